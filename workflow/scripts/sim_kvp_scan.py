"""Scan the VP gain and the dtheta_C readings over the step-down heights."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.tslip.datasets import base_gait_from_dataset, kvp_scan_dataset

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    with xr.open_dataset(snakemake.input.base) as ds:
        base = base_gait_from_dataset(ds.load(), sim)
    scan = kvp_scan_dataset(base, sim)
    log.info("best: %s k_vp=%s recovers %s of %s drops", scan.attrs["best_trunk_measure"],
             scan.attrs["best_k_vp"], scan.attrs["best_n_recovered"], scan.attrs["n_drops"])
    write_netcdf(scan, snakemake.output.nc, provenance=netcdf_provenance(sim))
