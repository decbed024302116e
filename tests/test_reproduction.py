"""The claims registry and its evaluator (issue 12): unit tests on small files the tests write."""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from conftest import ROOT

from vprun.reproduction.claims import SECTIONS, ClaimsError, expression_outputs, load_claims
from vprun.reproduction.evaluate import CLAIMS_COLUMNS, evaluate_claims, status_of, summary_line
from vprun.reproduction.render import (
    claims_frame,
    format_p,
    render_latex,
    render_markdown,
    tex_escape,
)

REGISTRY = ROOT / "config" / "paper_claims.yaml"
PAPER = ROOT.parent / "shared" / "paper" / "drama2020-postural-stability-running.tex"


@pytest.fixture(scope="module")
def claims():
    return load_claims(REGISTRY)


def test_registry_has_well_over_100_claims_with_unique_ids(claims):
    assert len(claims) >= 300
    assert len({c.id for c in claims}) == len(claims)


def test_explanations_name_the_default_controller_of_the_config(claims):
    """An explanation that gives "the default" controller's k_vp or k_xdot0 ratios gives those of
    config/config.yaml (a former default is called "former")."""
    controller = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"][
        "controller"
    ]
    ratios = {controller["k_xdot0_ratio_at_10cm"], controller["k_xdot0_ratio_at_40cm"]}
    wrong = []
    for c in claims:
        for m in re.finditer(r"(\bformer )?default\b([^;]*?)(?=;|$)", c.explanation):
            if m.group(1):
                continue
            said = m.group(2)
            k_vp = re.search(r"k_vp = (-?[\d.]+)", said)
            if k_vp and float(k_vp.group(1)) != controller["k_vp"]:
                wrong.append((c.id, m.group(0)))
            ratio = re.search(r"k_xdot0 ratios (-?[\d.]+)", said)
            if ratio and float(ratio.group(1)) not in ratios:
                wrong.append((c.id, m.group(0)))
    assert not wrong, wrong


def test_every_cell_of_table1_is_a_claim(claims):
    """23 rows x 3 conditions x (mean, s.d.) plus p, F and eta^2 of each row = 207 claims."""
    t1 = [c for c in claims if c.id.startswith("t1.")]
    assert len(t1) == 23 * (6 + 3)
    by_id = {c.id: c for c in claims}
    # spot checks typed from the paper's Table 1 (not read back from the registry's generator)
    assert by_id["t1.sm1.vp_x_100.V0.mean"].value == -2.9
    assert by_id["t1.s0.r2_90.C10.sd"].value == 8.7
    assert by_id["t1.s0.duty_factor.V10.mean"].value == 24.8
    assert by_id["t1.sm1.vp_z_100.p"].value == 0.965
    assert by_id["t1.s0.r2_90.F"].value == 70.13
    assert by_id["t1.s0.stance_time.C10.mean"].tolerance == pytest.approx(0.005)


def test_tables_2_and_a1_and_text_are_covered(claims):
    ids = {c.id for c in claims}
    assert {
        "t2.duty_factor",
        "t2.stance_time",
        "t2.forward_speed",
        "t2.vp_angle",
        "t2.trunk_angular_excursion",
        "t2.leg_angle_at_touch_down",
    } <= ids
    assert sum(i.startswith("tA1.") for i in ids) >= 10
    for section in (
        "3.1 Experimental results",
        "3.2 Simulation results",
        "4.2 Experiments vs. model",
        "A.4 Simulated GRFs and impulses",
    ):
        assert sum(c.section == section for c in claims) >= 4, section


@pytest.mark.skipif(not PAPER.is_file(), reason=f"the paper source is not at {PAPER}")
def test_every_quoted_number_of_table1_is_in_the_paper(claims):
    tex = re.sub(r"\s+", " ", PAPER.read_text())
    for c in claims:
        if c.id.startswith("t1."):
            assert c.source_quote in tex, c.id
            numbers = [
                float(x) for x in re.findall(r"-?\d+\.?\d*", c.source_quote.split("]", 1)[-1])
            ]
            assert c.value in numbers, (c.id, c.value, numbers)


def test_claims_come_in_the_papers_section_order(claims):
    order = [SECTIONS.index(c.section) for c in claims]
    assert order == sorted(order)


def test_a_malformed_claim_is_named(tmp_path):
    bad = {
        "claims": [
            {
                "id": "x1",
                "section": "3.1 Experimental results",
                "quantity": "q",
                "unit": "cm",
                "value": 1.0,
                "tolerance": 0.05,
                "source": {"where": "w", "quote": "q"},
                "data": "experiment",
                "outputs": ["results/a.csv"],
                "expr": "cell('results/b.csv', 'v')",
            }
        ]
    }
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(bad))
    with pytest.raises(ClaimsError, match="x1.*results/b.csv"):
        load_claims(p)
    bad["claims"][0].update(expr=None)
    p.write_text(yaml.safe_dump(bad))
    with pytest.raises(ClaimsError, match="x1.*explanation"):
        load_claims(p)


def test_expression_outputs_finds_every_reader_call():
    expr = "fold(nc('results/sim/a.nc', 'v', step=0), cell('results/t.csv', 'x', k=1)) + max(cells('results/u.csv', 'y'))"
    assert expression_outputs(expr) == [
        "results/sim/a.nc",
        "results/t.csv",
        "results/u.csv",
    ] or sorted(expression_outputs(expr)) == ["results/sim/a.nc", "results/t.csv", "results/u.csv"]


