"""Whole-pipeline budgets (issue 5, item 6; issue 14, item 4): run on demand, not a test.

Measures, in a temporary copy of the project with the default (paper-scale) config:

* a clean ``snakemake -c2`` build (issue 14 target ≤ 45 s on a 2-core machine at low load;
  issue 5: ≤ 300 s), with the CPU time of all its processes (a load-independent figure: with two
  cores, 45 s wall needs a CPU total of about 80 s or less),
* where the clean build's time goes: per rule, the jobs, their wall time (Snakemake's log) and
  the CPU time of their Python processes (``benchmarks/jobcpu/sitecustomize.py`` on
  ``PYTHONPATH`` records each process's CPU at exit), the Snakemake process itself, and the
  critical path (the longest chain of the rule graph, each rule weighted with its longest job),
* a no-op rerun, best of three (issue 14 target ≤ 2 s, also where the SLURM client tools are
  installed but no controller answers; the record says whether ``scontrol`` is installed and
  whether the SLURM executor plugin is),
* the rerun after changing ``simulation.controller.k_vp`` by +0.025 (target ≤ 60 s; the default
  is 0, so the former x 1.1 changed nothing),

The clean build is measured twice, in two copies, with numba's cache in two states:

* ``cold``: ``NUMBA_CACHE_DIR`` is a new, empty folder of the copy, so the build compiles every
  numba kernel (the warm-up job compiles the TSLIP kernels, the generator its integrator);
* ``env``: the environment's cache (``<venv>/numba-cache``, which ``make`` fills when it installs
  the environment; workflow/rules/common.smk uses it when it exists). The benchmark fills it first
  (untimed, as ``make numba-cache`` does) when it is missing, and says whether it did.

Their ``results/MANIFEST.sha256`` must be equal (issue 6: two clean builds of the default config
give identical manifests; the numba cache must not change a result). With ``--twice`` a third
clean build (cold cache again) is compared too. Writes the figures to
``results/benchmarks/pipeline.json`` of this checkout, with the 1-minute load average before and
after each measurement (the machine is shared). ``docs/benchmarks.md`` keeps the latest figures.

With ``--noop-only DIR`` it measures only the no-op run, in ``DIR`` (a checkout or copy of the
project whose default build has finished): ``snakemake -c2`` best of ``--repeat`` runs, wall and
CPU (the Snakemake process and its children), beside the same measurement of a one-rule
Snakefile whose output exists (Snakemake's own floor in this environment: interpreter, imports,
one-rule DAG), so that the record says what the project's parse time and DAG add on top. Writes
``results/benchmarks/noop.json`` unless ``--out`` is given.

Usage::

    .venv/bin/python benchmarks/bench_pipeline.py [--twice] [--out FILE]
    .venv/bin/python benchmarks/bench_pipeline.py --noop-only DIR [--repeat N] [--out FILE]
"""

from __future__ import annotations

import argparse
import collections
import datetime
import importlib.util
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

import yaml

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
ITEMS = ("Snakefile", "workflow", "config", "data", "src", "pyproject.toml")
JOB_CPU_HOOK = Path(__file__).resolve().parent / "jobcpu"
# Snakemake's log: "[Sun Dec 20 09:00:01 2026]" then "rule NAME:"/"localrule NAME:" ... "jobid: N",
# or "Finished jobid: N (Rule: NAME)"
_STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
_START = re.compile(r"^(?:local)?rule (\w+):$")
_JOBID = re.compile(r"^\s+jobid: (\d+)$")
_FINISHED = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)$")
# a job's Python process: Snakemake runs ".snakemake/scripts/tmpXXXX.<script>.py"
_SCRIPT = re.compile(r"tmp\w+\.(\w+)\.py$")


def _cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _load() -> float:
    return round(os.getloadavg()[0], 2)


#: The environment's numba cache (workflow/rules/common.smk uses it when the folder exists).
ENV_NUMBA_CACHE = Path(sys.prefix) / "numba-cache"


