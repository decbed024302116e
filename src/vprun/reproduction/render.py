"""Write the reproduction report: claims CSV, Markdown, LaTeX, and HTML tables for the Snakemake report.

The first line of every rendering is the summary line of :func:`vprun.reproduction.evaluate.summary_line`.
The Markdown is written here; the LaTeX in :mod:`.render_tex`, the HTML tables in
:mod:`.render_html`, what they share in :mod:`.render_common` (all re-exported here).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from vprun.reproduction.evaluate import ClaimResult
from vprun.reproduction.render_common import (
    SYNTHETIC_NOTE,
    by_section,
    claims_frame,
    counts_line,
    format_number,
)
from vprun.reproduction.render_html import (
    render_claims_html,
    strip_math,
    table1_html,
    table_html,
)
from vprun.reproduction.render_tex import LATEX_PREAMBLE, render_latex, tex_escape, tex_unit
from vprun.stats.table1 import format_p

__all__ = [
    "claims_frame",
    "render_markdown",
    "render_latex",
    "render_claims_html",
    "table_html",
    "table1_html",
    "tex_escape",
    "tex_unit",
    "strip_math",
    "SYNTHETIC_NOTE",
    "LATEX_PREAMBLE",
    "format_p",
]


def render_markdown(
    results: Sequence[ClaimResult],
    /,
    *,
    summary: str,
    source: str,
    figures: Mapping[str, str],
    figure_dir: str = "../figures",
) -> str:
    """The report as Markdown: summary, then the paper's sections in order with figures and claims.

    ``figures`` maps a figure name (results/figures/<name>.png) to its caption title (paper numbering).
    """
    lines = [summary, "", f"All claims: {counts_line(results)}. Data source: {source}.", ""]
    if source == "synthetic":
        lines += [
            f"> {SYNTHETIC_NOTE} Experimental claims are therefore `not_comparable`; our "
            "number is shown all the same.",
            "",
        ]
    lines += [
        "Status: `reproduced` within the tolerance implied by the paper's printed rounding; "
        "`differs` outside it (explanation where the cause is known); `not_comparable` this data "
        "source cannot answer it; `not_computed` no output gives it. Registry: "
        "`config/paper_claims.yaml`; table: `results/reproduction/claims.csv`.",
        "",
    ]
    for section, rs in by_section(results).items():
        lines += [f"## {section}", "", f"{counts_line(rs)}.", ""]
        figs = list(dict.fromkeys(f for r in rs for f in r.claim.figures if f in figures))
        for f in figs:
            lines += [f"![{figures[f]}]({figure_dir}/{f}.png)", "", f"*{figures[f]}*", ""]
        lines += [
            "| claim | quantity | unit | paper | ours | status | explanation |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in rs:
            c = r.claim
            cells = [
                f"`{c.id}`",
                c.quantity,
                c.unit,
                c.paper_text(),
                format_number(r.ours),
                r.status,
                r.explanation,
            ]
            lines.append(
                "| "
                + " | ".join(str(x).replace("|", "\\|").replace("\n", " ") for x in cells)
                + " |"
            )
        lines.append("")
    return "\n".join(lines) + "\n"