def _claim(tmp_path, **kw):
    raw = {
        "id": "c",
        "section": "3.2 Simulation results",
        "quantity": "q",
        "unit": "1",
        "tolerance": 0.05,
        "source": {"where": "w", "quote": "q"},
        "data": "simulation",
        "outputs": ["results/t.csv"],
        "expr": "cell('results/t.csv', 'v', k='a')",
        **kw,
    }
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump({"claims": [raw]}))
    return load_claims(p)[0]


def test_status_uses_the_printed_rounding(tmp_path):
    c = _claim(tmp_path, value=1.4)
    assert status_of(c, 1.449)[0] == "reproduced"
    assert status_of(c, 1.351)[0] == "reproduced"
    status, diff = status_of(c, 1.46)
    assert status == "differs" and diff == pytest.approx(0.06)
    assert status_of(c, math.inf)[0] == "differs"
    b = _claim(tmp_path, low=0.0, high=15.0, tolerance=0.0)
    assert status_of(b, 15.0)[0] == "reproduced"
    assert status_of(b, 16.0) == ("differs", pytest.approx(1.0))
    up = _claim(tmp_path, high=0.001, tolerance=0.0)
    assert status_of(up, 0.0002)[0] == "reproduced" and status_of(up, 0.002)[0] == "differs"


def test_evaluation_statuses(tmp_path):
    (tmp_path / "results").mkdir()
    pd.DataFrame({"k": ["a", "b"], "v": [1.41, 2.0]}).to_csv(
        tmp_path / "results" / "t.csv", index=False
    )
    sim = _claim(tmp_path, value=1.4)
    res = evaluate_claims([sim], data_source="synthetic", root=tmp_path)[0]
    assert (res.status, res.ours) == ("reproduced", 1.41)
    exp = _claim(tmp_path, value=1.4, data="experiment")
    res = evaluate_claims([exp], data_source="synthetic", root=tmp_path)[0]
    assert res.status == "not_comparable" and res.ours == 1.41
    assert evaluate_claims([exp], data_source="figshare", root=tmp_path)[0].status == "reproduced"
    res = evaluate_claims([sim], data_source="synthetic", root=tmp_path, built=[])[0]
    assert res.status == "not_computed" and "not built" in res.explanation
    bad = _claim(tmp_path, value=1.4, expr="cell('results/t.csv', 'v', k='zz')")
    res = evaluate_claims([bad], data_source="synthetic", root=tmp_path)[0]
    assert res.status == "not_computed" and "no row" in res.explanation
    wrong = _claim(tmp_path, value=3.0, explanation="known cause")
    res = evaluate_claims([wrong], data_source="synthetic", root=tmp_path)[0]
    assert (res.status, res.explanation) == ("differs", "known cause")


@pytest.mark.parametrize("dim", ["dz", "dz_m"])
def test_nc_selects_the_drop_by_either_name(tmp_path, dim):
    (tmp_path / "results").mkdir()
    ds = xr.Dataset(
        {"peak": ((dim, "step"), np.array([[4.2, 3.1], [6.1, 3.5]]))},
        coords={dim: [-0.1, -0.4], "step": [0, 1]},
    )
    ds.to_netcdf(tmp_path / "results" / "s.nc")
    c = _claim(
        tmp_path,
        value=6.1,
        outputs=["results/s.nc"],
        expr="float(nc('results/s.nc', 'peak', dz=-0.4, step=0))",
    )
    res = evaluate_claims([c], data_source="synthetic", root=tmp_path)[0]
    assert (res.status, res.ours) == ("reproduced", 6.1)
    c2 = _claim(
        tmp_path,
        value=-10,
        outputs=["results/s.nc"],
        expr="100 * float(nc('results/s.nc', 'dz')[0])",
    )
    assert evaluate_claims([c2], data_source="synthetic", root=tmp_path)[0].ours == pytest.approx(
        -10
    )


def test_summary_line_and_renderings(tmp_path):
    (tmp_path / "results").mkdir()
    pd.DataFrame({"k": ["a"], "v": [1.41]}).to_csv(tmp_path / "results" / "t.csv", index=False)
    results = evaluate_claims(
        [
            _claim(tmp_path, value=1.4),
        ],
        data_source="local",
        root=tmp_path,
    )
    line = summary_line(results, source="local")
    assert (
        line
        == "1 of 1 paper numbers reproduced, 0 differ, 0 not comparable on this data source (source: local)"
    )
    assert re.fullmatch(
        r"\d+ of \d+ paper numbers reproduced, \d+ differ, \d+ not comparable on this data "
        r"source \(source: \w+\)",
        line,
    )
    df = claims_frame(results)
    assert list(df.columns) == CLAIMS_COLUMNS
    md = render_markdown(results, summary=line, source="local", figures={})
    assert md.splitlines()[0] == line and "## 3.2 Simulation results" in md
    tex = render_latex(results, summary=line, source="local", figures={})
    assert "\\usepackage{siunitx}" in tex and "\\begin{longtable}" in tex


def test_p_values_print_as_in_the_paper():
    assert format_p(0.0004) == "<0.001"
    assert format_p(0.0) == "<0.001"
    assert format_p(0.0014) == "0.001"
    assert format_p(0.9651) == "0.965"
    assert format_p(float("nan")) == "–"


def test_tex_escape_leaves_no_unicode_and_escapes_specials():
    out = tex_escape("R² ± 5 % of Δθ_C ≈ 1 & k_xdot ≤ ∞ — Šidák")
    assert all(ord(ch) < 128 for ch in out)
    assert r"\%" in out and r"\&" in out and r"\_" in out and r"\pm" in out
