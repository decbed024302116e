"""Experiment vs. model table: curve quantities, impulses and the tidy rows on constructed data."""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd
import pytest
from test_compare_curves import stepdown_ds, subject_ds

from vprun.compare import (
    PAIRS,
    PAPER_VALUES,
    QUANTITIES,
    TABLE_COLUMNS,
    comparison_curves,
    comparison_table,
    curve_metrics,
    experiment_impulses,
    model_impulses,
    render_markdown,
)

N = 21
P = np.linspace(0.0, 1.0, N)
S1 = np.sin(np.pi * P)  # 0 at touch-down and take-off, 1 at mid-stance
S2 = np.sin(2.0 * np.pi * P)  # extremes at 25 % and 75 % of stance


def test_curve_metrics_hand_computed():
    out = curve_metrics(
        com_height_m=np.array([1.0, 0.9, 0.95]),
        com_vx_m_per_s=np.array([5.0, 4.5, 4.8]),
        trunk_angle_deg=np.array([-1.0, 2.0, 0.0]),
        kinetic_energy_j_per_kg=np.array([10.0, 8.0, 9.0]),
        grf_x_bw=np.array([-0.5, -0.7, 0.6]),
        grf_z_bw=np.array([0.0, 3.0, 1.0]),
    )
    assert out["com_height_max_m"] == pytest.approx(1.0)
    assert out["com_height_min_m"] == pytest.approx(0.9)
    assert out["speed_td_m_per_s"] == pytest.approx(5.0)
    assert out["speed_drop_m_per_s"] == pytest.approx(0.5)
    assert out["speed_drop_pct"] == pytest.approx(10.0)
    assert out["trunk_excursion_deg"] == pytest.approx(3.0)
    assert out["kinetic_energy_drop_pct"] == pytest.approx(20.0)
    assert out["peak_grf_x_bw"] == pytest.approx(0.7)
    assert out["peak_grf_z_bw"] == pytest.approx(3.0)


def test_curve_metrics_nan_at_touchdown_gives_nan_drops():
    nan_first = np.array([np.nan, 4.0, 5.0])
    out = curve_metrics(
        com_height_m=nan_first,
        com_vx_m_per_s=nan_first,
        trunk_angle_deg=nan_first,
        kinetic_energy_j_per_kg=nan_first,
        grf_x_bw=nan_first,
        grf_z_bw=nan_first,
    )
    assert math.isnan(out["speed_drop_pct"]) and math.isnan(out["kinetic_energy_drop_pct"])
    assert out["com_height_max_m"] == pytest.approx(5.0)


def _stances() -> pd.DataFrame:
    rows = [
        # subject, condition, step, brake_x, brake_z, prop_x, prop_z
        ("A", "V0", 0, -0.10, 0.5, 0.11, 0.6),
        ("A", "V0", 0, -0.12, 0.6, 0.09, 0.6),
        ("A", "V0", 0, -0.20, 0.6, 0.13, 0.7),
        ("B", "V0", 0, -0.08, 0.4, 0.07, 0.6),
        ("B", "V0", 0, -0.10, 0.7, 0.09, 0.7),
        ("B", "V0", 0, np.nan, 0.7, 0.09, 0.7),  # incomplete trial: dropped
        ("A", "V0", -1, -0.90, 9.0, 0.90, 9.0),  # other step: ignored
        ("A", "C0", 0, -0.90, 9.0, 0.90, 9.0),  # other condition: ignored
        ("A", "C10", 0, -0.04, 0.5, 0.06, 0.7),
        ("B", "C10", 0, -0.06, 0.5, 0.04, 0.6),
    ]
    return pd.DataFrame(
        rows,
        columns=[
            "subject",
            "condition",
            "step",
            "impulse_brake_x_norm",
            "impulse_brake_z_norm",
            "impulse_prop_x_norm",
            "impulse_prop_z_norm",
        ],
    )


def test_experiment_impulses_median_per_subject_then_mean():
    out = experiment_impulses(_stances(), conditions=["V0", "V10", "C10"], step=0)
    # V0 braking: A median of 0.10, 0.12, 0.20 = 0.12; B median of 0.08, 0.10 = 0.09 -> 0.105
    assert out.loc["V0", "impulse_brake_x_norm"] == pytest.approx(0.105)
    # V0 propulsion: A 0.11; B 0.08 -> 0.095
    assert out.loc["V0", "impulse_prop_x_norm"] == pytest.approx(0.095)
    # V0 net vertical (brake_z + prop_z): A 1.1, 1.2, 1.3 -> 1.2; B 1.0, 1.4 -> 1.2 -> 1.2
    assert out.loc["V0", "impulse_z_norm"] == pytest.approx(1.2)
    assert out.loc["C10", "impulse_brake_x_norm"] == pytest.approx(0.05)
    assert out.loc["C10", "impulse_z_norm"] == pytest.approx(1.15)
    assert out.loc["V0", "n_subjects"] == 2
    assert out.loc["V10", "n_subjects"] == 0
    assert math.isnan(out.loc["V10", "impulse_z_norm"])