def _snakemake(
    work: Path, *args: str, cpu_log: Path | None = None, numba_cache: Path | None = None
) -> float:
    """Run ``snakemake -c2 ARGS`` in ``work``; numba's cache is ``numba_cache`` (None: common.smk's)."""
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("NUMBA_CACHE_DIR", None)
    if numba_cache is not None:
        env["NUMBA_CACHE_DIR"] = str(numba_cache)
    if cpu_log is not None:
        env["PYTHONPATH"] = os.pathsep.join(
            [str(JOB_CPU_HOOK), *filter(None, [os.environ.get("PYTHONPATH")])]
        )
        env["VPRUN_JOB_CPU_LOG"] = str(cpu_log)
    t0 = time.perf_counter()
    proc = subprocess.run(
        [str(BIN / "snakemake"), "-c2", *args], cwd=work, env=env, capture_output=True, text=True
    )
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"snakemake {' '.join(args)} failed:\n{proc.stderr[-4000:]}")
    return elapsed


def _copy(work: Path) -> None:
    work.mkdir()
    for item in ITEMS:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, work / item, ignore=shutil.ignore_patterns("__pycache__", "raw"))
        else:
            shutil.copy2(src, work / item)


#: what ``make numba-cache`` compiles: module of the compiled code -> module with compile_kernels()
NUMBA_KERNELS = {
    "vprun.tslip.kernels": "vprun.tslip.engine",
    "vprun.synthetic.dop853": "vprun.synthetic.dop853",
    "vprun.synthetic.dynamics": "vprun.synthetic.dop853",
}


def fill_env_numba_cache() -> bool:
    """Compile the numba kernels into the environment's cache, as ``make numba-cache`` does.

    Returns whether it had to (False: the cache was filled, e.g. by ``make``, after the kernels'
    sources last changed). Untimed.
    """
    stamp = ENV_NUMBA_CACHE / ".filled"
    newest = max(Path(importlib.util.find_spec(m).origin).stat().st_mtime for m in NUMBA_KERNELS)
    if stamp.is_file() and stamp.stat().st_mtime >= newest:
        return False
    ENV_NUMBA_CACHE.mkdir(parents=True, exist_ok=True)
    fill = "; ".join(
        f"from {m} import compile_kernels; compile_kernels()"
        for m in dict.fromkeys(NUMBA_KERNELS.values())
    )
    subprocess.run(
        [sys.executable, "-c", fill],
        env=dict(os.environ, NUMBA_CACHE_DIR=str(ENV_NUMBA_CACHE)),
        check=True,
    )
    stamp.touch()
    return True


def job_times(log_text: str) -> list[dict]:
    """Jobs of a Snakemake log: rule, start and end (s after the first job started)."""
    stamp, pending, started, jobs = None, None, {}, []
    for line in log_text.splitlines():
        if m := _STAMP.match(line):
            stamp = datetime.datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y").timestamp()
        elif m := _START.match(line):
            pending = (m.group(1), stamp)
        elif (m := _JOBID.match(line)) and pending is not None:
            started[int(m.group(1))] = pending
            pending = None
        elif m := _FINISHED.match(line):
            rule, t0 = started.pop(int(m.group(1)), (m.group(2), stamp))
            jobs.append({"rule": rule, "start": t0, "end": stamp})
    if not jobs:
        return []
    origin = min(j["start"] for j in jobs)
    return [
        {"rule": j["rule"], "start_s": j["start"] - origin, "end_s": j["end"] - origin}
        for j in jobs
    ]


def process_cpu(cpu_log: Path) -> dict[str, dict]:
    """CPU time of the build's Python processes, by job script (and the Snakemake process)."""
    out = collections.defaultdict(lambda: {"n": 0, "cpu_s": 0.0})
    if not cpu_log.is_file():
        return {}
    for line in cpu_log.read_text().splitlines():
        rec = json.loads(line)
        argv = " ".join(rec["argv"])
        m = _SCRIPT.search(argv)
        name = m.group(1) if m else "snakemake" if "snakemake" in argv else "other"
        out[name]["n"] += 1
        out[name]["cpu_s"] += rec["cpu_s"]
    return {
        k: {"n": v["n"], "cpu_s": round(v["cpu_s"], 2)}
        for k, v in sorted(out.items(), key=lambda kv: -kv[1]["cpu_s"])
    }


