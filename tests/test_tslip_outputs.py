"""Simulation outputs: NetCDF metadata, tables, sweep chunk identities, figures."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import xarray as xr
import yaml
from conftest import ROOT

from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import ControllerScheduleSettings, ModelSettings, StepdownSettings
from vprun.tslip.figures import FIGURES, make_figure
from vprun.tslip.packing import (
    PER_STEP_COLUMNS,
    combine_stepdown,
    drop_controller,
    pack_base_gait,
    pack_stepdown,
    solve_model_base_gait,
    stepdown_per_step_table,
    stepdown_recovery_table,
    table2,
    unpack_base_gait,
)
from vprun.tslip.stepdown import simulate_stepdown

SIM = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]


def _controller(sim, dz):
    return drop_controller(ControllerScheduleSettings.from_config(sim["controller"]), dz)


def _stepdown(sim):
    return StepdownSettings.from_config(sim["stepdown"])


@pytest.fixture(scope="module")
def small_sim():
    sim = copy.deepcopy(SIM)
    sim["stepdown"]["n_steps"] = 6
    sim["stepdown"]["dz_m"] = [-0.1, -0.4]
    return sim


@pytest.fixture(scope="module")
def results(small_sim, tmp_path_factory):
    out = tmp_path_factory.mktemp("sim")
    bg = solve_model_base_gait(ModelSettings.from_config(small_sim))
    base_ds = pack_base_gait(bg, ModelSettings.from_config(small_sim))
    write_netcdf(base_ds, out / "base.nc", provenance=netcdf_provenance(small_sim))
    with xr.open_dataset(out / "base.nc") as ds:
        base = unpack_base_gait(ds.load(), ModelSettings.from_config(small_sim))
    parts = []
    for dz in small_sim["stepdown"]["dz_m"]:
        run = simulate_stepdown(base, dz=dz, n_steps=6, controller=_controller(small_sim, dz))
        parts.append(
            pack_stepdown(run, base, ModelSettings.from_config(small_sim), _stepdown(small_sim))
        )
    sd = combine_stepdown(parts)
    write_netcdf(sd, out / "stepdown.nc", provenance=netcdf_provenance(small_sim))
    return {"dir": out, "base": base_ds, "stepdown": sd}


def _check_metadata(ds):
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert "long_name" in var.attrs, name
        if var.dtype.kind in "fiu":
            assert "units" in var.attrs, name


def test_every_variable_has_units_and_long_name(results):
    for key in ("base", "stepdown"):
        _check_metadata(results[key])
    with xr.open_dataset(results["dir"] / "stepdown.nc") as ds:
        _check_metadata(ds)
        assert set(ds.dims) >= {"dz_m", "step", "sample"}
        assert "dz" not in ds.dims and ds["dz_m"].attrs["units"] == "m"
        # CF: one variable per state component, each with one UDUNITS unit
        assert ds["apex_state_theta"].attrs["units"] == "rad"
        assert ds["takeoff_state_xdot"].attrs["units"] == "m s-1"
        assert ds["touchdown_state_thetadot"].dims == ("dz_m", "step")
        assert ds.sizes["sample"] == SIM["n_normalised"]
        assert "controller_per_dz" in ds.attrs and "provenance_parameters" in ds.attrs


def test_stepdown_status_per_gait_is_stored(results):
    sd = results["stepdown"]
    assert sd["status"].sel(dz_m=-0.1).item() == "ok"
    assert sd["step_status"].sel(dz_m=-0.1, step=-1).item() == "ok"
    assert set(sd["recovery_status"].values) <= {"recovered", "fell", "not_settled"}
    # the appendix's controller (k_vp 0.125, ratio 0.5) makes the -40 cm drop fall: status,
    # reason and step are stored
    sim = copy.deepcopy(SIM)
    sim["controller"].update(k_vp=0.125, k_xdot0_ratio_at_10cm=0.5, k_xdot0_ratio_at_40cm=0.3)
    base = unpack_base_gait(results["base"], ModelSettings.from_config(sim))
    run = simulate_stepdown(base, dz=-0.4, n_steps=6, controller=_controller(sim, -0.4))
    d = pack_stepdown(
        run,
        base,
        ModelSettings.from_config(sim),
        StepdownSettings(n_steps=6, recovery_tol=SIM["stepdown"]["recovery_tol"]),
    )
    assert d["status"].item() == "fall" and d["recovery_status"].item() == "fell"
    fs = int(d["failed_step"])
    assert int(d["fall_step"]) == fs
    assert d["status_reason"].item() == d["fall_reason"].item() != "none"
    assert d["step_status"].sel(step=fs).item() == "fall"
    assert np.isnan(d["peak_grf_z_bw"].sel(step=fs).item())


def test_tables_have_the_issue_columns(results):
    t2 = table2(results["base"])
    assert list(t2.columns) == ["property", "unit", "value"]
    assert {
        "Duty factor",
        "Stance time",
        "Forward speed",
        "VP angle",
        "Trunk angular excursion",
        "Leg angle at touch-down",
    } <= set(t2["property"])
    per = stepdown_per_step_table(results["stepdown"])
    assert (
        list(per.columns)
        == PER_STEP_COLUMNS
        == [
            "dz_m",
            "step",
            "status",
            "peak_grf_z_bw",
            "peak_grf_x_bw",
            "impulse_z_norm",
            "impulse_brake_x_norm",
            "impulse_prop_x_norm",
            "trunk_excursion_deg",
            "speed_drop_pct",
            "theta_vp_deg",
            "hip_work_net_j",
            "damper_work_j",
        ]
    )
    assert len(per) == 2 * 7
    rec = stepdown_recovery_table(results["stepdown"])
    assert list(rec.columns) == [
        "dz_m",
        "status",
        "recovered_at_step",
        "final_deviation",
        "convergence_rate",
        "steps_to_1e-2",
        "steps_to_1e-4",
        "fall_reason",
    ]


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_figures_are_drawn(results, name, small_sim):
    fig = make_figure(
        name,
        base=results["base"],
        stepdown=results["stepdown"],
        model=ModelSettings.from_config(small_sim),
    )
    assert len(fig.axes) >= 1
    assert np.isfinite(fig.get_size_inches()).all()


def test_a_base_gait_that_does_not_converge_is_recorded_and_the_stepdown_carries_on(tmp_path):
    sim = copy.deepcopy(SIM)
    sim["base_gait"]["trunk_excursion_deg"] = 40.0  # no periodic gait has this excursion
    sim["stepdown"]["n_steps"] = 3
    bg = solve_model_base_gait(ModelSettings.from_config(sim))
    assert bg.status != "ok"
    ds = pack_base_gait(bg, ModelSettings.from_config(sim))
    write_netcdf(ds, tmp_path / "base.nc")
    with xr.open_dataset(tmp_path / "base.nc") as stored:
        assert stored["status"].item() == bg.status
        assert stored["status_reason"].item() != "none"
        base = unpack_base_gait(stored.load(), ModelSettings.from_config(sim))
    assert base.status != "ok"
    run = simulate_stepdown(base, dz=-0.1, n_steps=3, controller=_controller(sim, -0.1))
    sd = pack_stepdown(run, base, ModelSettings.from_config(sim), _stepdown(sim))
    write_netcdf(sd, tmp_path / "sd.nc")
    assert sd["status"].item() == f"base_gait_{bg.status}"
    assert (sd["step_status"].values == "not_run").all()
    assert list(table2(ds)["property"])[:2] == ["Duty factor", "Stance time"]
