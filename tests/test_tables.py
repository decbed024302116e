"""CI validation of the tidy tables of a full build (issue 5, item 3).

Expected values live in reviewed files under ``tests/expected/``, each with
its source (a paper table and row, or a ground-truth column of the synthetic
dataset); none is produced by the code under test.
"""

from __future__ import annotations

import math

import pandas as pd
import pytest
import yaml
from conftest import ROOT

EXPECTED = ROOT / "tests" / "expected"

pytestmark = pytest.mark.integration


def _table2_expectations():
    return yaml.safe_load((EXPECTED / "table2_paper.yaml").read_text())


@pytest.fixture(scope="module")
def table2(small_build) -> pd.DataFrame:
    return pd.read_csv(small_build / "results" / "tables" / "table2_gait_properties.csv")


def test_table2_has_the_issue_columns(table2):
    assert list(table2.columns) == ["property", "unit", "value"]


@pytest.mark.parametrize("row", _table2_expectations(), ids=lambda r: r["property"])
def test_table2_matches_the_paper(table2, row):
    hits = table2.loc[table2["property"] == row["property"], "value"]
    assert len(hits) == 1, f"Table 2 has no single row {row['property']!r}: {table2['property'].tolist()}"
    value = float(hits.iloc[0])
    if row.get("abs"):
        value = abs(value)
    assert math.isclose(value, row["value"], abs_tol=row["tol"]), (
        f"{row['property']}: {value} vs paper {row['value']} ± {row['tol']} ({row['source']})"
    )
