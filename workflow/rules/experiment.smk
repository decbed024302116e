# Stage: experiment -- preprocessing, virtual point, statistics, Table 1 and the experimental figures
# (paper section 2.1 and 3.1). Sections below: preprocess, virtual point, statistics, tables, figures.

# Stage: preprocess (experimental half). Per subject: read every trial
# of the subject listed in the trial sheet, filter, gap-fill, detect stance,
# compute CoM / trunk angle, and write one NetCDF with a `trial` dimension plus
# the subject's excluded trials. Params carry only the sections the rule uses,
# so a changed preprocessing key reruns this stage and what follows, nothing else.
# preprocess.grf_sign and preprocess.plausibility.* reach the script inside params.preprocess;
# any error of one trial becomes a row of the subject's excluded trials, never a failed job.
# One job for all subjects when they are known at parse time (synthetic, local): its imports
# (~1.5 CPU-s, as long as preprocessing a subject) are paid once, and the subjects are shared
# among `threads` worker processes forked after them. For figshare (subjects known after the
# download) one job per subject.

EXP_SUBJECT_PATTERN = "[A-Za-z0-9_-]+"
_PREPROCESS_BATCHED = DATA_SOURCE != "figshare"


from vprun.io.lab import lab_profile_path as _lab_profile_path


rule exp_preprocess:
    input:
        sheet=TRIAL_SHEET,
        manifest=DATA_MANIFEST,
        # the dataset folder: trial-sheet paths are relative to it
        trials=f"{DATASET_DIR}/trials.csv",
        lab_profile=str(_lab_profile_path(config["lab"]["profile"])),  # an edited profile reruns preprocessing
    output:
        nc=batched_or_per_subject("results/exp/preprocessed/{subject}.nc"),
        excluded=batched_or_per_subject("results/exp/excluded/{subject}.csv"),
    log:
        batched_or_per_subject(log_path("exp/preprocess_{subject}")),
    wildcard_constraints:
        subject=EXP_SUBJECT_PATTERN,
    # the critical path of a clean build (data -> trial sheet -> preprocessing -> VP -> stats) first
    priority: 10
    conda:
        CONDA_ENV
    # one worker per subject, at most 4; Snakemake lowers it to --cores (not read here: commands
    # such as --summary run without --cores)
    threads: max(1, min(4, len(SUBJECTS))) if _PREPROCESS_BATCHED else 1
    params:
        # the subjects of the job, in the order of its outputs (empty: the {subject} wildcard)
        subjects=SUBJECTS if _PREPROCESS_BATCHED else [],
        preprocess=config["preprocess"],
        n_normalised=config["analysis"]["n_normalised"],
        lab=config["lab"],
        # NetCDF attribute source_data (with the hash of the dataset manifest, an input)
        data_source=config["data"]["source"],
    script:
        "../scripts/exp_preprocess.py"


register_targets(per_subject("results/exp/preprocessed/{subject}.nc"))


# Stage: virtual_point (experimental half). VP of the 100 % and 90 % fit windows, R^2,
# impulses and gait timing for every stance of every subject, then the tidy
# tables of results/exp/. One job for all subjects: the per-subject work is
# ~0.1 s, far less than the start-up of a job; `threads` forked workers can share the
# subjects. Params: only
# analysis.drop_fraction and analysis.r2_instants, so changing one of them
# reruns this stage and what follows, not the preprocessing.


rule exp_virtual_point:
    input:
        sheet=TRIAL_SHEET,
        nc=per_subject("results/exp/preprocessed/{subject}.nc"),
        excluded=per_subject("results/exp/excluded/{subject}.csv"),
    output:
        # per-subject tables (not for figshare, whose subjects are known only after the download;
        # the tables below hold the same rows)
        subject_stances=expand("results/exp/stances/{subject}.csv", subject=SUBJECTS),
        subject_vp=expand("results/exp/vp/{subject}.csv", subject=SUBJECTS),
        subject_gait=expand("results/exp/gait/{subject}.csv", subject=SUBJECTS),
        stances="results/exp/stances.csv",
        vp="results/exp/vp_per_subject.csv",
        gait="results/exp/gait_per_subject.csv",
        excluded="results/exp/excluded_trials.csv",
        counts="results/exp/trial_counts.csv",
    log:
        log_path("exp/virtual_point"),
    # the critical path of a clean build (data -> trial sheet -> preprocessing -> VP -> stats) first
    priority: 10
    conda:
        CONDA_ENV
    # The subjects are shared among `threads` forked workers (the tables do not depend on their
    # number). One thread: Snakemake starts a job only when all its threads are free at once, so
    # in a clean build a 2-thread job on the critical path would wait behind 1-thread simulation
    # jobs for both cores. For a rerun of the experimental half alone:
    # `snakemake --set-threads exp_virtual_point=2` (bench_experiment.py --workers 2).
    threads: 1
    params:
        analysis={k: config["analysis"][k] for k in ("drop_fraction", "r2_instants")},
    script:
        "../scripts/exp_virtual_point.py"


