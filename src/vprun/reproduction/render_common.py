"""What the renderings of the reproduction report share: the synthetic-data note, status colours,
number formatting and the claims grouped by section."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import pandas as pd

from vprun.reproduction.claims import SECTIONS
from vprun.reproduction.evaluate import CLAIMS_COLUMNS, STATUSES, ClaimResult, counts

SYNTHETIC_NOTE = (
    "Synthetic data: the experiment numbers come from vprun's synthetic dataset (known ground "
    "truth), not from the paper's recordings."
)

STATUS_COLOURS = {
    "reproduced": "#1a7f37",
    "differs": "#b35900",
    "not_comparable": "#6e7781",
    "not_computed": "#8250df",
}


def format_number(x, digits: int = 4) -> str:
    """``x`` with ``digits`` significant digits for the report (empty when missing, ±∞ when infinite)."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return (
            "∞"
            if isinstance(x, float) and math.isinf(x) and x > 0
            else ("" if x is None or math.isnan(x) else "−∞")
        )
    return f"{x:.{digits}g}"


def claims_frame(results: Iterable[ClaimResult]) -> pd.DataFrame:
    """The claims table with the columns of issue 12 (``CLAIMS_COLUMNS``)."""
    return pd.DataFrame([r.row() for r in results], columns=CLAIMS_COLUMNS)


def by_section(results: Sequence[ClaimResult]) -> dict[str, list[ClaimResult]]:
    out: dict[str, list[ClaimResult]] = {s: [] for s in SECTIONS}
    for r in results:
        out[r.claim.section].append(r)
    return {s: v for s, v in out.items() if v}


def counts_line(results: Sequence[ClaimResult]) -> str:
    n = counts(results)
    return ", ".join(f"{n[s]} {s.replace('_', ' ')}" for s in STATUSES)
