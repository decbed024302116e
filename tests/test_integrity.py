"""Integrity of the results (issue 13): production hashes, a manifest of exactly the DAG's outputs,
stale files of another configuration, dataset-relative paths, ``-s`` from another directory and the
end-of-run warning when every step-down falls.

The workflow tests work on copies of the session's small build (``small_build``), so they never
change it for other tests; only the steps each test needs are rerun.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from conftest import copy_project, run_snakemake, small_configs, write_config

from vprun.outputs import production_record_path, write_csv, write_json, write_text
from vprun.provenance import (
    IntegrityError,
    clean_stale,
    stale_files,
    write_manifest,
)

TABLE = "results/tables/table1_vp_statistics.md"
needs_sha256sum = pytest.mark.skipif(
    shutil.which("sha256sum") is None, reason="coreutils sha256sum not installed"
)


def _copy_build(small_build: Path, dest: Path) -> Path:
    """A copy of a finished build (results, logs and Snakemake's metadata, modification times kept)."""
    shutil.copytree(small_build, dest, symlinks=True)
    return dest


def _sha256sum_check(work: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        ["sha256sum", "-c", "--quiet", "results/MANIFEST.sha256"],
        cwd=work,
        capture_output=True,
        text=True,
    )


def _vprun(work: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "vprun", *args],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=300,
    )


def _manifest_names(work: Path) -> list[str]:
    return [
        line.split("  ", 1)[1]
        for line in (work / "results/MANIFEST.sha256").read_text().splitlines()
    ]


# --- unit level: the writer's records and the manifest's refusal ---------------------------------


def test_every_writer_records_the_production_hash(tmp_path):
    results = tmp_path / "results"
    write_text("a\n", results / "tables" / "a.md")
    write_csv(pd.DataFrame({"x": [1.5]}), results / "exp" / "b.csv")
    write_json({"k": 1}, results / "c.json")
    write_text("outside\n", tmp_path / "elsewhere.txt")
    for rel in ("tables/a.md", "exp/b.csv", "c.json"):
        record = production_record_path(results / rel)
        assert record == results / ".production" / f"{rel}.sha256"
        proc = subprocess.run(
            ["sha256sum", "-c", str(record)], cwd=tmp_path, capture_output=True, text=True
        )
        assert proc.returncode == 0, proc.stdout + proc.stderr
    assert production_record_path(tmp_path / "elsewhere.txt") is None
    # a job's temporary build folder (the figshare adapter's results/.dataset.*/build/) is no output
    write_csv(pd.DataFrame({"x": [1]}), results / ".dataset.abc123" / "build" / "trials.csv")
    assert production_record_path(results / ".dataset.abc123" / "build" / "trials.csv") is None
    records = sorted(
        p.relative_to(results / ".production").as_posix()
        for p in (results / ".production").rglob("*")
        if p.is_file()
    )
    assert records == ["c.json.sha256", "exp/b.csv.sha256", "tables/a.md.sha256"]


def test_the_manifest_refuses_an_edited_file_and_names_it(tmp_path):
    results = tmp_path / "results"
    write_text("| a | 1.00 |\n", results / "tables" / "t.md")
    write_text("kept\n", results / "tables" / "u.md")
    (results / "tables" / "t.md").write_text("| a | 9.99 |\n")  # a hand edit
    (results / "hand_made.txt").write_text("not from a job\n")
    with pytest.raises(IntegrityError) as info:
        write_manifest(results, results / "MANIFEST.sha256")
    message = str(info.value)
    assert "refusing to certify 2 file(s)" in message
    assert "t.md': changed after its job wrote it" in message
    assert "hand_made.txt': no production hash recorded" in message
    assert "u.md" not in message
    assert not (results / "MANIFEST.sha256").exists()
    # listing only given files: outside files (a local dataset) are left out
    n = write_manifest(
        results, results / "MANIFEST.sha256", files=[results / "tables" / "u.md", tmp_path / "x"]
    )
    assert n == 1 and (results / "MANIFEST.sha256").read_text().endswith("  results/tables/u.md\n")


def test_the_records_name_no_dataset_location(tmp_path):
    """config.yaml and provenance.json identify a local dataset by its data manifest, not its path."""
    import json

    import yaml

    from vprun.provenance import LOCAL_PATH_RECORD, config_hash, provenance_record, recorded_config

    manifest = tmp_path / "dataset_manifest.csv"
    manifest.write_text("file,sha256\nS01/a.c3d," + "0" * 64 + "\n")
    records = []
    for where in ("/mnt/labA/dataset", "/srv/elsewhere/copyB"):
        config = {
            "data": {"source": "local", "local_path": where},
            "analysis": {"r2_instants": 100},
        }
        rec = provenance_record(config, data_manifest=manifest, repo=str(tmp_path))
        text = json.dumps(rec) + yaml.safe_dump(recorded_config(config))
        assert where not in text and "labA" not in text and "copyB" not in text
        assert rec["config"]["data"] == {"source": "local", "local_path": LOCAL_PATH_RECORD}
        assert rec["config"]["analysis"] == {"r2_instants": 100}
        assert config["data"]["local_path"] == where  # the caller's config is not changed
        # verify recomputes the hash from config.yaml: both record the same configuration
        assert rec["config_sha256"] == config_hash(recorded_config(config))
        records.append(rec)
    assert records[0] == records[1]
    synthetic = {"data": {"source": "synthetic", "local_path": None}}
    assert recorded_config(synthetic) == synthetic


