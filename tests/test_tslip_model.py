"""TSLIP model accuracy against exact answers (issue 4, item 2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vprun.tslip.engine import SolverSettings, integrate_stance
from vprun.tslip.gait import step
from vprun.tslip.model import (
    TSLIPParams,
    flight_state,
    foot_position,
    stance_outputs,
    stance_param_vector,
    touchdown_time,
)

PRM = TSLIPParams()
G = PRM.gravity_m_per_s2
REF = SolverSettings(engine="reference")
FAST = SolverSettings(engine="fast")
#: an apex state near the base gait (m, rad, m/s, rad/s)
APEX = np.array([0.0, 1.043, -0.177, 5.0, 0.0, 0.419])
THETA_L = math.radians(66.0)


def test_params_are_frozen_and_validated():
    with pytest.raises(AttributeError):
        PRM.mass_kg = 70.0  # type: ignore[misc]
    with pytest.raises(ValueError, match="mass_kg"):
        TSLIPParams(mass_kg=-1.0)
    with pytest.raises(ValueError, match="unknown"):
        TSLIPParams.from_config({"mass": 80.0})


def test_closed_form_flight_matches_the_integrated_ballistic_ode():
    state = np.array([0.3, 1.1, 0.05, 4.8, 0.7, -0.9])

    def ballistic(t, y):
        return [y[3], y[4], y[5], 0.0, -G, 0.0]

    t = np.linspace(0.0, 0.4, 9)
    sol = solve_ivp(ballistic, (0.0, 0.4), state, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=t)
    np.testing.assert_allclose(flight_state(state, t, g=G), sol.y.T, rtol=0, atol=1e-9)


def test_touchdown_time_is_the_exact_quadratic_root_without_trunk_rotation():
    apex = np.array([0.0, 1.05, 0.1, 5.0, 0.0, 0.0])
    t = touchdown_time(apex, THETA_L, params=PRM, z_ground=-0.1)
    drop = 1.05 - PRM.hip_to_com_m * math.cos(0.1) - math.sin(THETA_L) + 0.1
    assert t == pytest.approx(math.sqrt(2 * drop / G), rel=1e-14)


@pytest.mark.parametrize("thetadot", [3.0, 12.0])  # 12 rad/s: r_hc thetadot^2 > g, grid bracket
def test_touchdown_time_is_the_first_root_with_a_spinning_trunk(thetadot):
    apex = np.array([0.0, 1.05, -0.2, 5.0, 0.0, thetadot])
    t = touchdown_time(apex, THETA_L, params=PRM, z_ground=0.0)
    td = flight_state(apex, t, g=G)
    _, zf = foot_position(td, THETA_L, params=PRM)
    assert abs(zf) < 1e-13
    before = flight_state(apex, np.linspace(0, t, 200)[:-1], g=G)
    heights = [foot_position(s, THETA_L, params=PRM)[1] for s in before]
    assert min(heights) > 0.0


def test_touchdown_impossible_when_the_foot_is_below_ground_at_apex():
    assert touchdown_time(APEX, math.radians(89.0), params=PRM, z_ground=0.2) is None


def _touchdown(apex=APEX, theta_l=THETA_L, z_ground=0.0):
    t = touchdown_time(apex, theta_l, params=PRM, z_ground=z_ground)
    td = flight_state(apex, t, g=G)
    return td, foot_position(td, theta_l, params=PRM)


def _energy(y, p, prm):
    out = stance_outputs(y, p)
    ke = 0.5 * prm.mass_kg * (y[:, 3] ** 2 + y[:, 4] ** 2) + 0.5 * prm.inertia_kgm2 * y[:, 5] ** 2
    return (
        ke + prm.mass_kg * G * y[:, 1] + 0.5 * prm.stiffness_n_per_m * (1 - out["leg_length"]) ** 2
    )


@pytest.mark.parametrize("settings", [FAST, REF], ids=["fast", "reference"])
def test_stance_without_damper_and_hip_torque_conserves_energy(settings):
    prm = TSLIPParams(damping_n_s_per_m2=0.0)
    td, (xf, zf) = _touchdown()
    p = stance_param_vector(prm, r_vp=0.3, theta_vp=-math.pi, x_foot=xf, z_foot=zf, vp_on=False)
    st = integrate_stance(td, p, settings=settings, t_max=1.0, n_samples=51)
    assert st.status == "ok"
    e = _energy(st.samples, p, prm)
    assert np.max(np.abs(e - e[0])) / e[0] < 1e-9
    assert abs(st.end_state[6]) < 1e-9 and abs(st.end_state[8]) == 0.0  # no hip, no damper work


def test_grf_line_passes_through_the_vp_at_every_stance_instant():
    theta_vp = math.radians(-183.0)
    res = step(APEX, params=PRM, theta_l=THETA_L, r_vp=0.3, theta_vp=theta_vp, n_samples=101)
    assert res.ok
    y, p = res.samples, res.stance_params
    out = stance_outputs(y, p)
    vx = y[:, 0] - 0.3 * math.sin(theta_vp) - res.foot[0]
    vz = y[:, 1] + 0.3 * math.cos(theta_vp) - res.foot[1]
    gx, gz = out["grf_x"], out["grf_z"]
    inner = slice(1, -1)  # the force is zero at touch-down and take-off
    cross = vx * gz - vz * gx
    scale = np.hypot(vx, vz) * np.hypot(gx, gz)
    assert np.max(np.abs(cross[inner]) / scale[inner]) < 1e-12
    assert np.all((vx * gx + vz * gz)[inner] > 0)  # pointing from the foot towards the VP
    # hip torque = (F - H) x G, so the total moment about the CoM is (F - C) x G
    hx = y[:, 0] + PRM.hip_to_com_m * np.sin(y[:, 2])
    hz = y[:, 1] - PRM.hip_to_com_m * np.cos(y[:, 2])
    tau = (res.foot[0] - hx) * gz - (res.foot[1] - hz) * gx
    np.testing.assert_allclose(out["hip_torque"], tau, rtol=0, atol=1e-9)


def test_vp_below_com_conserves_angular_quantity_through_the_step():
    res = step(APEX, params=PRM, theta_l=THETA_L, r_vp=0.3, theta_vp=-math.pi, n_samples=101)
    y = res.samples
    q = PRM.inertia_kgm2 * y[:, 5] - 0.3 * PRM.mass_kg * y[:, 3]
    q0 = PRM.inertia_kgm2 * APEX[5] - 0.3 * PRM.mass_kg * APEX[3]
    assert np.max(np.abs(q - q0)) < 1e-9 * abs(q0)
    nxt = res.next_apex
    assert PRM.inertia_kgm2 * nxt[5] - 0.3 * PRM.mass_kg * nxt[3] == pytest.approx(q0, rel=1e-9)


@pytest.mark.parametrize("z_ground,theta_vp_deg", [(0.0, -180.0), (-0.2, -182.0), (0.0, -177.0)])
def test_energy_change_per_step_equals_hip_minus_damper_work(z_ground, theta_vp_deg):
    res = step(
        APEX,
        params=PRM,
        theta_l=THETA_L,
        r_vp=0.3,
        theta_vp=math.radians(theta_vp_deg),
        z_ground=z_ground,
    )
    assert res.ok

    def energy(s):
        return (
            0.5 * PRM.mass_kg * (s[3] ** 2 + s[4] ** 2)
            + 0.5 * PRM.inertia_kgm2 * s[5] ** 2
            + PRM.mass_kg * G * s[1]
        )

    de = energy(res.next_apex) - energy(res.apex)
    work = res.w_hip - res.w_damper
    scale = max(res.w_hip_pos - (res.w_hip - res.w_hip_pos), res.w_damper)
    assert abs(de - work) <= 1e-8 * scale
    assert res.w_damper > 0 and res.w_hip_pos >= res.w_hip


@pytest.mark.parametrize("theta_vp_deg,z_ground", [(-180.0, 0.0), (-182.5, -0.1), (-178.0, -0.3)])
def test_fast_engine_and_solve_ivp_reference_agree_on_apex_states(theta_vp_deg, z_ground):
    kw = dict(
        params=PRM,
        theta_l=THETA_L,
        r_vp=0.3,
        theta_vp=math.radians(theta_vp_deg),
        z_ground=z_ground,
    )
    fast = step(APEX, settings=FAST, **kw)
    ref = step(APEX, settings=REF, **kw)
    assert fast.ok and ref.ok
    np.testing.assert_allclose(fast.next_apex, ref.next_apex, rtol=0, atol=1e-9)
    assert fast.stance_time == pytest.approx(ref.stance_time, abs=1e-9)
    assert fast.grf_x_zero_time == pytest.approx(ref.grf_x_zero_time, abs=1e-9)
