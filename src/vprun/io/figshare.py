"""Download the paper's data from figshare, verified file by file.

Two ways to name the files:

* a public article: the files are listed through the figshare REST API v2,
  ``GET {api_url}/articles/{article_id}/files?page=N&page_size=M``, page by page
  until a short or empty page. (The article record itself lists at most 10
  files, which is why a DOI-based registry such as pooch's may miss files.)
  Each record carries ``id``, ``name``, ``size`` (bytes), ``computed_md5`` and
  ``supplied_md5``.
* a private share link (``figshare.com/s/<token>``), which the public API
  cannot list: a registry CSV (columns ``id, name, md5, size``) names the
  files, and each is fetched from ``{download_url}/{id}?private_link={token}``.

Download mechanics (per file)
-----------------------------
:func:`pooch.retrieve` does one attempt: it streams into a temporary file,
checks the ``md5:`` hash and only then moves the file to its name. pooch does
not classify HTTP failures (its own retry loop, in ``Pooch.fetch``, retries a
404 like a 500 and waits a fixed time), so the retry policy lives here:
exponential backoff on connection errors, timeouts, truncated transfers and
HTTP 5xx/408/429; an immediate, clear error on other 4xx, on an md5 mismatch
(the same URL serves the same bytes again), and on a local write error such
as a full disk. pooch works in a staging folder (``.partial/``) next to
``files/``; a verified file is renamed from there into ``files/`` (same file
system, atomic), and the staging folder is emptied at the start of every run,
so a killed run leaves no partial file under a final name and a rerun starts
the unfinished files clean while skipping every file whose md5 already matches.

Progress goes to the ``vprun.io.figshare`` logger (one line per file and
every 10 % of it); with tqdm installed and a terminal on stderr, pooch's
progress bar is used instead.
"""

from __future__ import annotations

import csv
import errno
import hashlib
import http.client
import json
import logging
import os
import re
import shutil
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import pandas as pd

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
    "download_file",
    "file_md5",
    "list_article_files",
    "read_manifest",
    "read_registry",
    "remote_files",
]

log = logging.getLogger(__name__)

#: Columns of ``data/raw/figshare/MANIFEST.csv``.
MANIFEST_COLUMNS = ("name", "size", "md5", "source_url")
#: Folder (inside the download folder) that holds the verified files.
FILES_DIR = "files"
#: Folder (inside the download folder) where pooch streams; emptied every run.
STAGING_DIR = ".partial"
#: The figshare API refuses page numbers above this.
MAX_PAGES = 5000
#: HTTP statuses worth another attempt besides 5xx.
RETRYABLE_STATUS = frozenset({408, 429})

_MD5_RE = re.compile(r"^[0-9a-fA-F]{32}$")
_T = TypeVar("_T")

# Indirection so that tests can replace the waiting between attempts.
_sleep = time.sleep


class FigshareError(RuntimeError):
    """Base class of every figshare failure; the message names file and URL."""


class FigshareHTTPError(FigshareError):
    """A request failed with an HTTP status that another attempt will not fix."""


class FigshareAPIError(FigshareError):
    """The figshare API answered with something other than the expected shape."""


class FigshareRegistryError(FigshareError):
    """The registry CSV of a private share link is missing, empty or malformed."""


class FigshareDownloadError(FigshareError):
    """A file could not be downloaded and verified (mismatch, truncation, disk full, ...)."""


class _TransientError(Exception):
    """One attempt failed in a way that another attempt may fix."""


class _LocalWriteError(Exception):
    """Writing the downloaded bytes to the local disk failed."""

    def __init__(self, error: OSError):
        super().__init__(str(error))
        self.error = error


class _TruncatedTransfer(Exception):
    """The body ended before the expected number of bytes arrived."""