@pytest.mark.integration
def test_verify_names_every_file_that_does_not_match(small_build, tmp_path):
    work = _copy_build(small_build, tmp_path / "work")
    ok = _vprun(work, "verify")
    assert ok.returncode == 0, ok.stderr
    assert (
        "files match the manifest, their production hashes and the provenance record" in ok.stdout
    )
    with open(work / TABLE, "a") as fh:
        fh.write("| fake | 1 |\n")
    nc = work / "results/exp/preprocessed/S02.nc"
    nc.write_bytes(nc.read_bytes()[:-10] + b"0123456789")
    c3d = work / "results/dataset/S01/S01_V0_01.c3d"
    c3d.write_bytes(c3d.read_bytes() + b"\0")  # production record and dataset manifest both differ
    config = work / "results/config.yaml"
    config.write_text(config.read_text().replace("alpha: 0.05", "alpha: 0.5"))
    proc = _vprun(work, "verify", "results")
    assert proc.returncode == 1
    for name in (
        TABLE,
        "results/exp/preprocessed/S02.nc",
        "results/dataset/S01/S01_V0_01.c3d",
        "results/config.yaml",
    ):
        assert name in proc.stderr, (name, proc.stderr)
    assert "dataset file differs from the data manifest" in proc.stderr
    assert "its configuration's hash differs from provenance.json" in proc.stderr
    assert "vprun verify: " in proc.stderr and "file(s) do not match" in proc.stderr


# --- the workflow -------------------------------------------------------------------------------


@pytest.mark.integration
@needs_sha256sum
def test_an_edited_result_is_never_certified(small_build, tmp_path):
    """Edit Table 1 by hand and rerun: the run fails naming the file; after rm, it is rebuilt."""
    work = _copy_build(small_build, tmp_path / "work")
    table = work / TABLE
    original = table.read_text()
    table.write_text(original.replace("|", "| 99.99 |", 1))
    proc = run_snakemake(work, "-c2", *small_configs(), check=False)
    assert proc.returncode != 0
    log = (work / "logs/manifest.log").read_text()
    assert "refusing to certify 1 file(s)" in log
    assert f"'{TABLE}': changed after its job wrote it" in log
    manifest = work / "results/MANIFEST.sha256"
    assert not manifest.exists() or _sha256sum_check(work).returncode != 0
    verify = _vprun(work, "verify")
    assert verify.returncode == 1 and TABLE in verify.stderr

    table.unlink()
    run_snakemake(work, "-c2", *small_configs())
    assert table.read_text() == original
    check = _sha256sum_check(work)
    assert check.returncode == 0, check.stdout + check.stderr
    assert _vprun(work, "verify").returncode == 0


@pytest.mark.integration
def test_the_manifest_lists_exactly_what_the_dag_builds(small_build):
    """Every output of every job of `rule all` under results/, and nothing else."""
    proc = run_snakemake(small_build, "--summary", *small_configs(), timeout=600)
    outputs = set()
    for line in proc.stdout.splitlines()[1:]:
        name = line.split("\t", 1)[0]
        if name.startswith("results/") and name != "results/MANIFEST.sha256":
            outputs.add(name)
    listed = _manifest_names(small_build)
    assert len(listed) == len(set(listed))
    assert set(listed) == outputs, (sorted(set(listed) - outputs), sorted(outputs - set(listed)))
    for name in (
        "results/exp/preprocessed/S02.nc",
        "results/exp/stances/S02.csv",
        "results/exp/excluded/S02.csv",
        "results/sim/stepdown/dz_-0.40.nc",
        "results/dataset/S01/S01_V0_01.c3d",
    ):
        assert name in listed
    assert any(n.startswith("results/sim/sweep/chunk_") for n in listed)


