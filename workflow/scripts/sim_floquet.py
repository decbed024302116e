"""Floquet multipliers of the apex return map at the base gait (results/sim/floquet.nc)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.studies.floquet import floquet_analysis
from vprun.tslip.configure import controller_from_config, limits_from_config, solver_from_config
from vprun.tslip.datasets import unpack_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), sim)
    fl = sim["floquet"]
    ctrl = controller_from_config(sim, float(fl["gain_dz_m"]))
    out = floquet_analysis(
        base,
        ctrl,
        settings=solver_from_config(sim),
        limits=limits_from_config(sim),
        h=float(fl["fd_step"]),
    )
    log.info(
        "|multipliers| open %s closed %s",
        out["multiplier_abs"].sel(loop="open").values,
        out["multiplier_abs"].sel(loop="closed").values,
    )
    write_netcdf(out, snakemake.output.nc, provenance=netcdf_provenance(sim))
