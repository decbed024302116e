"""Combine the stability-map parts into results/sim/stability_map.nc."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import StabilityMapSettings, StepdownSettings
from vprun.studies.maps import combine_maps

with script_logging(snakemake.log[0]):
    parts = []
    for path in snakemake.input.parts:
        with xr.open_dataset(path) as ds:
            parts.append(ds.load())
    sim = snakemake.params.sim
    maps = combine_maps(
        parts,
        StabilityMapSettings.from_config(sim["stability_map"]),
        recovery_tol=StepdownSettings.from_config(sim["stepdown"]).recovery_tol,
    )
    write_netcdf(
        maps,
        snakemake.output.nc,
        provenance=netcdf_provenance(snakemake.params.sim),
    )