@pytest.mark.integration
@needs_sha256sum
def test_missing_intermediates_are_rebuilt(small_build, tmp_path):
    work = _copy_build(small_build, tmp_path / "work")
    chunk = next((work / "results/sim/sweep").glob("chunk_*.nc"))
    removed = [
        work / "results/exp/preprocessed/S02.nc",
        work / "results/exp/stances/S03.csv",
        chunk,
    ]
    for path in removed:
        path.unlink()
    dry = run_snakemake(work, "-n", "-c2", *small_configs())
    assert "Nothing to be done" not in dry.stdout
    for rule in ("exp_preprocess", "exp_virtual_point", "sweep_chunk", "manifest"):
        assert f"rule {rule}:" in dry.stdout or f"localrule {rule}:" in dry.stdout, rule
    run_snakemake(work, "-c2", *small_configs())
    assert all(p.is_file() for p in removed)
    check = _sha256sum_check(work)
    assert check.returncode == 0, check.stdout + check.stderr
    # byte-identical to the first build
    assert (work / "results/MANIFEST.sha256").read_text() == (
        small_build / "results/MANIFEST.sha256"
    ).read_text()


def _local_dataset(small_build: Path, dest: Path) -> Path:
    """The small synthetic dataset as a lab folder: subject S01 renamed "NA", S02's folder a symlink to a
    hidden folder, one S03 trial inside a hidden folder; no ground truth."""
    src = small_build / "results/dataset"
    dest.mkdir(parents=True)
    for name in ("subjects.csv", "trials.csv"):
        shutil.copy(src / name, dest / name)
    for sub in ("S01", "S03"):
        shutil.copytree(src / sub, dest / sub)
    (dest / ".store").mkdir()
    shutil.copytree(src / "S02", dest / ".store" / "S02")
    (dest / "S02").symlink_to(Path(".store") / "S02", target_is_directory=True)
    (dest / ".hidden").mkdir()
    trials = pd.read_csv(dest / "trials.csv", dtype=str, keep_default_na=False)
    moved = trials.index[trials["subject"] == "S03"][0]
    old = trials.loc[moved, "file"]
    (dest / old).rename(dest / ".hidden" / Path(old).name)
    trials.loc[moved, "file"] = f".hidden/{Path(old).name}"
    subjects = pd.read_csv(dest / "subjects.csv", dtype=str, keep_default_na=False)
    subjects.loc[subjects["subject"] == "S01", "subject"] = "NA"
    trials.loc[trials["subject"] == "S01", "subject"] = "NA"
    subjects.to_csv(dest / "subjects.csv", index=False)
    trials.to_csv(dest / "trials.csv", index=False)
    return dest


@pytest.fixture(scope="module")
def local_build(small_build, tmp_path_factory):
    """The small build, then data.source switched to a local folder in the same project."""
    base = tmp_path_factory.mktemp("local")
    work = _copy_build(small_build, base / "work")
    lab = _local_dataset(small_build, base / "lab" / "dataset")
    cfg = write_config(work / "local.yaml", {"data": {"source": "local", "local_path": str(lab)}})
    run_snakemake(work, "-c2", *small_configs(str(cfg)), timeout=1500)
    return work, lab, cfg


@pytest.mark.integration
@needs_sha256sum
def test_switching_to_a_local_source_leaves_no_stale_file_in_the_manifest(local_build):
    work, lab, _ = local_build
    listed = _manifest_names(work)
    assert not [n for n in listed if n.startswith("results/dataset/")], (
        "synthetic files still listed"
    )
    assert (work / "results/dataset/ground_truth.csv").is_file()  # still on disk, not certified
    check = _sha256sum_check(work)
    assert check.returncode == 0, check.stdout + check.stderr
    # the local data were analysed: subject "NA" is an id, the symlinked and hidden trials count
    vp = pd.read_csv(
        work / "results/exp/vp_per_subject.csv", dtype={"subject": str}, keep_default_na=False
    )
    assert sorted(set(vp["subject"])) == ["NA", "S02", "S03"]
    man = pd.read_csv(work / "results/data/dataset_manifest.csv")
    hidden = [f for f in man["file"] if f.startswith(".hidden/")]
    assert len(hidden) == 1 and any(f.startswith("S02/") for f in man["file"])
    assert not any(
        f.startswith(".store/") for f in man["file"]
    )  # reached through S02/, listed once
    # no file under results/ (config record, provenance, CSV, NetCDF attributes, production
    # records) names the folder the data live in, or any other absolute path of this build
    for path in (work / "results").rglob("*"):
        if path.is_file():
            data = path.read_bytes()
            assert str(lab).encode() not in data, path
            assert str(work.parent).encode() not in data, path


