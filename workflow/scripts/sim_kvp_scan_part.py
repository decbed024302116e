"""Evaluate the controller settings of one trunk measure (wildcard measure) over the drops."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.studies.controller import evaluate_settings, scan_settings
from vprun.studies.scan import pack_scan_part
from vprun.tslip.datasets import unpack_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    measure = snakemake.params.measure
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), sim)
    settings = [s for s in scan_settings(sim["k_vp_scan"]) if s["trunk_measure"] == measure]
    dzs = [float(v) for v in sim["stepdown"]["dz_m"] if float(v) < 0]
    log.info(
        "%s: %d settings x %d drops, plus the largest-drop search", measure, len(settings), len(dzs)
    )
    results = evaluate_settings(base, sim, settings, dzs, log=log)
    part = pack_scan_part(results, dzs, within_steps=int(sim["k_vp_scan"]["within_steps"]))
    write_netcdf(
        part, snakemake.output.nc, provenance=netcdf_provenance({"sim": sim, "measure": measure})
    )
