"""Shared test fixtures: project paths and a way to run Snakemake on a copy of the project."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SNAKEMAKE = str(BIN / "snakemake")

#: What a copy of the project needs to run the workflow (everything else is output).
PROJECT_ITEMS = ("Snakefile", "workflow", "config", "data", "src", "tests/configs", "pyproject.toml")


def copy_project(dest: Path) -> Path:
    """Copy the workflow sources (not results, logs or .snakemake) into ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "raw", ".snakemake")
    for item in PROJECT_ITEMS:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=ignore, dirs_exist_ok=True)
        elif src.is_file():
            (dest / item).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / item)
    return dest


def run_snakemake(workdir: Path, *args: str, timeout: float = 1200, check: bool = True):
    """Run Snakemake in ``workdir`` with this interpreter's environment."""
    env = dict(os.environ)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    proc = subprocess.run(
        [SNAKEMAKE, *args],
        cwd=workdir, env=env, capture_output=True, text=True, timeout=timeout,
    )
    if check and proc.returncode != 0:
        raise AssertionError(
            f"snakemake {' '.join(args)} failed ({proc.returncode}):\n{proc.stdout[-4000:]}\n{proc.stderr[-6000:]}"
        )
    return proc


def write_config(path: Path, data: dict) -> Path:
    """Write a (partial) config file for ``--configfile``."""
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture()
def default_config() -> dict:
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


SMALL = "tests/configs/small.yaml"


def small_configs(*extra: str) -> list[str]:
    """``--configfile`` arguments of the small test config (merged over the default)."""
    return ["--configfile", "config/config.yaml", SMALL, *extra]


@pytest.fixture(scope="session")
def small_build(tmp_path_factory) -> Path:
    """A complete build of the small config in a temporary copy of the project (once per session)."""
    work = copy_project(tmp_path_factory.mktemp("build1") / "proj")
    run_snakemake(work, "-c2", "--workflow-profile", "workflow/profiles/default", *small_configs(), timeout=1800)
    return work


@pytest.fixture()
def fake(monkeypatch):
    """A fake figshare (API v2 and ndownloader) on 127.0.0.1, for the downloader and its rules."""
    from test_figshare_download import FakeFigshare

    # Never send test traffic through a proxy.
    for var in ("http_proxy", "HTTP_PROXY", "https_proxy", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    server = FakeFigshare()
    yield server
    server.close()