@dataclass(frozen=True)
class FigshareSettings:
    """Where and how to download; mirrors the ``data.figshare`` config section.

    Attributes
    ----------
    api_url, download_url
        Base URLs of the API v2 and of the file download service (no trailing slash needed).
    article_id
        Public article id; when ``None`` the private link and registry are used.
    private_link
        Token of a private share link (hex string), or ``None``.
    registry
        Path of the registry CSV (``id, name, md5, size``) for a private link.
    retries
        Attempts per request (>= 1).
    backoff_s
        Wait (s) after the first failed attempt; doubles after each further failure.
    timeout_s
        Seconds to wait for the server before an attempt counts as failed.
    page_size
        Files per page when listing an article through the API.
    adapter
        Name of the adapter that turns the download into a contract folder.
    """

    api_url: str = "https://api.figshare.com/v2"
    download_url: str = "https://figshare.com/ndownloader/files"
    article_id: int | None = None
    private_link: str | None = None
    registry: str = "data/figshare_registry.csv"
    retries: int = 4
    backoff_s: float = 1.0
    timeout_s: float = 60.0
    page_size: int = 100
    adapter: str = "drama2020"

    def __post_init__(self):
        if not isinstance(self.retries, int) or self.retries < 1:
            raise ValueError(f"retries must be an integer >= 1, got {self.retries!r}")
        if not (isinstance(self.backoff_s, int | float) and self.backoff_s >= 0):
            raise ValueError(f"backoff_s must be a number >= 0, got {self.backoff_s!r}")
        if not (isinstance(self.timeout_s, int | float) and self.timeout_s > 0):
            raise ValueError(f"timeout_s must be a number > 0, got {self.timeout_s!r}")
        if not isinstance(self.page_size, int) or not 1 <= self.page_size <= 1000:
            raise ValueError(f"page_size must be an integer in 1..1000, got {self.page_size!r}")
        for key in ("api_url", "download_url"):
            value = getattr(self, key)
            if not (isinstance(value, str) and re.match(r"^https?://", value)):
                raise ValueError(f"{key} must be an http(s) URL, got {value!r}")

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> FigshareSettings:
        """Build from the ``data.figshare`` config section (unknown keys are an error)."""
        known = set(cls.__dataclass_fields__)
        unknown = sorted(set(section) - known)
        if unknown:
            raise ValueError(
                f"unknown data.figshare keys {unknown}; allowed: {sorted(known)}"
            )
        return cls(**dict(section))


@dataclass(frozen=True)
class RemoteFile:
    """One file to download.

    Attributes
    ----------
    file_id
        figshare file id.
    name
        File name on disk (a plain name, no folders).
    size
        Expected size in bytes, or ``None`` when unknown.
    md5
        Expected MD5 (32 lower-case hex digits).
    url
        Source URL the bytes come from.
    """

    file_id: int
    name: str
    size: int | None
    md5: str
    url: str


# --------------------------------------------------------------------------
# Retrying


def _with_retries(
    attempt: Callable[[], _T], *, what: str, url: str, retries: int, backoff_s: float
) -> _T:
    """Call ``attempt`` up to ``retries`` times, backing off exponentially on transient errors."""
    delay = float(backoff_s)
    for number in range(1, retries + 1):
        try:
            return attempt()
        except _TransientError as exc:
            if number == retries:
                raise FigshareDownloadError(
                    f"{what}: giving up after {retries} attempt{'s' if retries > 1 else ''} "
                    f"from {url}; last error: {exc}"
                ) from None
            log.info(
                "%s: attempt %d of %d failed (%s); next attempt in %.3g s",
                what, number, retries, exc, delay,
            )
            _sleep(delay)
            delay *= 2
    raise AssertionError("unreachable")  # pragma: no cover


# --------------------------------------------------------------------------
# Listing through the API (urllib: a small JSON answer needs no streaming)


