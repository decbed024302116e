"""Download the paper's data from figshare, verified file by file, within bounds.

Three ways to name the files (``data.figshare``; the first one set wins):

* ``article_id``, a public article: the files are listed through the figshare
  REST API v2, ``GET {api_url}/articles/{article_id}/files?page=N&page_size=M``,
  page by page until a short or empty page. Each record carries ``id``,
  ``name``, ``size`` (bytes), ``computed_md5`` and ``supplied_md5``.
* ``doi``, the published article's DOI: figshare DOIs end in
  ``.<article_id>[.v<version>]``. The article record is read from the API and its
  ``doi`` must equal the configured one; a versioned DOI lists the files of that
  version, an unversioned one the latest files (paginated as above).
* ``private_link``, a share link ``figshare.com/s/<token>``: figshare's API v2
  has no endpoint that lists the files behind a share token (the only private-link
  endpoints are the owner's ``/account/articles/{id}/private_links``, with OAuth),
  so a registry CSV (``id, name, md5, size``) names the files, and each is fetched
  from ``{download_url}/{id}?private_link={token}``. ``python -m vprun figshare
  registry`` writes that CSV from a saved listing (see ``docs/figshare.md``).

What pooch does, and what is added here
---------------------------------------
pooch (``pooch.retrieve``, ``pooch.HTTPDownloader``) streams each file into a
temporary name, checks its ``md5:`` hash and only then moves it to its name;
``pooch.core.download_action`` is the cache check that skips a file whose hash
already matches; ``pooch.file_hash`` computes hashes. What pooch lacks stays here:

* status-aware retries: pooch's own loop (``Pooch.fetch(retry_if_failed=)``)
  retries a 404 like a 500 and waits a fixed time. Here: exponential backoff on
  connection errors, timeouts, truncated transfers and HTTP 5xx/408/429; an
  immediate, clear error on other 4xx, on an md5 mismatch, on a body larger than
  listed and on a local write error such as a full disk;
* the private share link (token in the URL, registry CSV);
* bounds: a body may not exceed the listed size plus ``size_slack_bytes``
  (counted before each write, so nothing beyond is written); each file must be
  complete within ``deadline_s`` over all its attempts (a watchdog shuts the
  socket, so a 1 byte/s drip ends too); an API answer is read in pieces and
  refused beyond ``max_listing_bytes``; file names with control or bidirectional
  characters, or longer than the file system allows, are refused before any
  download;
* pagination: pooch's ``DOIDownloader``/``Pooch.load_registry_from_doi`` read the
  file list from the article record (not paginated), always from
  ``https://doi.org`` and ``https://api.figshare.com`` (no mirror, no test
  server), and give neither ids nor sizes, which the size bound needs;
  ``Pooch.load_registry`` reads ``name hash [url]`` lines, which have no size.

pooch works in a staging folder (``.partial/``) next to ``files/``; a verified
file is renamed from there into ``files/`` (same file system, atomic), and the
staging folder is emptied at the start of every run, so a killed run leaves no
partial file under a final name and a rerun starts the unfinished files clean
while skipping every file whose md5 already matches.

Progress goes to the ``vprun.io.figshare`` logger (one line per file and
every 10 % of it); with tqdm installed and a terminal on stderr, pooch's
progress bar is used instead.

Modules: :mod:`~vprun.io.figshare.common` (settings, errors, file names, DOIs),
:mod:`~vprun.io.figshare.api` (bounded, retried API answers; listing by article id or DOI),
:mod:`~vprun.io.figshare.registry` (the private link's registry CSV, the files to download,
``python -m vprun figshare registry``), :mod:`~vprun.io.figshare.transfer` (one file, within
bounds) and this one (every file, then the manifest). Everything public is importable from here.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from vprun.io.figshare.api import list_article_files, list_doi_files
from vprun.io.figshare.common import (
    FILES_DIR,
    MANIFEST_COLUMNS,
    NAME_MAX_BYTES,
    STAGING_DIR,
    FigshareAPIError,
    FigshareDownloadError,
    FigshareError,
    FigshareHTTPError,
    FigshareRegistryError,
    FigshareSettings,
    RemoteFile,
    check_file_name,
    log,
    parse_figshare_doi,
)
from vprun.io.figshare.registry import (
    REGISTRY_COLUMNS,
    add_figshare_cli,
    read_registry,
    registry_from_listing,
    remote_files,
    write_registry,
)
from vprun.io.figshare.transfer import download_file
from vprun.outputs import write_csv

__all__ = [
    "FigshareAPIError",
    "FigshareDownloadError",
    "FigshareError",
    "FigshareHTTPError",
    "FigshareRegistryError",
    "FigshareSettings",
    "MANIFEST_COLUMNS",
    "RemoteFile",
    "download_figshare",
    "check_file_name",
    "download_file",
    "list_article_files",
    "list_doi_files",
    "parse_figshare_doi",
    "read_manifest",
    "read_registry",
    "registry_from_listing",
    "remote_files",
    "write_registry",
    "FILES_DIR",
    "REGISTRY_COLUMNS",
    "STAGING_DIR",
    "add_figshare_cli",
]

# --------------------------------------------------------------------------
# Everything


def _check_names_fit(files: Sequence[RemoteFile], folder: Path) -> None:
    """Refuse, before any download, a name longer than ``folder``'s file system allows."""
    try:
        limit = int(os.pathconf(folder, "PC_NAME_MAX"))
    except (OSError, ValueError, AttributeError):
        limit = NAME_MAX_BYTES
    for f in files:
        try:
            check_file_name(f.name, where=f"figshare file id {f.file_id}", max_bytes=limit)
        except FigshareAPIError as exc:
            raise FigshareDownloadError(f"{exc} (download folder {folder})") from None