def critical_path(rulegraph_dot: str, jobs: list[dict]) -> dict:
    """Longest chain of the rule graph, each rule weighted with its longest job's wall time (s)."""
    labels = dict(re.findall(r'^\s*(\d+)\[label = "(\w+)"', rulegraph_dot, re.M))
    edges = re.findall(r"^\s*(\d+) -> (\d+)", rulegraph_dot, re.M)
    wall = collections.defaultdict(float)
    for j in jobs:
        wall[j["rule"]] = max(wall[j["rule"]], j["end_s"] - j["start_s"])
    preds = collections.defaultdict(list)
    for a, b in edges:  # Snakemake draws input -> consumer
        preds[labels.get(b, b)].append(labels.get(a, a))
    best: dict[str, tuple[float, list[str]]] = {}

    def longest(rule: str) -> tuple[float, list[str]]:
        if rule not in best:
            chains = [longest(p) for p in preds[rule]]
            length, chain = max(chains, default=(0.0, []))
            best[rule] = (length + wall[rule], [*chain, rule])
        return best[rule]

    length, chain = max((longest(r) for r in set(labels.values())), default=(0.0, []))
    return {"wall_s": round(length, 1), "rules": chain, "rule_wall_s": [wall[r] for r in chain]}


def clean_build_breakdown(work: Path, cpu_log: Path) -> dict:
    """Per rule (jobs, summed job wall), per job script (CPU), the critical path of a finished build."""
    logs = sorted((work / ".snakemake" / "log").glob("*.snakemake.log"))
    jobs = job_times(logs[0].read_text()) if logs else []
    per_rule = collections.defaultdict(lambda: {"n_jobs": 0, "wall_s": 0.0})
    for j in jobs:
        per_rule[j["rule"]]["n_jobs"] += 1
        per_rule[j["rule"]]["wall_s"] += j["end_s"] - j["start_s"]
    dot = subprocess.run(
        [str(BIN / "snakemake"), "-c2", "--rulegraph", "-F"],
        cwd=work,
        capture_output=True,
        text=True,
        env=dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"),
    ).stdout
    return {
        "n_jobs": len(jobs),
        "rules": dict(sorted(per_rule.items(), key=lambda kv: -kv[1]["wall_s"])),
        "cpu_by_script": process_cpu(cpu_log),
        "critical_path": critical_path(dot, jobs),
        "jobs": jobs,
    }


def _slurm_record() -> dict:
    return {
        "scontrol_installed": shutil.which("scontrol") is not None,
        "slurm_executor_plugin_installed": importlib.util.find_spec(
            "snakemake_executor_plugin_slurm"
        )
        is not None,
    }


def _noops(
    work: Path, repeat: int, numba_cache: Path | None = None
) -> tuple[list[float], list[float]]:
    """``repeat`` no-op runs of ``snakemake -c2`` in ``work``: wall and CPU (s) of each."""
    walls, cpus = [], []
    for _ in range(repeat):
        c0 = _cpu_children()
        walls.append(_snakemake(work, numba_cache=numba_cache))
        cpus.append(_cpu_children() - c0)
    return walls, cpus


#: A one-rule workflow whose output exists: Snakemake's own no-op floor in this environment. Its
#: one param makes Snakemake check the params rerun trigger, for which it imports pandas when pandas
#: is installed (``Persistence._serialize_param``), as it does for the project's rules.
FLOOR_SNAKEFILE = """\
rule all:
    input:
        "done.txt"


rule done:
    output:
        "done.txt"
    params:
        n=1
    shell:
        "touch {output}"
"""


