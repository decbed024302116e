"""SLURM executor benchmark (issue 7, item 4): run on demand, not a test.

Needs the local SLURM cluster (``.ci/slurm-cluster.sh start``). In temporary copies of the project
it measures, for a 1,000-gait sweep (200 drop heights x 5 VP gains, one base gait):

* ``local_s``: ``results/sim/sweep.nc`` with ``snakemake -c2`` (default profile, the config's chunk size);
* ``slurm_same_chunks_s``: the same jobs through ``--workflow-profile workflow/profiles/slurm``;
* ``slurm_s``: through the SLURM profile with its own, larger chunk size (cluster-config.yaml);
* ``per_job_overhead_s``: extra wall time a job costs through SLURM, from the same-chunks pair,
  ``(slurm_same_chunks_s - local_s) * slots / jobs`` (``slots`` = jobs that run at once: 2 here);
* ``noop_job_overhead_s``: the same for jobs that do nothing (20 no-op jobs, local vs. SLURM).

Everything upstream of the sweep's chunk jobs (base gait, ...) is built first and not timed. The
figures, with the cluster's start-up time from ``.ci/slurm-cluster.sh``, go to
``results/benchmarks/slurm.json`` of this checkout.

Usage::

    .ci/slurm-cluster.sh start
    .venv/bin/python benchmarks/bench_slurm.py
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SWEEP = "results/sim/sweep.nc"
SLURM = ["--workflow-profile", "workflow/profiles/slurm"]
LOCAL = ["-c2", "--workflow-profile", "workflow/profiles/default"]
CLUSTER_CONFIG = "workflow/profiles/slurm/cluster-config.yaml"
SLOTS = 2
STARTUP = Path(os.environ.get("VPRUN_SLURM_DIR", "/tmp/vprun-slurm")) / "startup.json"
SUBMITTED = re.compile(r"^Job \d+ has been submitted with SLURM jobid \d+ ", re.MULTILINE)

NOOP_SNAKEFILE = """\
rule all:
    input: expand("noop/{i}.txt", i=range(20))

rule noop:
    output: "noop/{i}.txt"
    log: "logs/noop_{i}.log"
    shell: "touch {output} {log}"