def _get_json(url: str, *, timeout_s: float) -> Any:
    """One GET of a JSON document; transient failures raise :class:`_TransientError`."""
    request = urllib.request.Request(
        url, headers={"Accept": "application/json", "User-Agent": "vprun"}
    )
    try:
        with urllib.request.urlopen(request, timeout=timeout_s) as response:
            body = response.read()
    except urllib.error.HTTPError as exc:
        if exc.code >= 500 or exc.code in RETRYABLE_STATUS:
            raise _TransientError(f"HTTP {exc.code} {exc.reason}") from None
        raise FigshareHTTPError(
            f"figshare API answered HTTP {exc.code} {exc.reason} for {url} (not retried); "
            "check data.figshare.article_id and data.figshare.api_url"
        ) from None
    except (urllib.error.URLError, TimeoutError, ConnectionError, http.client.HTTPException) as exc:
        raise _TransientError(f"{type(exc).__name__}: {exc}") from None
    try:
        return json.loads(body)
    except ValueError:
        raise FigshareAPIError(
            f"figshare API answer for {url} has the wrong shape: expected a JSON list of file "
            f"records, got non-JSON text starting {body[:80]!r}"
        ) from None


def _check_name(name: str, *, where: str) -> str:
    if (
        not name
        or name in (".", "..")
        or name.startswith(".")
        or "/" in name
        or "\\" in name
        or "\x00" in name
    ):
        raise FigshareAPIError(
            f"{where}: file name {name!r} is not a plain file name (no folders, not hidden)"
        )
    return name


def _file_from_record(
    record: Any, *, where: str, download_url: str, query: str
) -> RemoteFile:
    """Validate one API file record and turn it into a :class:`RemoteFile`."""
    expected = "a JSON object with id (integer), name (string), size (integer) and computed_md5"
    if not isinstance(record, dict):
        raise FigshareAPIError(
            f"{where} has the wrong shape: expected {expected}, got {type(record).__name__} "
            f"{json.dumps(record)[:80]}"
        )
    problems = []
    file_id, name, size = record.get("id"), record.get("name"), record.get("size")
    if not (isinstance(file_id, int) and not isinstance(file_id, bool) and file_id > 0):
        problems.append(f"id={file_id!r}")
    if not isinstance(name, str):
        problems.append(f"name={name!r}")
    if not (isinstance(size, int) and not isinstance(size, bool) and size >= 0):
        problems.append(f"size={size!r}")
    md5 = record.get("computed_md5") or record.get("supplied_md5")
    if not (isinstance(md5, str) and _MD5_RE.match(md5)):
        problems.append(
            f"computed_md5={record.get('computed_md5')!r}/supplied_md5={record.get('supplied_md5')!r}"
        )
    if problems:
        raise FigshareAPIError(
            f"{where} has the wrong shape: expected {expected}; missing or invalid: "
            + ", ".join(problems)
        )
    if record.get("is_link_only"):
        raise FigshareAPIError(
            f"{where}: file {name!r} (id {file_id}) is only a link to another site; "
            "vprun cannot download or verify it"
        )
    _check_name(name, where=where)
    url = f"{download_url.rstrip('/')}/{file_id}{query}"
    return RemoteFile(file_id=file_id, name=name, size=size, md5=md5.lower(), url=url)


