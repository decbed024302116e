"""Simulate the experiment's pothole (results/sim/pothole.nc)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import (
    ControllerScheduleSettings,
    ModelSettings,
    StepdownSettings,
    TerrainSettings,
)
from vprun.tslip.configure import drop_controller, fall_limits, solver_settings
from vprun.tslip.packing import pack_stepdown, unpack_base_gait
from vprun.tslip.stepdown import simulate_stepdown

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    model = ModelSettings.from_config(sim)
    schedule = ControllerScheduleSettings.from_config(sim["controller"])
    stepdown = StepdownSettings.from_config(sim["stepdown"])
    t = TerrainSettings.from_config(sim["terrain"])
    dz = float(t.pothole_dz_m)
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), model)
    run = simulate_stepdown(
        base,
        dz=dz,
        n_steps=int(stepdown.n_steps),
        controller=drop_controller(schedule, dz),
        settings=solver_settings(model),
        limits=fall_limits(model),
        n_samples=int(model.n_normalised),
        terrain="pothole",
        pothole_steps=int(t.pothole_steps),
        step_up_clearance=float(t.step_up_clearance_m),
    )
    log.info(
        "pothole %+.2f m for %d step(s): %s %s (step %s)",
        dz,
        int(t.pothole_steps),
        run.status,
        run.reason,
        run.failed_step,
    )
    write_netcdf(
        pack_stepdown(run, base, model, stepdown),
        snakemake.output.nc,
        provenance=netcdf_provenance(sim),
    )
