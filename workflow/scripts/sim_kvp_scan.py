"""Grid the controller scan (results/sim/kvp_scan.nc, with the default choice) and max_drop.nc."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import KvpScanSettings, MaxDropSettings, StepdownSettings
from vprun.studies.scan import combine_scan, pack_max_drop

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    parts = []
    for path in snakemake.input.parts:
        with xr.open_dataset(path) as ds:
            ds = ds.load()
        ds.attrs = {k: v for k, v in ds.attrs.items() if not k.startswith("provenance_")}
        parts.append(ds)
    tol = StepdownSettings.from_config(sim["stepdown"]).recovery_tol
    scan = combine_scan(
        parts,
        within_steps=KvpScanSettings.from_config(sim["k_vp_scan"]).within_steps,
        recovery_tol=tol,
    )
    log.info(
        "chosen: %s (largest recoverable drop %.2f m, worst convergence rate %.4f)",
        scan.attrs["chosen_name"],
        scan.attrs["chosen_max_drop_m"],
        scan.attrs["chosen_worst_convergence_rate"],
    )
    write_netcdf(scan, snakemake.output.nc, provenance=netcdf_provenance(sim))
    write_netcdf(
        pack_max_drop(scan, MaxDropSettings.from_config(sim["max_drop"]), recovery_tol=tol),
        snakemake.output.max_drop,
        provenance=netcdf_provenance(sim),
    )