def noop_only(work: Path, repeat: int, out: Path) -> None:
    """No-op runs in the built tree ``work`` beside Snakemake's floor; the record goes to ``out``."""
    if not (work / "results" / "MANIFEST.sha256").is_file():
        sys.exit(f"{work} has no results/MANIFEST.sha256: build it first (snakemake -c2)")
    dry = subprocess.run(
        [str(BIN / "snakemake"), "-c2", "-n", "--quiet", "rules"],
        cwd=work,
        capture_output=True,
        text=True,
        env=dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"),
    )
    if "Nothing to be done" not in dry.stdout + dry.stderr:
        sys.exit(f"{work} is not up to date (snakemake -n has jobs to run):\n{dry.stdout[-2000:]}")
    loads = {"before_floor": _load()}
    with tempfile.TemporaryDirectory(prefix="vprun-bench-floor-") as tmp:
        floor_dir = Path(tmp)
        (floor_dir / "Snakefile").write_text(FLOOR_SNAKEFILE)
        _snakemake(floor_dir)  # builds done.txt; the runs below are no-ops
        floor, floor_cpu = _noops(floor_dir, repeat)
    loads["before_noop"] = _load()
    noops, noop_cpu = _noops(work, repeat)
    loads["after_noop"] = _load()
    best = min(range(repeat), key=lambda i: noop_cpu[i])
    best_floor = min(range(repeat), key=lambda i: floor_cpu[i])
    record = {
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M"),
        "workdir": str(work),
        "noop_rerun_s": round(min(noops), 2),
        "noop_reruns_s": [round(v, 2) for v in noops],
        "noop_reruns_cpu_s": [round(v, 2) for v in noop_cpu],
        "noop_rerun_target_s": 2,
        "floor_noop_s": round(min(floor), 2),
        "floor_noops_s": [round(v, 2) for v in floor],
        "floor_noops_cpu_s": [round(v, 2) for v in floor_cpu],
        # the project's part of a no-op: its CPU beyond the one-rule workflow's (best of each)
        "project_over_floor_cpu_s": round(noop_cpu[best] - floor_cpu[best_floor], 2),
        **_slurm_record(),
        "load_average_1min": loads,
        "cores": 2,
        "cpu_count": os.cpu_count(),
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(record, indent=2) + "\n")
    print(json.dumps(record, indent=2))


