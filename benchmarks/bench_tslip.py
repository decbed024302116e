"""Benchmark of the TSLIP engine (issue 4, item 7); writes results/benchmarks/tslip.json.

Times, in one run:

* one 100-step -10 cm step-down gait at rtol = atol = 1e-12 with all per-step post-processing
  (101-sample stance series, per-step quantities, the NetCDF-ready dataset) through the fast
  engine (numba DOP853) and through ``scipy.integrate.solve_ivp(method="DOP853")`` with the
  pure-Python right-hand side; prints both times, their ratio and RHS evaluations per stance;
* the whole paper set (base gait + four drops, post-processed) on the fast engine after JIT
  warm-up (target <= 2 s on one core);
* RHS evaluations per stance of the fast engine, integration and event location only
  (``rhs_evals_per_stance``, the gait run without samples; issue 14 target <= 450) and with the
  101-sample dense output (``rhs_evals_per_stance_with_samples``);
* the take-off-state error of every stance of that gait against ``solve_ivp`` DOP853 at
  rtol = atol = 1e-14 (scipy raises rtol to 100 eps = 2.2e-14), max and median over stances,
  max over the six components ``x, z, theta, xdot, zdot, thetadot``; and, as the floor of
  that reference, the same difference between it and the fast engine at 1e-14;
* the 1-minute load average before and after (the machine is shared; times are the best of
  ``--repeat`` repetitions, recorded as ``repeat``), and the CPU time (``time.process_time``) beside each wall time: the
  whole gait (``engine_cpu_s``, ``baseline_cpu_s``, ``speedup_cpu``) and its two parts, the core
  simulation (``engine_core_s``, ``simulate_stepdown``) and the post-processing
  (``engine_postprocess_s``, ``pack_stepdown``: per-step quantities, the 101-sample series
  and the NetCDF-ready dataset), each the best of the repetitions on its own.

* with ``--sweep``: a 1,000-gait sweep (50 drops x 4 VP radii x 5 gains) built by
  ``snakemake -c2 results/sim/sweep.nc`` in a temporary copy of the workflow (target <= 60 s),
  wall time from the start of Snakemake to the combined NetCDF.

Usage: ``.venv/bin/python benchmarks/bench_tslip.py [--sweep] [--out results/benchmarks/tslip.json]``;
``--sweep-config FILE`` only writes the sweep's config.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import yaml

from vprun.settings import ControllerScheduleSettings, ModelSettings, StepdownSettings
from vprun.tslip.engine import SolverSettings, integrate_stance
from vprun.tslip.packing import (
    drop_controller,
    fall_limits,
    pack_stepdown,
    solve_model_base_gait,
    solver_settings,
)
from vprun.tslip.stepdown import simulate_stepdown

ROOT = Path(__file__).resolve().parents[1]


def _gait(sim, base, dz, engine, n_samples=None, times=None):
    """One gait with its dataset; ``times`` (a dict) receives the wall and CPU time (s) of the
    core simulation (``core_s``, ``core_cpu_s``) and of the post-processing (``post_s``,
    ``post_cpu_s``)."""
    t0, c0 = time.perf_counter(), time.process_time()
    model = ModelSettings.from_config(sim)
    stepdown = StepdownSettings.from_config(sim["stepdown"])
    run = simulate_stepdown(
        base,
        dz=dz,
        n_steps=int(stepdown.n_steps),
        controller=drop_controller(ControllerScheduleSettings.from_config(sim["controller"]), dz),
        settings=solver_settings(model, engine=engine),
        limits=fall_limits(model),
        n_samples=int(model.n_normalised) if n_samples is None else n_samples,
    )
    t1, c1 = time.perf_counter(), time.process_time()
    ds = pack_stepdown(run, base, model, stepdown)
    if times is not None:
        t2, c2 = time.perf_counter(), time.process_time()
        times.update(core_s=t1 - t0, core_cpu_s=c1 - c0, post_s=t2 - t1, post_cpu_s=c2 - c1)
    return run, ds


def takeoff_errors(run, sim) -> dict[str, float]:
    """Take-off-state error of each stance of ``run`` against 1e-14 references (see module doc)."""
    t_max = fall_limits(ModelSettings.from_config(sim)).max_stance_time_s
    ref = SolverSettings(rtol=1e-14, atol=1e-14, engine="reference")
    fast14 = SolverSettings(rtol=1e-14, atol=1e-14, engine="fast")
    err, floor = [], []
    for s in run.steps:
        if not s.ok:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # scipy: rtol raised to 100 eps
            r = integrate_stance(s.touchdown, s.stance_params, settings=ref, t_max=t_max)
        f = integrate_stance(s.touchdown, s.stance_params, settings=fast14, t_max=t_max)
        err.append(float(np.max(np.abs(r.end_state[:6] - s.takeoff))))
        floor.append(float(np.max(np.abs(r.end_state[:6] - f.end_state[:6]))))
    return {
        "takeoff_state_error_max": max(err),
        "takeoff_state_error_median": float(np.median(err)),
        "reference_floor_fast_1e14_vs_scipy_1e14_max": max(floor),
        "reference_floor_fast_1e14_vs_scipy_1e14_median": float(np.median(floor)),
    }


#: 50 drops x 4 VP radii x 5 gains; a chunk is one line of drops, so 20 jobs of 50 gaits
SWEEP_1000 = {
    "dz_m": [round(-0.008 * i, 3) for i in range(1, 51)],
    "r_vp_m": [0.2, 0.25, 0.3, 0.35],
    "theta_vp_offset_deg": [0.0],
    "speed_m_per_s": [5.0],
    "k_vp": [0.05, 0.1, 0.125, 0.15, 0.2],
    "chunk_size": 50,
}


def time_sweep() -> tuple[float, float]:
    """Wall and CPU time (s) of ``snakemake -c2 results/sim/sweep.nc`` for the 1,000-gait sweep.

    The CPU time (all child processes) shows what the wall time is on two idle cores when the
    machine is shared.
    """
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copytree(ROOT / "workflow", work / "workflow")
        shutil.copytree(ROOT / "config", work / "config")
        # only the stages the sweep needs (the full Snakefile also parses the data stages)
        (work / "Snakefile").write_text(
            'configfile: "config/config.yaml"\n'
            'include: "workflow/rules/common.smk"\n'
            'include: "workflow/rules/simulation.smk"\n'
            'include: "workflow/rules/studies.smk"\n'
        )
        (work / "sweep.yaml").write_text(yaml.safe_dump({"simulation": {"sweep": SWEEP_1000}}))
        cmd = [
            str(Path(sys.executable).parent / "snakemake"),
            "-c2",
            "results/sim/sweep.nc",
            "--configfile",
            "config/config.yaml",
            "sweep.yaml",
        ]
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=work, check=True, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        return wall, (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "results" / "benchmarks" / "tslip.json"))
    ap.add_argument("--sweep", action="store_true", help="also time the 1,000-gait sweep")
    ap.add_argument("--repeat", type=int, default=7, help="repetitions of the timed gait (best)")
    ap.add_argument(
        "--sweep-config",
        default=None,
        help="write the 1,000-gait sweep config (YAML) to this path and exit",
    )
    args = ap.parse_args()
    sim = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
    if args.sweep_config:
        Path(args.sweep_config).write_text(yaml.safe_dump({"simulation": {"sweep": SWEEP_1000}}))
        print(f"wrote {args.sweep_config}: {50 * 4 * 5} gaits")
        return

    load_before = os.getloadavg()[0]
    # JIT warm-up (loads numba's on-disk cache or compiles)
    t0 = time.perf_counter()
    base = solve_model_base_gait(ModelSettings.from_config(sim))
    _gait(sim, base, -0.1, "fast")
    warm = time.perf_counter() - t0

    engine_s = engine_cpu_s = float("inf")
    parts: dict[str, float] = {}
    for _ in range(args.repeat):  # best of several (the machine is shared)
        t0, c0 = time.perf_counter(), time.process_time()
        times: dict[str, float] = {}
        run, _ = _gait(sim, base, -0.1, "fast", times=times)
        engine_s = min(engine_s, time.perf_counter() - t0)
        engine_cpu_s = min(engine_cpu_s, time.process_time() - c0)
        for key, value in times.items():  # each part's best on its own
            parts[key] = min(parts.get(key, float("inf")), value)
    n_stance = sum(1 for s in run.steps if s.ok)
    rhs_samples = sum(s.n_rhs for s in run.steps) / n_stance
    run0, _ = _gait(sim, base, -0.1, "fast", n_samples=0)
    rhs_fast = sum(s.n_rhs for s in run0.steps) / sum(1 for s in run0.steps if s.ok)
    errors = takeoff_errors(run, sim)

    baseline_s = baseline_cpu_s = float("inf")
    for _ in range(2):
        t0, c0 = time.perf_counter(), time.process_time()
        run_ref, _ = _gait(sim, base, -0.1, "reference")
        baseline_s = min(baseline_s, time.perf_counter() - t0)
        baseline_cpu_s = min(baseline_cpu_s, time.process_time() - c0)
    rhs_ref = sum(s.n_rhs for s in run_ref.steps) / sum(1 for s in run_ref.steps if s.ok)
    dev = max(
        float(abs(a.next_apex - b.next_apex).max())
        for a, b in zip(run.steps, run_ref.steps, strict=True)
        if a.ok and b.ok
    )

    t0 = time.perf_counter()
    base2 = solve_model_base_gait(ModelSettings.from_config(copy.deepcopy(sim)))
    for dz in sim["stepdown"]["dz_m"]:
        _gait(sim, base2, float(dz), "fast")
    paper_set_s = time.perf_counter() - t0

    result = {
        "engine_s": round(engine_s, 4),
        "baseline_s": round(baseline_s, 4),
        "speedup": round(baseline_s / engine_s, 2),
        "engine_cpu_s": round(engine_cpu_s, 4),
        "engine_core_s": round(parts["core_s"], 4),
        "engine_core_cpu_s": round(parts["core_cpu_s"], 4),
        "engine_postprocess_s": round(parts["post_s"], 4),
        "engine_postprocess_cpu_s": round(parts["post_cpu_s"], 4),
        "speedup_cpu": round(baseline_cpu_s / engine_cpu_s, 2),
        "baseline_cpu_s": round(baseline_cpu_s, 4),
        "rhs_evals_per_stance": round(rhs_fast, 1),
        "rhs_evals_per_stance_with_samples": round(rhs_samples, 1),
        "rhs_evals_per_stance_baseline": round(rhs_ref, 1),
        **{k: float(f"{v:.3g}") for k, v in errors.items()},
        "paper_set_s": round(paper_set_s, 4),
        "jit_warmup_s": round(warm, 4),
        "max_apex_difference_fast_vs_reference": dev,
        "steps": len(run.steps),
        "status": run.status,
        "repeat": args.repeat,
        "load_average_1min_before": round(load_before, 2),
        "load_average_1min_after": round(os.getloadavg()[0], 2),
    }
    if args.sweep:
        wall, cpu = time_sweep()
        result["sweep_1000_gaits_c2_s"] = round(wall, 2)
        result["sweep_1000_gaits_cpu_s"] = round(cpu, 2)
        result["load_average_1min"] = round(os.getloadavg()[0], 2)
    print(json.dumps(result, indent=2))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