def list_article_files(
    article_id: int,
    *,
    api_url: str,
    download_url: str,
    page_size: int = 100,
    retries: int = 4,
    backoff_s: float = 1.0,
    timeout_s: float = 60.0,
) -> list[RemoteFile]:
    """List every file of a public figshare article, page by page.

    Parameters
    ----------
    article_id
        Public figshare article id.
    api_url
        Base URL of the API v2 (e.g. ``https://api.figshare.com/v2``).
    download_url
        Base URL of the download service; a file's URL is ``{download_url}/{id}``.
    page_size
        Files requested per page (1..1000); listing stops at the first short page.
    retries, backoff_s, timeout_s
        Retry policy of each page request.

    Returns
    -------
    list of RemoteFile
        In the order the API lists them.

    Raises
    ------
    FigshareAPIError
        If a page is not a JSON list of file records, a record lacks a field,
        names repeat, or the article lists no files.
    FigshareHTTPError, FigshareDownloadError
        On a non-retryable HTTP status, or when every attempt failed.
    """
    if not (isinstance(article_id, int) and article_id > 0):
        raise ValueError(f"article_id must be a positive integer, got {article_id!r}")
    if not (isinstance(page_size, int) and 1 <= page_size <= 1000):
        raise ValueError(f"page_size must be an integer in 1..1000, got {page_size!r}")
    files: list[RemoteFile] = []
    for page in range(1, MAX_PAGES + 1):
        query = urllib.parse.urlencode({"page": page, "page_size": page_size})
        url = f"{api_url.rstrip('/')}/articles/{article_id}/files?{query}"
        log.info("listing figshare article %d, page %d: %s", article_id, page, url)
        records = _with_retries(
            lambda url=url: _get_json(url, timeout_s=timeout_s),
            what=f"listing figshare article {article_id} (page {page})",
            url=url, retries=retries, backoff_s=backoff_s,
        )
        if not isinstance(records, list):
            keys = f" with keys {sorted(records)[:10]}" if isinstance(records, dict) else ""
            raise FigshareAPIError(
                f"figshare API answer for {url} has the wrong shape: expected a JSON list of "
                f"file records (id, name, size, computed_md5), got a {type(records).__name__}{keys}"
            )
        files.extend(
            _file_from_record(
                rec, where=f"figshare API answer for {url}, record {i}",
                download_url=download_url, query="",
            )
            for i, rec in enumerate(records)
        )
        if len(records) < page_size:
            break
    else:
        raise FigshareAPIError(
            f"figshare article {article_id} still lists files after {MAX_PAGES} pages"
        )
    if not files:
        raise FigshareAPIError(
            f"figshare article {article_id} lists no files ({api_url}/articles/{article_id}/files)"
        )
    _check_unique(files, where=f"figshare article {article_id}")
    log.info("figshare article %d lists %d files", article_id, len(files))
    return files


def _check_unique(files: Sequence[RemoteFile], *, where: str) -> None:
    seen: dict[str, int] = {}
    for f in files:
        seen[f.name] = seen.get(f.name, 0) + 1
    twice = sorted(n for n, c in seen.items() if c > 1)
    if twice:
        raise FigshareAPIError(
            f"{where} lists the same file name more than once: {', '.join(twice)}; "
            "files are stored by name, so names must be unique"
        )


# --------------------------------------------------------------------------
# Registry of a private share link


REGISTRY_COLUMNS = ("id", "name", "md5", "size")


