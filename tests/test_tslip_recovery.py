"""Recovery measure, terrain (step-up, pothole), desired-speed updates and the VP-angle offset."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from conftest import ROOT

from vprun.settings import ControllerScheduleSettings, ModelSettings
from vprun.tslip.configure import drop_controller, solve_model_base_gait
from vprun.tslip.control import (
    ControllerMemory,
    ControllerReference,
    ControllerSettings,
    apex_energy,
    speed_reference_value,
)
from vprun.tslip.gait import step
from vprun.tslip.recovery import geometric_rate, recovery_measure, steps_below
from vprun.tslip.stepdown import GaitRun, ground_heights, simulate_stepdown

SIM = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
MODEL = ModelSettings.from_config(SIM)
SCHEDULE = ControllerScheduleSettings.from_config(SIM["controller"])
TOL = SIM["stepdown"]["recovery_tol"]


@pytest.fixture(scope="module")
def base():
    bg = solve_model_base_gait(MODEL)
    assert bg.status == "ok"
    return bg


def test_steps_below_and_geometric_rate_on_known_sequences():
    d = np.array([0.2, 0.05, 0.02, 0.009, 0.011, 0.008, 0.004, 0.002])
    assert steps_below(d, 0.01) == 5  # the 0.011 at index 4 counts
    assert steps_below(d, 1e-4) == -1
    assert steps_below(np.array([0.2, 0.1, 0.005]), 0.01) == -1  # only the last apex: never
    rho = 0.83
    seq = 0.3 * rho ** np.arange(120)
    assert geometric_rate(seq) == pytest.approx(rho, rel=1e-9)
    noisy = seq * (1 + 0.05 * np.cos(np.arange(120) * 2.1))  # an oscillation on the decay
    assert geometric_rate(noisy) == pytest.approx(rho, rel=0.01)
    assert math.isnan(geometric_rate(np.array([0.1, 0.2])))


def test_statuses_recovered_fell_not_settled(base):
    ctrl = drop_controller(SCHEDULE, -0.1)
    rec = recovery_measure(
        simulate_stepdown(base, dz=-0.1, n_steps=60, controller=ctrl, n_samples=0),
        base.apex,
        tol=TOL,
    )
    assert rec.status == "recovered" and 0 < rec.recovery_step <= 15
    assert rec.steps_to_1e_2 == rec.recovery_step and rec.steps_to_1e_4 > rec.steps_to_1e_2
    assert rec.final_deviation < 1e-4 and rec.max_deviation >= 0.1 - 1e-12
    assert 0.5 < rec.convergence_rate < 1.0
    assert (rec.fall_reason, rec.fall_step) == ("none", -999)
    # too few steps to settle: never fell, never within tolerance for good
    short = recovery_measure(
        simulate_stepdown(base, dz=-0.1, n_steps=3, controller=ctrl, n_samples=0),
        base.apex,
        tol=TOL,
    )
    assert short.status == "not_settled" and short.recovery_step == -1
    # a fall: reason and step
    hard = ControllerSettings(
        k_vp=2.0, trunk_measure="apex_angle_change", k_xdot=0.25, k_xdot0=0.125
    )
    run = simulate_stepdown(base, dz=-0.4, n_steps=50, controller=hard, n_samples=0)
    fell = recovery_measure(run, base.apex, tol=TOL)
    assert fell.status == "fell" and fell.fall_reason == run.reason != ""
    assert fell.fall_step == run.failed_step >= 0 and fell.steps_to_1e_2 == -1
    empty = GaitRun(-0.1, (), "base_gait_not_converged", "residual", -1, ctrl, 5)
    assert recovery_measure(empty, base.apex, tol=TOL).status == "base_gait_failed"


def test_ground_heights_of_step_and_pothole():
    assert ground_heights(-0.1, 4).tolist() == [-0.1] * 4
    assert ground_heights(0.05, 3).tolist() == [0.05] * 3
    assert ground_heights(-0.1, 5, terrain="pothole", pothole_steps=2).tolist() == [
        -0.1,
        -0.1,
        0,
        0,
        0,
    ]
    with pytest.raises(ValueError):
        ground_heights(-0.1, 5, terrain="ramp")


@pytest.mark.parametrize("dz", [0.01, 0.02, 0.05, 0.08, 0.10])
def test_a_step_up_is_never_a_fall_because_of_the_terrain_change(base, dz):
    ctrl = drop_controller(SCHEDULE, dz)
    run = simulate_stepdown(base, dz=dz, n_steps=60, controller=ctrl, n_samples=0)
    # without the step-up placement the foot would start below the new ground (for dz > 2.6 cm)
    naive = step(
        run.steps[1].apex,
        params=base.params,
        theta_l=base.theta_l,
        r_vp=base.r_vp,
        theta_vp=base.theta_vp,
        z_ground=dz,
    )
    if dz > 0.03:
        assert naive.reason == "leg_below_ground_at_apex"
    # with it, the step onto the higher ground lands and takes off
    assert run.steps[1].ok and run.steps[1].z_ground == dz
    assert run.steps[1].theta_l <= base.theta_l + 1e-12
    assert all(s.reason != "leg_below_ground_at_apex" for s in run.steps)
    m = recovery_measure(run, base.apex, tol=TOL)
    # heights are measured above the current ground: a recovered step-up is "recovered"
    if dz <= 0.05:
        assert m.status == "recovered", (dz, m)
    assert m.status != "fell" or m.fall_step >= 1


def test_pothole_lands_back_on_the_level_ground(base):
    ctrl = drop_controller(SCHEDULE, -0.1)
    run = simulate_stepdown(
        base, dz=-0.1, n_steps=40, controller=ctrl, n_samples=0, terrain="pothole", pothole_steps=1
    )
    assert [s.z_ground for s in run.steps[:4]] == [0.0, -0.1, 0.0, 0.0]
    down = simulate_stepdown(base, dz=-0.1, n_steps=1, controller=ctrl, n_samples=0)
    np.testing.assert_array_equal(run.steps[1].next_apex, down.steps[1].next_apex)
    assert run.steps[2].ok  # the step back up


def test_speed_references_follow_their_definitions(base):
    prm = base.params
    ref = ControllerReference(
        xdot_des=5.0,
        theta_des=0.0,
        energy_base_j=0.0,
        mass_kg=prm.mass_kg,
        inertia_kgm2=prm.inertia_kgm2,
        gravity_m_per_s2=prm.gravity_m_per_s2,
    )
    ref = ControllerReference(
        **{**ref.__dict__, "energy_base_j": apex_energy(base.apex, z_ground=0.0, ref=ref)}
    )
    mem = ControllerMemory(
        theta_l=1.1,
        theta_vp=-math.pi,
        xdot_prev=4.7,
        theta_apex_prev=0.0,
        theta_mean_last=0.0,
        theta_mean_before=0.0,
        z_ground_last=-0.1,
    )
    apex = base.apex.copy()  # same state, but 10 cm above the last contact's ground
    assert speed_reference_value("fixed", ref=ref, memory=mem, apex=apex) == 5.0
    assert speed_reference_value("previous_apex", ref=ref, memory=mem, apex=apex) == 4.7
    v = speed_reference_value("energy_equivalent", ref=ref, memory=mem, apex=apex)
    # the excess m g 0.1 as kinetic energy: v^2 = 25 + 2 g 0.1
    assert v == pytest.approx(math.sqrt(25.0 + 2 * prm.gravity_m_per_s2 * 0.1), rel=1e-12)
    with pytest.raises(ValueError, match="speed_reference"):
        ControllerSettings(
            k_vp=0.0, trunk_measure="apex_angle", k_xdot=0.2, k_xdot0=0.1, speed_reference="bogus"
        )


def test_speed_references_give_different_gaits_only_with_k_xdot0(base):
    def final(ref, ratio):
        c = drop_controller(
            SCHEDULE, -0.1, speed_reference=ref, k_vp=0.125, k_xdot0_ratio_at_10cm=ratio
        )
        return simulate_stepdown(base, dz=-0.1, n_steps=8, controller=c, n_samples=0).steps[-1].apex

    assert not np.allclose(final("fixed", 0.5), final("energy_equivalent", 0.5))
    assert not np.allclose(final("fixed", 0.5), final("previous_apex", 0.5))
    np.testing.assert_array_equal(final("fixed", 0.0), final("energy_equivalent", 0.0))


def test_vp_angle_offset_applies_from_step_0(base):
    ctrl = drop_controller(SCHEDULE, -0.1)
    run = simulate_stepdown(
        base, dz=0.0, n_steps=3, controller=ctrl, n_samples=0, theta_vp_offset=math.radians(2.0)
    )
    assert run.steps[0].theta_vp == pytest.approx(base.theta_vp)
    assert run.steps[1].theta_vp == pytest.approx(base.theta_vp + math.radians(2.0))
