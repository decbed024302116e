"""Running the workflow in tests: project paths, a copy of the project, Snakemake in it.

Imported by ``tests/conftest.py`` (which re-exports these names) and by the workflow tests.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
SNAKEMAKE = str(BIN / "snakemake")

#: What a copy of the project needs to run the workflow (everything else is output).
PROJECT_ITEMS = (
    "Snakefile",
    "workflow",
    "config",
    "data",
    "src",
    "tests/configs",
    "pyproject.toml",
)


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


#: The numba cache that every Snakemake run of this test session shares (set by conftest's
#: session fixture ``shared_numba_cache``; None outside pytest: each project keeps its own).
NUMBA_CACHE: Path | None = None


def subprocess_env() -> dict[str, str]:
    """The environment for Snakemake and the project's commands: this interpreter's bin first.

    Within a test session, ``NUMBA_CACHE_DIR`` names the session's shared numba cache (unless
    the caller's environment already sets one). The workflow only defaults ``NUMBA_CACHE_DIR``
    to the project's ``.numba-cache/`` (workflow/rules/common.smk), so every build of the
    session, each in its own copy of the project, loads the TSLIP kernels and the synthetic
    generator's right-hand side that the session's first build compiled (about 15 s of CPU per
    build, on the critical path of the simulation half) instead of compiling them again. The
    cache is keyed by the source file (path, modification time, size), so a changed kernel is
    compiled again; it is no output of the workflow, and no test is about where it lives.
    """
    env = dict(os.environ)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    if NUMBA_CACHE is not None:
        env.setdefault("NUMBA_CACHE_DIR", str(NUMBA_CACHE))
    return env


def run_snakemake(workdir: Path, *args: str, timeout: float = 1200, check: bool = True):
    """Run Snakemake in ``workdir`` with :func:`subprocess_env`."""
    proc = subprocess.run(
        [SNAKEMAKE, *args],
        cwd=workdir,
        env=subprocess_env(),
        capture_output=True,
        text=True,
        timeout=timeout,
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


SMALL = "tests/configs/small.yaml"


def small_configs(*extra: str) -> list[str]:
    """``--configfile`` arguments of the small test config (merged over the default)."""
    return ["--configfile", "config/config.yaml", SMALL, *extra]
