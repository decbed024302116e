"""The figshare rules in Snakemake, on a copy of the project, against the local fake figshare."""

from __future__ import annotations

import re
import urllib.parse

import pandas as pd
import pytest
from conftest import copy_project, run_snakemake, write_config
from helpers.fake_figshare import ARTICLE, FakeFigshare, md5
from test_figshare_adapter import SUBJECTS, make_c3d

pytestmark = pytest.mark.integration

CONFIGS = ("--configfile", "config/config.yaml", "figshare.yaml")


STAGE_SNAKEFILE = """\
# The figshare stage alone (other stages are tested by their own tests).
configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/data.smk"
"""


@pytest.fixture()
def project(tmp_path):
    """A copy of the project whose Snakefile holds only the config validation and the figshare stage.

    This keeps the test independent of the other stages' rules; the lead's full-DAG
    tests cover the real Snakefile.
    """
    work = copy_project(tmp_path / "project")
    (work / "Snakefile").write_text(STAGE_SNAKEFILE)
    return work


def figshare_config(fake: FakeFigshare, **changes) -> dict:
    section = {
        "api_url": f"{fake.base}/v2",
        "download_url": f"{fake.base}/ndownloader/files",
        "article_id": ARTICLE,
        "retries": 2,
        "backoff_s": 0.0,
        "timeout_s": 10,
    }
    section.update(changes)
    return {"data": {"source": "figshare", "figshare": section}}


def test_download_and_adapt_rules_build_the_contract_folder(project, fake, tmp_path):
    make_c3d(tmp_path / "a.c3d", seed=1)
    make_c3d(tmp_path / "b.c3d", seed=2)
    fake.add(11, "S01_V0_01.c3d", (tmp_path / "a.c3d").read_bytes())
    fake.add(12, "S02_C10_03.c3d", (tmp_path / "b.c3d").read_bytes())
    fake.add(13, "subjects.csv", SUBJECTS.encode())
    write_config(project / "figshare.yaml", figshare_config(fake, page_size=2))
    run_snakemake(project, "-c1", "results/dataset/trials.csv", *CONFIGS)

    assert (project / "results/dataset/trials.csv").read_text() == (
        "subject,condition,trial,file\nS01,V0,1,c3d/S01_V0_01.c3d\nS02,C10,3,c3d/S02_C10_03.c3d\n"
    )
    assert (project / "results/dataset/subjects.csv").is_file()
    manifest = pd.read_csv(project / "data/raw/figshare/MANIFEST.csv")
    assert manifest["name"].tolist() == ["S01_V0_01.c3d", "S02_C10_03.c3d", "subjects.csv"]
    assert manifest["md5"].tolist() == [md5(fake.files[i][1]) for i in (11, 12, 13)]
    assert manifest["source_url"].tolist() == [
        f"{fake.base}/ndownloader/files/{i}" for i in (11, 12, 13)
    ]
    pages = [urllib.parse.urlsplit(r).query for r in fake.requests if r.startswith("/v2/")]
    assert pages == ["page=1&page_size=2", "page=2&page_size=2"]
    log = (project / "logs/download_figshare.log").read_text()
    assert "figshare download complete: 3 downloaded, 0 already verified" in log

    # A changed parameter reruns the download; the verified files are not fetched again.
    write_config(project / "figshare.yaml", figshare_config(fake, page_size=5))
    run_snakemake(project, "-c1", "results/dataset/trials.csv", *CONFIGS)
    assert sum(r.startswith("/ndownloader/") for r in fake.requests) == 3
    log = (project / "logs/download_figshare.log").read_text()
    assert "figshare download complete: 0 downloaded, 3 already verified" in log


def test_rules_exist_only_for_the_figshare_source(project, fake):
    listed = run_snakemake(project, "--list-rules").stdout.split()
    assert "download_figshare" not in listed and "adapt_figshare" not in listed
    write_config(project / "figshare.yaml", figshare_config(fake))
    listed = run_snakemake(project, *CONFIGS, "--list-rules").stdout.split()
    assert "download_figshare" in listed and "adapt_figshare" in listed


def test_private_link_with_the_shipped_empty_registry_fails_clearly(project, fake):
    config = figshare_config(fake)
    config["data"]["figshare"]["article_id"] = None  # the default: private link + registry
    write_config(project / "figshare.yaml", config)
    proc = run_snakemake(project, "-c1", "results/dataset/trials.csv", *CONFIGS, check=False)
    assert proc.returncode != 0
    log = (project / "logs/download_figshare.log").read_text()
    assert "figshare registry data/figshare_registry.csv lists no files: " in log
    assert not (project / "data/raw/figshare/MANIFEST.csv").exists()
    assert fake.requests == []


