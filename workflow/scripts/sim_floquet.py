"""Floquet multipliers of the apex return map at the base gait (results/sim/floquet.nc)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import ControllerScheduleSettings, FloquetSettings, ModelSettings
from vprun.studies.floquet import floquet_analysis
from vprun.tslip.configure import drop_controller, fall_limits, solver_settings
from vprun.tslip.packing import unpack_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    model = ModelSettings.from_config(sim)
    schedule = ControllerScheduleSettings.from_config(sim["controller"])
    fl = FloquetSettings.from_config(sim["floquet"])
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), model)
    ctrl = drop_controller(schedule, float(fl.gain_dz_m))
    out = floquet_analysis(
        base,
        ctrl,
        settings=solver_settings(model),
        limits=fall_limits(model),
        h=float(fl.fd_step),
    )
    log.info(
        "|multipliers| open %s closed %s",
        out["multiplier_abs"].sel(loop="open").values,
        out["multiplier_abs"].sel(loop="closed").values,
    )
    write_netcdf(out, snakemake.output.nc, provenance=netcdf_provenance(sim))
