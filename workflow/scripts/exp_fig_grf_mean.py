"""Figure: mean ± s.e. GRF over normalised stance of step 0 (thin adapter)."""

import xarray as xr

from vprun.experiment.aggregate import mean_grf_curves
from vprun.experiment.plots import plot_mean_grf
from vprun.logs import script_logging
from vprun.plotting import mark_synthetic, save_figure

with script_logging(snakemake.log[0]):
    subjects = []
    for path in snakemake.input.nc:
        with xr.open_dataset(path) as ds:
            subjects.append(ds[["trial_present", "norm_grf_x_bw", "norm_grf_z_bw"]].load())
    curves, phase = mean_grf_curves(subjects, conditions=list(snakemake.params.conditions), step=0)
    fig = plot_mean_grf(curves, phase, conditions=list(snakemake.params.conditions))
    mark_synthetic(fig, snakemake.params.get("data_source"))
    save_figure(fig, [snakemake.output.png, snakemake.output.pdf])
