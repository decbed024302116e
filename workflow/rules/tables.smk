# Stage: tables.

# --- Experimental half (owner: experiment) ----------------------------------


rule exp_table1:
    input:
        values="results/exp/table1_per_subject.csv",
        anova="results/exp/stats_rm_anova.csv",
        posthoc="results/exp/stats_posthoc_sidak.csv",
    output:
        csv=report("results/tables/table1_vp_statistics.csv", caption="../report/exp_table1.rst",
                   category="Experiment", subcategory="Table 1"),
        md="results/tables/table1_vp_statistics.md",
        tex="results/tables/table1_vp_statistics.tex",
    params:
        conditions=config["analysis"]["stats_conditions"],
        stats=config["stats"],
    conda:
        CONDA_ENV
    log:
        log_path("exp/table1"),
    script:
        "../scripts/exp_table1.py"


register_targets(
    "results/tables/table1_vp_statistics.csv",
    "results/tables/table1_vp_statistics.md",
    "results/tables/table1_vp_statistics.tex",
)
# --- end of the experimental half --------------------------------------------
