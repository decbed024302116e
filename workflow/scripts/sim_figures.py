"""The step-down figures of the simulation (params.figures: name -> the input keys it plots), PNG and PDF."""

import xarray as xr

from vprun.logs import script_logging
from vprun.plotting import save_figure
from vprun.settings import ModelSettings
from vprun.tslip.figures import make_figure

with script_logging(snakemake.log[0]):
    data = {}
    for key in snakemake.input.keys():
        with xr.open_dataset(snakemake.input[key]) as ds:
            data[key] = ds.load()
    model = ModelSettings.from_config(snakemake.params.sim)
    for name, keys in snakemake.params.figures.items():
        fig = make_figure(name, model=model, **{key: data[key] for key in keys})
        save_figure(fig, [snakemake.output[f"{name}_png"], snakemake.output[f"{name}_pdf"]])
