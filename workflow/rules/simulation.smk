# Stage: simulation -- TSLIP with a VP hip torque (paper section 2.2, Table 2, figures 7-10, A1-A3):
# base gait, step-downs, Table 2 and the step-down figures. The studies over the model (k_vp scan,
# sweep) are in studies.smk; the definitions below are shared with it.
# Every rule gets only the keys of config["simulation"] it uses, so a changed simulation key reruns
# only the simulation jobs that depend on it (e.g. a new sweep value reruns no step-down job).
# Parse time imports only settings modules (no numba, scipy or xarray: every snakemake call pays them).
from vprun.studies.settings import MAPS
from vprun.studies.sweep import SweepSettings, chunk_points

SIM = config["simulation"]

# the keys the base gait needs, then what step-down runs and the k_vp scan add
_SIM_BASE_KEYS = ("model", "base_gait", "solver", "falls", "n_normalised")
SIM_BASE = {k: SIM[k] for k in _SIM_BASE_KEYS}
# a step-down or step-up job needs only the step-up leg placement of the terrain section
SIM_STEPDOWN = {
    **{k: SIM[k] for k in _SIM_BASE_KEYS + ("controller", "stepdown")},
    "terrain": {"step_up_clearance_m": SIM["terrain"]["step_up_clearance_m"]},
}
# One drop per job: its height comes from the wildcard, so the list of drops is left out (adding a
# drop must not rerun the drops that exist).
SIM_ONE_DROP = {
    **SIM_STEPDOWN,
    "stepdown": {k: v for k, v in SIM["stepdown"].items() if k != "dz_m"},
}
# The controller scan sets the controller itself; a sweep point sets the controller and the drop.
_without = lambda section, *keys: {
    k: v for k, v in SIM[section].items() if k not in keys
}  # noqa: E731
_SCAN_SETS = (
    "k_vp",
    "trunk_measure",
    "speed_reference",
    "k_xdot_at_10cm",
    "k_xdot0_ratio_at_10cm",
    "k_xdot_at_40cm",
    "k_xdot0_ratio_at_40cm",
)
SIM_SCAN = {
    **{k: SIM[k] for k in _SIM_BASE_KEYS + ("stepdown", "k_vp_scan", "max_drop", "claims")},
    "terrain": SIM_STEPDOWN["terrain"],
    "controller": _without("controller", *_SCAN_SETS),
}
SIM_SWEEP = {
    **{k: SIM[k] for k in _SIM_BASE_KEYS},
    "terrain": SIM_STEPDOWN["terrain"],
    "controller": _without("controller", *_SCAN_SETS),
    "stepdown": _without("stepdown", "dz_m"),
}
SIM_MAP = {
    **{k: SIM[k] for k in _SIM_BASE_KEYS + ("controller", "stepdown", "stability_map")},
    "terrain": SIM_STEPDOWN["terrain"],
}
SIM_MAP_PARTS = [
    f"{name}_{part}" for name in MAPS for part in range(int(SIM["stability_map"]["parts"]))
]
SIM_FLOQUET = {k: SIM[k] for k in _SIM_BASE_KEYS + ("controller", "floquet")}
SIM_POTHOLE = {**SIM_ONE_DROP, "terrain": SIM["terrain"]}
SIM_MEASURES = list(SIM["k_vp_scan"]["trunk_measures"])
SIM_DZ = {f"{float(v):.2f}": float(v) for v in SIM["stepdown"]["dz_m"]}
SIM_CHUNKS = chunk_points(SweepSettings.from_config(SIM["sweep"]))
# Each figure rule gets only the NetCDF files that its figure plots.
SIM_FIGURE_INPUTS = {
    "sim_trajectories": ("base", "stepdown"),
    "sim_energy": ("base", "stepdown"),
    "sim_grf_impulses": ("base", "stepdown"),
    "sim_kvp_scan": ("kvp_scan",),
    "sim_sweep": ("sweep",),
    "sim_floquet": ("floquet",),
    "sim_stability_map": ("stability_map",),
    "sim_claims": ("kvp_scan", "claims"),
}
SIM_NETCDF = {
    "base": "results/sim/base_gait.nc",
    "stepdown": "results/sim/stepdown.nc",
    "kvp_scan": "results/sim/kvp_scan.nc",
    "sweep": "results/sim/sweep.nc",
    "floquet": "results/sim/floquet.nc",
    "stability_map": "results/sim/stability_map.nc",
    "claims": "results/tables/recovery_claims.csv",
}
SIM_FIGURES = ["sim_trajectories", "sim_energy", "sim_grf_impulses"]  # this stage's
STUDY_FIGURES = [
    "sim_kvp_scan",
    "sim_sweep",
    "sim_floquet",
    "sim_stability_map",
    "sim_claims",
]  # studies.smk