def read_registry(
    path: str | os.PathLike[str], *, download_url: str, private_link: str
) -> list[RemoteFile]:
    """Read the registry CSV of a private share link.

    Parameters
    ----------
    path
        CSV with the header ``id,name,md5,size``; lines starting with ``#`` are comments.
    download_url
        Base URL of the download service.
    private_link
        Token of the share link; each URL is ``{download_url}/{id}?private_link={token}``.

    Returns
    -------
    list of RemoteFile

    Raises
    ------
    FigshareRegistryError
        If the file is missing, has other columns, lists no files, or a row is invalid.
    """
    path = Path(path)
    how_to_fill = (
        f"add one row per file (id, name, md5, size in bytes), e.g. from the file list on "
        f"https://figshare.com/s/{private_link} (each file's download link ends in its id) "
        "or from the API once the article is public; or set data.figshare.article_id"
    )
    if not path.is_file():
        raise FigshareRegistryError(f"figshare registry {path} does not exist: {how_to_fill}")
    with open(path, encoding="utf-8", newline="") as fh:
        lines = [line for line in fh if line.strip() and not line.lstrip().startswith("#")]
    rows = list(csv.reader(lines))
    if not rows or tuple(c.strip() for c in rows[0]) != REGISTRY_COLUMNS:
        got = rows[0] if rows else "nothing"
        raise FigshareRegistryError(
            f"figshare registry {path} must start with the header "
            f"{','.join(REGISTRY_COLUMNS)}; got {got}"
        )
    if len(rows) == 1:
        raise FigshareRegistryError(f"figshare registry {path} lists no files: {how_to_fill}")
    query = "?" + urllib.parse.urlencode({"private_link": private_link})
    files = []
    for number, row in enumerate(rows[1:], start=2):
        where = f"figshare registry {path}, data row {number - 1}"
        if len(row) != len(REGISTRY_COLUMNS):
            raise FigshareRegistryError(f"{where}: expected 4 fields (id,name,md5,size), got {row}")
        raw_id, name, md5, raw_size = (c.strip() for c in row)
        try:
            file_id, size = int(raw_id), int(raw_size)
        except ValueError:
            raise FigshareRegistryError(
                f"{where}: id and size must be integers, got id={raw_id!r}, size={raw_size!r}"
            ) from None
        if file_id <= 0 or size < 0 or not _MD5_RE.match(md5):
            raise FigshareRegistryError(
                f"{where}: need id > 0, size >= 0 and a 32-digit hex md5, got {row}"
            )
        try:
            _check_name(name, where=where)
        except FigshareAPIError as exc:
            raise FigshareRegistryError(str(exc)) from None
        files.append(
            RemoteFile(
                file_id=file_id, name=name, size=size, md5=md5.lower(),
                url=f"{download_url.rstrip('/')}/{file_id}{query}",
            )
        )
    try:
        _check_unique(files, where=f"figshare registry {path}")
    except FigshareAPIError as exc:
        raise FigshareRegistryError(str(exc)) from None
    return files


def remote_files(settings: FigshareSettings) -> list[RemoteFile]:
    """The files to download: the article's listing, or else the private-link registry."""
    if settings.article_id is not None:
        return list_article_files(
            settings.article_id, api_url=settings.api_url, download_url=settings.download_url,
            page_size=settings.page_size, retries=settings.retries,
            backoff_s=settings.backoff_s, timeout_s=settings.timeout_s,
        )
    if settings.private_link:
        return read_registry(
            settings.registry, download_url=settings.download_url,
            private_link=settings.private_link,
        )
    raise FigshareRegistryError(
        "data.figshare names no files: set data.figshare.article_id (public article) or "
        "data.figshare.private_link with a filled registry CSV"
    )


# --------------------------------------------------------------------------
# Downloading one file


def file_md5(path: str | os.PathLike[str], *, chunk_bytes: int = 1 << 20) -> str:
    """MD5 of a file as 32 lower-case hex digits."""
    digest = hashlib.md5(usedforsecurity=False)
    with open(path, "rb") as fh:
        while chunk := fh.read(chunk_bytes):
            digest.update(chunk)
    return digest.hexdigest()


def _open_output(path: str):
    """Open the temporary file pooch gives us (a seam for the disk-full tests)."""
    return open(path, "wb")  # noqa: SIM115 - closed by _GuardedWriter.close


class _GuardedWriter:
    """File-like object for pooch's HTTPDownloader: counts bytes, hashes, tags write errors."""

    def __init__(self, raw):
        self._raw = raw
        self.bytes_written = 0
        self.md5 = hashlib.md5(usedforsecurity=False)

    def write(self, data: bytes) -> int:
        try:
            n = self._raw.write(data)
        except OSError as exc:
            raise _LocalWriteError(exc) from exc
        self.bytes_written += len(data)
        self.md5.update(data)
        return n

    def flush(self) -> None:
        try:
            self._raw.flush()
        except OSError as exc:
            raise _LocalWriteError(exc) from exc

    def close(self) -> None:
        try:
            self._raw.close()
        except OSError as exc:
            raise _LocalWriteError(exc) from exc