def _clean_staging(staging: Path) -> None:
    if staging.exists():
        shutil.rmtree(staging)


def download_figshare(
    settings: FigshareSettings,
    out_dir: str | os.PathLike[str],
    *,
    manifest: str | os.PathLike[str] | None = None,
) -> pd.DataFrame:
    """Download and verify every file; write the manifest last.

    Parameters
    ----------
    settings
        Where and how to download (``FigshareSettings.from_config`` of ``data.figshare``).
    out_dir
        Download folder (``data/raw/figshare``); files land in ``out_dir/files/``.
    manifest
        Manifest path; default ``out_dir/MANIFEST.csv``. It is removed at the start
        and written (atomically) only when every file is verified, so it exists only
        for a complete download.

    Returns
    -------
    pandas.DataFrame
        The manifest: ``name, size, md5, source_url`` (size in bytes), sorted by name.
    """
    out_dir = Path(out_dir)
    manifest = Path(manifest) if manifest is not None else out_dir / "MANIFEST.csv"
    manifest.unlink(missing_ok=True)
    files = remote_files(settings)
    dest, staging = out_dir / FILES_DIR, out_dir / STAGING_DIR
    _clean_staging(staging)  # leftovers of a killed run: those files start clean
    dest.mkdir(parents=True, exist_ok=True)
    _check_names_fit(files, dest)
    total = sum(f.size or 0 for f in files)
    log.info("%d figshare files, %.1f MB in total, into %s", len(files), total / 1e6, dest)
    counts = {"verified": 0, "downloaded": 0}
    try:
        for number, remote in enumerate(files, start=1):
            log.info("file %d of %d: %s", number, len(files), remote.name)
            status = download_file(
                remote,
                dest,
                staging_dir=staging,
                retries=settings.retries,
                backoff_s=settings.backoff_s,
                timeout_s=settings.timeout_s,
                deadline_s=settings.deadline_s,
                size_slack_bytes=settings.size_slack_bytes,
            )
            counts[status] += 1
    finally:
        _clean_staging(staging)
    rows = [
        {"name": f.name, "size": os.path.getsize(dest / f.name), "md5": f.md5, "source_url": f.url}
        for f in sorted(files, key=lambda f: f.name)
    ]
    table = pd.DataFrame(rows, columns=list(MANIFEST_COLUMNS))
    write_csv(table, manifest)
    log.info(
        "figshare download complete: %d downloaded, %d already verified; manifest %s",
        counts["downloaded"],
        counts["verified"],
        manifest,
    )
    return table


def read_manifest(path: str | os.PathLike[str]) -> pd.DataFrame:
    """Read ``MANIFEST.csv`` back, checking its columns."""
    table = pd.read_csv(path, dtype={"name": str, "md5": str, "source_url": str})
    if tuple(table.columns) != MANIFEST_COLUMNS:
        raise ValueError(
            f"{path}: expected columns {','.join(MANIFEST_COLUMNS)}, got {','.join(table.columns)}"
        )
    return table
