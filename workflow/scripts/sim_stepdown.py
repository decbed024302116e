"""Simulate one step-down gait (wildcard dz) from the base gait."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.tslip.datasets import (
    controller_from_config,
    limits_from_config,
    pack_stepdown,
    solver_from_config,
    unpack_base_gait,
)
from vprun.tslip.stepdown import simulate_stepdown

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    dz = float(snakemake.params.dz)
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), sim)
    run = simulate_stepdown(
        base,
        dz=dz,
        n_steps=int(sim["stepdown"]["n_steps"]),
        controller=controller_from_config(sim, dz),
        settings=solver_from_config(sim),
        limits=limits_from_config(sim),
        n_samples=int(sim["n_normalised"]),
        step_up_clearance=float(sim["terrain"]["step_up_clearance_m"]),
    )
    log.info("dz %+.2f m: %s %s (step %s)", dz, run.status, run.reason, run.failed_step)
    write_netcdf(
        pack_stepdown(run, base, sim), snakemake.output.nc, provenance=netcdf_provenance(sim)
    )
