# Stage: studies over the TSLIP model and its controllers (src/vprun/studies): the controller scan
# (one job per trunk measure, then kvp_scan.nc with the default choice and max_drop.nc), the
# verdict on the paper's recovery claim (recovery_claims.csv), the Floquet multipliers of the
# apex return map, the stability maps (parts in parallel) and the general sweep (chunks in
# parallel). Shared definitions (SIM_SCAN, SIM_SWEEP, SIM_MAP, SIM_CHUNKS, ...) are in
# simulation.smk, which is included first.


rule kvp_scan_part:
    input:
        base="results/sim/base_gait.nc",
    output:
        nc="results/sim/kvp_scan/{measure}.nc",
    log:
        log_path("sim/kvp_scan_{measure}"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_SCAN,
        measure=lambda wc: wc.measure,
    script:
        "../scripts/sim_kvp_scan_part.py"


rule kvp_scan:
    input:
        parts=expand("results/sim/kvp_scan/{measure}.nc", measure=SIM_MEASURES),
    output:
        nc="results/sim/kvp_scan.nc",
        max_drop="results/sim/max_drop.nc",
    log:
        log_path("sim/kvp_scan"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_SCAN,
    script:
        "../scripts/sim_kvp_scan.py"


rule recovery_claims:
    input:
        scan="results/sim/kvp_scan.nc",
    output:
        csv=report(
            "results/tables/recovery_claims.csv",
            caption="../report/sim_recovery_claims.rst",
            category="Simulation",
            subcategory="Tables",
        ),
        md="results/tables/recovery_claims.md",
    log:
        log_path("sim/recovery_claims"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_SCAN,
    script:
        "../scripts/sim_recovery_claims.py"


rule floquet:
    input:
        base="results/sim/base_gait.nc",
    output:
        nc="results/sim/floquet.nc",
    log:
        log_path("sim/floquet"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_FLOQUET,
    script:
        "../scripts/sim_floquet.py"


rule stability_map_part:
    input:
        base="results/sim/base_gait.nc",
    output:
        nc="results/sim/stability_map/{map_part}.nc",
    log:
        log_path("sim/stability_map_{map_part}"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_MAP,
        map_part=lambda wc: wc.map_part,
    script:
        "../scripts/sim_stability_map_part.py"


rule stability_map:
    input:
        parts=expand("results/sim/stability_map/{map_part}.nc", map_part=SIM_MAP_PARTS),
    output:
        nc="results/sim/stability_map.nc",
    log:
        log_path("sim/stability_map"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_MAP,
    script:
        "../scripts/sim_stability_map.py"


rule sweep_chunk:
    input:
        numba=ancient(NUMBA_WARMUP),
    output:
        nc="results/sim/sweep/chunk_{chunk}.nc",
    log:
        log_path("sim/sweep_chunk_{chunk}"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_SWEEP,
        points=lambda wc: [list(p) for p in SIM_CHUNKS[wc.chunk]],
    script:
        "../scripts/sim_sweep_chunk.py"


rule sweep_combine:
    input:
        chunks=expand("results/sim/sweep/chunk_{chunk}.nc", chunk=sorted(SIM_CHUNKS)),
    output:
        nc="results/sim/sweep.nc",
    log:
        log_path("sim/sweep_combine"),
    conda:
        CONDA_ENV
    params:
        sim={"sweep": SIM["sweep"]},
    script:
        "../scripts/sim_sweep_combine.py"


# One rule per figure (a report caption cannot contain a wildcard), each depending only on the
# files it plots (SIM_FIGURE_INPUTS) and the config sections it reads: the step-down settings, and
# the claims section for the claims figure.
for _fig in STUDY_FIGURES:

    rule:
        name:
            f"figure_{_fig}"
        input:
            **{key: SIM_NETCDF[key] for key in SIM_FIGURE_INPUTS[_fig]},
        output:
            **{
                f"{_fig}_png": report(
                    f"results/figures/{_fig}.png",
                    caption=f"../report/{_fig}.rst",
                    category="Simulation",
                    subcategory="Figures",
                ),
                f"{_fig}_pdf": f"results/figures/{_fig}.pdf",
            },
        log:
            log_path(f"sim/figure_{_fig}"),
        localrule: True
        conda:
            CONDA_ENV
        params:
            sim={"stepdown": SIM["stepdown"]}
            | ({"claims": SIM["claims"]} if "claims" in SIM_FIGURE_INPUTS[_fig] else {}),
            figures={_fig: list(SIM_FIGURE_INPUTS[_fig])},
        script:
            "../scripts/sim_study_figures.py"


register_targets(
    "results/sim/kvp_scan.nc",
    "results/sim/max_drop.nc",
    "results/sim/floquet.nc",
    "results/sim/stability_map.nc",
    "results/sim/sweep.nc",
    "results/tables/recovery_claims.csv",
    "results/tables/recovery_claims.md",
    *expand("results/figures/{figure}.{ext}", figure=STUDY_FIGURES, ext=["png", "pdf"]),
)
