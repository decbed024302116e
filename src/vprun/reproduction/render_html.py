"""HTML tables for the Snakemake report: the claims, any results table, and Table 1."""

from __future__ import annotations

import html
import math
import re
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from vprun.reproduction.evaluate import ClaimResult
from vprun.reproduction.render_common import (
    STATUS_COLOURS,
    SYNTHETIC_NOTE,
    by_section,
    counts_line,
    format_number,
)
from vprun.stats.table1 import format_p

_CSS = """<style>
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;font-size:13px;margin:12px;color:#1f2328}
table{border-collapse:collapse;margin:8px 0}th,td{border:1px solid #d0d7de;padding:3px 7px;vertical-align:top}
th{background:#f6f8fa;text-align:left;position:sticky;top:0}td.num{text-align:right;font-variant-numeric:tabular-nums}
.banner{background:#fff8c5;border:1px solid #d4a72c;padding:6px 10px;margin:6px 0;font-weight:600}
.summary{font-size:15px;font-weight:600;margin:4px 0 8px 0}h2{font-size:15px;margin:18px 0 4px 0}
</style>"""


def _page(title: str, body: str, *, banner: str | None) -> str:
    head = f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>{_CSS}</head><body>"
    ban = f"<div class='banner'>{html.escape(banner)}</div>" if banner else ""
    return head + ban + body + "</body></html>\n"


def _cell(v) -> str:
    if isinstance(v, float | np.floating):
        return f"<td class='num'>{html.escape(format_number(float(v), 5))}</td>"
    if isinstance(v, int | np.integer) and not isinstance(v, bool):
        return f"<td class='num'>{int(v)}</td>"
    return f"<td>{html.escape('' if v is None or (isinstance(v, float) and math.isnan(v)) else str(v))}</td>"


def table_html(
    df: pd.DataFrame,
    /,
    *,
    title: str,
    note: str = "",
    banner: str | None = None,
    max_rows: int | None = None,
) -> str:
    """Any table as a self-contained HTML page (shown inline by the Snakemake report)."""
    shown = df if max_rows is None else df.head(max_rows)
    rows = ["<tr>" + "".join(f"<th>{html.escape(str(c))}</th>" for c in shown.columns) + "</tr>"]
    for rec in shown.itertuples(index=False):
        rows.append("<tr>" + "".join(_cell(v) for v in rec) + "</tr>")
    more = f"<p>{len(df) - len(shown)} more rows in the CSV.</p>" if len(shown) < len(df) else ""
    body = (
        f"<div class='summary'>{html.escape(title)}</div>"
        + (f"<p>{html.escape(note)}</p>" if note else "")
        + "<table>"
        + "".join(rows)
        + "</table>"
        + more
    )
    return _page(title, body, banner=banner)


def render_claims_html(results: Sequence[ClaimResult], /, *, summary: str, source: str) -> str:
    """The claims table as HTML, summary line first, grouped by section in the paper's order."""
    parts = [
        f"<div class='summary'>{html.escape(summary)}</div>",
        f"<p>All claims: {html.escape(counts_line(results))}. Registry config/paper_claims.yaml; "
        "CSV results/reproduction/claims.csv.</p>",
    ]
    for section, rs in by_section(results).items():
        parts.append(
            f"<h2>{html.escape(section)} <small>({html.escape(counts_line(rs))})</small></h2>"
        )
        parts.append(
            "<table><tr><th>claim</th><th>quantity</th><th>unit</th><th>paper</th><th>ours</th>"
            "<th>difference</th><th>status</th><th>explanation</th></tr>"
        )
        for r in rs:
            c = r.claim
            col = STATUS_COLOURS[r.status]
            parts.append(
                "<tr>" + f"<td><code>{html.escape(c.id)}</code></td><td>{html.escape(c.quantity)}"
                f"<br><small title='{html.escape(c.source)}'>{html.escape(c.source_where)}</small></td>"
                f"<td>{html.escape(c.unit)}</td><td class='num'>{html.escape(c.paper_text())}</td>"
                f"<td class='num'>{html.escape(format_number(r.ours))}</td><td class='num'>{html.escape(format_number(r.difference, 3))}</td>"
                f"<td style='color:{col};font-weight:600'>{r.status}</td><td>{html.escape(r.explanation)}</td></tr>"
            )
        parts.append("</table>")
    return _page(
        "Reproduction of the paper's numbers",
        "".join(parts),
        banner=SYNTHETIC_NOTE if source == "synthetic" else None,
    )


def table1_html(
    table: pd.DataFrame,
    /,
    *,
    conditions: Sequence[str],
    alpha: float,
    labels: Mapping[str, str],
    banner: str | None = None,
) -> str:
    """Table 1 in the paper's layout: mean ± s.d. with post hoc superscripts, p-value, F/η²_G."""
    head = (
        "<tr><th>step</th><th>variable</th>"
        + "".join(f"<th>{html.escape(c)}</th>" for c in conditions)
        + "<th>p-value</th><th>F / η²<sub>G</sub></th><th>n</th></tr>"
    )
    rows = [head]
    variables = list(dict.fromkeys(table["variable"]))
    order = [(step, var) for step in sorted(table["step"].unique()) for var in variables]
    for step, var in order:  # the paper's order: step -1 block, then step 0
        sub = table[(table["step"] == step) & (table["variable"] == var)]
        if sub.empty:
            continue
        sub = sub.set_index("condition")
        cells = []
        for c in conditions:
            if c not in sub.index:
                cells.append("<td>–</td>")
                continue
            m, s, sup = sub.loc[c, "mean"], sub.loc[c, "sd"], str(sub.loc[c, "superscript"] or "")
            sup = "" if sup == "nan" else sup
            d = 2 if str(sub.loc[c, "unit"]) in ("normalised impulse", "s") else 1
            cells.append(
                f"<td class='num'>{m:.{d}f} ± {s:.{d}f}"
                + (f"<sup>{html.escape(sup)}</sup>" if sup else "")
                + "</td>"
            )
        first = sub.iloc[0]
        p = float(first["p_value"])
        ptxt = format_p(p)
        ptxt = f"<b>{ptxt}</b>" if np.isfinite(p) and p < alpha else ptxt
        n = sub["n"]
        rows.append(
            f"<tr><td class='num'>{int(step)}</td><td>{html.escape(labels.get(var, var))}</td>"
            + "".join(cells)
            + f"<td class='num'>{ptxt}</td><td class='num'>{float(first['F']):.2f} / {float(first['eta2_g']):.2f}</td>"
            + f"<td class='num'>{n.min()}{'' if n.min() == n.max() else '–' + str(n.max())}</td></tr>"
        )
    body = (
        "<div class='summary'>Table 1: VP, R², impulses and gait properties (mean ± s.d. across subjects)</div>"
        f"<p>Superscripts: Šidák-corrected post hoc difference from {', '.join(f'{c} (' + 'abc'[k] + ')' for k, c in enumerate(conditions[:-1]))} "
        f"at p &lt; {alpha:g} (read where the rm-ANOVA is significant); bold p &lt; {alpha:g}. "
        "Impulses normalised by BW·√(l/g).</p><table>" + "".join(rows) + "</table>"
    )
    return _page("Table 1", body, banner=banner)


def strip_math(label: str) -> str:
    """'$\\mathrm{VPx_{100\\%}}$ [cm]' -> 'VPx 100% [cm]' (for HTML row labels)."""
    s = re.sub(r"\\mathrm\{([^}]*)\}", r"\1", label)
    return s.replace("$", "").replace("\\", "")
