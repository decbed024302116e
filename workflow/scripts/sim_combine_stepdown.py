"""Combine the per-drop NetCDFs into results/sim/stepdown.nc."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.tslip.packing import combine_stepdown

with script_logging(snakemake.log[0]):
    parts = []
    for path in snakemake.input.parts:
        with xr.open_dataset(path) as ds:
            parts.append(ds.load())
    for part in parts:
        part.attrs = {k: v for k, v in part.attrs.items() if not k.startswith("provenance_")}
    write_netcdf(
        combine_stepdown(parts),
        snakemake.output.nc,
        provenance=netcdf_provenance(snakemake.params.sim),
    )