class _LogProgress:
    """Progress object in pooch's protocol (``total``, ``update``, ``reset``, ``close``) that logs."""

    def __init__(self, name: str):
        self.name = name
        self.total = 0
        self._done = 0
        self._next_decile = 1

    def update(self, n: int) -> None:
        self._done += n
        if self.total <= 0:
            return
        fraction = min(self._done / self.total, 1.0)
        while self._next_decile <= 10 and fraction >= self._next_decile / 10:
            log.info("  %s: %d %%", self.name, self._next_decile * 10)
            self._next_decile += 1

    def reset(self) -> None:
        self._done = 0

    def close(self) -> None:
        pass


def _progressbar(name: str):
    """pooch's tqdm bar on a terminal when tqdm is installed, else log lines."""
    try:
        import tqdm  # noqa: F401
    except ImportError:
        return _LogProgress(name)
    return True if sys.stderr.isatty() else _LogProgress(name)


class _CheckingDownloader:
    """One attempt through :class:`pooch.HTTPDownloader`, with the size checked before the hash."""

    def __init__(self, remote: RemoteFile, *, timeout_s: float):
        self.remote = remote
        self.timeout_s = timeout_s
        self.writer: _GuardedWriter | None = None

    def __call__(self, url: str, output_file: str, pooch_instance) -> None:
        import pooch

        downloader = pooch.HTTPDownloader(
            progressbar=_progressbar(self.remote.name), chunk_size=1 << 16,
            timeout=self.timeout_s, headers={"User-Agent": "vprun"},
        )
        self.writer = _GuardedWriter(_open_output(output_file))
        try:
            downloader(url, self.writer, pooch_instance)
        finally:
            self.writer.close()
        got, want = self.writer.bytes_written, self.remote.size
        if want is not None and got < want:
            raise _TruncatedTransfer(f"transfer ended after {got} of {want} bytes")


def _classify_attempt(remote: RemoteFile, staging: Path, *, timeout_s: float) -> Path:
    """One download attempt into ``staging``; failures mapped to transient or final errors."""
    import pooch
    import requests

    downloader = _CheckingDownloader(remote, timeout_s=timeout_s)
    label = f"figshare file {remote.name!r} (id {remote.file_id})"
    try:
        return Path(
            pooch.retrieve(
                remote.url, known_hash=f"md5:{remote.md5}", fname=remote.name,
                path=staging, downloader=downloader,
            )
        )
    except requests.HTTPError as exc:
        status = exc.response.status_code if exc.response is not None else None
        reason = exc.response.reason if exc.response is not None else str(exc)
        if status is not None and (status >= 500 or status in RETRYABLE_STATUS):
            raise _TransientError(f"HTTP {status} {reason}") from None
        hint = (
            " (the private link token may be wrong or expired)"
            if status in (401, 403) else " (check the file id in the registry or article)"
        )
        raise FigshareHTTPError(
            f"cannot download {label} from {remote.url}: HTTP {status} {reason}, "
            f"not retried{hint}"
        ) from None
    except (
        requests.ConnectionError,
        requests.Timeout,
        requests.exceptions.ChunkedEncodingError,
        requests.exceptions.ContentDecodingError,
        _TruncatedTransfer,
    ) as exc:
        raise _TransientError(f"{type(exc).__name__}: {exc}") from None
    except requests.RequestException as exc:
        raise FigshareHTTPError(
            f"cannot download {label} from {remote.url}: {type(exc).__name__}: {exc}"
        ) from None
    except _LocalWriteError as exc:
        code = errno.errorcode.get(exc.error.errno or 0, "?")
        advice = (
            "the disk is full: free space and rerun (verified files are kept, "
            "this one starts again)"
            if exc.error.errno == errno.ENOSPC else "check the download folder"
        )
        raise FigshareDownloadError(
            f"cannot write {label} into {staging} ({code}: {exc.error.strerror or exc}); "
            f"{advice}; nothing was kept under its final name"
        ) from None
    except ValueError as exc:
        if "does not match the known hash" not in str(exc):
            raise
        got = downloader.writer.md5.hexdigest() if downloader.writer else "?"
        raise FigshareDownloadError(
            f"md5 mismatch for {label} from {remote.url}: expected {remote.md5}, got {got} "
            f"({downloader.writer.bytes_written if downloader.writer else '?'} bytes); "
            "the download was deleted and not retried (the same URL serves the same bytes); "
            "check the md5 in the registry or on figshare"
        ) from None


