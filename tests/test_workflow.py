"""The workflow itself: lint-clean, a complete dry-run DAG, and a full reproducible build.

The full build runs once per session on the small synthetic config in a
temporary copy of the project (fixture ``small_build``); other tests read its
outputs.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import ROOT, copy_project, run_snakemake
from conftest import small_configs as _configs


@pytest.mark.workflow
def test_lint_is_clean(tmp_path):
    work = copy_project(tmp_path / "proj")
    proc = run_snakemake(work, "--lint", check=False, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Lints for rule" not in out and "Lints for snakefile" not in out, out


def test_every_rule_has_a_log_and_no_run_block():
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        text = smk.read_text()
        assert not re.search(r"^\s+run:\s*$", text, re.M), f"{smk.name} has a run: block"
        for rule in re.finditer(r"^(?:rule|checkpoint) (\w+):\n((?:[ \t]+.*\n|\n)+)", text, re.M):
            name, body = rule.group(1), rule.group(2)
            if name == "all":
                continue
            assert re.search(r"^\s+log:", body, re.M), f"rule {name} in {smk.name} has no log:"


def _dry_run_jobs(work: Path, *args: str) -> dict[str, int]:
    proc = run_snakemake(work, "-n", "-c2", *args, timeout=600)
    table = proc.stdout.split("Job stats:", 1)
    assert len(table) == 2, proc.stdout[-3000:]
    jobs = {}
    for line in table[1].splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit() and parts[0] not in ("job", "total"):
            jobs[parts[0]] = int(parts[1])
    return jobs


@pytest.mark.workflow
def test_dry_run_of_default_config_lists_the_whole_dag(tmp_path):
    work = copy_project(tmp_path / "proj")
    jobs = _dry_run_jobs(work)
    for rule in ("generate_synthetic", "trial_sheet", "provenance", "manifest", "all"):
        assert jobs.get(rule) == 1, jobs
    expected = {
        "base_gait",
        "simulate_stepdown",
        "combine_stepdown",
        "exp_table1",
        "exp_stats",
        "table2_and_stepdown_tables",
        "kvp_scan",
        "sweep_combine",
    }
    missing = sorted(expected - set(jobs))
    assert not missing, f"rules missing from the DAG: {missing}; got {sorted(jobs)}"
    # one preprocessing job for the subjects known at parse time (synthetic: its imports are paid
    # once, its workers share the subjects), one step-down job per drop
    assert jobs["simulate_stepdown"] == 4, jobs
    assert jobs.get("exp_preprocess") == 1, jobs


@pytest.mark.integration
def test_full_build_produces_manifest_and_provenance(small_build):
    results = small_build / "results"
    for rel in (
        "MANIFEST.sha256",
        "provenance.json",
        "config.yaml",
        "data/trial_sheet.csv",
        "data/dataset_manifest.csv",
        "dataset/ground_truth.csv",
    ):
        assert (results / rel).is_file(), rel
    if shutil.which("sha256sum"):
        check = subprocess.run(
            ["sha256sum", "-c", "--quiet", "results/MANIFEST.sha256"],
            cwd=small_build,
            capture_output=True,
            text=True,
        )
        assert check.returncode == 0, check.stdout + check.stderr
    listed = (results / "MANIFEST.sha256").read_text()
    assert "results/dataset/trials.csv" in listed
    assert "results/provenance.json" in listed


@pytest.mark.integration
def test_no_op_rerun_schedules_nothing(small_build):
    proc = run_snakemake(small_build, "-n", "-c2", *_configs())
    assert "Nothing to be done" in proc.stdout + proc.stderr


@pytest.mark.integration
def test_two_clean_builds_give_identical_manifests(small_build, tmp_path):
    work = copy_project(tmp_path / "proj2")
    run_snakemake(work, "-c2", *_configs(), timeout=1500)
    first = (small_build / "results" / "MANIFEST.sha256").read_text().splitlines()
    second = (work / "results" / "MANIFEST.sha256").read_text().splitlines()
    differing = sorted(set(first) ^ set(second))
    assert not differing, "files differ between clean builds:\n" + "\n".join(differing[:40])


@pytest.mark.integration
def test_report_shows_every_stage_with_captions(small_build, tmp_path):
    """``snakemake --report`` (``make report``) builds a self-contained HTML report."""
    report = tmp_path / "report.html"
    run_snakemake(small_build, "--report", str(report), *_configs(), timeout=600)
    html = report.read_text(errors="replace")
    assert len(html) > 100_000
    for needle in (
        "Experiment",
        "Simulation",
        "Experiment vs. model",
        "Provenance",
        "table1_vp_statistics.csv",
        "table2_gait_properties.csv",
        "provenance.json",
        "compare_grf.png",
    ):
        assert needle in html, needle
