"""Per-stance VP, impulses and gait timing of every subject, and the tidy tables of results/exp/ (thin adapter)."""

import logging
from pathlib import Path

import pandas as pd

from vprun.experiment.aggregate import check_usable_trials, concat_tables, trial_counts
from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.experiment.subject import EXCLUSION_COLUMNS, VP_COLUMNS
from vprun.experiment.subject_analysis import analyse_files
from vprun.logs import script_logging
from vprun.outputs import write_csv

with script_logging(snakemake.log[0]):
    log = logging.getLogger("vprun")
    settings = AnalysisSettings.from_config(snakemake.params.analysis)
    out = snakemake.output
    # Per-subject tables, by subject (none are declared for figshare, whose subjects are known
    # only after the download).
    by_subject = {Path(p).stem: k for k, p in enumerate(out.subject_stances)}
    # The subjects are shared among `threads` forked workers; the results come back in the
    # order of the inputs, so every table is the same whatever the number of workers.
    # Containment: a trial whose analysis raises becomes a row of excluded_trials.csv (beside the
    # preprocessing exclusions), never a failed job.
    results = analyse_files(snakemake.input.nc, settings=settings, workers=snakemake.threads)
    stances, vp, gait, analysis_excluded = [], [], [], []
    for nc, res in zip(snakemake.input.nc, results, strict=True):
        log.info("%s: %d stances", res.subject, len(res.stances))
        k = by_subject.get(Path(nc).stem)
        if k is not None:
            write_csv(res.stances, out.subject_stances[k])
            write_csv(res.vp, out.subject_vp[k])
            write_csv(res.gait, out.subject_gait[k])
        stances.append(res.stances)
        vp.append(res.vp)
        gait.append(res.gait)
        analysis_excluded += res.excluded
    excluded = concat_tables(
        [
            pd.read_csv(
                p, dtype={"subject": str, "condition": str}, keep_default_na=False, na_values=[""]
            )
            for p in snakemake.input.excluded
        ]
        + [pd.DataFrame(analysis_excluded, columns=EXCLUSION_COLUMNS)],
        columns=EXCLUSION_COLUMNS,
    )
    stances = concat_tables(stances)
    sheet = pd.read_csv(
        snakemake.input.sheet,
        dtype={"subject": str, "condition": str},
        keep_default_na=False,
        na_values=[""],
    )
    write_csv(stances, out.stances)
    write_csv(concat_tables(vp, columns=VP_COLUMNS), out.vp)
    write_csv(concat_tables(gait), out.gait)
    counts = trial_counts(sheet, stances, excluded)
    # A run that excludes every trial has failed: stop here, naming the reasons (AllTrialsExcludedError).
    summary = check_usable_trials(counts, excluded)
    log.info(
        "%d of %d listed trials used, %d excluded",
        counts["n_used"].sum(),
        counts["n_listed"].sum(),
        len(excluded),
    )
    for r in summary.itertuples():
        log.info("excluded %d trial(s): %s (e.g. %s)", r.n_trials, r.reason, r.example)
    write_csv(excluded, out.excluded)
    write_csv(counts, out.counts)
