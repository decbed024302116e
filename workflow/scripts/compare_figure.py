"""One experiment-vs-model figure (params.figure), PNG and PDF (thin adapter)."""

import xarray as xr

from vprun.compare.figures import make_figure
from vprun.logs import script_logging
from vprun.plotting import save_figure

with script_logging(snakemake.log[0]):
    with xr.open_dataset(snakemake.input.curves) as ds:
        curves = ds.load()
    save_figure(make_figure(snakemake.params.figure, curves),
                [snakemake.output.png, snakemake.output.pdf])
