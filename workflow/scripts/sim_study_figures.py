"""The figures of the studies named in params.figures (name -> the input keys it plots), PNG and PDF."""

import pandas as pd
import xarray as xr

from vprun.logs import script_logging
from vprun.plotting import save_figure
from vprun.settings import ClaimsSettings, StepdownSettings
from vprun.studies.figures import make_figure

with script_logging(snakemake.log[0]):
    data = {}
    for key in snakemake.input.keys():
        path = snakemake.input[key]
        if path.endswith(".csv"):
            data[key] = pd.read_csv(path)
        else:
            with xr.open_dataset(path) as ds:
                data[key] = ds.load()
    sim = snakemake.params.sim
    stepdown = StepdownSettings.from_config(sim["stepdown"])
    claims = ClaimsSettings.from_config(sim["claims"]) if "claims" in sim else None
    for name, keys in snakemake.params.figures.items():
        fig = make_figure(
            name,
            stepdown_settings=stepdown,
            claims_settings=claims if "claims" in keys else None,
            **{key: data[key] for key in keys},
        )
        save_figure(fig, [snakemake.output[f"{name}_png"], snakemake.output[f"{name}_pdf"]])
