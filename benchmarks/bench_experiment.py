"""Benchmark: the experimental half on the existing dataset with ``snakemake -c2`` (target <= 15 s wall).

Run from the project root after the dataset exists (e.g. after ``snakemake -c2 results/data/trial_sheet.csv``)::

    .venv/bin/python benchmarks/bench_experiment.py [--configfile extra.yaml] [--cores 2] [--workers 2]

It reruns every experiment rule (preprocessing per subject, per-stance analysis,
aggregation, statistics, Table 1 and the three figures) with ``--forcerun`` and
writes the wall time, the CPU time of Snakemake and all its jobs, the number of
jobs and the 1-minute load average before and after to
``results/benchmarks/experiment.json``, with where the time went: per job its rule, start and
end (s after the benchmark's start), wall and CPU (its own and its forked workers'), and the CPU
of the Snakemake process itself (``benchmarks/jobcpu/sitecustomize.py`` on ``PYTHONPATH``
records every Python process at exit). ``--workers N`` runs ``exp_preprocess`` and
``exp_virtual_point`` with N threads (``--set-threads``): their forked workers share the
subjects. The default config's synthetic dataset has 500 trials (10 subjects, ``synthetic.scale: paper``). It refuses to run
when anything other than experiment rules would be scheduled (the data would be
regenerated and timed too). On a shared machine the wall time grows with the
load; ``cpu_s / cores`` bounds it from below.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")
TARGETS = [
    "results/tables/table1_vp_statistics.csv",
    "results/exp/stats_vp_ttest_vs_zero.csv",
    "results/exp/trial_counts.csv",
    "results/figures/exp_grf_vectors.png",
    "results/figures/exp_vp_by_condition.png",
    "results/figures/exp_grf_mean.png",
]
EXP_RULES = [
    "exp_preprocess",
    "exp_virtual_point",
    "exp_stats",
    "exp_table1",
    "exp_fig_grf_vectors",
    "exp_fig_vp_by_condition",
    "exp_fig_grf_mean",
]


JOB_CPU_HOOK = Path(__file__).resolve().parent / "jobcpu"


def _snakemake(args, *, check=True, cpu_log: Path | None = None):
    env = dict(
        os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    )
    if cpu_log is not None:
        env["PYTHONPATH"] = os.pathsep.join(
            [str(JOB_CPU_HOOK), *filter(None, [os.environ.get("PYTHONPATH")])]
        )
        env["VPRUN_JOB_CPU_LOG"] = str(cpu_log)
    return subprocess.run(
        [SNAKEMAKE, *args], cwd=ROOT, env=env, capture_output=True, text=True, check=check
    )


def _where_the_time_went(cpu_log: Path, epoch0: float):
    """Per job (rule, start, end, wall, CPU with its workers) and the Snakemake process's own CPU."""
    records = (
        [json.loads(line) for line in cpu_log.read_text().splitlines() if line.strip()]
        if cpu_log.exists()
        else []
    )
    jobs, snakemake_cpu = [], None
    for rec in records:
        argv0 = Path(rec["argv"][0]).name if rec["argv"] else ""
        if rec.get("rule"):
            jobs.append(
                {
                    "rule": rec["rule"],
                    "start_s": round(rec["start"] - epoch0, 2),
                    "end_s": round(rec["end"] - epoch0, 2),
                    "wall_s": round(rec["end"] - rec["start"], 2),
                    "cpu_s": round(rec["cpu_s"] + rec.get("children_cpu_s", 0.0), 2),
                }
            )
        elif argv0 == "snakemake":
            # the Snakemake process (it waits for the jobs: its own CPU only); the longest-lived
            # one if it started others
            if snakemake_cpu is None or rec["end"] - rec["start"] > snakemake_cpu[0]:
                snakemake_cpu = (rec["end"] - rec["start"], round(rec["cpu_s"], 2))
    snakemake_cpu = None if snakemake_cpu is None else snakemake_cpu[1]
    return sorted(jobs, key=lambda j: j["start_s"]), snakemake_cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", nargs="*", default=[])
    ap.add_argument("--target-s", type=float, default=15.0)
    ap.add_argument(
        "--workers",
        type=int,
        default=None,
        help="threads of exp_preprocess and exp_virtual_point (--set-threads): their forked "
        "workers share the subjects; default: the rules' own threads",
    )
    args = ap.parse_args(argv)
    set_threads = (
        ["--set-threads", *(f"{r}={args.workers}" for r in ("exp_preprocess", "exp_virtual_point"))]
        if args.workers
        else []
    )
    cfg = ["--configfile", "config/config.yaml", *args.configfile] if args.configfile else []
    # Only modification times decide about the data stage (the experiment rules are forced anyway), so a
    # provenance trigger of an upstream rule cannot sneak its work into the timing.
    common = [
        *cfg,
        "--rerun-triggers",
        "mtime",
        "--forcerun",
        *EXP_RULES,
        "--cores",
        str(args.cores),
        *set_threads,
        "--",
        *TARGETS,
    ]
    dry = _snakemake(["-n", *common], check=False)
    scheduled = set(re.findall(r"^rule (\w+):", dry.stdout, re.M)) | set(
        re.findall(r"^\s*(\w+)\s+\d+\s*$", dry.stdout.split("Job stats:")[-1], re.M)
    )
    scheduled -= {"job", "total"}
    other = sorted(r for r in scheduled if r not in EXP_RULES)
    job_counts = {
        rule: int(n)
        for rule, n in re.findall(
            r"^\s*(\w+)\s+(\d+)\s*$", dry.stdout.split("Job stats:")[-1], re.M
        )
        if rule in EXP_RULES
    }
    if dry.returncode != 0 or other:
        print(
            f"refusing to benchmark: dry-run failed or would also run {other}; "
            "build the dataset first.\n" + dry.stdout[-2000:] + dry.stderr[-2000:],
            file=sys.stderr,
        )
        return 2
    load_before = os.getloadavg()[0]
    cpu_log = Path(tempfile.mkdtemp(prefix="vprun-bench-exp-")) / "cpu.jsonl"
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    epoch0 = time.time()
    t0 = time.perf_counter()
    run = _snakemake(common, check=False, cpu_log=cpu_log)
    wall = time.perf_counter() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    per_job, snakemake_cpu = _where_the_time_went(cpu_log, epoch0)
    cpu_log.unlink(missing_ok=True)
    cpu_log.parent.rmdir()
    # CPU seconds of snakemake and all its jobs: on a machine shared with other work the wall time
    # grows, this does not; cpu_s / cores bounds the wall time on an otherwise idle machine from below.
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    if run.returncode != 0:
        print(run.stdout[-3000:] + run.stderr[-3000:], file=sys.stderr)
        return 1
    sheet = pd.read_csv(ROOT / "results/data/trial_sheet.csv")
    record = {
        "benchmark": "experimental half (exp_* rules, forced rerun)",
        "cores": args.cores,
        "workers": args.workers,
        "wall_s": round(wall, 2),
        "cpu_s": round(cpu, 2),
        "load_average_1min_before": round(load_before, 2),
        "load_average_1min_after": round(os.getloadavg()[0], 2),
        "jobs": job_counts,
        "target_s": args.target_s,
        "within_target": wall <= args.target_s,
        "n_subjects": int(sheet["subject"].nunique()),
        "n_trials": int(len(sheet)),
        "cpu_ms_per_trial": round(1e3 * cpu / max(len(sheet), 1), 1),
        "snakemake_process_cpu_s": snakemake_cpu,
        "per_job": per_job,
        "python": platform.python_version(),
        "machine": platform.machine(),
        "cpu_count": os.cpu_count(),
    }
    out = ROOT / "results/benchmarks/experiment.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    sys.path.insert(0, str(ROOT / "src"))
    from vprun.outputs import write_json

    write_json(record, out)
    print(json.dumps({k: v for k, v in record.items() if k != "per_job"}, indent=2))
    for job in per_job:
        print(
            f"{job['rule']:<26} {job['start_s']:6.2f} -> {job['end_s']:6.2f} s  "
            f"wall {job['wall_s']:5.2f} s  cpu {job['cpu_s']:5.2f} s"
        )
    return 0 if record["within_target"] else 3


if __name__ == "__main__":
    sys.exit(main())
