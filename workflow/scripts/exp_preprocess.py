"""Preprocess every trial of each subject -> results/exp/preprocessed/{subject}.nc (thin adapter).

One job handles one subject (the ``{subject}`` wildcard) or, when the rule lists them in
``params.subjects``, all subjects: ``threads`` worker processes forked after the imports share
them, each writing its subjects' outputs and log.
"""

import contextlib
import logging
from pathlib import Path

import pandas as pd

# the filters and splines of preprocessing import scipy on first use: import it here, once,
# before the workers fork (each would import it for itself, 1 CPU-s)
import scipy.interpolate  # noqa: F401
import scipy.signal  # noqa: F401

from vprun.experiment.subject import preprocess_subject
from vprun.experiment.trial import PreprocessSettings
from vprun.io.c3d import read_trial
from vprun.io.lab import lab_profile_for
from vprun.logs import script_logging
from vprun.outputs import data_source, write_csv, write_netcdf
from vprun.provenance import netcdf_provenance
from vprun.settings import LabSettings
from vprun.workers import map_in_order


def _paths(value) -> list[str]:
    """An output: one path (a per-subject job) or the list of a job for all subjects, as a list."""
    return [value] if isinstance(value, str) else list(value)


subjects = list(snakemake.params.subjects) or [snakemake.wildcards.subject]
nc_files = _paths(snakemake.output.nc)
excluded_files = _paths(snakemake.output.excluded)
log_files = list(snakemake.log)  # a list of log paths either way
if not len(nc_files) == len(excluded_files) == len(log_files) == len(subjects):
    raise RuntimeError(
        f"exp_preprocess: {len(subjects)} subjects but {len(nc_files)} NetCDF, "
        f"{len(excluded_files)} exclusion and {len(log_files)} log paths"
    )


def preprocess_one(k: int) -> None:
    """Preprocess subject ``subjects[k]`` into its NetCDF and excluded-trials CSV."""
    subject = subjects[k]
    with script_logging(log_files[k]):
        log = logging.getLogger("vprun")
        sheet = pd.read_csv(
            snakemake.input.sheet,
            dtype={"subject": str, "condition": str, "path": str},
            keep_default_na=False,
        )
        # Trial-sheet paths are relative to the dataset folder (outputs name files that way).
        dataset = Path(snakemake.input.trials).parent

        # the lab profile (a config/labs/ file) is read before moving into the dataset folder
        lab = lab_profile_for(LabSettings.from_config(snakemake.params.lab))

        def read_in_dataset(path):
            """Read a trial by its dataset-relative path, so that messages name it that way too."""
            with contextlib.chdir(dataset):
                return read_trial(path, lab=lab)

        rows = sheet[sheet["subject"] == subject]
        if rows.empty:
            raise ValueError(f"subject {subject!r} has no rows in {snakemake.input.sheet}")
        settings = PreprocessSettings.from_config(
            snakemake.params.preprocess, {"n_normalised": snakemake.params.n_normalised}
        )
        ds, excluded = preprocess_subject(rows, settings=settings, reader=read_in_dataset)
        log.info(
            "%s: %d trials used, %d excluded", subject, int(ds["n_trials"].sum()), len(excluded)
        )
        for r in excluded.itertuples():
            log.info("excluded %s %s trial %s: %s", r.subject, r.condition, r.trial, r.reason)
        params = {
            "preprocess": dict(snakemake.params.preprocess),
            "n_normalised": snakemake.params.n_normalised,
            "lab": dict(snakemake.params.lab),
        }
        write_netcdf(
            ds,
            nc_files[k],
            provenance=netcdf_provenance(params),
            source_data=data_source(snakemake.params.data_source, snakemake.input.manifest),
        )
        write_csv(excluded, excluded_files[k])


# forked workers inherit the imports; each subject's outputs depend on that subject only
map_in_order(preprocess_one, len(subjects), workers=snakemake.threads)