def test_experiment_impulses_require_columns():
    with pytest.raises(ValueError, match="impulse_prop_z_norm"):
        experiment_impulses(_stances().drop(columns="impulse_prop_z_norm"), conditions=["V0"])


def _stepdown():
    sd = stepdown_ds(dzs=(-0.1,), steps=(-1, 0, 1, 2), n=N)
    # step -1: xdot = 5 - 0.5 sin(pi p); zdot = -1 everywhere
    xd = sd["com_xdot_m_per_s"].values
    xd[0, 0] = 5.0 - 0.5 * S1
    sd["com_xdot_m_per_s"] = (("dz_m", "step", "sample"), xd)
    steps = sd["step"].values.astype(float)[None, :]
    sd["impulse_z_norm"] = (("dz_m", "step"), 1.0 + 0.1 * steps)
    sd["impulse_brake_x_norm"] = (("dz_m", "step"), -0.1 - 0.01 * steps)
    sd["impulse_prop_x_norm"] = (("dz_m", "step"), 0.1 + 0.02 * steps)
    return sd


def test_model_impulses_braking_as_magnitude():
    out = model_impulses(_stepdown(), dz=-0.1, steps=[-1, 0, 1])
    assert list(out.index) == [-1, 0, 1]
    assert out["impulse_brake_x_norm"].tolist() == pytest.approx([0.09, 0.10, 0.11])
    assert out["impulse_z_norm"].tolist() == pytest.approx([0.9, 1.0, 1.1])


def _subjects():
    m_a, m_b = 60.0, 80.0
    a = subject_ds(
        [("V0", m_a, {}), ("V10", m_a, {"vx": 4.0}), ("C10", m_a, {"vx": 4.5})], n_phase=N
    )
    b = subject_ds(
        [("V0", m_b, {}), ("V10", m_b, {"vx": 4.2}), ("C10", m_b, {"vx": 4.5})], n_phase=N
    )
    for ds, m, h0, v0, t0, dt, k0, dk, gx, gz in (
        (a, m_a, 1.0, (5.0, 0.2), -5.0, 2.0, 12.5, 2.0, 0.5, 3.0),
        (b, m_b, 1.1, (5.4, 0.4), -7.0, 4.0, 14.5, 3.0, 0.7, 2.0),
    ):
        i = (0, 0)  # the V0 trial (condition 0, trial 1), step 0 (index 1 of the step dim)
        ds["norm_com_height_m"].values[(*i, 1)] = h0 - 0.05 * S1
        ds["norm_com_vx_m_per_s"].values[(*i, 1)] = v0[0] - v0[1] * S1
        ds["norm_trunk_angle_rad"].values[(*i, 1)] = np.radians(t0 + dt * S1)
        ds["norm_kinetic_energy_j"].values[(*i, 1)] = m * (k0 - dk * S1)
        ds["norm_grf_x_bw"].values[(*i, 1)] = -gx * S2
        ds["norm_grf_z_bw"].values[(*i, 1)] = gz * S1
    return [a, b]


def test_comparison_table_rows_match_hand_computed_values():
    curves = comparison_curves(_subjects(), _stepdown(), dz=-0.1)
    table = comparison_table(curves, _stances(), _stepdown(), dz=-0.1)
    assert list(table.columns) == TABLE_COLUMNS
    assert len(table) == len(QUANTITIES) * len(PAIRS)

    def row(q, cond, step):
        sel = table[
            (table["quantity"] == q)
            & (table["experiment_condition"] == cond)
            & (table["model_step"] == step)
        ]
        assert len(sel) == 1
        return sel.iloc[0]

    # mean V0 curves of the two subjects: height 1.05 - 0.05 sin, vx 5.2 - 0.3 sin,
    # trunk -6 + 3 sin (deg), ke 13.5 - 2.5 sin (J/kg), gx -0.6 sin(2 pi p), gz 2.5 sin
    r = row("com_height_max_m", "V0", -1)
    assert r["experiment_value"] == pytest.approx(1.05)
    assert r["model_value"] == pytest.approx(0.9)  # z = 1 + dz
    assert row("com_height_min_m", "V0", -1)["experiment_value"] == pytest.approx(1.0)
    assert row("speed_td_m_per_s", "V0", -1)["experiment_value"] == pytest.approx(5.2)
    r = row("speed_drop_m_per_s", "V0", -1)
    assert r["experiment_value"] == pytest.approx(0.3)
    assert r["model_value"] == pytest.approx(0.5)
    r = row("speed_drop_pct", "V0", -1)
    assert r["experiment_value"] == pytest.approx(100 * 0.3 / 5.2)
    assert r["model_value"] == pytest.approx(10.0)
    assert row("trunk_excursion_deg", "V0", -1)["experiment_value"] == pytest.approx(3.0)
    r = row("kinetic_energy_drop_pct", "V0", -1)
    assert r["experiment_value"] == pytest.approx(100 * 2.5 / 13.5)
    # model step -1: ke = (xdot^2 + 1) / 2, xdot from 5 to 4.5
    assert r["model_value"] == pytest.approx(100 * (13.0 - 0.5 * (4.5**2 + 1)) / 13.0)
    assert row("peak_grf_x_bw", "V0", -1)["experiment_value"] == pytest.approx(0.6)
    assert row("peak_grf_z_bw", "V0", -1)["experiment_value"] == pytest.approx(2.5)
    # model steps 0 and 1 (constant curves): grf_z = 3 + step, |grf_x| = 0.1 step
    assert row("peak_grf_z_bw", "V10", 1)["model_value"] == pytest.approx(4.0)
    assert row("peak_grf_x_bw", "C10", 1)["model_value"] == pytest.approx(0.1)
    # impulses
    r = row("impulse_brake_x_norm", "V0", -1)
    assert r["experiment_value"] == pytest.approx(0.105)
    assert r["model_value"] == pytest.approx(0.09)
    assert r["experiment_n_subjects"] == 2
    assert row("impulse_z_norm", "C10", 1)["model_value"] == pytest.approx(1.1)
    assert math.isnan(row("impulse_z_norm", "V10", 0)["experiment_value"])
    assert row("impulse_z_norm", "V10", 0)["experiment_n_subjects"] == 0
    assert (table["model_dz_m"] == -0.1).all()


