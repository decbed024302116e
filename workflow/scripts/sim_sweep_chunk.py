"""Simulate one chunk of the general sweep (wildcard chunk = hash of its grid points)."""

import time

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import ModelSettings, StepdownSettings
from vprun.studies.sweep_run import run_sweep_chunk
from vprun.tslip.engine import compile_kernels

with script_logging(snakemake.log[0]) as log:
    compile_kernels()  # loads numba's cache (rule numba_warmup wrote it)
    log.info("start-up: %.2f s CPU (interpreter, imports, numba cache)", time.process_time())
    points = [tuple(p) for p in snakemake.params.points]
    sim = snakemake.params.sim
    ds = run_sweep_chunk(
        points, ModelSettings.from_config(sim), StepdownSettings.from_config(sim["stepdown"])
    )
    log.info(
        "chunk %s: %d points, %.2f s CPU in all",
        snakemake.wildcards.chunk,
        len(points),
        time.process_time(),
    )
    write_netcdf(
        ds,
        snakemake.output.nc,
        provenance=netcdf_provenance({"sim": snakemake.params.sim, "points": points}),
    )