def download_file(
    remote: RemoteFile,
    dest_dir: str | os.PathLike[str],
    *,
    staging_dir: str | os.PathLike[str],
    retries: int = 4,
    backoff_s: float = 1.0,
    timeout_s: float = 60.0,
) -> str:
    """Download one file into ``dest_dir`` unless a verified copy is there.

    Parameters
    ----------
    remote
        The file (name, URL, expected md5 and size).
    dest_dir
        Folder of verified files; ``dest_dir / remote.name`` appears only after its md5 matched.
    staging_dir
        Folder where pooch streams (same file system as ``dest_dir``).
    retries, backoff_s, timeout_s
        Retry policy (attempts, first wait in s doubling each time, request timeout in s).

    Returns
    -------
    str
        ``"verified"`` if an existing file already had the right md5, ``"downloaded"`` otherwise.

    Raises
    ------
    FigshareHTTPError
        On 404/403 and other non-retryable statuses (names the file and URL).
    FigshareDownloadError
        On an md5 mismatch, a full disk, or when every attempt failed.
    """
    dest_dir, staging = Path(dest_dir), Path(staging_dir)
    final = dest_dir / remote.name
    if final.is_file():
        if file_md5(final) == remote.md5:
            log.info("%s: already downloaded, md5 verified, skipped", remote.name)
            return "verified"
        log.info("%s: present but md5 differs; removed, downloading again", remote.name)
        final.unlink()
    dest_dir.mkdir(parents=True, exist_ok=True)
    staging.mkdir(parents=True, exist_ok=True)
    size = "unknown size" if remote.size is None else f"{remote.size} bytes"
    log.info("%s: downloading %s from %s", remote.name, size, remote.url)
    try:
        staged = _with_retries(
            lambda: _classify_attempt(remote, staging, timeout_s=timeout_s),
            what=f"downloading figshare file {remote.name!r} (id {remote.file_id})",
            url=remote.url, retries=retries, backoff_s=backoff_s,
        )
        os.replace(staged, final)
    finally:
        (staging / remote.name).unlink(missing_ok=True)
    log.info("%s: downloaded, md5 %s verified", remote.name, remote.md5)
    return "downloaded"


# --------------------------------------------------------------------------
# Everything


def _clean_staging(staging: Path) -> None:
    if staging.exists():
        shutil.rmtree(staging)


def download_figshare(
    settings: FigshareSettings | Mapping[str, Any],
    out_dir: str | os.PathLike[str],
    *,
    manifest: str | os.PathLike[str] | None = None,
) -> pd.DataFrame:
    """Download and verify every file; write the manifest last.

    Parameters
    ----------
    settings
        :class:`FigshareSettings` or the ``data.figshare`` config section.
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
    if not isinstance(settings, FigshareSettings):
        settings = FigshareSettings.from_config(settings)
    out_dir = Path(out_dir)
    manifest = Path(manifest) if manifest is not None else out_dir / "MANIFEST.csv"
    manifest.unlink(missing_ok=True)
    files = remote_files(settings)
    dest, staging = out_dir / FILES_DIR, out_dir / STAGING_DIR
    _clean_staging(staging)  # leftovers of a killed run: those files start clean
    total = sum(f.size or 0 for f in files)
    log.info("%d figshare files, %.1f MB in total, into %s", len(files), total / 1e6, dest)
    counts = {"verified": 0, "downloaded": 0}
    try:
        for number, remote in enumerate(files, start=1):
            log.info("file %d of %d: %s", number, len(files), remote.name)
            status = download_file(
                remote, dest, staging_dir=staging, retries=settings.retries,
                backoff_s=settings.backoff_s, timeout_s=settings.timeout_s,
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
        counts["downloaded"], counts["verified"], manifest,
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