"""


def sweep_config() -> dict:
    """1,000 grid points: 200 drop heights x 5 VP gains, one base gait (r_vp, theta_vp, speed).

    ``vprun.studies.sweep.chunk_points`` chunks each line of drops (fixed r_vp, theta_vp, speed,
    k_vp) on its own, so long lines of drops are what lets the chunk size set the number of jobs.
    """
    dz = np.round(np.linspace(-0.002, -0.400, 200), 3).tolist()
    return {
        "simulation": {
            "sweep": {
                "dz_m": dz,
                "r_vp_m": [0.30],
                "theta_vp_offset_deg": [0.0],
                "speed_m_per_s": [5.0],
                "k_vp": [0.1, 0.3, 0.5, 0.7, 1.0],
            }
        }
    }


def copy_project(dest: Path) -> Path:
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split("\0")
    for rel in filter(None, files):
        if (ROOT / rel).is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, dest / rel)
    return dest


def snakemake(work: Path, *args: str) -> tuple[float, str]:
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    t0 = time.perf_counter()
    proc = subprocess.run(
        [str(BIN / "snakemake"), *args],
        cwd=work,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-4000:]}")
    return elapsed, proc.stdout


def job_counts(work: Path, *args: str) -> dict[str, int]:
    """Rule -> number of jobs of a dry run (Snakemake's "Job stats" table)."""
    _, out = snakemake(work, "-n", *args)
    counts: dict[str, int] = {}
    table = out.split("Job stats:", 1)[1].splitlines()[3:]
    for line in table:
        parts = line.split()
        if len(parts) != 2 or parts[0] == "total":
            break
        counts[parts[0]] = int(parts[1])
    return counts


def chunk_rule(counts: dict[str, int]) -> str:
    """The sweep's chunk rule: the rule with the most jobs for the sweep target."""
    return max(counts, key=counts.get)


def prepare(work: Path, configs: list[str], rule: str) -> int:
    """Build everything upstream of the sweep chunks (untimed); return the number of chunk jobs."""
    jobs = job_counts(work, SWEEP, *LOCAL, *configs)[rule]
    snakemake(work, SWEEP, "--omit-from", rule, *LOCAL, *configs)
    return jobs


def overhead(slurm_s: float, local_s: float, jobs: int) -> float:
    return (slurm_s - local_s) * min(SLOTS, jobs) / jobs


def bench_sweep(tmp: Path, record: dict) -> None:
    runs = {}
    rule = None
    for name, with_cluster_config in (
        ("local", False),
        ("slurm_same_chunks", False),
        ("slurm", True),
    ):
        work = copy_project(tmp / name)
        (work / "bench.yaml").write_text(yaml.safe_dump(sweep_config()))
        configs = ["--configfile", "bench.yaml"]
        if with_cluster_config:
            configs = ["--configfile", CLUSTER_CONFIG, "bench.yaml"]
        if rule is None:
            # The chunk rule is the one with the most jobs at the config's (small) chunk size.
            rule = chunk_rule(job_counts(work, SWEEP, *LOCAL, *configs))
        jobs = prepare(work, configs, rule)
        profile = LOCAL if name == "local" else SLURM
        elapsed, out = snakemake(work, SWEEP, *profile, *configs)
        if name != "local":
            submitted = len(SUBMITTED.findall(out))
            if submitted < jobs:
                sys.exit(f"{name}: {submitted} sbatch submissions for {jobs} chunk jobs")
        runs[name] = (elapsed, jobs)
        record[f"{name}_s"] = round(elapsed, 2)
        record[f"{name}_chunk_jobs"] = jobs
    record["chunk_rule"] = rule
    record["per_job_overhead_s"] = round(
        overhead(runs["slurm_same_chunks"][0], runs["local"][0], runs["local"][1]), 2
    )


def bench_noop(tmp: Path, record: dict) -> None:
    times = {}
    for name, profile in (("local", LOCAL), ("slurm", SLURM)):
        work = tmp / f"noop_{name}"
        shutil.copytree(ROOT / "workflow/profiles", work / "workflow/profiles")
        for prof in (work / "workflow/profiles").glob("*/profile.yaml"):
            # The no-op Snakefile has no project config: drop the profile's config file.
            prof.write_text(re.sub(r"^configfile: .*$", "", prof.read_text(), flags=re.MULTILINE))
        (work / "Snakefile").write_text(NOOP_SNAKEFILE)
        times[name] = snakemake(work, *profile)[0]
        record[f"noop_20_jobs_{name}_s"] = round(times[name], 2)
    record["noop_job_overhead_s"] = round(overhead(times["slurm"], times["local"], 20), 2)


def sweep_available() -> bool:
    """Whether the workflow has the sweep target yet (a dry run of it succeeds)."""
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    with tempfile.TemporaryDirectory(prefix="vprun-bench-slurm-dry-") as tmp:
        work = copy_project(Path(tmp))
        proc = subprocess.run(
            [str(BIN / "snakemake"), "-n", *LOCAL, SWEEP],
            cwd=work,
            env=env,
            capture_output=True,
            text=True,
        )
    return proc.returncode == 0


def main() -> None:
    if shutil.which("sbatch") is None:
        sys.exit("sbatch not found: start the cluster with .ci/slurm-cluster.sh start")
    record: dict[str, object] = {"gaits": 1000, "slots": SLOTS, "cpu_count": os.cpu_count()}
    with tempfile.TemporaryDirectory(prefix="vprun-bench-slurm-") as tmp:
        if sweep_available():
            bench_sweep(Path(tmp), record)
        else:
            record["sweep"] = f"not measured: the workflow has no rule for {SWEEP} yet"
            print(record["sweep"], file=sys.stderr)
        bench_noop(Path(tmp), record)
    if STARTUP.exists():
        record["cluster_startup"] = json.loads(STARTUP.read_text())
    out = ROOT / "results" / "benchmarks" / "slurm.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(record, indent=2) + "\n")
    print(json.dumps(record, indent=2))


if __name__ == "__main__":
    main()
