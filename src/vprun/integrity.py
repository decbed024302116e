"""Integrity of a results folder: the manifest, the production hashes and stale files.

Every writer of :mod:`vprun.outputs` records the hash a file had when its job wrote it
(``results/.production/<path>.sha256``). :func:`write_manifest` writes
``results/MANIFEST.sha256`` (``sha256sum -c`` format) and refuses to certify a file whose current
hash differs from that production hash (a hand-edited result) and names the files;
:func:`verify_results` checks a results folder afterwards (``python -m vprun verify``), and
:func:`stale_files` finds files that the manifest does not list, left by another configuration
(``python -m vprun clean-stale``). Importable from :mod:`vprun.provenance` too.

Why this size (about 410 lines): one job, the manifest of a results folder. Writing it,
verifying against it and finding the files it does not list share its format, its exclusions
(:data:`MANIFEST_EXCLUDE`) and the production records; :func:`integrity_command` is their
command-line front (about 45 lines).
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Iterable
from pathlib import Path

from vprun.outputs import PRODUCTION_DIR, production_record_path, write_text
from vprun.provenance import INTEGRITY_NAMES, config_hash, file_sha256

__all__ = list(INTEGRITY_NAMES)

#: Files under ``results/`` that the manifest leaves out: the manifest itself,
#: the HTML report (made afterwards by ``snakemake --report``, it embeds a
#: time stamp) and benchmark records (timings differ on every run).
MANIFEST_EXCLUDE = ("MANIFEST.sha256", "report.html", "benchmarks/")


def _excluded(rel: str) -> bool:
    return any(
        rel == pat or (pat.endswith("/") and rel.startswith(pat)) for pat in MANIFEST_EXCLUDE
    )


class IntegrityError(RuntimeError):
    """Files whose current content is not what their job wrote (or whose record is missing)."""

    def __init__(self, message: str, files: Iterable[str] = ()):
        super().__init__(message)
        self.files = list(files)


def _is_listable(rel: str) -> bool:
    """A path relative to ``results/`` that a manifest may list (no records, temp files, report)."""
    return not (_excluded(rel) or rel.startswith(f"{PRODUCTION_DIR}/") or rel.endswith(".part"))


def _read_record(record: Path) -> str | None:
    try:
        text = record.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    digest = text.split(" ", 1)[0].strip()
    return digest if len(digest) == 64 else None


def check_production(paths: Iterable[str | os.PathLike[str]]) -> list[tuple[str, str]]:
    """Compare files with their production hashes.

    Returns
    -------
    list of (path, problem)
        One entry per file that is missing, has no production record, or whose
        SHA-256 differs from the one recorded when its job wrote it; empty when
        every file is as produced.
    """
    problems = []
    for path in paths:
        path = Path(path)
        record = production_record_path(path)
        if not path.is_file():
            problems.append((path.as_posix(), "missing"))
            continue
        recorded = _read_record(record) if record is not None else None
        if recorded is None:
            problems.append(
                (path.as_posix(), "no production hash recorded (not written by a workflow job)")
            )
            continue
        current = file_sha256(path)
        if current != recorded:
            problems.append(
                (
                    path.as_posix(),
                    f"changed after its job wrote it (sha256 {current[:12]}..., "
                    f"produced {recorded[:12]}...)",
                )
            )
    return problems


def _format_problems(problems: list[tuple[str, str]], limit: int = 50) -> str:
    lines = [f"  {path!r}: {why}" for path, why in problems[:limit]]
    if len(problems) > limit:
        lines.append(f"  ... and {len(problems) - limit} more")
    return "\n".join(lines)


def write_manifest(
    results_dir: str | os.PathLike[str],
    manifest: str | os.PathLike[str],
    files: Iterable[str | os.PathLike[str]] | None = None,
    *,
    check: bool = True,
) -> int:
    """Write a ``sha256sum -c`` compatible manifest.

    Parameters
    ----------
    results_dir
        The results folder; paths are written relative to its parent (so the
        check runs from the project root: ``sha256sum -c results/MANIFEST.sha256``).
    manifest
        The manifest file.
    files
        The files to list: what the workflow's DAG builds (the manifest rule's
        inputs). Files outside ``results_dir`` (a local dataset) are left out.
        ``None`` lists every file under ``results_dir`` (records, temporary
        ``.part`` files and the report left out).
    check
        Refuse (raise :class:`IntegrityError`, write nothing) when a listed file
        differs from its production hash or has none.

    Returns
    -------
    int
        The number of files listed.
    """
    root = Path(results_dir)
    if files is None:
        rels = sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())
    else:
        rels = set()
        root_abs = root.absolute()
        for f in files:
            fa = Path(f).absolute()
            if root_abs in fa.parents:
                rels.add(fa.relative_to(root_abs).as_posix())
        rels = sorted(rels)
    rels = [r for r in rels if _is_listable(r)]
    if check:
        problems = check_production(root / r for r in rels)
        if problems:
            raise IntegrityError(
                f"refusing to certify {len(problems)} file(s) in {Path(manifest).as_posix()}: their content is not "
                "what the workflow produced:\n"
                + _format_problems(problems)
                + "\nRemove them and rerun snakemake to rebuild them (e.g. rm "
                + " ".join(repr(p) for p, _ in problems[:3])
                + ").",
                [p for p, _ in problems],
            )
    lines = [f"{file_sha256(root / rel)}  {(Path(root.name) / rel).as_posix()}\n" for rel in rels]
    write_text("".join(lines), manifest)
    return len(lines)


def _manifest_entries(manifest: Path) -> list[tuple[str, str]]:
    entries = []
    for line in manifest.read_text(encoding="utf-8").splitlines():
        if not line.strip():
            continue
        digest, _, name = line.partition("  ")
        entries.append((digest.strip(), name))
    return entries


def dataset_folder(
    results_dir: str | os.PathLike[str] = "results",
    dataset: str | os.PathLike[str] | None = None,
) -> Path | None:
    """The dataset folder whose files the data manifest of ``results_dir`` lists.

    ``dataset`` when given; else ``results/dataset`` (the synthetic and figshare sources). None for
    a local source without ``dataset``: the results do not record where a local dataset lives.
    """
    root = Path(results_dir)
    if dataset is not None:
        return Path(dataset)
    try:
        prov = json.loads((root / "provenance.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        prov = {}
    data = (prov.get("config") or {}).get("data") or {}
    if data.get("source") == "local":
        return None
    return root / "dataset"


def verify_results(
    results_dir: str | os.PathLike[str] = "results",
    *,
    dataset: str | os.PathLike[str] | None = None,
) -> list[tuple[str, str]]:
    """Check a results folder: manifest, production hashes and the provenance record.

    * every file in ``MANIFEST.sha256`` exists and has the listed SHA-256, and
      the listed SHA-256 equals the file's production hash;
    * ``provenance.json`` records the hash of ``config.yaml``'s configuration and
      of the data manifest, and every dataset file listed in the data manifest
      still has its recorded SHA-256 (in the folder :func:`dataset_folder` gives:
      for a local source only when ``dataset`` names it).

    Returns
    -------
    list of (path, problem)
        Empty when everything matches.
    """
    import yaml

    root = Path(results_dir)
    project = root.absolute().parent
    problems: list[tuple[str, str]] = []
    # every file with a production record: is it still what its job wrote?
    production = root / PRODUCTION_DIR
    for record in sorted(production.rglob("*.sha256")) if production.is_dir() else []:
        rel = record.relative_to(production).as_posix().removesuffix(".sha256")
        path = root / rel
        recorded = _read_record(record)
        if path.is_file() and recorded is not None and file_sha256(path) != recorded:
            problems.append(
                (
                    f"{root.name}/{rel}",
                    "differs from its production hash (edited after its job wrote it)",
                )
            )
    edited = {name for name, _ in problems}
    manifest = root / "MANIFEST.sha256"
    if not manifest.is_file():
        return [*problems, (manifest.as_posix(), "missing (run snakemake first)")]
    listed = _manifest_entries(manifest)
    for digest, name in listed:
        path = project / name
        if not path.is_file():
            problems.append((name, "listed in the manifest but missing"))
            continue
        current = file_sha256(path)
        if current != digest:
            if name not in edited:
                problems.append((name, "differs from the manifest"))
            continue
        record = production_record_path(path)
        recorded = _read_record(record) if record is not None else None
        if recorded is None:
            problems.append((name, "no production hash recorded"))
        elif recorded != current and name not in edited:
            problems.append((name, "differs from its production hash"))
    names = {name for _, name in listed}
    prov_path = root / "provenance.json"
    if not prov_path.is_file():
        problems.append((prov_path.as_posix(), "missing"))
        return problems
    try:
        prov = json.loads(prov_path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        problems.append((prov_path.as_posix(), f"not readable JSON: {exc}"))
        return problems
    config_path = root / "config.yaml"
    if config_path.is_file():
        recorded_config = yaml.safe_load(config_path.read_text(encoding="utf-8"))
        if config_hash(recorded_config) != prov.get("config_sha256"):
            problems.append(
                (config_path.as_posix(), "its configuration's hash differs from provenance.json")
            )
    data_manifest = prov.get("data_manifest")
    if data_manifest:
        dm = project / data_manifest
        if not dm.is_file():
            problems.append((data_manifest, "data manifest named in provenance.json is missing"))
        else:
            if file_sha256(dm) != prov.get("data_manifest_sha256"):
                problems.append((data_manifest, "differs from its hash in provenance.json"))
            folder = dataset_folder(root, dataset)
            if folder is not None:
                problems += _verify_dataset(dm, folder)
    for rel in ("provenance.json", "config.yaml"):
        if (root / rel).is_file() and f"{root.name}/{rel}" not in names:
            problems.append((f"{root.name}/{rel}", "not listed in the manifest"))
    return problems


def _verify_dataset(data_manifest: Path, folder: Path) -> list[tuple[str, str]]:
    """Dataset files of ``folder`` whose content differs from the data manifest."""
    import pandas as pd

    table = pd.read_csv(data_manifest, dtype=str, keep_default_na=False)
    problems = []
    for row in table.itertuples(index=False):
        path = folder / row.file
        if not path.is_file():
            problems.append(
                (
                    (folder / row.file).as_posix(),
                    "dataset file listed in the data manifest is missing",
                )
            )
        elif file_sha256(path) != row.sha256:
            problems.append(
                ((folder / row.file).as_posix(), "dataset file differs from the data manifest")
            )
    return problems


def stale_files(results_dir: str | os.PathLike[str] = "results") -> list[Path]:
    """Files under ``results_dir`` that its manifest does not list: left by another configuration.

    The manifest lists exactly what the current configuration's DAG builds, so
    run the workflow first. Production records of such files are included; the
    manifest itself, the report and benchmark records are kept.

    Raises
    ------
    FileNotFoundError
        If there is no ``MANIFEST.sha256`` in ``results_dir``.
    """
    root = Path(results_dir)
    manifest = root / "MANIFEST.sha256"
    if not manifest.is_file():
        raise FileNotFoundError(f"{manifest}: no manifest; run snakemake first, then clean-stale")
    listed = {name for _, name in _manifest_entries(manifest)}
    stale = []
    for path in sorted(p for p in root.rglob("*") if p.is_file() or p.is_symlink()):
        rel = path.relative_to(root).as_posix()
        if _excluded(rel):
            continue
        if rel.startswith(f"{PRODUCTION_DIR}/"):
            target = rel[len(PRODUCTION_DIR) + 1 :].removesuffix(".sha256")
            if f"{root.name}/{target}" not in listed:
                stale.append(path)
            continue
        if f"{root.name}/{rel}" not in listed:
            stale.append(path)
    return stale


def clean_stale(
    results_dir: str | os.PathLike[str] = "results", *, dry_run: bool = False
) -> list[Path]:
    """Remove (unless ``dry_run``) the files :func:`stale_files` finds, and empty folders; return them."""
    root = Path(results_dir)
    stale = stale_files(root)
    if not dry_run:
        for path in stale:
            path.unlink()
        for folder in sorted(
            (p for p in root.rglob("*") if p.is_dir()), key=lambda p: -len(p.parts)
        ):
            if not any(folder.iterdir()):
                folder.rmdir()
    return stale


def integrity_command(
    command: str,
    results_dir: str | os.PathLike[str],
    *,
    dry_run: bool = False,
    dataset: str | os.PathLike[str] | None = None,
) -> int:
    """``python -m vprun verify|clean-stale RESULTS``: print findings, return the exit status."""
    root = Path(results_dir)
    if not root.is_dir():
        print(f"vprun {command}: no results folder {str(root)!r}", file=sys.stderr)
        return 2
    if command == "verify":
        if dataset is not None and not Path(dataset).is_dir():
            print(f"vprun verify: no dataset folder {str(dataset)!r}", file=sys.stderr)
            return 2
        problems = verify_results(root, dataset=dataset)
        if dataset_folder(root, dataset) is None:
            print(
                "vprun verify: the dataset's own files were not checked: data.source is local and "
                "the results do not record where the dataset lives (pass --dataset PATH)"
            )
        if problems:
            print(f"vprun verify: {len(problems)} file(s) do not match:", file=sys.stderr)
            for path, why in problems:
                print(f"  {path}: {why}", file=sys.stderr)
            return 1
        n = len(_manifest_entries(root / "MANIFEST.sha256"))
        print(
            f"vprun verify: {n} files match the manifest, their production hashes and the provenance record"
        )
        return 0
    try:
        stale = clean_stale(root, dry_run=dry_run)
    except FileNotFoundError as exc:
        print(f"vprun clean-stale: {exc}", file=sys.stderr)
        return 2
    verb = "would remove" if dry_run else "removed"
    for path in stale:
        print(f"{verb} {path.as_posix()}")
    print(
        f"vprun clean-stale: {verb} {len(stale)} file(s) that {root.as_posix()}/MANIFEST.sha256 does not list"
    )
    return 0
