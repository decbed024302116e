"""The paper's Table 1: variables, per-subject values, statistics and the tidy table (its Markdown and
LaTeX in :mod:`vprun.stats.table1_render`, importable from here too).

Per subject and condition each value is the median over trials (VP) or the
pooled R^2 (``results/exp/vp_per_subject.csv``) or the median of a trial
quantity (``results/exp/gait_per_subject.csv``); the table shows mean ± s.d.
across subjects in the paper's units.

Why this size (about 450 lines): some 180 of them are :data:`TABLE1_VARIABLES`, one entry per
row of the paper's Table 1 (label, unit, source column, scale, decimals), kept in one place with
the code that reads it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from vprun.constants import FIT_WINDOWS
from vprun.stats.hypothesis_tests import posthoc_sidak, rm_anova, ttests_against_zero

__all__ = [
    "Table1Variable",
    "TABLE1_VARIABLES",
    "TABLE1_COLUMNS",
    "EXTRA_VARIABLES",
    "per_subject_values",
    "table1_statistics",
    "assemble_table1",
    "vp_ttests",
    "LATEX_PACKAGES",
]

#: The only LaTeX packages the .tex tables need (documented in docs/reproduction.md).
LATEX_PACKAGES = ("booktabs", "siunitx")

TABLE1_COLUMNS = [
    "variable",
    "unit",
    "step",
    "condition",
    "mean",
    "sd",
    "n",
    "p_value",
    "F",
    "eta2_g",
    "superscript",
]


@dataclass(frozen=True)
class Table1Variable:
    """One row of Table 1.

    Attributes
    ----------
    variable : str
        Name in the tidy CSV.
    group : str
        Block of the table ("VP variables", "Impulse", "Gait properties").
    label_md, label_tex : str
        Row labels.
    unit : str
        Paper unit.
    source : str
        "vp" (vp_per_subject.csv) or "gait" (gait_per_subject.csv).
    column : str
        Source column.
    fit_window : int or None
        90 or 100 for VP-table variables: the fit window, the ``dataset`` column of
        ``vp_per_subject.csv``.
    scale : float
        Factor from SI to the paper unit.
    decimals : int
        Decimals shown.
    steps : tuple of int
        Steps the row appears in.
    """

    variable: str
    group: str
    label_md: str
    label_tex: str
    unit: str
    source: str
    column: str
    fit_window: int | None
    scale: float
    decimals: int
    steps: tuple[int, ...] = (-1, 0)


_IMP = "normalised impulse"
TABLE1_VARIABLES: tuple[Table1Variable, ...] = (
    Table1Variable(
        "vp_x_100",
        "VP variables",
        "VPx 100% [cm]",
        r"$\mathrm{VPx_{100\%}}$ [cm]",
        "cm",
        "vp",
        "vp_x_m",
        100,
        100.0,
        1,
    ),
    Table1Variable(
        "vp_x_90",
        "VP variables",
        "VPx 90% [cm]",
        r"$\mathrm{VPx_{90\%}}$ [cm]",
        "cm",
        "vp",
        "vp_x_m",
        90,
        100.0,
        1,
    ),
    Table1Variable(
        "vp_z_100",
        "VP variables",
        "VPz 100% [cm]",
        r"$\mathrm{VPz_{100\%}}$ [cm]",
        "cm",
        "vp",
        "vp_z_m",
        100,
        100.0,
        1,
    ),
    Table1Variable(
        "vp_z_90",
        "VP variables",
        "VPz 90% [cm]",
        r"$\mathrm{VPz_{90\%}}$ [cm]",
        "cm",
        "vp",
        "vp_z_m",
        90,
        100.0,
        1,
    ),
    Table1Variable(
        "r2_100",
        "VP variables",
        "R² 100% [%]",
        r"$R^{2}_\mathrm{100\%}$ [\%]",
        "%",
        "vp",
        "r2",
        100,
        100.0,
        1,
    ),
    Table1Variable(
        "r2_90",
        "VP variables",
        "R² 90% [%]",
        r"$R^{2}_\mathrm{90\%}$ [\%]",
        "%",
        "vp",
        "r2",
        90,
        100.0,
        1,
    ),
    Table1Variable(
        "impulse_brake_x",
        "Impulse",
        "p brake,x",
        r"$\vec{p}_\mathrm{brake,x}$",
        _IMP,
        "gait",
        "impulse_brake_x_norm",
        None,
        1.0,
        2,
    ),
    Table1Variable(
        "impulse_brake_z",
        "Impulse",
        "p brake,z",
        r"$\vec{p}_\mathrm{brake,z}$",
        _IMP,
        "gait",
        "impulse_brake_z_norm",
        None,
        1.0,
        2,
    ),
    Table1Variable(
        "impulse_prop_x",
        "Impulse",
        "p prop,x",
        r"$\vec{p}_\mathrm{prop,x}$",
        _IMP,
        "gait",
        "impulse_prop_x_norm",
        None,
        1.0,
        2,
    ),
    Table1Variable(
        "impulse_prop_z",
        "Impulse",
        "p prop,z",
        r"$\vec{p}_\mathrm{prop,z}$",
        _IMP,
        "gait",
        "impulse_prop_z_norm",
        None,
        1.0,
        2,
    ),
    Table1Variable(
        "velocity",
        "Gait properties",
        "velocity [m/s]",
        r"velocity [m/s]",
        "m/s",
        "gait",
        "speed_m_per_s",
        None,
        1.0,
        1,
        (0,),
    ),
    Table1Variable(
        "stance_time",
        "Gait properties",
        "stance time [s]",
        r"stance time [s]",
        "s",
        "gait",
        "stance_time_s",
        None,
        1.0,
        2,
        (0,),
    ),
    Table1Variable(
        "duty_factor",
        "Gait properties",
        "duty factor [%]",
        r"duty factor [\%]",
        "%",
        "gait",
        "duty_factor",
        None,
        100.0,
        1,
        (0,),
    ),
)

#: Tested like Table 1 rows but not part of the paper's table (reported in the text).
EXTRA_VARIABLES: tuple[Table1Variable, ...] = (
    Table1Variable(
        "com_height_td",
        "Gait properties",
        "CoM height above CoP at TD [cm]",
        "CoM height at TD [cm]",
        "cm",
        "gait",
        "com_height_td_m",
        None,
        100.0,
        1,
        (0,),
    ),
)


def per_subject_values(
    vp: pd.DataFrame,
    gait: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    variables: Sequence[Table1Variable] = TABLE1_VARIABLES,
) -> pd.DataFrame:
    """Long table ``variable, unit, step, condition, subject, value`` in paper units."""
    frames = []
    for var in variables:
        src = vp if var.source == "vp" else gait
        sel = src[src["condition"].isin(conditions) & src["step"].isin(var.steps)]
        if var.fit_window is not None:
            sel = sel[sel["dataset"].astype(int) == var.fit_window]
        frames.append(
            pd.DataFrame(
                {
                    "variable": var.variable,
                    "unit": var.unit,
                    "step": sel["step"].astype(int).to_numpy(),
                    "condition": sel["condition"].to_numpy(),
                    "subject": sel["subject"].to_numpy(),
                    "value": sel[var.column].astype(float).to_numpy() * var.scale,
                }
            )
        )
    return pd.concat(frames, ignore_index=True)


def table1_statistics(
    values: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    variables: Sequence[Table1Variable] = TABLE1_VARIABLES,
):
    """rm-ANOVA and Šidák post hoc tests for every variable and step.

    Returns
    -------
    anova : pandas.DataFrame
        ``variable, step, F, p_value, eta2_g, ddof1, ddof2, p_gg, epsilon_gg, sphericity,
        n_subjects, status``.
    posthoc : pandas.DataFrame
        ``variable, step, A, B, T, dof, p_unc, p_sidak, hedges, n_subjects``.
    """
    an, ph = [], []
    for var in variables:
        for step in var.steps:
            sel = values[(values["variable"] == var.variable) & (values["step"] == step)]
            an.append(
                {"variable": var.variable, "step": step} | rm_anova(sel, conditions=conditions)
            )
            p = posthoc_sidak(sel, conditions=conditions)
            p.insert(0, "step", step)
            p.insert(0, "variable", var.variable)
            ph.append(p)
    anova = pd.DataFrame(
        an,
        columns=[
            "variable",
            "step",
            "F",
            "p_value",
            "eta2_g",
            "ddof1",
            "ddof2",
            "p_gg",
            "epsilon_gg",
            "sphericity",
            "n_subjects",
            "status",
        ],
    )
    posthoc = pd.concat(ph, ignore_index=True) if ph else pd.DataFrame()
    return anova, posthoc


def _superscript(
    posthoc: pd.DataFrame, condition: str, conditions: Sequence[str], alpha: float
) -> str:
    letters = []
    pos = list(conditions).index(condition)
    for j, other in enumerate(conditions[:pos]):
        hit = posthoc[
            ((posthoc["A"] == other) & (posthoc["B"] == condition))
            | ((posthoc["A"] == condition) & (posthoc["B"] == other))
        ]
        if len(hit) and float(hit["p_sidak"].iloc[0]) < alpha:
            letters.append("abcdefgh"[j])
    return ",".join(letters)


def assemble_table1(
    values: pd.DataFrame,
    anova: pd.DataFrame,
    posthoc: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    alpha: float,
    variables: Sequence[Table1Variable] = TABLE1_VARIABLES,
) -> pd.DataFrame:
    """Tidy Table 1: one row per variable × step × condition (``TABLE1_COLUMNS``).

    mean and sd (ddof = 1) run over the subjects with a value in that
    condition (``n``); ``p_value, F, eta2_g`` are the variable's rm-ANOVA
    (complete subjects); ``superscript`` lists 'a' / 'b' (...) where the
    Šidák-corrected post hoc test differs from the first / second condition at
    p < alpha; post hoc tests are read only when the rm-ANOVA itself is
    significant (p < alpha), as in the paper (all pairwise tests are in the
    post hoc table regardless).
    """
    rows = []
    for var in variables:
        for step in var.steps:
            a = anova[(anova["variable"] == var.variable) & (anova["step"] == step)].iloc[0]
            ph = (
                posthoc[(posthoc["variable"] == var.variable) & (posthoc["step"] == step)]
                if len(posthoc)
                else posthoc
            )
            for cond in conditions:
                v = values[
                    (values["variable"] == var.variable)
                    & (values["step"] == step)
                    & (values["condition"] == cond)
                ]["value"].astype(float)
                v = v[np.isfinite(v)]
                rows.append(
                    {
                        "variable": var.variable,
                        "unit": var.unit,
                        "step": step,
                        "condition": cond,
                        "mean": float(v.mean()) if len(v) else np.nan,
                        "sd": float(v.std(ddof=1)) if len(v) > 1 else np.nan,
                        "n": len(v),
                        "p_value": a["p_value"],
                        "F": a["F"],
                        "eta2_g": a["eta2_g"],
                        "superscript": (
                            _superscript(ph, cond, conditions, alpha)
                            if len(ph) and np.isfinite(a["p_value"]) and a["p_value"] < alpha
                            else ""
                        ),
                    }
                )
    return pd.DataFrame(rows, columns=TABLE1_COLUMNS)


def vp_ttests(vp: pd.DataFrame, /, *, conditions: Sequence[str]) -> pd.DataFrame:
    """One-sample t-tests of VPx and VPz against 0 per condition, step and fit window (Šidák over conditions).

    Returns ``coordinate, step, dataset, condition, n, mean_cm, T, dof, p_unc, p_sidak``.
    """
    frames = []
    for coord in ("vp_x_m", "vp_z_m"):
        for step in sorted(vp["step"].unique()):
            for window in FIT_WINDOWS:
                sel = vp[(vp["step"] == step) & (vp["dataset"].astype(int) == window)]
                vals = {c: sel.loc[sel["condition"] == c, coord].to_numpy() for c in conditions}
                res = ttests_against_zero(vals)
                res.insert(0, "dataset", window)
                res.insert(0, "step", int(step))
                res.insert(0, "coordinate", coord.split("_")[1])
                res["mean"] = res["mean"] * 100.0
                frames.append(res.rename(columns={"mean": "mean_cm"}))
    return pd.concat(frames, ignore_index=True)


# The Markdown and LaTeX of the table live in vprun.stats.table1_render (which uses the variables
# above); they are served from here when asked for, so that neither module imports the other
# while it is being imported.
_RENDER = ("format_p", "render_markdown", "render_latex")
__all__ += list(_RENDER)


def __getattr__(name: str):
    if name in _RENDER:
        from vprun.stats import table1_render

        return getattr(table1_render, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
