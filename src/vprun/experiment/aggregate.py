"""Joining the per-subject outputs into the dataset-wide tidy tables."""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

if TYPE_CHECKING:  # annotations only: the Table 1 job joins tables and needs no xarray
    import xarray as xr

__all__ = [
    "concat_tables",
    "trial_counts",
    "mean_grf_curves",
    "exclusion_summary",
    "check_usable_trials",
    "AllTrialsExcludedError",
    "untested_note",
]


class AllTrialsExcludedError(RuntimeError):
    """Every trial of the dataset was excluded: the run has failed, whatever the exit status would say."""


def concat_tables(
    frames: Sequence[pd.DataFrame], /, *, columns: Sequence[str] | None = None
) -> pd.DataFrame:
    """Concatenate per-subject tables (skipping empty ones), keeping the column order."""
    nonempty = [f for f in frames if len(f)]
    cols = list(columns) if columns is not None else (list(frames[0].columns) if frames else [])
    if not nonempty:
        return pd.DataFrame(columns=cols)
    return pd.concat(nonempty, ignore_index=True)[cols]


def trial_counts(
    sheet: pd.DataFrame, stances: pd.DataFrame, excluded: pd.DataFrame, /
) -> pd.DataFrame:
    """Per subject and condition: trials listed in trials.csv, used, excluded, and whether a VP is estimated.

    Raises
    ------
    ValueError
        If a listed trial is neither used nor excluded (nothing may be lost silently).
    """
    listed = sheet.groupby(["subject", "condition"]).size().rename("n_listed")
    used_trials = stances.drop_duplicates(["subject", "condition", "trial"])
    used = used_trials.groupby(["subject", "condition"]).size().rename("n_used")
    excl = excluded.groupby(["subject", "condition"]).size().rename("n_excluded")
    out = pd.concat([listed, used, excl], axis=1).fillna(0).astype(int).reset_index()
    lost = out[out["n_listed"] != out["n_used"] + out["n_excluded"]]
    if len(lost):
        raise ValueError("trials neither used nor excluded: " + lost.to_string(index=False))
    # imported here: vprun.experiment.subject pulls in scipy (1.4 CPU-s), which the Table 1 job
    # (untested_note) does not need
    from vprun.experiment.subject import NO_VP_CONDITIONS

    out["vp_estimated"] = ~out["condition"].isin(NO_VP_CONDITIONS)
    return out.sort_values(["subject", "condition"], kind="stable").reset_index(drop=True)


def mean_grf_curves(subjects: Sequence[xr.Dataset], /, *, conditions: Sequence[str], step: int = 0):
    """Per-subject mean normalised GRF [x, z] (BW) of one step per condition.

    ``subjects``: preprocessed subjects (``results/exp/preprocessed/{subject}.nc``); padding slots
    (``trial_present`` 0) are left out.

    Returns
    -------
    curves : dict condition -> ndarray (n_subject_with_data, 2, n_phase)
    phase : ndarray (n_phase,) percent of stance
    """
    phase = None
    curves: dict[str, list] = {c: [] for c in conditions}
    for ds in subjects:
        if int(ds["trial_present"].sum()) == 0:
            continue
        phase = ds["phase"].values
        for c in conditions:
            if c not in ds.indexes["condition"]:
                continue
            sel = ds["trial_present"].sel(condition=c).values.astype(bool)
            if not sel.any():
                continue
            at = {"condition": c, "step": step}
            gx = ds["norm_grf_x_bw"].sel(at).values[sel].mean(axis=0)
            gz = ds["norm_grf_z_bw"].sel(at).values[sel].mean(axis=0)
            curves[c].append(np.vstack([gx, gz]))
    if phase is None:
        raise ValueError("no subject has any usable trial")
    return {c: np.array(v) for c, v in curves.items() if v}, phase


_PATH = re.compile(r"(?:[A-Za-z]:)?[^\s:;,()']*[/\\][^\s:;,()']*")
_NUMBER = re.compile(r"(?<![A-Za-z_])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?", re.IGNORECASE)


def _reason_kind(reason: str) -> str:
    """A reason with its file paths and numbers replaced, so that reasons of one kind group together."""
    text = _PATH.sub("<file>", str(reason))
    return _NUMBER.sub("#", text).strip()


def exclusion_summary(excluded: pd.DataFrame, /) -> pd.DataFrame:
    """Exclusions by kind of reason: ``reason``, ``n_trials``, ``example`` (one full reason), most frequent first."""
    if excluded.empty:
        return pd.DataFrame(columns=["reason", "n_trials", "example"])
    kinds = excluded["reason"].astype(str).map(_reason_kind)
    out = (
        pd.DataFrame({"reason": kinds, "example": excluded["reason"].astype(str)})
        .groupby("reason", sort=False)
        .agg(n_trials=("example", "size"), example=("example", "first"))
        .reset_index()
        .sort_values(["n_trials", "reason"], ascending=[False, True], kind="stable")
    )
    return out.reset_index(drop=True)


def check_usable_trials(counts: pd.DataFrame, excluded: pd.DataFrame, /) -> pd.DataFrame:
    """Fail loudly when every listed trial was excluded; otherwise return the exclusion summary.

    Parameters
    ----------
    counts : pandas.DataFrame
        :func:`trial_counts` (``n_listed``, ``n_used``, ``n_excluded``).
    excluded : pandas.DataFrame
        All exclusions (``reason`` column).

    Raises
    ------
    AllTrialsExcludedError
        Naming the counts and every kind of reason with its count and an example.
    """
    summary = exclusion_summary(excluded)
    n_listed, n_used = int(counts["n_listed"].sum()), int(counts["n_used"].sum())
    if n_used == 0:
        lines = [
            f"  {r.n_trials} x {r.reason}\n      e.g. {r.example}" for r in summary.itertuples()
        ]
        raise AllTrialsExcludedError(
            f"every trial of the dataset was excluded ({n_listed} listed, 0 used, {len(excluded)} excluded); "
            "nothing can be analysed. Exclusions by reason:\n"
            + ("\n".join(lines) or "  (none recorded)")
            + "\nSee results/exp/excluded_trials.csv, the preprocess.* settings (e.g. preprocess.grf_sign, "
            "preprocess.plausibility) and docs/data-contract.md."
        )
    return summary


def untested_note(anova: pd.DataFrame, /) -> str:
    """Markdown paragraph naming the rm-ANOVAs that could not be run (e.g. not enough subjects); "" if none.

    Parameters
    ----------
    anova : pandas.DataFrame
        ``variable, step, ..., n_subjects, status`` (status "ok" or why no test was possible).
    """
    bad = anova[anova["status"].astype(str) != "ok"]
    if bad.empty:
        return ""
    by_status = bad.groupby("status", sort=False)
    parts = []
    for status, grp in by_status:
        names = ", ".join(
            f"{v} (step {int(s)})" for v, s in zip(grp["variable"], grp["step"], strict=True)
        )
        parts.append(f"- {status}: {names}")
    n = int(bad["n_subjects"].min())
    head = (
        "**Not enough subjects for the repeated-measures ANOVA**"
        if n < 2
        else "**rm-ANOVA not run**"
    )
    return "\n".join(
        [f"{head} ({len(bad)} of {len(anova)} tests; p, F and η² are empty there):", *parts, ""]
    )
