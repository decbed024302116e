"""Hypothesis tests with pingouin 0.7 (repeated-measures ANOVA, Šidák post hoc, one-sample t-tests)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

__all__ = ["rm_anova", "posthoc_sidak", "ttests_against_zero", "complete_cases"]


def _pingouin():
    """pingouin, imported on first use (2 CPU-s: Table 1's job imports this module but runs no test)."""
    import pingouin

    return pingouin


def complete_cases(
    long: pd.DataFrame, /, *, conditions: Sequence[str], dv: str = "value"
) -> pd.DataFrame:
    """Rows of subjects that have a finite ``dv`` in every condition (listwise deletion, as an rm-ANOVA needs)."""
    sel = long[long["condition"].isin(conditions) & np.isfinite(long[dv].astype(float))]
    counts = sel.groupby("subject")["condition"].nunique()
    keep = counts.index[counts == len(conditions)]
    return sel[sel["subject"].isin(keep)].copy()


def rm_anova(long: pd.DataFrame, /, *, conditions: Sequence[str], dv: str = "value") -> dict:
    """One-way repeated-measures ANOVA of ``dv`` over ``condition`` (pingouin ``rm_anova``).

    Parameters
    ----------
    long : pandas.DataFrame
        Columns ``subject, condition`` and ``dv``; one row per subject and condition.
    conditions : sequence of str
        Levels of the within factor.

    Returns
    -------
    dict
        ``F, p_value`` (uncorrected, as the paper reports), ``eta2_g`` (pingouin's
        generalised eta squared ``ng2``), ``ddof1, ddof2``, the Greenhouse-Geisser
        ``p_gg`` and ``epsilon_gg`` and Mauchly's ``sphericity`` verdict (for
        reference), ``n_subjects`` and
        ``status`` ("ok" or why no test was possible; then F, p are NaN).
    """
    data = complete_cases(long, conditions=conditions, dv=dv)
    n = data["subject"].nunique()
    out = {
        "F": np.nan,
        "p_value": np.nan,
        "eta2_g": np.nan,
        "ddof1": np.nan,
        "ddof2": np.nan,
        "p_gg": np.nan,
        "epsilon_gg": np.nan,
        "sphericity": None,
        "n_subjects": n,
        "status": "ok",
    }
    if n < 2:
        out["status"] = f"not tested: {n} subject(s) with data in all of {', '.join(conditions)}"
        return out
    resid = data[dv] - data.groupby("subject")[dv].transform("mean")
    if np.allclose(resid, 0.0) or np.allclose(data.groupby("condition")[dv].var(ddof=1), 0.0):
        out["status"] = "not tested: no variance within subjects"
        return out
    res = _pingouin().rm_anova(
        data=data, dv=dv, within="condition", subject="subject", detailed=False, correction=True
    )
    row = res.iloc[0]
    out.update(
        F=float(row["F"]),
        p_value=float(row["p_unc"]),
        eta2_g=float(row["ng2"]),
        ddof1=float(row["ddof1"]),
        ddof2=float(row["ddof2"]),
        p_gg=float(row["p_GG_corr"]),
        epsilon_gg=float(row["eps"]),
        sphericity=bool(row["sphericity"]),
    )
    return out


def posthoc_sidak(
    long: pd.DataFrame, /, *, conditions: Sequence[str], dv: str = "value"
) -> pd.DataFrame:
    """Paired t-tests between all pairs of conditions, Šidák-corrected (pingouin ``pairwise_tests``).

    Returns
    -------
    pandas.DataFrame
        ``A, B, T, dof, p_unc, p_sidak, hedges, n_subjects``; empty when fewer
        than two complete subjects.
    """
    cols = ["A", "B", "T", "dof", "p_unc", "p_sidak", "hedges", "n_subjects"]
    data = complete_cases(long, conditions=conditions, dv=dv)
    n = data["subject"].nunique()
    if n < 2:
        return pd.DataFrame(columns=cols)
    res = _pingouin().pairwise_tests(
        data=data, dv=dv, within="condition", subject="subject", padjust="sidak"
    )
    out = pd.DataFrame(
        {
            "A": res["A"].astype(str),
            "B": res["B"].astype(str),
            "T": res["T"].astype(float),
            "dof": res["dof"].astype(float),
            "p_unc": res["p_unc"].astype(float),
            "p_sidak": res["p_corr"].astype(float),
            "hedges": res["hedges"].astype(float),
        }
    )
    out["n_subjects"] = n
    return out[cols]


def ttests_against_zero(values: dict[str, np.ndarray], /) -> pd.DataFrame:
    """One-sample t-tests of each condition's values against 0, Šidák-corrected over the conditions.

    Parameters
    ----------
    values : dict
        condition -> per-subject values (NaN are dropped).

    Returns
    -------
    pandas.DataFrame
        ``condition, n, mean, T, dof, p_unc, p_sidak``.
    """
    rows = []
    for cond, vals in values.items():
        v = np.asarray(vals, dtype=float)
        v = v[np.isfinite(v)]
        if v.size >= 2 and np.std(v) > 0:
            res = _pingouin().ttest(v, 0.0).iloc[0]
            rows.append(
                {
                    "condition": cond,
                    "n": v.size,
                    "mean": float(v.mean()),
                    "T": float(res["T"]),
                    "dof": float(res["dof"]),
                    "p_unc": float(res["p_val"]),
                }
            )
        else:
            rows.append(
                {
                    "condition": cond,
                    "n": v.size,
                    "mean": float(v.mean()) if v.size else np.nan,
                    "T": np.nan,
                    "dof": np.nan,
                    "p_unc": np.nan,
                }
            )
    df = pd.DataFrame(rows, columns=["condition", "n", "mean", "T", "dof", "p_unc"])
    ok = df["p_unc"].notna()
    df["p_sidak"] = np.nan
    if ok.any():
        _, corrected = _pingouin().multicomp(df.loc[ok, "p_unc"].to_numpy(), method="sidak")
        df.loc[ok, "p_sidak"] = corrected
    return df
