"""The reproduction report as LaTeX (``results/reproduction/report.tex``) and the escaping of
text and units for it; :data:`LATEX_PREAMBLE` is what the .tex tables and the report need."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from vprun.reproduction.evaluate import ClaimResult
from vprun.reproduction.render_common import SYNTHETIC_NOTE, by_section, counts_line, format_number

#: The minimal preamble the .tex tables and the report need (documented in docs/reproduction.md).
LATEX_PREAMBLE = r"""\documentclass[10pt]{article}
\usepackage[a4paper,margin=2cm]{geometry}
\usepackage{booktabs}
\usepackage{siunitx}
\usepackage{longtable}
\usepackage{graphicx}
\sisetup{detect-all}
\DeclareSIUnit\bw{BW}
% no /ID in the PDF trailer (it hashes the build path), so that a rebuild is byte-identical
\ifdefined\pdftrailerid\pdftrailerid{}\fi
"""


_TEX_MAP = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
    "±": r"$\pm$",
    "−": "-",
    "–": "--",
    "—": "---",
    "≈": r"$\approx$",
    "≤": r"$\leq$",
    "≥": r"$\geq$",
    "∞": r"$\infty$",
    "²": r"\textsuperscript{2}",
    "⁻": r"\textsuperscript{-}",
    "¹": r"\textsuperscript{1}",
    "·": r"$\cdot$",
    "×": r"$\times$",
    "θ": r"$\theta$",
    "Δ": r"$\Delta$",
    "τ": r"$\tau$",
    "η": r"$\eta$",
    "°": r"\si{\degree}",
    "ẋ": r"$\dot{x}$",
    "l̇": r"$\dot{l}$",
    "Š": r"\v{S}",
    "á": r"\'a",
    "é": r"\'e",
    "ö": r"\"o",
    "ü": r"\"u",
    "…": r"\dots{}",
    "’": "'",
    "‘": "`",
    "“": "``",
    "”": "''",
    "→": r"$\to$",
    "<": r"\textless{}",
    ">": r"\textgreater{}",
    "\u0307": "",
}


def tex_escape(text: str) -> str:
    """Plain text (with the Unicode this project writes) as LaTeX that pdflatex compiles."""
    out = []
    for ch in str(text):
        if ch in _TEX_MAP:
            out.append(_TEX_MAP[ch])
        elif ord(ch) < 128:
            out.append(ch)
        else:
            out.append("?")
    return "".join(out)


_TEX_UNITS = {
    "cm": r"\si{\centi\metre}",
    "m": r"\si{\metre}",
    "m/s": r"\si{\metre\per\second}",
    "s": r"\si{\second}",
    "%": r"\si{\percent}",
    "deg": r"\si{\degree}",
    "BW": r"\si{\bw}",
    "kg": r"\si{\kilogram}",
    "kN/m": r"\si{\kilo\newton\per\metre}",
    "kN s/m": r"\si{\kilo\newton\second\per\metre}",
    "J": r"\si{\joule}",
    "kg m²": r"\si{\kilogram\metre\squared}",
    "1": "--",
    "steps": "steps",
}


def tex_unit(unit: str) -> str:
    """A unit of the registry typeset with siunitx."""
    return _TEX_UNITS.get(unit, tex_escape(unit))


def render_latex(
    results: Sequence[ClaimResult],
    /,
    *,
    summary: str,
    source: str,
    figures: Mapping[str, str],
    figure_dir: str = "../figures",
    with_figures: bool = True,
) -> str:
    """The report as a LaTeX document (preamble :data:`LATEX_PREAMBLE`), sections in the paper's order."""
    out = [
        "% " + summary,
        LATEX_PREAMBLE,
        r"\begin{document}",
        r"\section*{Reproduction report}",
        tex_escape(summary) + r"\par",
        "",
        tex_escape(f"All claims: {counts_line(results)}. Data source: {source}.") + r"\par",
    ]
    if source == "synthetic":
        out.append(r"\textbf{" + tex_escape(SYNTHETIC_NOTE) + r"}\par")
    for section, rs in by_section(results).items():
        out += [
            "",
            r"\section*{" + tex_escape(section) + "}",
            tex_escape(counts_line(rs)) + r"\par",
        ]
        if with_figures:
            for f in dict.fromkeys(x for r in rs for x in r.claim.figures if x in figures):
                out += [
                    r"\begin{center}",
                    rf"\includegraphics[width=0.9\linewidth]{{{figure_dir}/{f}.pdf}}",
                    r"\\ \small " + tex_escape(figures[f]),
                    r"\end{center}",
                ]
        out += [
            r"\begin{longtable}{p{0.23\linewidth}p{0.3\linewidth}lrrl}",
            r"\toprule",
            r"claim & quantity & unit & paper & ours & status \\",
            r"\midrule",
            r"\endhead",
        ]
        for r in rs:
            c = r.claim
            out.append(
                " & ".join(
                    [
                        r"\footnotesize\texttt{" + tex_escape(c.id) + "}",
                        r"\footnotesize " + tex_escape(c.quantity),
                        tex_unit(c.unit),
                        tex_escape(c.paper_text()),
                        tex_escape(format_number(r.ours)),
                        tex_escape(r.status.replace("_", " ")),
                    ]
                )
                + r" \\"
            )
            if r.explanation and r.status != "not_comparable":
                out.append(
                    r"\multicolumn{6}{p{0.95\linewidth}}{\footnotesize\emph{"
                    + tex_escape(r.explanation)
                    + r"}} \\"
                )
        out += [r"\bottomrule", r"\end{longtable}"]
    out.append(r"\end{document}")
    return "\n".join(out) + "\n"
