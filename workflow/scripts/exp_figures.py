"""The experimental figures, PNG and PDF each (thin adapter): GRF vectors and VP of a representative
V0 and C10 trial, VPz and R^2 by condition, mean ± s.e. GRF over normalised stance (all step 0)."""

import logging
from pathlib import Path

import pandas as pd

from vprun.experiment.aggregate import mean_grf_curves
from vprun.experiment.plots import (
    plot_grf_vectors,
    plot_mean_grf,
    plot_vp_by_condition,
    representative_trial,
)
from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.logs import script_logging
from vprun.plotting import mark_synthetic, save_figure


def save(fig, name: str) -> None:
    mark_synthetic(fig, snakemake.params.get("data_source"))
    save_figure(fig, [snakemake.output[f"{name}_png"], snakemake.output[f"{name}_pdf"]])
    logging.getLogger("vprun").info("wrote exp_%s", name)


with script_logging(snakemake.log[0]):
    log = logging.getLogger("vprun")
    figures = set(snakemake.params.figures)

    if figures & {"grf_vectors", "grf_mean"}:
        import xarray as xr  # only the figures that read the NetCDF files (0.3 CPU-s to import)

    if "grf_vectors" in figures:
        stances = pd.read_csv(
            snakemake.input.stances, dtype={"subject": str}, keep_default_na=False, na_values=[""]
        )
        nc_by_subject = {Path(p).stem: p for p in snakemake.input.nc}
        examples = []
        for cond in snakemake.params.example_conditions:
            try:
                row = representative_trial(stances, condition=cond, step=0)
            except ValueError as exc:  # no usable trial of this condition: the panel says so
                log.warning("exp_grf_vectors: %s", exc)
                examples.append((cond, None, None, None))
                continue
            with xr.open_dataset(nc_by_subject[row["subject"]]) as ds:
                ds = ds.load()
            examples.append((cond, ds, int(row["trial"]), row))
        settings = AnalysisSettings.from_config(snakemake.params.analysis)
        save(plot_grf_vectors(examples, settings=settings), "grf_vectors")

    if "vp_by_condition" in figures:
        vp = pd.read_csv(
            snakemake.input.vp, dtype={"subject": str}, keep_default_na=False, na_values=[""]
        )
        conditions = list(snakemake.params.conditions)
        save(plot_vp_by_condition(vp, conditions=conditions, step=0), "vp_by_condition")

    if "grf_mean" in figures:
        subjects = []
        for path in snakemake.input.nc:
            with xr.open_dataset(path) as ds:
                subjects.append(ds[["trial_present", "norm_grf_x_bw", "norm_grf_z_bw"]].load())
        conditions = list(snakemake.params.conditions)
        curves, phase = mean_grf_curves(subjects, conditions=conditions, step=0)
        save(plot_mean_grf(curves, phase, conditions=conditions), "grf_mean")
