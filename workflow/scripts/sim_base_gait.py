"""Solve the periodic base gait and write results/sim/base_gait.nc."""

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import ModelSettings
from vprun.tslip.packing import pack_base_gait, solve_model_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    model = ModelSettings.from_config(sim)
    bg = solve_model_base_gait(model)
    log.info(
        "base gait %s: residual %.3g, leg angle %.4f rad, excursion %.6f rad",
        bg.status,
        bg.residual,
        bg.theta_l,
        bg.excursion,
    )
    write_netcdf(pack_base_gait(bg, model), snakemake.output.nc, provenance=netcdf_provenance(sim))
