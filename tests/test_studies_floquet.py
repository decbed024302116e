"""Floquet multipliers of the apex return map: the conserved momentum's unit multiplier, and the
closed-loop multipliers against the observed decay of small perturbations."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr
import yaml
from conftest import ROOT

from vprun.outputs import write_netcdf
from vprun.settings import ControllerScheduleSettings, ModelSettings
from vprun.studies.floquet import (
    OPEN_LOOP_STATE,
    closed_loop_jacobian,
    closed_loop_state_names,
    floquet_analysis,
    open_loop_jacobian,
)
from vprun.tslip.configure import drop_controller, solve_model_base_gait
from vprun.tslip.control import ControllerSettings
from vprun.tslip.gait import step
from vprun.tslip.recovery import geometric_rate
from vprun.tslip.stepdown import apex_deviations, simulate_stepdown

SIM = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
MODEL = ModelSettings.from_config(SIM)
SCHEDULE = ControllerScheduleSettings.from_config(SIM["controller"])
APPENDIX = ControllerSettings(
    k_vp=0.125, trunk_measure="apex_angle_change", k_xdot=0.25, k_xdot0=0.125
)


@pytest.fixture(scope="module")
def base():
    bg = solve_model_base_gait(MODEL)
    assert bg.status == "ok"
    return bg


def test_vp_below_the_com_conserves_the_angular_momentum_about_the_vp(base):
    prm = base.params
    apex = base.apex + np.array([0.0, 0.01, 0.02, -0.1, 0.0, 0.3])
    res = step(apex, params=prm, theta_l=base.theta_l, r_vp=base.r_vp, theta_vp=-math.pi)
    assert res.ok

    def lam(s):
        return prm.inertia_kgm2 * s[5] - base.r_vp * prm.mass_kg * s[3]

    assert lam(res.next_apex) == pytest.approx(lam(apex), rel=1e-9)


def test_open_loop_has_the_unit_multiplier_of_the_conserved_momentum(base):
    op = open_loop_jacobian(base)
    assert op.state_names == OPEN_LOOP_STATE
    assert np.min(np.abs(op.multipliers - 1.0)) < 1e-6
    # its left eigenvector is the gradient of J thetadot - r_vp m xdot: (0, 0, -r m, J)
    grad = np.array([0.0, 0.0, -base.r_vp * base.params.mass_kg, base.params.inertia_kgm2])
    assert grad @ op.jacobian == pytest.approx(grad, abs=1e-5 * np.linalg.norm(grad))
    # the second finite-difference step gives the same multipliers
    assert op.multiplier_step_change < 1e-5


def test_open_loop_trunk_pitch_and_speed_mode_is_unstable(base):
    op = open_loop_jacobian(base)
    w = op.multipliers
    unstable = w[np.abs(w) > 1.0 + 1e-6]
    assert unstable.size == 2 and np.all(np.abs(unstable.imag) > 0.1)  # an oscillatory pair


@pytest.mark.parametrize(
    "controller,log_check",
    [
        (APPENDIX, True),
        (ControllerSettings(0.0, "apex_angle_change", 0.25, 0.0), True),
        (ControllerSettings(0.05, "mean_angle_change", 0.25, 0.125), False),
    ],
    ids=["appendix", "vp_fixed", "mean_change"],
)
def test_closed_loop_multipliers_predict_the_decay_of_a_small_perturbation(
    base, controller, log_check
):
    cl = closed_loop_jacobian(base, controller)
    assert cl.state_names == closed_loop_state_names(controller)
    w = cl.multipliers
    decaying = np.abs(w[np.abs(w - 1.0) > 1e-4])
    predicted = float(decaying.max())
    assert predicted < 1.0
    run = simulate_stepdown(base, dz=-0.01, n_steps=150, controller=controller, n_samples=0)
    observed = geometric_rate(apex_deviations(run, base.apex))
    assert run.status == "ok"
    # the check: the decay rate per step within 10 %
    assert abs(observed - predicted) < 0.1 * predicted
    if log_check:  # where the decay is fast, also the steps per decade within 10 %
        assert abs(math.log(observed) - math.log(predicted)) < 0.1 * abs(math.log(predicted))


def test_floquet_dataset_layout_and_units(base, tmp_path):
    ctrl = drop_controller(SCHEDULE, -0.1)
    ds = floquet_analysis(base, ctrl)
    assert list(ds["loop"].values) == ["open", "closed"]
    assert list(ds["state"].values) == list(closed_loop_state_names(ctrl))
    for name in ("multiplier_real", "multiplier_imag", "multiplier_abs", "eigenvector"):
        assert name in ds
    for name, var in ds.data_vars.items():
        assert "units" in var.attrs, name
    assert ds.attrs["controller_k_vp"] == ctrl.k_vp
    assert ds.attrs["controller_speed_reference"] == ctrl.speed_reference
    opn = ds["multiplier_abs"].sel(loop="open").values
    assert np.isnan(opn[4:]).all() and np.isfinite(opn[:4]).all()
    write_netcdf(ds, tmp_path / "floquet.nc")
    with xr.open_dataset(tmp_path / "floquet.nc") as back:
        assert back["multiplier_abs"].attrs["units"] == "1"
