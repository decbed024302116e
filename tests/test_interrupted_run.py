"""Issue 6, item 5: a killed run leaves nothing that looks complete and is not.

``snakemake -c2`` is killed (SIGKILL to its whole process group) in the middle
of the small build; then the lock is released, the run is repeated, and its
manifest must equal that of an uninterrupted clean build.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time

import pytest
from conftest import SNAKEMAKE, copy_project, run_snakemake, subprocess_env
from conftest import small_configs as _configs

PROFILE = ["--workflow-profile", "workflow/profiles/default"]


def _checksums(work):
    manifest = work / "results" / "MANIFEST.sha256"
    return dict(reversed(line.split("  ", 1)) for line in manifest.read_text().splitlines())


@pytest.mark.integration
def test_killed_run_then_rerun_equals_clean_build(small_build, tmp_path):
    work = copy_project(tmp_path / "proj")
    proc = subprocess.Popen(
        [SNAKEMAKE, "-c2", *PROFILE, *_configs()],
        cwd=work,
        env=subprocess_env(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    # Kill once the first analysis jobs run: the dataset exists, the manifest does not.
    deadline = time.monotonic() + 600
    while time.monotonic() < deadline:
        if (work / "results" / "data" / "trial_sheet.csv").exists() or proc.poll() is not None:
            break
        time.sleep(0.2)
    time.sleep(2.0)
    assert proc.poll() is None, "the build finished before it could be interrupted"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert not (work / "results" / "MANIFEST.sha256").exists()

    clean = _checksums(small_build)
    # Files of the killed jobs must not pass for complete: either they are
    # byte-identical to the clean build, or Snakemake reruns their job.
    dry = run_snakemake(work, "-n", "-c2", *PROFILE, *_configs(), "--unlock")
    dry = run_snakemake(work, "-n", "-c2", *PROFILE, *_configs())
    from vprun.provenance import file_sha256

    suspicious = []
    for path in sorted((work / "results").rglob("*")):
        if not path.is_file():
            continue
        rel = path.relative_to(work).as_posix()
        assert not path.name.endswith(".part") or path.name.startswith("."), rel
        if rel in clean and file_sha256(path) != clean[rel] and rel not in dry.stdout:
            suspicious.append(rel)
    assert not suspicious, f"changed files that Snakemake would not redo: {suspicious}"

    run_snakemake(work, "-c2", *PROFILE, *_configs(), timeout=1500)
    assert _checksums(work) == clean
