"""Simulate the experiment's pothole (results/sim/pothole.nc)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.tslip.configure import controller_from_config, limits_from_config, solver_from_config
from vprun.tslip.datasets import pack_stepdown, unpack_base_gait
from vprun.tslip.stepdown import simulate_stepdown

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    t = sim["terrain"]
    dz = float(t["pothole_dz_m"])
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
        terrain="pothole",
        pothole_steps=int(t["pothole_steps"]),
        step_up_clearance=float(t["step_up_clearance_m"]),
    )
    log.info(
        "pothole %+.2f m for %d step(s): %s %s (step %s)",
        dz,
        int(t["pothole_steps"]),
        run.status,
        run.reason,
        run.failed_step,
    )
    write_netcdf(
        pack_stepdown(run, base, sim), snakemake.output.nc, provenance=netcdf_provenance(sim)
    )
