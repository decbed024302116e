"""One simulation figure (wildcard figure), PNG and PDF."""

import xarray as xr

from vprun.logs import script_logging
from vprun.plotting import save_figure
from vprun.settings import ModelSettings
from vprun.tslip.figures import make_figure

with script_logging(snakemake.log[0]):
    data = {}
    for key in snakemake.input.keys():  # only the NetCDF files this figure plots
        with xr.open_dataset(snakemake.input[key]) as ds:
            data[key] = ds.load()
    model = ModelSettings.from_config(snakemake.params.sim)
    fig = make_figure(snakemake.params.figure, model=model, **data)
    save_figure(fig, [snakemake.output.png, snakemake.output.pdf])