def test_zip_limits_reach_the_adapter_through_params(project, fake, tmp_path):
    import io
    import zipfile

    make_c3d(tmp_path / "a.c3d", seed=1)
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_STORED) as zf:
        zf.write(tmp_path / "a.c3d", "S01/S01_V0_01.c3d")
    size = zipfile.ZipFile(buffer).getinfo("S01/S01_V0_01.c3d").file_size
    assert size > 1024
    fake.add(11, "trials.zip", buffer.getvalue())
    fake.add(12, "subjects.csv", SUBJECTS.encode())
    write_config(project / "figshare.yaml", figshare_config(fake, max_member_bytes=1024))
    proc = run_snakemake(project, "-c1", "results/dataset/trials.csv", *CONFIGS, check=False)
    assert proc.returncode != 0
    log = (project / "logs/adapt_figshare.log").read_text()
    assert (
        f"downloaded archive 'trials.zip', member 'S01/S01_V0_01.c3d' unpacks to {size} bytes, "
        "more than data.figshare.max_member_bytes = 1024; nothing was extracted"
    ) in log
    assert not (project / "results/dataset/trials.csv").exists()


def test_the_figshare_route_runs_in_one_snakemake_call(small_build, fake, tmp_path):
    """One `snakemake -c2` downloads, adapts (a checkpoint), and then analyses every subject.

    The fake figshare serves the small synthetic dataset in the paper's layout; before the
    checkpoint the first one-shot run failed with a bare KeyError: 'subject'.

    The run starts from a copy of the session's small build without anything the data source
    makes (the dataset, the trial sheet, the experiment and the comparison): the simulation
    half reads no data, so it is the same for every source and is not rebuilt (checked below);
    everything the route is about (download, checkpoint, the per-subject jobs it adds, the
    analysis, the manifest) runs in the one call, as in a fresh clone.
    """
    import shutil
    import subprocess

    from conftest import small_configs

    dataset = small_build / "results/dataset"
    trials = pd.read_csv(dataset / "trials.csv", dtype=str)
    for k, rel in enumerate(sorted(trials["file"])):
        fake.add(100 + k, rel.split("/")[-1], (dataset / rel).read_bytes())
    fake.add(99, "subjects.csv", (dataset / "subjects.csv").read_bytes())
    work = tmp_path / "project"
    shutil.copytree(small_build, work, symlinks=True)
    for made_from_data in ("dataset", "data", "exp", "compare"):
        shutil.rmtree(work / "results" / made_from_data)
    write_config(work / "figshare.yaml", figshare_config(fake, page_size=100))
    proc = run_snakemake(work, "-c2", *small_configs("figshare.yaml"), timeout=1800)
    for rel in ("results/sim/base_gait.nc", "results/sim/stepdown.nc"):
        assert (work / rel).stat().st_mtime == (small_build / rel).stat().st_mtime, rel
    log = proc.stdout + proc.stderr
    for job in ("rule download_figshare", "checkpoint adapt_figshare"):
        assert re.search(rf"^(local)?{job}:$", log, re.MULTILINE), job
    assert "KeyError" not in proc.stderr
    vp = pd.read_csv(work / "results/exp/vp_per_subject.csv", dtype={"subject": str})
    assert sorted(set(vp["subject"])) == ["S01", "S02", "S03"]
    assert sorted(p.stem for p in (work / "results/exp/preprocessed").glob("*.nc")) == [
        "S01",
        "S02",
        "S03",
    ]
    listed = (work / "results/MANIFEST.sha256").read_text()
    assert (
        "results/dataset/c3d/S01_V0_01.c3d" in listed
        and "results/exp/preprocessed/S03.nc" in listed
    )
    if shutil.which("sha256sum"):
        check = subprocess.run(
            ["sha256sum", "-c", "--quiet", "results/MANIFEST.sha256"],
            cwd=work,
            capture_output=True,
            text=True,
        )
        assert check.returncode == 0, check.stdout + check.stderr
    # and a rerun has nothing to do
    again = run_snakemake(work, "-n", "-c2", *small_configs("figshare.yaml"))
    assert "Nothing to be done" in again.stdout + again.stderr
