"""Evaluate the controller settings of one trunk measure (wildcard measure) over the drops."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import (
    ClaimsSettings,
    KvpScanSettings,
    MaxDropSettings,
    ModelSettings,
    StepdownSettings,
)
from vprun.studies.controller import evaluate_settings, scan_settings
from vprun.studies.scan import pack_scan_part
from vprun.tslip.packing import unpack_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    measure = snakemake.params.measure
    model = ModelSettings.from_config(sim)
    scan = KvpScanSettings.from_config(sim["k_vp_scan"])
    stepdown = StepdownSettings.from_config(sim["stepdown"])
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), model)
    settings = [s for s in scan_settings(scan) if s["trunk_measure"] == measure]
    dzs = [float(v) for v in stepdown.dz_m if float(v) < 0]
    log.info(
        "%s: %d settings x %d drops, plus the largest-drop search", measure, len(settings), len(dzs)
    )
    results = evaluate_settings(
        base,
        model,
        settings,
        dzs,
        stepdown=stepdown,
        max_drop=MaxDropSettings.from_config(sim["max_drop"]),
        claims=ClaimsSettings.from_config(sim["claims"]),
        log=log,
    )
    part = pack_scan_part(results, dzs, within_steps=int(scan.within_steps))
    write_netcdf(
        part, snakemake.output.nc, provenance=netcdf_provenance({"sim": sim, "measure": measure})
    )
