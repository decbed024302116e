# Stage: figures.

# --- Experimental half (owner: experiment) ----------------------------------


rule exp_fig_grf_vectors:
    input:
        stances="results/exp/stances.csv",
        nc=expand("results/exp/preprocessed/{subject}.nc", subject=SUBJECTS),
    output:
        png=report("results/figures/exp_grf_vectors.png", caption="../report/exp_grf_vectors.rst",
                   category="Experiment", subcategory="Figures"),
        pdf="results/figures/exp_grf_vectors.pdf",
    params:
        conditions=["V0", "C10"],
        analysis={k: config["analysis"][k] for k in ("drop_fraction", "r2_instants")},
    conda:
        CONDA_ENV
    log:
        log_path("exp/fig_grf_vectors"),
    script:
        "../scripts/exp_fig_grf_vectors.py"


rule exp_fig_vp_by_condition:
    input:
        vp="results/exp/vp_per_subject.csv",
    output:
        png=report("results/figures/exp_vp_by_condition.png", caption="../report/exp_vp_by_condition.rst",
                   category="Experiment", subcategory="Figures"),
        pdf="results/figures/exp_vp_by_condition.pdf",
    params:
        conditions=config["analysis"]["stats_conditions"],
    conda:
        CONDA_ENV
    log:
        log_path("exp/fig_vp_by_condition"),
    script:
        "../scripts/exp_fig_vp_by_condition.py"


rule exp_fig_grf_mean:
    input:
        nc=expand("results/exp/preprocessed/{subject}.nc", subject=SUBJECTS),
    output:
        png=report("results/figures/exp_grf_mean.png", caption="../report/exp_grf_mean.rst",
                   category="Experiment", subcategory="Figures"),
        pdf="results/figures/exp_grf_mean.pdf",
    params:
        conditions=config["analysis"]["stats_conditions"],
    conda:
        CONDA_ENV
    log:
        log_path("exp/fig_grf_mean"),
    script:
        "../scripts/exp_fig_grf_mean.py"


register_targets(*[f"results/figures/exp_{name}.{ext}"
                   for name in ("grf_vectors", "vp_by_condition", "grf_mean") for ext in ("png", "pdf")])
# --- end of the experimental half --------------------------------------------