def clean_build(work: Path, tmp: Path, label: str, numba_cache: Path | None) -> dict:
    """One clean ``snakemake -c2`` in a new copy ``work``: wall, CPU of all processes, breakdown."""
    _copy(work)
    cpu_log = tmp / f"job_cpu_{label}.jsonl"
    load_before = _load()
    cpu0 = _cpu_children()
    wall = _snakemake(work, cpu_log=cpu_log, numba_cache=numba_cache)
    cpu = _cpu_children() - cpu0
    return {
        "wall_s": round(wall, 2),
        "cpu_s": round(cpu, 2),
        "load_average_1min": {"before": load_before, "after": _load()},
        "numba_cache": "a new, empty folder (everything compiles)"
        if numba_cache is not None
        else f"the environment's, {ENV_NUMBA_CACHE}",
        **clean_build_breakdown(work, cpu_log),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--twice", action="store_true", help="a third clean build (cold cache), manifest compared"
    )
    ap.add_argument(
        "--out", help="the record (default results/benchmarks/pipeline.json or noop.json)"
    )
    ap.add_argument("--save-manifest", help="copy the cold-cache build's MANIFEST.sha256 here")
    ap.add_argument(
        "--noop-only", metavar="DIR", help="only the no-op runs, in this built project tree"
    )
    ap.add_argument("--repeat", type=int, default=3, help="no-op runs (best of them is reported)")
    args = ap.parse_args()
    bench_dir = ROOT / "results" / "benchmarks"
    if args.noop_only:
        noop_only(
            Path(args.noop_only).resolve(), args.repeat, Path(args.out or bench_dir / "noop.json")
        )
        return
    args.out = args.out or str(bench_dir / "pipeline.json")
    loads = {}
    with tempfile.TemporaryDirectory(prefix="vprun-bench-") as tmp_name:
        tmp = Path(tmp_name)
        cold_dir, env_dir = tmp / "cold", tmp / "env"
        cold = clean_build(cold_dir, tmp, "cold", numba_cache=cold_dir / ".numba-cache-cold")
        filled_now = fill_env_numba_cache()
        env = clean_build(env_dir, tmp, "env", numba_cache=None)
        manifests = {
            "cold": (cold_dir / "results" / "MANIFEST.sha256").read_text(),
            "env": (env_dir / "results" / "MANIFEST.sha256").read_text(),
        }
        shutil.rmtree(env_dir)
        if args.save_manifest:
            shutil.copy2(cold_dir / "results" / "MANIFEST.sha256", args.save_manifest)
        if args.twice:
            other = tmp / "cold2"
            _copy(other)
            _snakemake(other, numba_cache=other / ".numba-cache-cold")
            manifests["cold2"] = (other / "results" / "MANIFEST.sha256").read_text()
            shutil.rmtree(other)
        first = manifests["cold"]
        identical = all(text == first for text in manifests.values())
        if not identical:
            for name, text in manifests.items():
                diff = sorted(set(first.splitlines()) ^ set(text.splitlines()))
                if diff:
                    print(
                        f"manifests cold/{name} differ:\n" + "\n".join(diff[:40]), file=sys.stderr
                    )
        work = cold_dir  # the reruns: in the cold build's copy, its cache now filled
        loads["before_noop"] = _load()
        noops, noop_cpu = _noops(work, args.repeat, numba_cache=work / ".numba-cache-cold")
        loads["after_noop"] = _load()
        cfg = yaml.safe_load((work / "config" / "config.yaml").read_text())
        k_vp = cfg["simulation"]["controller"]["k_vp"]
        (work / "kvp.yaml").write_text(
            yaml.safe_dump({"simulation": {"controller": {"k_vp": k_vp + 0.025}}})
        )
        loads["before_k_vp"] = _load()
        c0 = _cpu_children()
        rerun = _snakemake(
            work,
            "--configfile",
            "config/config.yaml",
            "kvp.yaml",
            numba_cache=work / ".numba-cache-cold",
        )
        rerun_cpu = _cpu_children() - c0
        loads["after_k_vp"] = _load()
    loads = {
        "before_clean": cold["load_average_1min"]["before"],
        "after_clean": cold["load_average_1min"]["after"],
        "before_clean_env_cache": env["load_average_1min"]["before"],
        "after_clean_env_cache": env["load_average_1min"]["after"],
        **loads,
    }
    record = {
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M"),
        # cold numba cache: every kernel compiles in the build
        "clean_build_s": cold["wall_s"],
        "clean_build_target_s": 45,
        "clean_build_cpu_s": cold["cpu_s"],
        "clean_build_cpu_target_s": 80,
        # the environment's numba cache (filled by make): the kernels load
        "clean_build_env_cache_s": env["wall_s"],
        "clean_build_env_cache_cpu_s": env["cpu_s"],
        "env_numba_cache": str(ENV_NUMBA_CACHE),
        "env_numba_cache_filled_by_benchmark": filled_now,
        "noop_rerun_s": round(min(noops), 2),
        "noop_reruns_s": [round(v, 2) for v in noops],
        "noop_reruns_cpu_s": [round(v, 2) for v in noop_cpu],
        "noop_rerun_target_s": 2,
        **_slurm_record(),
        "load_average_1min": loads,
        "k_vp_rerun_s": round(rerun, 2),
        "k_vp_rerun_cpu_s": round(rerun_cpu, 2),
        "k_vp_rerun_target_s": 60,
        "clean_builds_compared": list(manifests),
        "two_clean_builds_identical_manifests": identical,
        "cores": 2,
        "cpu_count": os.cpu_count(),
        "clean_build": cold,
        "clean_build_env_cache": env,
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(record, indent=2) + "\n")
    summary = {
        k: v for k, v in record.items() if not k.startswith("clean_build") or k.endswith("_s")
    }
    for key in ("clean_build", "clean_build_env_cache"):
        summary[key] = {
            "cpu_by_script": record[key]["cpu_by_script"],
            "critical_path": record[key]["critical_path"],
        }
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
