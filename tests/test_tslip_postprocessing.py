"""Vectorised post-processing of a gait (issue 14, item 2) against the per-step definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vprun.tslip.gait import step, trunk_excursion
from vprun.tslip.model import TSLIPParams, stance_outputs
from vprun.tslip.packing import apex_deviations
from vprun.tslip.quantities import (
    STEP_VARIABLES,
    gait_quantities,
    step_quantities,
    vp_least_squares_hip,
    vp_least_squares_hip_batch,
)
from vprun.tslip.stepdown import apex_deviation
from vprun.virtual_point import DegenerateLinesError

PRM = TSLIPParams()
APEX = np.array([0.0, 1.043, -0.177, 5.0, 0.0, 0.419])


@pytest.fixture(scope="module")
def steps():
    """Three finished steps on different grounds and VP angles, and one fall."""
    out = []
    for theta_vp_deg, z_ground in ((-180.0, 0.0), (-182.5, -0.1), (-178.0, -0.3)):
        out.append(
            step(
                APEX,
                params=PRM,
                theta_l=math.radians(66.0),
                r_vp=0.3,
                theta_vp=math.radians(theta_vp_deg),
                z_ground=z_ground,
                n_samples=101,
            )
        )
    out.append(
        step(
            APEX,
            params=PRM,
            theta_l=math.radians(66.0),
            r_vp=0.3,
            theta_vp=math.radians(-180.0),
            z_ground=0.6,
            n_samples=101,
        )
    )
    assert [s.ok for s in out] == [True, True, True, False]
    return out


def test_rows_of_a_gait_equal_each_step_processed_alone(steps):
    q, series = gait_quantities(steps, PRM, n_rows=6, n_samples=101)
    for k, res in enumerate(steps):
        alone = step_quantities(res, PRM)
        for name in STEP_VARIABLES:
            np.testing.assert_allclose(q[name][k], alone[name], rtol=1e-13, atol=0, err_msg=name)
    assert all(np.isnan(v[4:]).all() for v in q.values())  # rows after the steps
    assert all(np.isnan(v[3]).all() for v in series.values())  # the fall has no series


def test_vectorised_quantities_follow_their_definitions(steps):
    q, series = gait_quantities(steps, PRM)
    for k, res in enumerate(steps[:3]):
        out = stance_outputs(res.samples, res.stance_params)
        bw = PRM.body_weight_n
        # peaks: at least the largest sample, at most a parabola's rise above it
        assert np.max(out["grf_z"]) / bw <= q["peak_grf_z_bw"][k] < np.max(out["grf_z"]) / bw + 1e-3
        assert q["trunk_excursion_deg"][k] == pytest.approx(
            math.degrees(trunk_excursion(res)), rel=1e-14
        )
        assert q["hip_work_neg_j"][k] == pytest.approx(res.w_hip - res.w_hip_pos, rel=1e-14)
        np.testing.assert_allclose(series["grf_x_bw"][k], out["grf_x"] / bw, rtol=1e-15)
        np.testing.assert_allclose(series["hip_work_cum_j"][k], res.samples[:, 6], rtol=0)


def test_apex_deviations_equal_the_per_step_definition():
    rng = np.random.default_rng(3)
    fixed = np.array([0.0, 1.04, -0.18, 5.0, 0.0, 0.42])
    apexes = fixed + rng.normal(0.0, 0.05, (20, 6))
    grounds = rng.uniform(-0.4, 0.0, 20)
    got = apex_deviations(apexes, fixed, z_ground=grounds, l0=1.0, g=9.81)
    want = [
        apex_deviation(a, fixed, z_ground=z, l0=1.0, g=9.81)
        for a, z in zip(apexes, grounds, strict=True)
    ]
    np.testing.assert_allclose(got, want, rtol=1e-15, atol=0)


def _hip_vp_step_by_step(steps_ok, gx, gz):
    out = []
    for k, res in enumerate(steps_ok):
        n = res.samples.shape[0]
        lines = {
            "grf_x": gx[k],
            "grf_z": gz[k],
            "foot_x": np.full(n, res.foot[0]),
            "foot_z": np.full(n, res.foot[1]),
        }
        out.append(vp_least_squares_hip(res.samples, lines, r_hc=PRM.hip_to_com_m))
    return np.array(out)


def test_batched_hip_vp_equals_the_per_step_estimator(steps):
    done = steps[:3]
    y = np.stack([s.samples for s in done])
    outs = [stance_outputs(s.samples, s.stance_params) for s in done]
    gx = np.stack([o["grf_x"] for o in outs])
    gz = np.stack([o["grf_z"] for o in outs])
    # different zero-force patterns in one call: a step whose take-off sample also has no force,
    # and one with a zero-force sample inside the stance
    gx[1, -1] = gz[1, -1] = 0.0
    gx[2, 40] = gz[2, 40] = 0.0
    foot = np.array([s.foot for s in done])
    got = vp_least_squares_hip_batch(y, gx, gz, foot, r_hc=PRM.hip_to_com_m)
    want = _hip_vp_step_by_step(done, gx, gz)
    np.testing.assert_array_equal(got, want)
    # and the gait's rows are these values
    q, _ = gait_quantities(done, PRM)
    plain = _hip_vp_step_by_step(
        done,
        np.stack([o["grf_x"] for o in outs]),
        np.stack([o["grf_z"] for o in outs]),
    )
    np.testing.assert_array_equal(np.column_stack([q["vp_hip_x_m"], q["vp_hip_z_m"]]), plain)


def test_batched_hip_vp_rejects_parallel_force_lines(steps):
    res = steps[0]
    y = res.samples[None]
    n = y.shape[1]
    gx, gz = np.full((1, n), 100.0), np.full((1, n), 800.0)  # one direction: parallel lines
    with pytest.raises(DegenerateLinesError, match="parallel"):
        vp_least_squares_hip_batch(y, gx, gz, np.array([res.foot]), r_hc=PRM.hip_to_com_m)


@pytest.mark.parametrize("n_done", [4, 3, 1])
def test_gait_apex_deviations_equal_the_per_apex_definition(steps, n_done):
    """The recovery measure's deviations of a gait: every apex from step 0 on, then the apex
    after the last step if it finished -- each as apex_deviation, to the bit."""
    from vprun.tslip.control import ControllerSettings
    from vprun.tslip.stepdown import GaitRun, apex_deviations

    run_steps = tuple(steps[:n_done])
    ctrl = ControllerSettings(k_vp=0.1, trunk_measure="apex_angle_change", k_xdot=0.2, k_xdot0=0.0)
    run = GaitRun(-0.1, run_steps, "ok", "", None, ctrl, 5)
    fixed = np.array([0.0, 1.04, -0.18, 5.0, 0.0, 0.42])
    want = [
        apex_deviation(res.apex, fixed, z_ground=res.z_ground, l0=1.0, g=9.81)
        for res in run_steps[1:]
    ]
    if n_done > 1 and run_steps[-1].ok:
        last = run_steps[-1]
        want.append(apex_deviation(last.next_apex, fixed, z_ground=last.z_ground, l0=1.0, g=9.81))
    got = apex_deviations(run, fixed, l0=1.0, g=9.81)
    assert got.shape == (len(want),)
    np.testing.assert_array_equal(got, np.array(want, dtype=float))


def _parabola_max(v):
    """Largest sample of ``v``, refined by the parabola through it and its neighbours."""
    i = int(np.argmax(v))
    if 0 < i < v.size - 1:
        a, b, c = v[i - 1], v[i], v[i + 1]
        return b - (a - c) ** 2 / (8.0 * (a - 2.0 * b + c))
    return v[i]


def test_compiled_series_and_peaks_follow_their_definitions(steps):
    q, series = gait_quantities(steps, PRM)
    m, g, k_leg, l0 = PRM.mass_kg, PRM.gravity_m_per_s2, PRM.stiffness_n_per_m, PRM.leg_length_m
    bw = PRM.body_weight_n
    for k, res in enumerate(steps[:3]):
        y = res.samples
        out = stance_outputs(y, res.stance_params)
        zg = res.z_ground
        want = {
            "com_x_m": y[:, 0] - res.foot[0],
            "com_z_m": y[:, 1] - zg,
            "com_xdot_m_per_s": y[:, 3],
            "com_zdot_m_per_s": y[:, 4],
            "trunk_angle_deg": np.degrees(y[:, 2]),
            "grf_x_bw": out["grf_x"] / bw,
            "grf_z_bw": out["grf_z"] / bw,
            "hip_torque_nm": out["hip_torque"],
            "leg_length_m": out["leg_length"],
            "kinetic_energy_j": 0.5 * m * (y[:, 3] ** 2 + y[:, 4] ** 2)
            + 0.5 * PRM.inertia_kgm2 * y[:, 5] ** 2,
            "potential_energy_j": m * g * (y[:, 1] - zg),
            "spring_energy_j": 0.5 * k_leg * (l0 - out["leg_length"]) ** 2,
            "hip_work_cum_j": y[:, 6],
            "damper_work_cum_j": y[:, 8],
        }
        assert set(want) == set(series)
        for name, values in want.items():
            np.testing.assert_allclose(series[name][k], values, rtol=1e-14, atol=0, err_msg=name)
        defl = _parabola_max(l0 - out["leg_length"])
        assert q["leg_deflection_m"][k] == pytest.approx(defl, rel=1e-12)
        assert q["spring_energy_max_j"][k] == pytest.approx(0.5 * k_leg * defl**2, rel=1e-12)
        assert q["peak_grf_z_bw"][k] == pytest.approx(_parabola_max(out["grf_z"]) / bw, rel=1e-12)
        assert q["peak_grf_x_bw"][k] == pytest.approx(
            _parabola_max(np.abs(out["grf_x"])) / bw, rel=1e-12
        )


def test_dataset_of_equals_the_public_constructor():
    import xarray as xr

    from vprun.tslip.packing import dataset_of

    rng = np.random.default_rng(3)
    v = {
        "a": ("step", rng.normal(size=4), {"units": "m", "long_name": "a"}),
        "s": ("step", np.array(["ok", "fall", "ok", "none"]), {"long_name": "status"}),
        "series": (("step", "sample"), rng.normal(size=(4, 3)), {"units": "1"}),
        "scalar": ((), 1.5, {"units": "s"}),
        "word": ((), "ok", {}),
        "count": ((), np.int64(-999), {"units": "1"}),
        "step": ("step", np.arange(-1, 3), {"units": "1", "long_name": "step index"}),
        "sample": ("sample", np.linspace(0.0, 1.0, 3), {"units": "1"}),
        "late": ("step", rng.normal(size=4), {}),
    }
    got, want = dataset_of(v), xr.Dataset(data_vars=v)
    xr.testing.assert_identical(got, want)
    assert list(got.variables) == list(want.variables)
    assert list(got.dims) == list(want.dims)
    assert list(got.coords) == list(want.coords)
    assert list(got.xindexes) == list(want.xindexes)
    with pytest.raises(ValueError, match="sizes"):
        dataset_of({**v, "bad": ("step", np.zeros(5), {})})
