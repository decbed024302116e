"""Base gait (Table 2), controllers, step-down runs, and falls/failures as statuses."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from conftest import ROOT

from vprun.settings import ControllerScheduleSettings, ModelSettings
from vprun.tslip.configure import drop_controller, solve_model_base_gait
from vprun.tslip.control import ControllerSettings, leg_angle_gains
from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import apex_return_map, solve_base_gait, step
from vprun.tslip.model import FallLimits, TSLIPParams
from vprun.tslip.quantities import step_quantities
from vprun.tslip.stepdown import recovery_step, simulate_stepdown

SIM = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
MODEL = ModelSettings.from_config(SIM)
SCHEDULE = ControllerScheduleSettings.from_config(SIM["controller"])


@pytest.fixture(scope="module")
def base():
    bg = solve_model_base_gait(MODEL)
    assert bg.status == "ok", bg.reason
    return bg


def test_base_gait_is_a_fixed_point_of_the_return_map_for_both_engines(base):
    assert base.residual < 1e-9
    for engine in ("fast", "reference"):
        nxt, status = apex_return_map(
            base.apex,
            params=base.params,
            theta_l=base.theta_l,
            r_vp=base.r_vp,
            theta_vp=base.theta_vp,
            settings=SolverSettings(engine=engine),
        )
        assert status == "ok"
        assert np.max(np.abs((nxt - base.apex)[[1, 2, 3, 5]])) < 1e-9


def test_base_gait_matches_table2_within_the_issue_tolerances(base):
    q = step_quantities(base.step, base.params)
    assert q["trunk_excursion_deg"] == pytest.approx(4.45, abs=0.05)
    assert q["theta_l_td_deg"] == pytest.approx(66.0, abs=1.0)
    assert q["duty_factor_pct"] == pytest.approx(26.2, abs=0.5)
    assert q["stance_time_s"] == pytest.approx(0.16, abs=0.01)
    assert base.apex[3] == 5.0 and q["theta_vp_deg"] == -180.0
    assert q["peak_grf_z_bw"] == pytest.approx(3.0, abs=0.15)
    assert q["peak_grf_x_bw"] == pytest.approx(0.6, abs=0.1)
    assert -q["impulse_brake_x_norm"] == pytest.approx(0.10, abs=0.02)
    assert q["impulse_prop_x_norm"] == pytest.approx(0.10, abs=0.02)
    # periodic: no net horizontal impulse, hip work balances damper work
    assert abs(q["impulse_net_x_norm"]) < 1e-9
    assert q["hip_work_net_j"] == pytest.approx(q["damper_work_j"], rel=1e-8)


def test_tuning_damping_at_fixed_leg_angle_gives_a_periodic_gait():
    bg = solve_base_gait(
        params=TSLIPParams(),
        speed=5.0,
        r_vp=0.3,
        theta_vp=-math.pi,
        trunk_excursion_target=math.radians(4.45),
        theta_l=math.radians(66.0),
    )
    assert bg.status == "ok" and bg.residual < 1e-9
    assert 0 < bg.params.damping_n_s_per_m2 < 5000
    assert math.degrees(bg.excursion) == pytest.approx(4.45, abs=1e-9)


def test_unreachable_excursion_is_a_status_not_an_exception():
    bg = solve_base_gait(
        params=TSLIPParams(),
        speed=5.0,
        r_vp=0.3,
        theta_vp=-math.pi,
        trunk_excursion_target=math.radians(40.0),
    )
    assert bg.status in ("not_converged", "fall")
    assert bg.reason


def test_leg_angle_gains_follow_the_appendix():
    kw = dict(
        k_xdot_at_10cm=0.25,
        k_xdot0_ratio_at_10cm=0.5,
        k_xdot_at_40cm=0.2,
        k_xdot0_ratio_at_40cm=0.3,
    )
    assert leg_angle_gains(-0.10, **kw) == pytest.approx((0.25, 0.125))
    assert leg_angle_gains(-0.40, **kw) == pytest.approx((0.2, 0.06))
    assert leg_angle_gains(-0.25, **kw) == pytest.approx((0.225, 0.225 * 0.4))
    # a step-up uses the gains of the drop of the same size
    assert leg_angle_gains(0.1, **kw) == pytest.approx(leg_angle_gains(-0.1, **kw))
    assert leg_angle_gains(0.25, **kw) == pytest.approx(leg_angle_gains(-0.25, **kw))


def test_stepdown_controllers_are_blind_in_step_0_and_react_in_step_1(base):
    appendix = drop_controller(
        SCHEDULE,
        -0.1,
        k_vp=0.125,
        trunk_measure="apex_angle_change",
        k_xdot0_ratio_at_10cm=0.5,
        k_xdot0_ratio_at_40cm=0.3,
    )
    run = simulate_stepdown(base, dz=-0.1, n_steps=3, controller=appendix, n_samples=0)
    s_m1, s0, s1 = run.steps[0], run.steps[1], run.steps[2]
    assert s_m1.z_ground == 0.0 and s0.z_ground == -0.1 and s1.z_ground == -0.1
    assert s0.theta_vp == pytest.approx(base.theta_vp, abs=1e-9)
    assert s0.theta_l == pytest.approx(base.theta_l, abs=1e-9)
    assert abs(s1.theta_vp - base.theta_vp) > 1e-3  # reacts at the apex of step 1
    assert s1.theta_vp < base.theta_vp  # VP moves backwards (left), as in the paper


def test_default_controller_recovers_the_10cm_drop_within_15_steps(base):
    run = simulate_stepdown(
        base, dz=-0.1, n_steps=40, controller=drop_controller(SCHEDULE, -0.1), n_samples=0
    )
    assert run.status == "ok"
    rec = recovery_step(run, base.apex, tol=SIM["stepdown"]["recovery_tol"])
    assert rec is not None and rec <= 15


def test_a_fall_is_recorded_with_reason_and_step(base):
    ctrl = ControllerSettings(
        k_vp=2.0, trunk_measure="apex_angle_change", k_xdot=0.25, k_xdot0=0.125
    )
    run = simulate_stepdown(base, dz=-0.4, n_steps=50, controller=ctrl, n_samples=0)
    assert run.status == "fall"
    assert run.reason in {
        "com_too_low",
        "trunk_forward_limit",
        "trunk_backward_limit",
        "no_apex_after_takeoff",
        "leg_below_ground_at_apex",
        "no_takeoff",
        "grf_undefined",
        "leg_not_compressing_at_touchdown",
    }
    assert 0 <= run.failed_step < 50
    assert run.steps[-1].status == "fall" and len(run.steps) == run.failed_step + 2


@pytest.mark.parametrize(
    "settings,reason",
    [
        (SolverSettings(max_steps=10), "too_many_steps"),
        (SolverSettings(rtol=1e-30, atol=1e-30), "step_size_underflow"),
    ],
)
def test_solver_failures_are_statuses(base, settings, reason):
    res = step(
        base.apex,
        params=base.params,
        theta_l=base.theta_l,
        r_vp=base.r_vp,
        theta_vp=base.theta_vp,
        settings=settings,
    )
    assert (res.status, res.reason) == ("solver_failure", reason)


@pytest.mark.parametrize(
    "kw,reason",
    [
        (dict(theta_l=math.radians(88.0), z_ground=0.0), "leg_below_ground_at_apex"),
        (dict(theta_l=math.radians(190.0)), "impossible_leg_angle"),
        (dict(z_ground=0.7), "com_too_low"),
    ],
)
def test_impossible_steps_are_falls(base, kw, reason):
    args = dict(params=base.params, theta_l=base.theta_l, r_vp=base.r_vp, theta_vp=base.theta_vp)
    args.update(kw)
    res = step(base.apex, **args)
    assert (res.status, res.reason) == ("fall", reason)


def test_trunk_limit_during_stance_is_a_fall(base):
    res = step(
        base.apex,
        params=base.params,
        theta_l=base.theta_l,
        r_vp=base.r_vp,
        theta_vp=base.theta_vp,
        limits=FallLimits(max_trunk_angle_rad=math.radians(11.0)),
        n_samples=5,
    )
    assert (res.status, res.reason) == ("fall", "trunk_forward_limit")
    assert math.degrees(res.samples[-1, 2]) == pytest.approx(-11.0, abs=1e-9)  # located event
