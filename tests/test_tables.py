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
from helpers.agreed_columns import TABLE1_COLUMNS, VP_PER_SUBJECT_COLUMNS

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
    assert len(hits) == 1, (
        f"Table 2 has no single row {row['property']!r}: {table2['property'].tolist()}"
    )
    value = float(hits.iloc[0])
    if row.get("abs"):
        value = abs(value)
    assert math.isclose(value, row["value"], abs_tol=row["tol"]), (
        f"{row['property']}: {value} vs paper {row['value']} ± {row['tol']} ({row['source']})"
    )


def _table1_expectations() -> dict:
    return yaml.safe_load((EXPECTED / "table1_truth.yaml").read_text())


@pytest.fixture(scope="module")
def table1(small_build) -> pd.DataFrame:
    return pd.read_csv(small_build / "results" / "tables" / "table1_vp_statistics.csv")


@pytest.fixture(scope="module")
def truth(small_build) -> pd.DataFrame:
    return pd.read_csv(small_build / "results" / "dataset" / "ground_truth_subjects.csv")


def test_table1_has_the_issue_columns(table1):
    assert list(table1.columns) == TABLE1_COLUMNS


@pytest.mark.parametrize("row", _table1_expectations()["rows"], ids=lambda r: r["variable"])
def test_table1_recovers_the_synthetic_truth(table1, truth, row):
    for step in row["steps"]:
        for cond in ("V0", "V10", "C10"):
            got = table1.query(
                "variable == @row['variable'] and step == @step and condition == @cond"
            )
            assert len(got) == 1, (row["variable"], step, cond)
            true = (
                truth.query("step == @step and condition == @cond")[row["truth"]].mean()
                * row["scale"]
            )
            value = float(got["mean"].iloc[0])
            tol = row.get("abs_tol", 0.0) or row["rel_tol"] * abs(true)
            assert abs(value - true) <= tol, (
                f"{row['variable']} step {step} {cond}: table {value:.5g}, truth {true:.5g} ± {tol:.3g} ({row['source']})"
            )


def test_table1_r2_90_lands_in_the_generator_range(table1):
    lo, hi = _table1_expectations()["r2_90_range_pct"]
    r2 = table1.query("variable == 'r2_90'")["mean"]
    assert len(r2) == 6
    assert r2.between(lo, hi).all(), r2.tolist()


def test_table1_p_values_are_probabilities(table1):
    p = table1["p_value"].dropna()
    assert len(p) > 0 and p.between(0.0, 1.0).all()
    assert (table1["n"] > 0).all()


def test_table1_superscripts_exactly_where_sidak_post_hoc_is_significant(small_build, table1):
    """'a' marks a difference from V0, 'b' from V10 (Šidák-corrected post hoc p < alpha),
    on the later column of the pair, as in the paper (V0 carries none).

    As in the paper, post hoc tests are read only where the rm-ANOVA of the row is
    significant; the check recomputes every superscript from the post hoc table.
    """
    cfg = yaml.safe_load((small_build / "results" / "config.yaml").read_text())
    alpha = cfg["stats"]["alpha"]
    posthoc = pd.read_csv(small_build / "results" / "exp" / "stats_posthoc_sidak.csv")

    def p_between(variable, step, c1, c2):
        hit = posthoc.query(
            "variable == @variable and step == @step and "
            "((A == @c1 and B == @c2) or (A == @c2 and B == @c1))"
        )
        assert len(hit) == 1, (variable, step, c1, c2)
        return float(hit["p_sidak"].iloc[0])

    for (variable, step), rows in table1.groupby(["variable", "step"]):
        anova_p = rows["p_value"].iloc[0]
        for _, row in rows.iterrows():
            want = ""
            if anova_p < alpha:
                # as in the paper's layout, a mark sits on the later column of a pair:
                # 'a' on V10 and C10 (vs V0), 'b' on C10 (vs V10)
                order = ["V0", "V10", "C10"]
                marks = [
                    m
                    for m, ref in (("a", "V0"), ("b", "V10"))
                    if order.index(row["condition"]) > order.index(ref)
                    and p_between(variable, step, row["condition"], ref) < alpha
                ]
                want = ",".join(marks)
            got = "" if pd.isna(row["superscript"]) else str(row["superscript"])
            assert got == want, (variable, step, row["condition"], got, want)


def test_table1_means_and_sd_recomputed_from_the_per_subject_table(small_build, table1):
    per_subject = pd.read_csv(small_build / "results" / "exp" / "table1_per_subject.csv")
    for _, row in table1.iterrows():
        values = per_subject.query(
            "variable == @row['variable'] and step == @row['step'] and "
            "condition == @row['condition']"
        )["value"].dropna()
        assert len(values) == row["n"], row.to_dict()
        assert math.isclose(values.mean(), row["mean"], rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(values.std(ddof=1), row["sd"], rel_tol=1e-9, abs_tol=1e-12)


def test_vp_per_subject_feeds_table1(small_build, table1):
    """Table 1's VP rows are the across-subject statistics of results/exp/vp_per_subject.csv (m → cm)."""
    vp = pd.read_csv(small_build / "results" / "exp" / "vp_per_subject.csv")
    assert list(vp.columns) == VP_PER_SUBJECT_COLUMNS
    for (cond, step, window), grp in vp[vp["condition"] != "C0"].groupby(
        ["condition", "step", "dataset"]
    ):
        row = table1[
            (table1["variable"] == f"vp_z_{window}")
            & (table1["step"] == step)
            & (table1["condition"] == cond)
        ]
        assert len(row) == 1
        assert math.isclose(grp["vp_z_m"].mean() * 100.0, float(row["mean"].iloc[0]), rel_tol=1e-9)


def test_manifest_lists_every_table(small_build):
    listed = (small_build / "results" / "MANIFEST.sha256").read_text()
    for rel in (
        "tables/table1_vp_statistics.csv",
        "tables/table2_gait_properties.csv",
        "tables/stepdown_per_step.csv",
        "tables/stepdown_recovery.csv",
        "exp/vp_per_subject.csv",
    ):
        assert f"results/{rel}\n" in listed, rel
