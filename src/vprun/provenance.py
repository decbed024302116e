"""Provenance: what produced the results.

``results/provenance.json`` records the package versions of the running
environment, the git commit and whether the tree was dirty, a hash of the
configuration, a hash of the data manifest, and Python and platform. It holds
no wall-clock time, so a clean rebuild from the same commit and inputs
reproduces it byte for byte. ``results/MANIFEST.sha256`` lists the SHA-256 of
every file under ``results/`` in ``sha256sum -c`` format.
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

from vprun.outputs import write_text

__all__ = [
    "config_hash",
    "file_sha256",
    "git_state",
    "package_versions",
    "provenance_record",
    "write_manifest",
]

#: Files under ``results/`` that the manifest leaves out: the manifest itself,
#: the HTML report (made afterwards by ``snakemake --report``, it embeds a
#: time stamp) and benchmark records (timings differ on every run).
MANIFEST_EXCLUDE = ("MANIFEST.sha256", "report.html", "benchmarks/")

KEY_PACKAGES = (
    "vprun", "snakemake", "numpy", "scipy", "pandas", "pingouin", "statsmodels",
    "xarray", "netCDF4", "matplotlib", "ezc3d", "pooch", "numba",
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
            cwd=repo, capture_output=True, text=True, check=True,
        ).stdout
        return {"commit": commit, "dirty": bool(status.strip())}
    except (OSError, subprocess.CalledProcessError):
        return {"commit": None, "dirty": None}


def package_versions(names: Iterable[str] = KEY_PACKAGES, *, all_installed: bool = True) -> dict[str, str]:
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


def provenance_record(
    config: Mapping[str, Any], *, data_manifest: str | os.PathLike[str] | None, repo: str = "."
) -> dict[str, Any]:
    """Everything that determines the results, without wall-clock time."""
    return {
        "config_sha256": config_hash(config),
        "config": dict(config),
        "data_manifest": str(data_manifest) if data_manifest else None,
        "data_manifest_sha256": file_sha256(data_manifest) if data_manifest else None,
        "git": git_state(repo),
        "python": sys.version.split()[0],
        "platform": f"{platform.system()}-{platform.machine()}",
        "packages": package_versions(),
    }


def _excluded(rel: str) -> bool:
    return any(rel == pat or (pat.endswith("/") and rel.startswith(pat)) for pat in MANIFEST_EXCLUDE)


def write_manifest(results_dir: str | os.PathLike[str], manifest: str | os.PathLike[str]) -> int:
    """Write a ``sha256sum -c`` compatible manifest of every file under ``results_dir``.

    Paths are written relative to the parent of ``results_dir`` (so the check
    runs from the project root: ``sha256sum -c results/MANIFEST.sha256``).
    Temporary ``.part`` files of running jobs are skipped. Returns the number
    of files listed.
    """
    root = Path(results_dir)
    lines = []
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        rel = path.relative_to(root).as_posix()
        if _excluded(rel) or path.name.endswith(".part") or path.name.startswith("."):
            continue
        lines.append(f"{file_sha256(path)}  {(Path(root.name) / rel).as_posix()}\n")
    write_text("".join(lines), manifest)
    return len(lines)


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
