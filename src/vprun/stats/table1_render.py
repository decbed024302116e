"""Table 1 as Markdown and LaTeX (``results/tables/table1.md`` and ``.tex``), in the paper's
layout: mean ± s.d. per condition and step, p-values and the post hoc superscripts."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from vprun.stats.table1 import TABLE1_VARIABLES, Table1Variable

__all__ = ["format_p", "render_markdown", "render_latex"]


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