wildcard_constraints:
    dz=r"-?\d+\.\d\d",
    chunk=r"[0-9a-f]{16}",
    measure=r"[a-z_]+",
    map_part=r"[a-z_]+_\d+",


# One job fills numba's cache (NUMBA_CACHE_DIR, common.smk) before the simulation jobs fan out,
# so they load the compiled kernels instead of each compiling them. ancient(): the flag orders
# the jobs and never makes them rerun; an edited kernels.py reruns only the warm-up.
import importlib.util as _importlib_util

_KERNELS_SOURCE = _importlib_util.find_spec("vprun.tslip.kernels").origin


rule numba_warmup:
    input:
        kernels=_KERNELS_SOURCE,
    output:
        flag=NUMBA_WARMUP,
    log:
        log_path("sim/numba_warmup"),
    priority: 5
    conda:
        CONDA_ENV
    script:
        "../scripts/sim_numba_warmup.py"


rule base_gait:
    input:
        numba=ancient(NUMBA_WARMUP),
    output:
        nc="results/sim/base_gait.nc",
    log:
        log_path("sim/base_gait"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_BASE,
    script:
        "../scripts/sim_base_gait.py"


rule simulate_stepdown:
    input:
        base="results/sim/base_gait.nc",
    output:
        nc="results/sim/stepdown/dz_{dz}.nc",
    log:
        log_path("sim/stepdown_dz_{dz}"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_ONE_DROP,
        dz=lambda wc: SIM_DZ[wc.dz],
    script:
        "../scripts/sim_stepdown.py"


rule combine_stepdown:
    input:
        parts=expand("results/sim/stepdown/dz_{dz}.nc", dz=sorted(SIM_DZ)),
    output:
        nc="results/sim/stepdown.nc",
    log:
        log_path("sim/combine_stepdown"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_STEPDOWN,
    script:
        "../scripts/sim_combine_stepdown.py"


rule table2_and_stepdown_tables:
    input:
        base="results/sim/base_gait.nc",
        stepdown="results/sim/stepdown.nc",
    output:
        table2_csv=report(
            "results/tables/table2_gait_properties.csv",
            caption="../report/sim_table2.rst",
            category="Simulation",
            subcategory="Tables",
        ),
        table2_md="results/tables/table2_gait_properties.md",
        table2_tex="results/tables/table2_gait_properties.tex",
        per_step=report(
            "results/tables/stepdown_per_step.csv",
            caption="../report/sim_stepdown_per_step.rst",
            category="Simulation",
            subcategory="Tables",
        ),
        recovery=report(
            "results/tables/stepdown_recovery.csv",
            caption="../report/sim_stepdown_recovery.rst",
            category="Simulation",
            subcategory="Tables",
        ),
    log:
        log_path("sim/tables"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_STEPDOWN,
    script:
        "../scripts/sim_tables.py"


# The three step-down figures plot the same files: one job draws them all (a job's start-up,
# Python with matplotlib and xarray, costs more than drawing a figure). Each output has its own
# report caption.
rule figures_simulation:
    input:
        base=SIM_NETCDF["base"],
        stepdown=SIM_NETCDF["stepdown"],
    output:
        **{
            f"{_fig}_png": report(
                f"results/figures/{_fig}.png",
                caption=f"../report/{_fig}.rst",
                category="Simulation",
                subcategory="Figures",
            )
            for _fig in SIM_FIGURES
        },
        **{f"{_fig}_pdf": f"results/figures/{_fig}.pdf" for _fig in SIM_FIGURES},
    log:
        log_path("sim/figures_simulation"),
    localrule: True
    conda:
        CONDA_ENV
    params:
        sim=SIM_STEPDOWN,
        figures={_fig: list(SIM_FIGURE_INPUTS[_fig]) for _fig in SIM_FIGURES},
    script:
        "../scripts/sim_figures.py"


# The experiment's pothole: down by simulation.terrain.pothole_dz_m at step 0, back up after
# pothole_steps steps (the lowered force plate); compared with the experiment in comparison.smk.
rule simulate_pothole:
    input:
        base="results/sim/base_gait.nc",
    output:
        nc="results/sim/pothole.nc",
    log:
        log_path("sim/pothole"),
    conda:
        CONDA_ENV
    params:
        sim=SIM_POTHOLE,
    script:
        "../scripts/sim_pothole.py"


register_targets(
    "results/sim/base_gait.nc",
    "results/sim/stepdown.nc",
    "results/sim/pothole.nc",
    "results/tables/table2_gait_properties.csv",
    "results/tables/table2_gait_properties.md",
    "results/tables/table2_gait_properties.tex",
    "results/tables/stepdown_per_step.csv",
    "results/tables/stepdown_recovery.csv",
    *expand("results/figures/{figure}.{ext}", figure=SIM_FIGURES, ext=["png", "pdf"]),
)
