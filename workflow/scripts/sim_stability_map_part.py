"""One part of one stability map (wildcard map_part = <map>_<part>)."""

import xarray as xr

from vprun.logs import script_logging
from vprun.outputs import write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import (
    ControllerScheduleSettings,
    ModelSettings,
    StabilityMapSettings,
    StepdownSettings,
)
from vprun.studies.maps import run_map_part
from vprun.tslip.packing import unpack_base_gait

with script_logging(snakemake.log[0]) as log:
    sim = snakemake.params.sim
    name, part = snakemake.params.map_part.rsplit("_", 1)
    model = ModelSettings.from_config(sim)
    with xr.open_dataset(snakemake.input.base) as ds:
        base = unpack_base_gait(ds.load(), model)
    out = run_map_part(
        model,
        ControllerScheduleSettings.from_config(sim["controller"]),
        StepdownSettings.from_config(sim["stepdown"]),
        StabilityMapSettings.from_config(sim["stability_map"]),
        name,
        int(part),
        base=base,
        log=log,
    )
    log.info("map %s part %s: %d gaits", name, part, out.attrs["n_gaits"])
    write_netcdf(
        out,
        snakemake.output.nc,
        provenance=netcdf_provenance({"sim": sim, "map_part": snakemake.params.map_part}),
    )