def test_paper_columns_carry_the_reference_literals():
    curves = comparison_curves(_subjects(), _stepdown(), dz=-0.1)
    table = comparison_table(curves, _stances(), _stepdown(), dz=-0.1)
    sel = table[(table["quantity"] == "trunk_excursion_deg")]
    # paper, section 4.3: 1.8 (V0), 5.5 (V10), 1.9 (C10) deg; model 4.5 (level), 7.8 / 8.6 deg
    assert dict(zip(sel["experiment_condition"], sel["paper_experiment"], strict=False)) == {
        "V0": 1.8,
        "V10": 5.5,
        "C10": 1.9,
    }
    assert dict(zip(sel["model_step"], sel["paper_model"], strict=False)) == {
        -1: 4.5,
        0: 7.8,
        1: 8.6,
    }
    r = table[
        (table["quantity"] == "impulse_brake_x_norm") & (table["experiment_condition"] == "V10")
    ]
    assert r["paper_experiment"].isna().all()  # "no significant change": no number in the text


def test_every_paper_literal_appears_in_its_sentence():
    for q, ref in PAPER_VALUES.items():
        assert q in QUANTITIES
        numbers = {float(x) for x in re.findall(r"\d+(?:\.\d+)?", ref["source"])}
        for side in ("experiment", "model"):
            for key, value in ref[side].items():
                assert value in numbers, f"{q} {side} {key}: {value} not in its sentence"


def test_markdown_has_one_line_per_row_and_the_sources():
    curves = comparison_curves(_subjects(), _stepdown(), dz=-0.1)
    table = comparison_table(curves, _stances(), _stepdown(), dz=-0.1)
    md = render_markdown(table)
    body = [ln for ln in md.splitlines() if ln.startswith("| ") and "Quantity" not in ln]
    assert len(body) == len(table)
    assert "| 5.20 (5.2) |" in md  # V0 speed at touch-down beside the paper's 5.2 m/s
    assert f"[{len(QUANTITIES)}]" in md
    assert "-10 cm step-down" in md


def test_pothole_rows_sit_beside_the_same_experiment_values():
    curves = comparison_curves(_subjects(), _stepdown(), dz=-0.1)
    sd = _stepdown()
    hole = sd.isel(dz_m=0).drop_vars("dz_m").assign(dz_m=((), -0.1, {"units": "m"}))
    hole.attrs = dict(sd.attrs)
    # the pothole's step 1 (back up): a different net vertical impulse and a higher peak GRF
    hole["impulse_z_norm"].values[2] = 0.7
    hole["grf_z_bw"].values[2] = hole["grf_z_bw"].values[2] + 1.0
    table = comparison_table(curves, _stances(), sd, dz=-0.1, pothole=hole)
    assert list(table.columns) == TABLE_COLUMNS
    assert len(table) == 2 * len(QUANTITIES) * len(PAIRS)
    down = table[table["model_terrain"] == "step_down"].reset_index(drop=True)
    pot = table[table["model_terrain"] == "pothole"].reset_index(drop=True)
    assert pot["experiment_value"].to_numpy() == pytest.approx(
        down["experiment_value"].to_numpy(), nan_ok=True
    )
    assert pot["paper_model"].isna().all()
    imp = pot[(pot["quantity"] == "impulse_z_norm") & (pot["model_step"] == 1)]
    assert imp["model_value"].to_numpy() == pytest.approx(0.7)
    peak = pot[(pot["quantity"] == "peak_grf_z_bw") & (pot["model_step"] == 1)]["model_value"]
    peak_down = down[(down["quantity"] == "peak_grf_z_bw") & (down["model_step"] == 1)][
        "model_value"
    ]
    assert peak.to_numpy() == pytest.approx(peak_down.to_numpy() + 1.0)
    assert "1 (pothole)" in render_markdown(table)
