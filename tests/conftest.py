"""Shared test fixtures: project paths and a way to run Snakemake on a copy of the project.

The helpers live in ``tests/helpers/`` (``project.py``: copy the project, run Snakemake;
``fake_figshare.py``: a local figshare). They are re-exported here for the tests that import
them from ``conftest``; new tests import them from ``helpers``.
"""

from __future__ import annotations

from pathlib import Path

import helpers.project
import pytest
import yaml
from helpers.project import (  # noqa: F401  (re-exported for the tests)
    BIN,
    PROJECT_ITEMS,
    ROOT,
    SMALL,
    SNAKEMAKE,
    copy_project,
    run_snakemake,
    small_configs,
    subprocess_env,
    write_config,
)


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture()
def default_config() -> dict:
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


@pytest.fixture(scope="session", autouse=True)
def shared_numba_cache(tmp_path_factory) -> Path:
    """One numba cache for every Snakemake run of the session (``helpers.project.subprocess_env``).

    The session's first build compiles the kernels into it (a cold compile, as in a fresh
    clone); later builds load them. Only the commands the tests start get it: numba in the
    test process itself keeps its own cache.
    """
    path = tmp_path_factory.mktemp("numba-cache")
    helpers.project.NUMBA_CACHE = path
    yield path
    helpers.project.NUMBA_CACHE = None


@pytest.fixture(scope="session")
def small_build(tmp_path_factory) -> Path:
    """A complete build of the small config in a temporary copy of the project (once per session)."""
    work = copy_project(tmp_path_factory.mktemp("build1") / "proj")
    run_snakemake(
        work,
        "-c2",
        "--workflow-profile",
        "workflow/profiles/default",
        *small_configs(),
        timeout=1800,
    )
    return work


@pytest.fixture()
def fake(monkeypatch):
    """A fake figshare (API v2 and ndownloader) on 127.0.0.1, for the downloader and its rules."""
    from helpers.fake_figshare import FakeFigshare

    # Never send test traffic through a proxy.
    for var in ("http_proxy", "HTTP_PROXY", "https_proxy", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    server = FakeFigshare()
    yield server
    server.close()
