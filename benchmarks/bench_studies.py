"""Studies at scale (issue 14, item 3): a sweep of N gaits of 100 steps with ``snakemake -c2``.

Runs ``snakemake -c2 results/sim/sweep.nc`` in a temporary copy of the workflow (only the
simulation and studies stages) for a grid of about ``--n`` gaits (4 VP radii x ``--n``/400 VP
gains x 100 drop heights) with chunks spanning drops and gains of ``--chunk-size`` points, and
writes ``results/benchmarks/studies.json``:

* ``n_gaits``, ``wall_s`` (start of Snakemake to the combined NetCDF), ``cpu_s_per_gait`` (CPU of
  Snakemake and every job, over the gaits), ``startup_fraction`` (CPU each sweep job spends
  before its first gait -- interpreter, imports, numba cache -- over the CPU of those jobs, from
  the jobs' logs), ``n_jobs``, ``chunk_size``, and the 1-minute load average before and after.

Targets: 100,000 gaits in <= 15 min wall with -c2; <= 15 ms CPU per gait at N = 10,000;
start-up < 10 % of a job. It is a benchmark, not a test.

At N = 100,000 the default chunks of 2,500 points make 40 equal jobs of about 30 s CPU each, so
the start-up of a job (about 1.5 s: interpreter, imports, numba cache) stays near 5 %, and with
about 12 ms CPU per gait the two cores need about 10 min. ``--plan`` prints the jobs and that
estimate (from the last ``studies.json``) without running anything.

Usage: ``.venv/bin/python benchmarks/bench_studies.py [--n 100000] [--chunk-size 2500] [--plan]``
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
STARTUP = re.compile(r"start-up: ([\d.]+) s CPU")
TOTAL = re.compile(r"chunk \w+: (\d+) points, ([\d.]+) s CPU in all")


def sweep_grid(n: int, chunk_size: int) -> dict:
    """About ``n`` grid points: 4 VP radii x n/400 gains x 100 drops (m)."""
    n_kvp = max(1, round(n / 400))
    return {
        "dz_m": [round(-0.004 * i, 3) for i in range(1, 101)],
        "r_vp_m": [0.2, 0.25, 0.3, 0.35],
        "theta_vp_offset_deg": [0.0],
        "speed_m_per_s": [5.0],
        "k_vp": [float(v) for v in np.round(np.linspace(0.05, 0.2, n_kvp), 6)],
        "chunk_size": chunk_size,
        "chunk_axes": ["dz_m", "k_vp"],
    }


def sweep_jobs(grid: dict) -> list[int]:
    """Points of each sweep job of ``grid`` merged over the default config's sweep section."""
    from vprun.studies.sweep import SweepSettings, chunk_points

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    sweep = SweepSettings.from_config({**config["simulation"]["sweep"], **grid})
    return [len(points) for points in chunk_points(sweep).values()]


def plan(n_gaits: int, grid: dict, last: Path) -> dict:
    """Jobs of a run and its wall time estimated from the last record (CPU per gait, start-up)."""
    jobs = sweep_jobs(grid)
    n_jobs, chunk_size = len(jobs), grid["chunk_size"]
    out = {
        "n_gaits": n_gaits,
        "gaits_in_jobs": sum(jobs),
        "chunk_size": chunk_size,
        "n_jobs": n_jobs,
        "largest_job": max(jobs),
        "smallest_job": min(jobs),
        "cores": 2,
    }
    if last.is_file():
        rec = json.loads(last.read_text())
        cpu = rec["cpu_s_per_gait"] * n_gaits
        out |= {
            "from_record": {k: rec[k] for k in ("n_gaits", "cpu_s_per_gait", "startup_fraction")},
            "cpu_s_estimate": round(cpu, 1),
            "wall_s_estimate_at_low_load": round(cpu / 2, 1),
            "wall_s_target": 900,
        }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000, help="about this many gaits")
    ap.add_argument("--chunk-size", type=int, default=2500, help="grid points per job")
    ap.add_argument("--out", default=str(ROOT / "results" / "benchmarks" / "studies.json"))
    ap.add_argument(
        "--plan", action="store_true", help="print the jobs and an estimate, run nothing"
    )
    args = ap.parse_args()
    grid = sweep_grid(args.n, args.chunk_size)
    n_gaits = len(grid["dz_m"]) * len(grid["r_vp_m"]) * len(grid["k_vp"])
    if args.plan:
        print(json.dumps(plan(n_gaits, grid, Path(args.out)), indent=2))
        return
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="vprun-studies-") as tmp:
        work = Path(tmp)
        shutil.copytree(
            ROOT / "workflow", work / "workflow", ignore=shutil.ignore_patterns("__pycache__")
        )
        shutil.copytree(ROOT / "config", work / "config")
        (work / "Snakefile").write_text(
            'configfile: "config/config.yaml"\n'
            'include: "workflow/rules/common.smk"\n'
            'include: "workflow/rules/simulation.smk"\n'
            'include: "workflow/rules/studies.smk"\n'
        )
        (work / "sweep.yaml").write_text(yaml.safe_dump({"simulation": {"sweep": grid}}))
        cmd = [
            str(Path(sys.executable).parent / "snakemake"),
            "-c2",
            "results/sim/sweep.nc",
            "--configfile",
            "config/config.yaml",
            "sweep.yaml",
        ]
        env = dict(
            os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"
        )
        env.pop("NUMBA_CACHE_DIR", None)  # the project's own cache dir, filled by the warm-up job
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode != 0:
            sys.exit(f"snakemake failed:\n{proc.stderr[-4000:]}")
        cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
        startup = total = 0.0
        n_jobs = points = 0
        for log in (work / "logs" / "sim").glob("sweep_chunk_*.log"):
            text = log.read_text()
            s, t = STARTUP.search(text), TOTAL.search(text)
            if s and t:
                startup += float(s.group(1))
                total += float(t.group(2))
                points += int(t.group(1))
                n_jobs += 1
    if points != n_gaits:
        sys.exit(f"the chunk logs account for {points} of {n_gaits} gaits")
    result = {
        "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
        "command": " ".join(["benchmarks/bench_studies.py", *sys.argv[1:]]),
        "n_gaits": n_gaits,
        "wall_s": round(wall, 2),
        "cpu_s": round(cpu, 2),
        "cpu_s_per_gait": round(cpu / n_gaits, 5),
        "startup_fraction": round(startup / total, 4),
        "n_jobs": n_jobs,
        "chunk_size": args.chunk_size,
        "steps_per_gait": 100,
        "cores": 2,
        "load_average_1min_before": round(load_before, 2),
        "load_average_1min_after": round(os.getloadavg()[0], 2),
        "targets": {
            "wall_s_at_100000": 900,
            "cpu_s_per_gait_at_10000": 0.015,
            "startup_fraction": 0.10,
        },
    }
    print(json.dumps(result, indent=2))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
