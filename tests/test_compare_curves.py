"""Experiment vs. model curves: per-subject reduction, mean/s.d./s.e. across subjects, model steps.

Constructed datasets with hand-computed answers (constant curves, so every phase sample carries
the same known value).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import xarray as xr

from vprun.compare import (
    across_subjects,
    comparison_curves,
    experiment_trial_curves,
    model_curves,
    select_dz,
    subject_curves,
)
from vprun.compare.figures import FIGURES, make_figure
from vprun.plotting import plt

N_PHASE = 11
G = 9.81


def subject_ds(trials, *, n_phase=N_PHASE):
    """A preprocessed-subject dataset; ``trials`` = list of (condition, mass_kg, {var: value}).

    The layout of ``results/exp/preprocessed/{subject}.nc``: dims ``(condition, trial, step,
    phase)``, trials numbered 1, 2, ... within each condition, padding slots marked by
    ``trial_present`` 0. Values are constants over stance for step 0 (step -1 gets 100 x the
    value, so that a wrong step selection shows). Variables: height (m), vx (m/s), trunk (rad),
    ke (J), pe (J), gx, gz (BW).
    """
    names = {
        "height": "norm_com_height_m",
        "vx": "norm_com_vx_m_per_s",
        "trunk": "norm_trunk_angle_rad",
        "ke": "norm_kinetic_energy_j",
        "pe": "norm_potential_energy_j",
        "gx": "norm_grf_x_bw",
        "gz": "norm_grf_z_bw",
    }
    conditions = list(dict.fromkeys(t[0] for t in trials))
    slots = []
    for cond, _, _ in trials:
        slots.append((conditions.index(cond), sum(s[0] == conditions.index(cond) for s in slots)))
    n_trial = max((t for _, t in slots), default=-1) + 1
    shape = (len(conditions), n_trial)
    present = np.zeros(shape, dtype=np.int8)
    mass = np.full(shape, np.nan)
    data = {}
    for short, long_name in names.items():
        arr = np.full((*shape, 2, n_phase), np.nan)
        for (c, t), (_, _, vals) in zip(slots, trials, strict=True):
            v = vals.get(short, 0.0)
            arr[c, t, 0] = 100.0 * v
            arr[c, t, 1] = v
        data[long_name] = (("condition", "trial", "step", "phase"), arr, {"units": "1"})
    for (c, t), (_, m, _) in zip(slots, trials, strict=True):
        present[c, t] = 1
        mass[c, t] = m
    data["trial_present"] = (("condition", "trial"), present, {"units": "1"})
    data["mass_kg"] = (("condition", "trial"), mass, {"units": "kg"})
    return xr.Dataset(
        data,
        coords={
            "condition": conditions,
            "trial": np.arange(1, n_trial + 1),
            "step": [-1, 0],
            "phase": np.linspace(0.0, 100.0, n_phase),
        },
    )


def stepdown_ds(*, dzs=(-0.1, -0.2), steps=(-1, 0, 1, 2), n=5, mass=80.0):
    """A combined step-down dataset: step s of drop dz has xdot = 5 + s, zdot = -1, z = 1 + dz."""
    shape = (len(dzs), len(steps), n)
    dz = np.array(dzs)[:, None, None] * np.ones(shape)
    st = np.array(steps)[None, :, None] * np.ones(shape)
    z = 1.0 + dz
    ds = xr.Dataset(
        {
            "com_z_m": (("dz_m", "step", "sample"), z),
            "com_xdot_m_per_s": (("dz_m", "step", "sample"), 5.0 + st),
            "com_zdot_m_per_s": (("dz_m", "step", "sample"), -np.ones(shape)),
            "trunk_angle_deg": (("dz_m", "step", "sample"), 2.0 * st),
            "potential_energy_j": (("dz_m", "step", "sample"), mass * G * z),
            "grf_x_bw": (("dz_m", "step", "sample"), 0.1 * st),
            "grf_z_bw": (("dz_m", "step", "sample"), 3.0 + st),
            "step_status": (("dz_m", "step"), np.full(shape[:2], "ok")),
        },
        coords={"dz_m": list(dzs), "step": list(steps), "sample": np.linspace(0.0, 1.0, n)},
    )
    ds.attrs["model_parameters"] = json.dumps({"mass_kg": mass, "gravity_m_per_s2": G})
    return ds


def test_trial_curves_convert_units_and_take_step_0():
    ds = subject_ds(
        [
            (
                "V0",
                70.0,
                {"height": 1.02, "trunk": math.pi / 6, "ke": 70.0 * 12.5, "pe": 70.0 * G * 1.02},
            )
        ]
    )
    out = experiment_trial_curves(ds, step=0)
    one = (1, 1, N_PHASE)
    assert out["com_height_m"].values == pytest.approx(np.full(one, 1.02))
    assert out["trunk_angle_deg"].values == pytest.approx(np.full(one, 30.0))
    assert out["kinetic_energy_j_per_kg"].values == pytest.approx(np.full(one, 12.5))
    assert out["potential_energy_j_per_kg"].values == pytest.approx(np.full(one, G * 1.02))
    assert out["kinetic_energy_j_per_kg"].attrs["units"] == "J kg-1"


def test_trial_curves_leave_padding_slots_nan():
    # V0 has trials 1 and 2, V10 only trial 1: V10 trial 2 is padding (no mass, no curve)
    ds = subject_ds([("V0", 70.0, {"vx": 5.0}), ("V0", 70.0, {"vx": 6.0}), ("V10", 80.0, {})])
    out = experiment_trial_curves(ds, step=0)
    assert out["trial_present"].values.tolist() == [[1, 1], [1, 0]]
    assert out["com_vx_m_per_s"].sel(condition="V0", trial=2).values == pytest.approx(
        np.full(N_PHASE, 6.0)
    )
    assert np.isnan(out["kinetic_energy_j_per_kg"].sel(condition="V10", trial=2).values).all()
    assert subject_curves(ds, conditions=["V0", "V10"])["n_trials"].values.tolist() == [2, 1]


def test_subject_mean_and_median_over_trials():
    ds = subject_ds(
        [
            ("V0", 70.0, {"vx": 5.0}),
            ("V0", 70.0, {"vx": 5.3}),
            ("V0", 70.0, {"vx": 6.2}),
            ("V10", 70.0, {"vx": 4.0}),
        ]
    )
    mean = subject_curves(ds, conditions=["V0", "V10", "C10"], statistic="mean")
    med = subject_curves(ds, conditions=["V0", "V10", "C10"], statistic="median")
    assert mean["com_vx_m_per_s"].sel(condition="V0").values == pytest.approx(np.full(N_PHASE, 5.5))
    assert med["com_vx_m_per_s"].sel(condition="V0").values == pytest.approx(np.full(N_PHASE, 5.3))
    assert med["com_vx_m_per_s"].sel(condition="V10").values == pytest.approx(np.full(N_PHASE, 4.0))
    assert list(mean["n_trials"].values) == [3, 1, 0]
    assert np.isnan(mean["com_vx_m_per_s"].sel(condition="C10").values).all()


def test_median_of_even_number_of_trials_is_midpoint():
    ds = subject_ds(
        [
            ("V0", 70.0, {"gz": 2.0}),
            ("V0", 70.0, {"gz": 3.0}),
            ("V0", 70.0, {"gz": 10.0}),
            ("V0", 70.0, {"gz": 4.0}),
        ]
    )
    med = subject_curves(ds, conditions=["V0"], statistic="median")
    assert med["grf_z_bw"].sel(condition="V0").values == pytest.approx(np.full(N_PHASE, 3.5))


def test_across_subjects_mean_sd_se():
    # subject means 1, 2, 3 (subject 1 from two trials 0.5 and 1.5): mean 2, s.d. 1, s.e. 1/sqrt(3)
    subs = [
        subject_ds([("V0", 60.0, {"height": 0.5}), ("V0", 60.0, {"height": 1.5})]),
        subject_ds([("V0", 70.0, {"height": 2.0}), ("C10", 70.0, {"height": 7.0})]),
        subject_ds([("V0", 80.0, {"height": 3.0}), ("C10", 80.0, {"height": 9.0})]),
        subject_ds([("V10", 80.0, {"height": 4.0})]),
    ]
    per = [subject_curves(d, conditions=["V0", "V10", "C10"]) for d in subs]
    out = across_subjects(per)
    v0 = out.sel(condition="V0")
    assert v0["com_height_m_mean"].values == pytest.approx(np.full(N_PHASE, 2.0))
    assert v0["com_height_m_sd"].values == pytest.approx(np.full(N_PHASE, 1.0))
    assert v0["com_height_m_se"].values == pytest.approx(np.full(N_PHASE, 1.0 / math.sqrt(3.0)))
    # C10: 7 and 9 -> mean 8, s.d. sqrt(2), s.e. 1; the subjects without C10 trials do not count
    c10 = out.sel(condition="C10")
    assert c10["com_height_m_mean"].values == pytest.approx(np.full(N_PHASE, 8.0))
    assert c10["com_height_m_sd"].values == pytest.approx(np.full(N_PHASE, math.sqrt(2.0)))
    assert c10["com_height_m_se"].values == pytest.approx(np.full(N_PHASE, 1.0))
    # V10: one subject -> mean 4, no spread
    v10 = out.sel(condition="V10")
    assert v10["com_height_m_mean"].values == pytest.approx(np.full(N_PHASE, 4.0))
    assert np.isnan(v10["com_height_m_sd"].values).all()
    assert np.isnan(v10["com_height_m_se"].values).all()
    assert dict(zip(out["condition"].values, out["n_subjects"].values, strict=True)) == {
        "V0": 3,
        "V10": 1,
        "C10": 2,
    }


def test_across_subjects_is_pointwise():
    base = subject_ds([("V0", 70.0, {})])
    a, b = base.copy(deep=True), base.copy(deep=True)
    a["norm_grf_z_bw"].loc[{"step": 0}] = np.linspace(0.0, 1.0, N_PHASE)
    b["norm_grf_z_bw"].loc[{"step": 0}] = np.linspace(0.0, 3.0, N_PHASE)
    out = across_subjects(
        [subject_curves(a, conditions=["V0"]), subject_curves(b, conditions=["V0"])]
    )
    assert out["grf_z_bw_mean"].sel(condition="V0").values == pytest.approx(
        np.linspace(0.0, 2.0, N_PHASE)
    )
    # two values x and 3x: s.d. = sqrt(2) x
    assert out["grf_z_bw_sd"].sel(condition="V0").values == pytest.approx(
        math.sqrt(2.0) * np.linspace(0.0, 1.0, N_PHASE)
    )


def test_across_subjects_rejects_mismatched_grids():
    a = subject_curves(subject_ds([("V0", 70.0, {})]), conditions=["V0"])
    b = subject_curves(subject_ds([("V0", 70.0, {})], n_phase=21), conditions=["V0"])
    with pytest.raises(ValueError, match="phase grids"):
        across_subjects([a, b])


def test_statistic_is_validated():
    with pytest.raises(ValueError, match="statistic"):
        subject_curves(subject_ds([("V0", 70.0, {})]), statistic="mode")


def test_model_curves_select_drop_and_steps():
    sd = stepdown_ds()
    out = model_curves(sd, dz=-0.2, steps=(-1, 0, 1))
    assert list(out["step"].values) == [-1, 0, 1]
    assert out["com_height_m"].values == pytest.approx(np.full((3, 5), 0.8))
    # translational kinetic energy (xdot^2 + zdot^2) / 2 with xdot = 5 + step, zdot = -1
    ke = out["kinetic_energy_j_per_kg"].values[:, 0]
    assert ke == pytest.approx([0.5 * (16 + 1), 0.5 * (25 + 1), 0.5 * (36 + 1)])
    assert out["potential_energy_j_per_kg"].values == pytest.approx(np.full((3, 5), G * 0.8))
    assert out["model_phase"].values == pytest.approx([0.0, 25.0, 50.0, 75.0, 100.0])


def test_select_dz_accepts_a_single_drop_file_and_rejects_unknown_drops():
    sd = stepdown_ds()
    single = sd.isel(dz_m=0).drop_vars("dz_m").assign(dz_m=((), -0.1, {"units": "m"}))
    assert float(select_dz(single, dz=-0.1)["dz_m"]) == pytest.approx(-0.1)
    with pytest.raises(ValueError, match="not -0.3"):
        select_dz(single, dz=-0.3)
    with pytest.raises(ValueError, match="not among"):
        select_dz(sd, dz=-0.3)
    with pytest.raises(ValueError, match="negative"):
        select_dz(sd, dz=0.1)


def test_comparison_curves_combine_both_sides_and_plot():
    subs = [
        subject_ds(
            [("V0", 70.0, {"vx": 5.0}), ("V10", 70.0, {"vx": 4.0}), ("C10", 70.0, {"vx": 4.5})]
        ),
        subject_ds(
            [("V0", 80.0, {"vx": 5.4}), ("V10", 80.0, {"vx": 4.4}), ("C10", 80.0, {"vx": 4.9})]
        ),
        subject_ds([]),
    ]
    out = comparison_curves(subs, stepdown_ds(), dz=-0.1)
    assert out["exp_com_vx_m_per_s_mean"].sel(condition="V0").values == pytest.approx(
        np.full(N_PHASE, 5.2)
    )
    assert out["model_com_vx_m_per_s"].sel(step=1).values == pytest.approx(np.full(5, 6.0))
    assert out.attrs["model_dz_m"] == pytest.approx(-0.1)
    assert out.attrs["n_subjects_used"] == 2
    for var in out.data_vars.values():
        if var.dtype.kind in "fiu":
            assert "units" in var.attrs
    for name in FIGURES:
        fig = make_figure(name, out)
        assert len(fig.axes) >= 4
        plt.close(fig)
    with pytest.raises(ValueError, match="unknown comparison figure"):
        make_figure("compare_nothing", out)
