"""Grid the sweep chunks into results/sim/sweep.nc (one dimension per swept parameter)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.studies.sweep import SweepSettings
from vprun.studies.sweep_run import combine_sweep

with script_logging(snakemake.log[0]):
    chunks = []
    for path in snakemake.input.chunks:
        with xr.open_dataset(path) as ds:
            chunks.append(ds.load())
    sweep = SweepSettings.from_config(snakemake.params.sim["sweep"])
    write_netcdf(
        combine_sweep(chunks, sweep),
        snakemake.output.nc,
        provenance=netcdf_provenance(snakemake.params.sim),
    )