@pytest.mark.integration
@needs_sha256sum
def test_clean_stale_lists_and_removes_files_of_another_configuration(local_build, tmp_path):
    work = _copy_build(local_build[0], tmp_path / "work")
    stale = {p.relative_to(work).as_posix() for p in stale_files(work / "results")}
    assert (
        "results/dataset/ground_truth.csv" in stale and "results/dataset/S01/S01_V0_01.c3d" in stale
    )
    assert not stale & set(_manifest_names(work))
    listed = _vprun(work, "clean-stale", "--dry-run")
    assert (
        listed.returncode == 0 and "would remove results/dataset/ground_truth.csv" in listed.stdout
    )
    assert (work / "results/dataset/ground_truth.csv").is_file()
    done = _vprun(work, "clean-stale", "results")
    assert done.returncode == 0 and f"removed {len(stale)} file(s)" in done.stdout
    assert not (work / "results/dataset").exists()
    assert not (work / "results/.production/dataset").exists()
    assert stale_files(work / "results") == []
    assert _sha256sum_check(work).returncode == 0
    verify = _vprun(work, "verify")
    assert verify.returncode == 0, verify.stderr
    assert "the dataset's own files were not checked: data.source is local" in verify.stdout
    with_data = _vprun(work, "verify", "--dataset", str(local_build[1]))
    assert with_data.returncode == 0, with_data.stderr
    assert "not checked" not in with_data.stdout
    assert clean_stale(work / "results") == []


@pytest.mark.integration
def test_two_copies_of_one_dataset_at_different_paths_give_identical_manifests(
    local_build, tmp_path
):
    work_a, lab_a, _ = local_build
    work = _copy_build(work_a, tmp_path / "work")
    lab_b = tmp_path / "another" / "place" / "copy"
    shutil.copytree(lab_a, lab_b, symlinks=True)
    cfg = write_config(
        work / "local_b.yaml", {"data": {"source": "local", "local_path": str(lab_b)}}
    )
    run_snakemake(work, "-c2", *small_configs(str(cfg)), timeout=1500)
    a = dict(
        line.split("  ", 1)[::-1]
        for line in (work_a / "results/MANIFEST.sha256").read_text().splitlines()
    )
    b = dict(
        line.split("  ", 1)[::-1]
        for line in (work / "results/MANIFEST.sha256").read_text().splitlines()
    )
    # the whole manifest is identical: config.yaml and provenance.json included (they identify the
    # dataset by its data manifest, not by where it lives); the path is only in the logs
    differ = sorted(name for name in set(a) | set(b) if a.get(name) != b.get(name))
    assert differ == [], differ
    assert a == b
    for name in ("results/data/dataset_manifest.csv", "results/exp/preprocessed/NA.nc"):
        assert name in a
    for name in ("results/config.yaml", "results/provenance.json"):
        assert (work / name).read_bytes() == (work_a / name).read_bytes()
    assert str(lab_b) in (work / "logs/provenance.log").read_text()
    # verify --dataset still checks the dataset's own files against the data manifest
    assert _vprun(work, "verify", "--dataset", str(lab_b)).returncode == 0
    edited = lab_b / ".hidden" / next((lab_b / ".hidden").iterdir()).name
    edited.write_bytes(edited.read_bytes() + b"\0")
    proc = _vprun(work, "verify", "--dataset", str(lab_b))
    assert proc.returncode == 1
    assert f"{edited.as_posix()}: dataset file differs from the data manifest" in proc.stderr


@pytest.mark.integration
def test_the_workflow_runs_with_s_from_another_directory(tmp_path):
    project = copy_project(tmp_path / "vprun")
    elsewhere = tmp_path / "analysis"
    elsewhere.mkdir()
    args = (
        "-s",
        str(project / "Snakefile"),
        "-c1",
        "--configfile",
        str(project / "tests/configs/small.yaml"),
    )
    dry = run_snakemake(elsewhere, "-n", *args, timeout=600)
    assert "trial_sheet" in dry.stdout and "manifest" in dry.stdout
    run_snakemake(elsewhere, *args, "--", "results/data/trial_sheet.csv", timeout=900)
    sheet = pd.read_csv(elsewhere / "results/data/trial_sheet.csv")
    assert len(sheet) == 42 and sheet["file_exists"].all()
    assert not (project / "results").exists()


@pytest.mark.integration
def test_a_config_whose_drops_all_fall_ends_with_a_warning(small_build, tmp_path):
    work = _copy_build(small_build, tmp_path / "work")
    cfg = write_config(work / "falls.yaml", {"simulation": {"controller": {"k_vp": 0.3}}})
    proc = run_snakemake(
        work, "-c2", *small_configs(str(cfg)), "--", "results/tables/stepdown_recovery.csv"
    )
    table = pd.read_csv(work / "results/tables/stepdown_recovery.csv")
    assert (table["status"] == "fall").all(), table
    assert (
        "WARNING: every simulated step-down falls (dz_m = -0.1, -0.2, -0.3, -0.4 m" in proc.stderr
    )
    # the default gain recovers some drops: no warning
    quiet = run_snakemake(
        work, "-c2", *small_configs(), "--", "results/tables/stepdown_recovery.csv"
    )
    assert "every simulated step-down falls" not in quiet.stderr
