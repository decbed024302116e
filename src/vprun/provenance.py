"""Provenance: what produced the results.

``results/provenance.json`` records the package versions of the running
environment, the git commit and whether the tree was dirty, a hash of the
configuration, a hash of the data manifest, and Python and platform. It holds
no wall-clock time, so a clean rebuild from the same commit and inputs
reproduces it byte for byte. ``results/MANIFEST.sha256`` lists the SHA-256 of
every file the workflow's DAG builds under ``results/``, in ``sha256sum -c`` format.

The manifest, the production hashes and stale files are in :mod:`vprun.integrity`
(importable from here too).
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import os
import platform
import subprocess
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

__all__ = [
    "all_drops_fall_warning",
    "config_hash",
    "recorded_config",
    "LOCAL_PATH_RECORD",
    "file_sha256",
    "git_state",
    "package_versions",
    "provenance_record",
]

KEY_PACKAGES = (
    "vprun",
    "snakemake",
    "numpy",
    "scipy",
    "pandas",
    "pingouin",
    "statsmodels",
    "xarray",
    "netCDF4",
    "matplotlib",
    "ezc3d",
    "pooch",
    "numba",
)


def config_hash(config: Mapping[str, Any]) -> str:
    """SHA-256 of the configuration as canonical JSON (sorted keys)."""
    blob = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def file_sha256(path: str | os.PathLike[str], *, chunk: int = 1 << 20) -> str:
    """SHA-256 hex digest of a file."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        while block := fh.read(chunk):
            h.update(block)
    return h.hexdigest()


def git_state(repo: str | os.PathLike[str] = ".") -> dict[str, Any]:
    """Commit hash and dirty flag of the git tree at ``repo`` (None outside git)."""
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=repo, capture_output=True, text=True, check=True
        ).stdout.strip()
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=repo,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        return {"commit": commit, "dirty": bool(status.strip())}
    except (OSError, subprocess.CalledProcessError):
        return {"commit": None, "dirty": None}


def package_versions(
    names: Iterable[str] = KEY_PACKAGES, *, all_installed: bool = True
) -> dict[str, str]:
    """Versions of installed distributions (all of them by default), sorted by name."""
    versions: dict[str, str] = {}
    if all_installed:
        for dist in importlib.metadata.distributions():
            name = dist.metadata["Name"]
            if name:
                versions[name.lower()] = dist.version
    for name in names:
        try:
            versions[name.lower()] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[name.lower()] = "not installed"
    return dict(sorted(versions.items()))


#: What ``results/config.yaml`` and ``provenance.json`` record for ``data.local_path``: the dataset
#: is identified by its content (``results/data/dataset_manifest.csv``: every file by its
#: dataset-relative path and SHA-256, whose hash ``provenance.json`` holds), never by where it lives,
#: so two copies of one dataset at different paths give identical results. The path itself goes to
#: the job's log.
LOCAL_PATH_RECORD = (
    "<the dataset folder: its files and SHA-256 are in results/data/dataset_manifest.csv>"
)


def recorded_config(config: Mapping[str, Any]) -> dict[str, Any]:
    """The configuration as the results record it: ``data.local_path`` replaced by :data:`LOCAL_PATH_RECORD`.

    Every other key is kept; ``config`` is not changed. Used for ``results/config.yaml`` and the
    ``config`` and ``config_sha256`` of ``results/provenance.json``.
    """
    out = dict(config)
    data = out.get("data")
    if isinstance(data, Mapping) and data.get("local_path") is not None:
        out["data"] = {**data, "local_path": LOCAL_PATH_RECORD}
    return out


def provenance_record(
    config: Mapping[str, Any], *, data_manifest: str | os.PathLike[str] | None, repo: str = "."
) -> dict[str, Any]:
    """Everything that determines the results, without wall-clock time.

    ``config`` is recorded as :func:`recorded_config` gives it (no dataset location).
    """
    config = recorded_config(config)
    return {
        "config_sha256": config_hash(config),
        "config": config,
        "data_manifest": str(data_manifest) if data_manifest else None,
        "data_manifest_sha256": file_sha256(data_manifest) if data_manifest else None,
        "git": git_state(repo),
        "python": sys.version.split()[0],
        "platform": f"{platform.system()}-{platform.machine()}",
        "packages": package_versions(),
    }


def netcdf_provenance(parameters: Mapping[str, Any], *, repo: str = ".") -> dict[str, Any]:
    """Global attributes that trace a NetCDF output to code and parameters.

    Pass the result as ``provenance=`` to :func:`vprun.outputs.write_netcdf`.
    Holds the vprun version, git commit and dirty flag, and the parameters
    (as JSON) with their SHA-256; no wall-clock time.
    """
    from vprun import __version__

    git = git_state(repo)
    return {
        "vprun_version": __version__,
        "git_commit": git["commit"] or "unknown",
        "git_dirty": str(git["dirty"]),
        "parameters": json.dumps(parameters, sort_keys=True, default=str),
        "parameters_sha256": config_hash(parameters),
    }


def all_drops_fall_warning(recovery_csv: str | os.PathLike[str]) -> str | None:
    """A warning when every simulated step-down of ``stepdown_recovery.csv`` ends in a fall (else None)."""
    import pandas as pd

    path = Path(recovery_csv)
    if not path.is_file():
        return None
    table = pd.read_csv(path, dtype={"status": str}, keep_default_na=False)
    if table.empty or "status" not in table.columns:
        return None
    if (table["status"] == "ok").any():
        return None
    drops = ", ".join(f"{float(v):g}" for v in table["dz_m"]) if "dz_m" in table.columns else "?"
    return (
        f"WARNING: every simulated step-down falls (dz_m = {drops} m; see {path.as_posix()}): "
        "the controller settings do not stabilise the runner; try the default "
        "simulation.controller (k_vp 0: the VP held at -180 deg, k_xdot0 ratios 0) or see config/README.md"
    )


# The integrity checks live in vprun.integrity (which uses the hashes above); they are served from
# here when asked for, so that neither module imports the other while it is being imported.
#: The names :mod:`vprun.integrity` defines and this module serves (its ``__all__`` is this list).
INTEGRITY_NAMES = (
    "IntegrityError",
    "check_production",
    "integrity_command",
    "clean_stale",
    "dataset_folder",
    "stale_files",
    "verify_results",
    "write_manifest",
    "MANIFEST_EXCLUDE",
)
__all__ += list(INTEGRITY_NAMES)


def __getattr__(name: str):
    if name in INTEGRITY_NAMES:
        from vprun import integrity

        return getattr(integrity, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


if (
    __name__ == "__main__"
):  # python -m vprun.provenance record PATH...: for files a shell rule writes
    from vprun.outputs import record_production

    if len(sys.argv) < 3 or sys.argv[1] != "record":
        print("usage: python -m vprun.provenance record PATH...", file=sys.stderr)
        raise SystemExit(2)
    for _path in sys.argv[2:]:
        record_production(_path)
