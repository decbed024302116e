"""The paper's Table 1: variables, per-subject values, statistics, tidy table, Markdown and LaTeX.

Per subject and condition each value is the median over trials (VP) or the
pooled R^2 (``results/exp/vp_per_subject.csv``) or the median of a trial
quantity (``results/exp/gait_per_subject.csv``); the table shows mean ± s.d.
across subjects in the paper's units.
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
    "render_markdown",
    "render_latex",
    "vp_ttests",
    "format_p",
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


def _fmt(x: float, decimals: int) -> str:
    return "–" if not np.isfinite(x) else f"{x:.{decimals}f}"


def format_p(p: float) -> str:
    """A p-value as the paper prints it: "<0.001" below 0.001, else three decimals ("–" if undefined)."""
    if p is None or not np.isfinite(p):
        return "–"
    return "<0.001" if p < 0.001 else f"{p:.3f}"


#: paper unit -> siunitx (the .tex tables typeset units with \si{})
_SI_UNITS = {
    "[cm]": r"[\si{\centi\metre}]",
    r"[\%]": r"[\si{\percent}]",
    "[m/s]": r"[\si{\metre\per\second}]",
    "[s]": r"[\si{\second}]",
}


def _tex_label(label: str) -> str:
    for plain, si in _SI_UNITS.items():
        label = label.replace(plain, si)
    return label


def _cells(table: pd.DataFrame, var: Table1Variable, step: int, conditions: Sequence[str]):
    sub = table[(table["variable"] == var.variable) & (table["step"] == step)].set_index(
        "condition"
    )
    cells = [
        (
            _fmt(sub.loc[c, "mean"], var.decimals),
            _fmt(sub.loc[c, "sd"], var.decimals),
            sub.loc[c, "superscript"],
        )
        for c in conditions
    ]
    first = sub.iloc[0]
    return cells, first["p_value"], first["F"], first["eta2_g"]


def render_markdown(
    table: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    alpha: float,
    variables: Sequence[Table1Variable] = TABLE1_VARIABLES,
    header: str = "",
) -> str:
    """Table 1 as Markdown: mean ± s.d. with post hoc superscripts, p-value (bold if < alpha), F/η²_G.

    ``header``: a line put above the table (e.g. that the data are synthetic).
    """
    head = ["Step", "Variable", *conditions, "p-value", "F-Value/η²"]
    lines = ([f"> {header}", ""] if header else []) + [
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for step in (-1, 0):
        group = None
        for var in variables:
            if step not in var.steps:
                continue
            if var.group != group:
                group = var.group
                lines.append(f"| **Step {step}** | **{group}** |" + " |" * (len(head) - 2))
            cells, p, f, eta = _cells(table, var, step, conditions)
            vals = [f"{m} ± {s}" + (f"<sup>{sup}</sup>" if sup else "") for m, s, sup in cells]
            ptxt = format_p(p)
            if np.isfinite(p) and p < alpha:
                ptxt = f"**{ptxt}**"
            lines.append(
                "| "
                + " | ".join([f"{step}", var.label_md, *vals, ptxt, f"{_fmt(f, 2)}/{_fmt(eta, 2)}"])
                + " |"
            )
    n = table["n"]
    n_txt = f"{n.min()}" if n.min() == n.max() else f"{n.min()}–{n.max()}"
    lines += [
        "",
        f"Mean ± s.d. across subjects (n = {n_txt} per cell, column `n` of the CSV). "
        "Superscripts: Šidák-corrected post hoc difference from "
        + ", ".join(f"{c} ('{'abcdefgh'[k]}')" for k, c in enumerate(conditions[:-1]))
        + f" at p < {alpha:g} (read where the ANOVA is significant); p-value and F/η²_G of the one-way"
        " repeated-measures ANOVA.",
        "",
    ]
    return "\n".join(lines)


def render_latex(
    table: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    alpha: float,
    variables: Sequence[Table1Variable] = TABLE1_VARIABLES,
    header: str = "",
) -> str:
    """Table 1 as a LaTeX ``tabular`` in the paper's layout; needs only ``booktabs`` and ``siunitx``.

    Units are typeset with ``\\si{}``, p-values as the paper prints them ("<0.001", three decimals),
    bold where p < alpha. ``header``: a first row across the table (e.g. that the data are synthetic).
    """
    ncond = len(conditions)
    ncols = 2 + 2 * ncond + 2
    spec = "ll" + "r@{${}\\pm{}$}l" * ncond + "cc"
    out = [
        "% Table 1. Preamble: \\usepackage{booktabs}\\usepackage{siunitx}",
        f"\\begin{{tabular}}{{{spec}}}",
        "  \\toprule",
    ]
    if header:
        out.append(f"  \\multicolumn{{{ncols}}}{{l}}{{\\emph{{{header}}}}}\\\\")
        out.append("  \\midrule")
    out += [
        "  &  & "
        + " & ".join(f"\\multicolumn{{2}}{{c}}{{\\textbf{{{c}}}}}" for c in conditions)
        + " & p-value & F-Value/$\\eta^2$\\\\",
        "  \\midrule",
    ]
    for k, step in enumerate((-1, 0)):
        rows = [v for v in variables if step in v.steps]
        if k:
            out.append("  \\midrule")
        out.append(f"  \\multicolumn{{{ncols}}}{{l}}{{\\textbf{{Step {step}}}}}\\\\")
        group = None
        for var in rows:
            if var.group != group:
                group = var.group
                out.append(f"  & \\textit{{{group}}} \\\\")
            cells, p, f, eta = _cells(table, var, step, conditions)
            vals = " & ".join(
                f"{m} & {s}" + (f"$^{{{sup}}}$" if sup else "") for m, s, sup in cells
            )
            ptxt = format_p(p).replace("<", "$<$")
            if np.isfinite(p) and p < alpha:
                ptxt = f"\\textbf{{{ptxt}}}"
            out.append(
                f"  & {_tex_label(var.label_tex)} & {vals} & {ptxt} & {_fmt(f, 2)}/{_fmt(eta, 2)}\\\\"
            )
    out += ["  \\bottomrule", "\\end{tabular}"]
    return "\n".join(out) + "\n"
