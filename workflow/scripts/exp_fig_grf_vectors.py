"""Figure: GRF vectors and VP of a representative V0 and C10 trial, step 0 (thin adapter)."""

import logging
from pathlib import Path

import pandas as pd
import xarray as xr

from vprun.experiment.plots import plot_grf_vectors, representative_trial
from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.logs import script_logging
from vprun.plotting import mark_synthetic, save_figure

with script_logging(snakemake.log[0]):
    stances = pd.read_csv(
        snakemake.input.stances, dtype={"subject": str}, keep_default_na=False, na_values=[""]
    )
    nc_by_subject = {Path(p).stem: p for p in snakemake.input.nc}
    examples = []
    for cond in snakemake.params.conditions:
        try:
            row = representative_trial(stances, condition=cond, step=0)
        except ValueError as exc:  # no usable trial of this condition: the panel says so
            logging.getLogger("vprun").warning("exp_grf_vectors: %s", exc)
            examples.append((cond, None, None, None))
            continue
        with xr.open_dataset(nc_by_subject[row["subject"]]) as ds:
            ds = ds.load()
        examples.append((cond, ds, int(row["trial"]), row))
    fig = plot_grf_vectors(
        examples, settings=AnalysisSettings.from_config(snakemake.params.analysis)
    )
    mark_synthetic(fig, snakemake.params.get("data_source"))
    save_figure(fig, [snakemake.output.png, snakemake.output.pdf])
