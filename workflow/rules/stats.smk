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
    params:
        conditions=config["analysis"]["stats_conditions"],
    conda:
        CONDA_ENV
    log:
        log_path("exp/stats"),
    script:
        "../scripts/exp_stats.py"


register_targets(
    "results/exp/table1_per_subject.csv",
    "results/exp/stats_rm_anova.csv",
    "results/exp/stats_posthoc_sidak.csv",
    "results/exp/stats_vp_ttest_vs_zero.csv",
)
