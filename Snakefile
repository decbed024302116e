# vprun: rebuilds every result of Drama et al. (2020), R. Soc. Open Sci. 7: 200570.
#   snakemake -c2                           # everything (default config)
#   snakemake -c2 --configfile my.yaml      # with your changes merged over the default
# Stages live in workflow/rules/*.smk; the science lives in src/vprun/.
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


# common.smk validates the config against workflow/schemas/config.schema.yaml
# before any rule is defined, and holds the helpers the stages share.
include: "workflow/rules/common.smk"
include: "workflow/rules/data.smk"
include: "workflow/rules/figshare.smk"
include: "workflow/rules/preprocess.smk"
include: "workflow/rules/virtual_point.smk"
include: "workflow/rules/stats.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/compare.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/report.smk"
# provenance.smk comes last: its manifest depends on every stage's targets.
include: "workflow/rules/provenance.smk"


# Small jobs that run on the submitting machine when a cluster executor is used
# (workflow/profiles/slurm); everything else is submitted.
localrules:
    all,
    trial_sheet,
    exp_stats,
    exp_table1,
    exp_fig_grf_vectors,
    exp_fig_vp_by_condition,
    exp_fig_grf_mean,
    combine_stepdown,
    table2_and_stepdown_tables,
    figure_sim_trajectories,
    figure_sim_energy,
    figure_sim_grf_impulses,
    figure_sim_kvp_scan,
    figure_sim_sweep,
    compare_table,
    compare_figures,
    config_record,
    provenance,
    manifest,


rule all:
    default_target: True
    input:
        "results/MANIFEST.sha256",
        "results/provenance.json",