register_targets(
    "results/exp/stances.csv",
    "results/exp/vp_per_subject.csv",
    "results/exp/gait_per_subject.csv",
    "results/exp/excluded_trials.csv",
    "results/exp/trial_counts.csv",
)


# Stage: stats (experimental half): rm-ANOVA with generalised eta squared,
# Šidák post hoc tests and one-sample t-tests of the VP against zero (pingouin).


rule exp_stats:
    input:
        vp="results/exp/vp_per_subject.csv",
        gait="results/exp/gait_per_subject.csv",
    output:
        values="results/exp/table1_per_subject.csv",
        anova="results/exp/stats_rm_anova.csv",
        posthoc="results/exp/stats_posthoc_sidak.csv",
        ttests="results/exp/stats_vp_ttest_vs_zero.csv",
    log:
        log_path("exp/stats"),
    # the critical path of a clean build (data -> trial sheet -> preprocessing -> VP -> stats) first
    priority: 10
    localrule: True
    conda:
        CONDA_ENV
    params:
        conditions=config["analysis"]["stats_conditions"],
    script:
        "../scripts/exp_stats.py"


register_targets(
    "results/exp/table1_per_subject.csv",
    "results/exp/stats_rm_anova.csv",
    "results/exp/stats_posthoc_sidak.csv",
    "results/exp/stats_vp_ttest_vs_zero.csv",
)


rule exp_table1:
    input:
        values="results/exp/table1_per_subject.csv",
        anova="results/exp/stats_rm_anova.csv",
        posthoc="results/exp/stats_posthoc_sidak.csv",
    output:
        csv=report(
            "results/tables/table1_vp_statistics.csv",
            caption="../report/exp_table1.rst",
            category="Experiment",
            subcategory="Table 1",
        ),
        md="results/tables/table1_vp_statistics.md",
        tex="results/tables/table1_vp_statistics.tex",
    log:
        log_path("exp/table1"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        data_source=DATA_SOURCE,
        conditions=config["analysis"]["stats_conditions"],
        stats=config["stats"],
    script:
        "../scripts/exp_table1.py"


register_targets(
    "results/tables/table1_vp_statistics.csv",
    "results/tables/table1_vp_statistics.md",
    "results/tables/table1_vp_statistics.tex",
)


# One rule per figure, each depending only on the files it plots (a change to the VP table
# redraws the VP figure, not the mean GRF curves). The three share one script, which draws the
# figures named in params.figures.
EXP_FIGURES = ("grf_vectors", "vp_by_condition", "grf_mean")
_EXP_FIGURE_INPUTS = {
    "grf_vectors": {
        "stances": "results/exp/stances.csv",
        "nc": per_subject("results/exp/preprocessed/{subject}.nc"),
    },
    "vp_by_condition": {"vp": "results/exp/vp_per_subject.csv"},
    "grf_mean": {"nc": per_subject("results/exp/preprocessed/{subject}.nc")},
}
_EXP_FIGURE_PARAMS = {
    # the representative trials of the GRF-vector figure and the fit-window settings it draws with
    "grf_vectors": {
        "example_conditions": ["V0", "C10"],
        "analysis": {k: config["analysis"][k] for k in ("drop_fraction", "r2_instants")},
    },
    "vp_by_condition": {"conditions": config["analysis"]["stats_conditions"]},
    "grf_mean": {"conditions": config["analysis"]["stats_conditions"]},
}

for _name in EXP_FIGURES:

    rule:
        name:
            f"exp_fig_{_name}"
        input:
            **_EXP_FIGURE_INPUTS[_name],
        output:
            **{
                f"{_name}_png": report(
                    f"results/figures/exp_{_name}.png",
                    caption=f"../report/exp_{_name}.rst",
                    category="Experiment",
                    subcategory="Figures",
                ),
                f"{_name}_pdf": f"results/figures/exp_{_name}.pdf",
            },
        log:
            log_path(f"exp/fig_{_name}"),
        localrule: True
        conda:
            CONDA_ENV
        params:
            **_EXP_FIGURE_PARAMS[_name],
            data_source=DATA_SOURCE,
            figures=[_name],
        script:
            "../scripts/exp_figures.py"


register_targets(
    *[
        f"results/figures/exp_{name}.{ext}"
        for name in ("grf_vectors", "vp_by_condition", "grf_mean")
        for ext in ("png", "pdf")
    ]
)
