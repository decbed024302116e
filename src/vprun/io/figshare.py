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
import socket
import sys
import threading
import time
import unicodedata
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
#: Longest file name (UTF-8 bytes) accepted before the download folder exists;
#: NAME_MAX of Linux, macOS and Windows file systems. The folder's own limit
#: (``os.pathconf(..., "PC_NAME_MAX")``) is checked again before downloading.
NAME_MAX_BYTES = 255
#: Unicode categories refused in file names: controls (newline, CR, tab, ...),
#: format characters (the bidirectional overrides U+202A-U+202E, U+2066-U+2069,
#: zero-width characters), line/paragraph separators, surrogates, private use
#: and unassigned code points.
_BAD_NAME_CATEGORIES = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs", "Co", "Cn"})
#: Bytes read from an API answer per call (a piece, never the whole answer).
_READ_PIECE = 1 << 16

_MD5_RE = re.compile(r"^[0-9a-fA-F]{32}\Z")  # \Z: "$" would accept a final newline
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
    doi
        DOI of the published article (``10.6084/m9.figshare.<id>[.v<n>]``), or ``None``.
    deadline_s
        Seconds one file (all its attempts) or one API page may take in total.
    size_slack_bytes
        Bytes a body may exceed the listed size by before the transfer is stopped.
    max_listing_bytes
        Largest API answer (one listing page, one article record) read, in bytes.
    max_member_bytes
        Largest uncompressed size of one zip member (bytes), checked before extraction.
    max_compression_ratio
        Largest uncompressed/compressed size ratio of a zip member above 1 MiB.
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
    doi: str | None = None
    deadline_s: float = 1800.0
    size_slack_bytes: int = 65536
    max_listing_bytes: int = 16 * 1024 * 1024
    max_member_bytes: int = 1024 * 1024 * 1024
    max_compression_ratio: float = 200.0

    def __post_init__(self):
        if not isinstance(self.retries, int) or self.retries < 1:
            raise ValueError(f"retries must be an integer >= 1, got {self.retries!r}")
        if not (isinstance(self.backoff_s, int | float) and self.backoff_s >= 0):
            raise ValueError(f"backoff_s must be a number >= 0, got {self.backoff_s!r}")
        if not (isinstance(self.timeout_s, int | float) and self.timeout_s > 0):
            raise ValueError(f"timeout_s must be a number > 0, got {self.timeout_s!r}")
        if not isinstance(self.page_size, int) or not 1 <= self.page_size <= 1000:
            raise ValueError(f"page_size must be an integer in 1..1000, got {self.page_size!r}")
        if not (isinstance(self.deadline_s, int | float) and self.deadline_s > 0):
            raise ValueError(f"deadline_s must be a number > 0, got {self.deadline_s!r}")
        for key in ("size_slack_bytes", "max_listing_bytes", "max_member_bytes"):
            value = getattr(self, key)
            if not (isinstance(value, int) and not isinstance(value, bool) and value >= 0):
                raise ValueError(f"{key} must be an integer >= 0, got {value!r}")
        if not (
            isinstance(self.max_compression_ratio, int | float) and self.max_compression_ratio >= 1
        ):
            raise ValueError(
                f"max_compression_ratio must be a number >= 1, got {self.max_compression_ratio!r}"
            )
        if self.doi is not None:
            parse_figshare_doi(self.doi)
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
            raise ValueError(f"unknown data.figshare keys {unknown}; allowed: {sorted(known)}")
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
    attempt: Callable[[], _T],
    *,
    what: str,
    url: str,
    retries: int,
    backoff_s: float,
    wait: Callable[[float], None] | None = None,
) -> _T:
    """Call ``attempt`` up to ``retries`` times, backing off exponentially on transient errors.

    ``wait(delay)`` does the waiting (default: sleep); it may raise to stop early.
    """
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
                what,
                number,
                retries,
                exc,
                delay,
            )
            (wait or _sleep)(delay)
            delay *= 2
    raise AssertionError("unreachable")  # pragma: no cover


# --------------------------------------------------------------------------
# Listing through the API (urllib: a small JSON answer needs no streaming)


class _Deadline:
    """A point in time (monotonic clock) by which something must be done."""

    def __init__(self, seconds: float):
        self.seconds = float(seconds)
        self.at = time.monotonic() + self.seconds

    def left(self) -> float:
        return self.at - time.monotonic()

    def passed(self) -> bool:
        return self.left() <= 0


def _read_bounded(response, *, url: str, max_bytes: int, deadline: _Deadline) -> bytes:
    """Read an HTTP answer in pieces, refusing more than ``max_bytes`` or a passed deadline.

    ``read1`` returns what one receive gave, so a slow drip still comes back here
    between pieces and the deadline is checked; the whole answer is never asked for.
    """
    announced = response.headers.get("Content-Length")
    if announced is not None and announced.isdigit() and int(announced) > max_bytes:
        raise FigshareAPIError(
            f"figshare API answer for {url} announces {int(announced)} bytes, more than "
            f"data.figshare.max_listing_bytes = {max_bytes}; not read"
        )
    pieces: list[bytes] = []
    total = 0
    while piece := response.read1(_READ_PIECE):
        total += len(piece)
        if total > max_bytes:
            raise FigshareAPIError(
                f"figshare API answer for {url} is larger than data.figshare.max_listing_bytes "
                f"= {max_bytes} bytes; stopped reading after {total} bytes"
            )
        if deadline.passed():
            raise _TransientError(
                f"answer not complete after data.figshare.deadline_s = {deadline.seconds:g} s "
                f"({total} bytes read)"
            )
        pieces.append(piece)
    return b"".join(pieces)


def _get_json(
    url: str,
    *,
    timeout_s: float,
    max_bytes: int = FigshareSettings.max_listing_bytes,
    deadline_s: float = FigshareSettings.deadline_s,
) -> Any:
    """One GET of a JSON document; transient failures raise :class:`_TransientError`.

    The answer is read in pieces of 64 KiB and refused beyond ``max_bytes``
    (:class:`FigshareAPIError`, not retried: the same URL gives the same answer).
    """
    request = urllib.request.Request(
        url, headers={"Accept": "application/json", "User-Agent": "vprun"}
    )
    deadline = _Deadline(deadline_s)
    try:
        with urllib.request.urlopen(request, timeout=timeout_s) as response:
            body = _read_bounded(response, url=url, max_bytes=max_bytes, deadline=deadline)
    except urllib.error.HTTPError as exc:
        if exc.code >= 500 or exc.code in RETRYABLE_STATUS:
            raise _TransientError(f"HTTP {exc.code} {exc.reason}") from None
        raise FigshareHTTPError(
            f"figshare API answered HTTP {exc.code} {exc.reason} for {url} (not retried); "
            "check data.figshare.article_id, data.figshare.doi and data.figshare.api_url"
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


def check_file_name(name: str, *, where: str, max_bytes: int = NAME_MAX_BYTES) -> str:
    """Return ``name`` if it is a plain, printable file name that fits the file system.

    Raises
    ------
    FigshareAPIError
        If the name is empty, hidden, holds a folder separator, a control or
        bidirectional-formatting character (newline, CR, tab, U+202E ...), or is
        longer than ``max_bytes`` in UTF-8. The message shows the name with ``repr``.
    """
    problem = None
    if not isinstance(name, str) or not name:
        problem = "is empty"
    elif name in (".", "..") or name.startswith("."):
        problem = "is hidden or a folder reference"
    elif "/" in name or "\\" in name:
        problem = "holds a folder separator"
    else:
        bad = sorted({c for c in name if unicodedata.category(c) in _BAD_NAME_CATEGORIES})
        if bad:
            codes = ", ".join(f"U+{ord(c):04X} {unicodedata.name(c, 'control')}" for c in bad)
            problem = f"holds control or bidirectional-formatting characters ({codes})"
        elif len(name.encode("utf-8")) > max_bytes:
            problem = (
                f"is {len(name.encode('utf-8'))} bytes long (UTF-8); the file system allows "
                f"at most {max_bytes}"
            )
    if problem is not None:
        raise FigshareAPIError(
            f"{where}: file name {name!r} {problem}; it is not a plain file name "
            "(no folders, not hidden, printable, short enough), so it is refused"
        )
    return name


def _file_from_record(record: Any, *, where: str, download_url: str, query: str) -> RemoteFile:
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
    check_file_name(name, where=where)
    url = f"{download_url.rstrip('/')}/{file_id}{query}"
    return RemoteFile(file_id=file_id, name=name, size=size, md5=md5.lower(), url=url)


def _records(records: Any, *, url: str) -> list:
    if not isinstance(records, list):
        keys = f" with keys {sorted(records)[:10]}" if isinstance(records, dict) else ""
        raise FigshareAPIError(
            f"figshare API answer for {url} has the wrong shape: expected a JSON list of "
            f"file records (id, name, size, computed_md5), got a {type(records).__name__}{keys}"
        )
    return records


def list_article_files(
    article_id: int,
    *,
    api_url: str,
    download_url: str,
    page_size: int = 100,
    retries: int = 4,
    backoff_s: float = 1.0,
    timeout_s: float = 60.0,
    max_listing_bytes: int = FigshareSettings.max_listing_bytes,
    deadline_s: float = FigshareSettings.deadline_s,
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
    max_listing_bytes, deadline_s
        Largest answer read per page (bytes) and the time one page may take (s).

    Returns
    -------
    list of RemoteFile
        In the order the API lists them.

    Raises
    ------
    FigshareAPIError
        If a page is not a JSON list of file records, is larger than
        ``max_listing_bytes``, a record lacks a field or has an unusable name,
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
        records = _records(
            _with_retries(
                lambda url=url: _get_json(
                    url, timeout_s=timeout_s, max_bytes=max_listing_bytes, deadline_s=deadline_s
                ),
                what=f"listing figshare article {article_id} (page {page})",
                url=url,
                retries=retries,
                backoff_s=backoff_s,
            ),
            url=url,
        )
        files.extend(
            _file_from_record(
                rec,
                where=f"figshare API answer for {url}, record {i}",
                download_url=download_url,
                query="",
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


# figshare mints DOIs that end in the article id and, for a version, ".v<n>":
# 10.6084/m9.figshare.14763051.v1, 10.25405/data.ncl.12345678.v2 (institutional portals).
_DOI_RE = re.compile(r"^(10\.\d{4,9}/\S*?\.)(\d+)(?:\.v(\d+))?$", re.IGNORECASE)


def _strip_doi_prefix(doi: str) -> str:
    bare = str(doi).strip()
    for prefix in ("https://doi.org/", "http://doi.org/", "https://dx.doi.org/", "doi:"):
        if bare.lower().startswith(prefix):
            return bare[len(prefix) :]
    return bare


def parse_figshare_doi(doi: str) -> tuple[int, int | None]:
    """``(article_id, version or None)`` from a figshare DOI.

    Accepts the bare DOI (``10.6084/m9.figshare.14763051.v1``) and the forms
    ``doi:...`` and ``https://doi.org/...``.

    Raises
    ------
    ValueError
        If the DOI does not end in ``.<article id>[.v<version>]`` as figshare's do.
    """
    match = _DOI_RE.match(_strip_doi_prefix(doi))
    if match is None:
        raise ValueError(
            f"data.figshare.doi {doi!r} is not a figshare DOI: figshare DOIs end in "
            "'.<article id>' or '.<article id>.v<version>', e.g. 10.6084/m9.figshare.14763051.v1; "
            "set data.figshare.article_id instead if the article id is known"
        )
    version = int(match.group(3)) if match.group(3) else None
    return int(match.group(2)), version


def _unversioned_doi(doi: str) -> str:
    """The DOI without its ``.v<n>`` suffix, lower case (DOIs are case-insensitive)."""
    match = _DOI_RE.match(_strip_doi_prefix(doi))
    return f"{match.group(1)}{match.group(2)}".lower() if match else _strip_doi_prefix(doi).lower()


def list_doi_files(doi: str, settings: FigshareSettings) -> list[RemoteFile]:
    """List the files of the published article a figshare DOI names.

    The article id (and version) come from the DOI; the article record read from
    ``{api_url}/articles/{id}`` (or ``.../versions/{v}``) must carry the same DOI,
    so a DOI that merely looks like figshare's never selects another article. A
    versioned DOI lists that version's files (from its record, as pooch does); an
    unversioned one lists the latest files page by page.
    """
    article_id, version = parse_figshare_doi(doi)
    api = settings.api_url.rstrip("/")
    url = f"{api}/articles/{article_id}" + (f"/versions/{version}" if version else "")
    log.info("figshare DOI %s: reading the article record %s", doi, url)
    record = _with_retries(
        lambda: _get_json(
            url,
            timeout_s=settings.timeout_s,
            max_bytes=settings.max_listing_bytes,
            deadline_s=settings.deadline_s,
        ),
        what=f"reading figshare article {article_id} for DOI {doi}",
        url=url,
        retries=settings.retries,
        backoff_s=settings.backoff_s,
    )
    if not isinstance(record, dict):
        raise FigshareAPIError(
            f"figshare API answer for {url} has the wrong shape: expected a JSON object "
            f"(an article record), got a {type(record).__name__}"
        )
    got = record.get("doi")
    if not (isinstance(got, str) and _unversioned_doi(got) == _unversioned_doi(doi)):
        raise FigshareAPIError(
            f"figshare article {article_id} ({url}) has DOI {got!r}, not {doi!r}; "
            "check data.figshare.doi"
        )
    if version is None:
        return list_article_files(
            article_id,
            api_url=settings.api_url,
            download_url=settings.download_url,
            page_size=settings.page_size,
            retries=settings.retries,
            backoff_s=settings.backoff_s,
            timeout_s=settings.timeout_s,
            max_listing_bytes=settings.max_listing_bytes,
            deadline_s=settings.deadline_s,
        )
    records = _records(record.get("files"), url=f"{url} (field 'files')")
    files = [
        _file_from_record(
            rec,
            where=f"figshare API answer for {url}, file {i}",
            download_url=settings.download_url,
            query="",
        )
        for i, rec in enumerate(records)
    ]
    if not files:
        raise FigshareAPIError(
            f"figshare article {article_id} version {version} lists no files ({url})"
        )
    _check_unique(files, where=f"figshare article {article_id} version {version}")
    log.info("figshare DOI %s lists %d files", doi, len(files))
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
        # Only spaces are stripped: a newline, CR or tab in a name is refused, not hidden.
        raw_id, name, md5, raw_size = (c.strip(" ") for c in row)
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
            check_file_name(name, where=where)
        except FigshareAPIError as exc:
            raise FigshareRegistryError(str(exc)) from None
        files.append(
            RemoteFile(
                file_id=file_id,
                name=name,
                size=size,
                md5=md5.lower(),
                url=f"{download_url.rstrip('/')}/{file_id}{query}",
            )
        )
    try:
        _check_unique(files, where=f"figshare registry {path}")
    except FigshareAPIError as exc:
        raise FigshareRegistryError(str(exc)) from None
    return files


def registry_from_listing(
    listing: str | os.PathLike[str], *, max_bytes: int = FigshareSettings.max_listing_bytes
) -> list[dict[str, Any]]:
    """Registry rows (``id, name, md5, size``) from a saved figshare file listing.

    Parameters
    ----------
    listing
        A JSON file holding a list of figshare file records (``id``, ``name``,
        ``size``, ``computed_md5`` or ``supplied_md5``), or an object whose
        ``files`` field is such a list (an article record). This is what the
        share page loads and what the owner's ``GET /account/articles/{id}/files``
        answers (see ``docs/figshare.md``).
    max_bytes
        Largest listing read (bytes).

    Raises
    ------
    FigshareRegistryError
        If the file is missing, too large, not JSON, or a record is unusable
        (the message names the record and the field).
    """
    path = Path(listing)
    if not path.is_file():
        raise FigshareRegistryError(f"figshare listing {path} does not exist")
    size = path.stat().st_size
    if size > max_bytes:
        raise FigshareRegistryError(
            f"figshare listing {path} is {size} bytes, more than {max_bytes} "
            "(data.figshare.max_listing_bytes); not read"
        )
    try:
        data = json.loads(path.read_bytes())
    except ValueError as exc:
        raise FigshareRegistryError(f"figshare listing {path} is not JSON: {exc}") from None
    if isinstance(data, dict) and "files" in data:
        data = data["files"]
    try:
        records = _records(data, url=str(path))
        files = [
            _file_from_record(
                rec,
                where=f"figshare listing {path}, record {i}",
                download_url="https://figshare.com/ndownloader/files",
                query="",
            )
            for i, rec in enumerate(records)
        ]
        if not files:
            raise FigshareAPIError(f"figshare listing {path} lists no files")
        _check_unique(files, where=f"figshare listing {path}")
    except FigshareAPIError as exc:
        raise FigshareRegistryError(
            str(exc).replace("figshare API answer for ", "figshare listing ")
        ) from None
    return [
        {"id": f.file_id, "name": f.name, "md5": f.md5, "size": f.size}
        for f in sorted(files, key=lambda f: f.name)
    ]


def write_registry(
    listing: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    max_bytes: int = FigshareSettings.max_listing_bytes,
) -> int:
    """Write the registry CSV ``out`` from a saved listing; return the number of files.

    The CSV is the one :func:`read_registry` reads: a comment line naming the
    listing, the header ``id,name,md5,size``, one row per file sorted by name.
    It is written atomically and read back through :func:`read_registry` first,
    so a registry that the download would refuse is never left in place.
    """
    from vprun.outputs import atomic_path

    rows = registry_from_listing(listing, max_bytes=max_bytes)
    out = Path(out)
    with atomic_path(out) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write(
                f"# figshare registry written by `python -m vprun figshare registry` from {Path(listing).name}\n"
            )
            writer = csv.writer(fh, lineterminator="\n")
            writer.writerow(REGISTRY_COLUMNS)
            for row in rows:
                writer.writerow([row[c] for c in REGISTRY_COLUMNS])
        read_registry(tmp, download_url="https://figshare.com/ndownloader/files", private_link="0")
    log.info("figshare registry %s: %d files from %s", out, len(rows), listing)
    return len(rows)


def remote_files(settings: FigshareSettings) -> list[RemoteFile]:
    """The files to download: the article's listing, the DOI's, or the private-link registry."""
    if settings.article_id is not None:
        return list_article_files(
            settings.article_id,
            api_url=settings.api_url,
            download_url=settings.download_url,
            page_size=settings.page_size,
            retries=settings.retries,
            backoff_s=settings.backoff_s,
            timeout_s=settings.timeout_s,
            max_listing_bytes=settings.max_listing_bytes,
            deadline_s=settings.deadline_s,
        )
    if settings.doi:
        return list_doi_files(settings.doi, settings)
    if settings.private_link:
        return read_registry(
            settings.registry,
            download_url=settings.download_url,
            private_link=settings.private_link,
        )
    raise FigshareRegistryError(
        "data.figshare names no files: set data.figshare.article_id or data.figshare.doi "
        "(public article) or data.figshare.private_link with a filled registry CSV"
    )


# --------------------------------------------------------------------------
# Downloading one file


def _open_output(path: str):
    """Open the temporary file pooch gives us (a seam for the disk-full tests)."""
    return open(path, "wb")  # noqa: SIM115 - closed by _GuardedWriter.close


class _Oversize(Exception):
    """The body is longer than the listed size plus the slack."""


class _DeadlinePassed(Exception):
    """The file was not complete within ``deadline_s``."""


class _GuardedWriter:
    """File-like object for pooch's HTTPDownloader: bounds, counts, hashes, tags write errors.

    ``limit`` is the listed size plus the slack: a chunk that would take the
    file beyond it is refused before it is written, so no byte beyond the
    limit ever reaches the disk.
    """

    def __init__(self, raw, *, limit: int | None = None):
        self._raw = raw
        self.limit = limit
        self.bytes_written = 0
        self.md5 = hashlib.md5(usedforsecurity=False)

    def write(self, data: bytes) -> int:
        if self.limit is not None and self.bytes_written + len(data) > self.limit:
            raise _Oversize(
                f"the server sent more than {self.limit} bytes "
                f"(at least {self.bytes_written + len(data)})"
            )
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


def _socket_of(response) -> socket.socket | None:
    """The socket under a streamed :class:`requests.Response` (urllib3 2 / http.client)."""
    fp = getattr(getattr(response, "raw", None), "_fp", None)  # http.client.HTTPResponse
    sock = getattr(getattr(getattr(fp, "fp", None), "raw", None), "_sock", None)  # SocketIO
    return sock if isinstance(sock, socket.socket) else None


class _CheckingDownloader:
    """One attempt through :class:`pooch.HTTPDownloader`, bounded in size and time.

    * A ``Content-Length`` above ``limit`` is refused before the body is read;
      :class:`_GuardedWriter` refuses a chunk that would pass ``limit``.
    * A watchdog shuts the socket down when ``deadline`` passes. pooch reads
      64 KiB chunks, and a read waits for the whole chunk, so a server that
      drips 1 byte/s never trips the per-read timeout; the shutdown ends the read.
    * After the body, a shortfall against the listed size is a truncated transfer.
    """

    def __init__(
        self, remote: RemoteFile, *, timeout_s: float, limit: int | None, deadline: _Deadline
    ):
        self.remote = remote
        self.timeout_s = timeout_s
        self.limit = limit
        self.deadline = deadline
        self.deadline_hit = False
        self.writer: _GuardedWriter | None = None
        self._watchdog: threading.Timer | None = None
        self._response = None

    def _on_response(self, response, *args, **kwargs):
        """requests response hook: check the announced length, arm the watchdog.

        Called for every response, redirects included (figshare's download links
        redirect to the storage host); only the final one carries the body.
        """
        if response.is_redirect:
            return response
        self._response = response
        announced = response.headers.get("Content-Length", "")
        if self.limit is not None and announced.isdigit() and int(announced) > self.limit:
            response.close()
            raise _Oversize(f"the server announces {int(announced)} bytes (Content-Length)")

        def expire():
            self.deadline_hit = True
            sock = _socket_of(response)
            try:
                if sock is not None:
                    sock.shutdown(socket.SHUT_RDWR)
                else:  # pragma: no cover - other transports
                    response.close()
            except OSError:
                pass

        if self._watchdog is not None:
            self._watchdog.cancel()
        self._watchdog = threading.Timer(max(self.deadline.left(), 0.0), expire)
        self._watchdog.name = f"vprun-deadline-{self.remote.file_id}"
        self._watchdog.daemon = True
        self._watchdog.start()
        return response

    def __call__(self, url: str, output_file: str, pooch_instance) -> None:
        import pooch

        if self.deadline.passed():
            self.deadline_hit = True
            raise _DeadlinePassed()
        downloader = pooch.HTTPDownloader(
            progressbar=_progressbar(self.remote.name),
            chunk_size=1 << 16,
            timeout=min(self.timeout_s, max(self.deadline.left(), 0.001)),
            headers={"User-Agent": "vprun"},
            hooks={"response": self._on_response},
        )
        self.writer = _GuardedWriter(_open_output(output_file), limit=self.limit)
        try:
            downloader(url, self.writer, pooch_instance)
        finally:
            if self._watchdog is not None:
                self._watchdog.cancel()
            if self._response is not None:
                # pooch leaves the response open when a write fails; closing it drops the
                # connection, so the server stops sending (the rest is never read).
                self._response.close()
            self.writer.close()
        if self.deadline_hit:
            raise _DeadlinePassed()
        got, want = self.writer.bytes_written, self.remote.size
        if want is not None and got < want:
            raise _TruncatedTransfer(f"transfer ended after {got} of {want} bytes")


def _classify_attempt(
    remote: RemoteFile,
    staging: Path,
    *,
    timeout_s: float,
    size_slack_bytes: int | None,
    deadline: _Deadline,
) -> Path:
    """One download attempt into ``staging``; failures mapped to transient or final errors."""
    import pooch
    import requests

    limit = (
        None if remote.size is None or size_slack_bytes is None else remote.size + size_slack_bytes
    )
    downloader = _CheckingDownloader(remote, timeout_s=timeout_s, limit=limit, deadline=deadline)
    label = f"figshare file {remote.name!r} (id {remote.file_id})"

    def deadline_error() -> FigshareDownloadError:
        got = downloader.writer.bytes_written if downloader.writer else 0
        return FigshareDownloadError(
            f"{label} from {remote.url} was not complete after data.figshare.deadline_s = "
            f"{deadline.seconds:g} s ({got} of {remote.size} bytes in the last attempt); "
            "the transfer was stopped and nothing was kept under its final name"
        )

    try:
        return Path(
            pooch.retrieve(
                remote.url,
                known_hash=f"md5:{remote.md5}",
                fname=remote.name,
                path=staging,
                downloader=downloader,
            )
        )
    except _Oversize as exc:
        raise FigshareDownloadError(
            f"{label} from {remote.url} is larger than listed: {exc}, but the listing says "
            f"{remote.size} bytes (+ data.figshare.size_slack_bytes = {size_slack_bytes}); "
            "the transfer was stopped, nothing beyond the limit was written and nothing was "
            "kept; not retried (check the size in the registry or on figshare)"
        ) from None
    except _DeadlinePassed:
        raise deadline_error() from None
    except requests.HTTPError as exc:
        status = exc.response.status_code if exc.response is not None else None
        reason = exc.response.reason if exc.response is not None else str(exc)
        if status is not None and (status >= 500 or status in RETRYABLE_STATUS):
            raise _TransientError(f"HTTP {status} {reason}") from None
        hint = (
            " (the private link token may be wrong or expired)"
            if status in (401, 403)
            else " (check the file id in the registry or article)"
        )
        raise FigshareHTTPError(
            f"cannot download {label} from {remote.url}: HTTP {status} {reason}, not retried{hint}"
        ) from None
    except (
        requests.ConnectionError,
        requests.Timeout,
        requests.exceptions.ChunkedEncodingError,
        requests.exceptions.ContentDecodingError,
        _TruncatedTransfer,
    ) as exc:
        if downloader.deadline_hit:
            raise deadline_error() from None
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
            if exc.error.errno == errno.ENOSPC
            else "check the download folder"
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
    deadline_s: float = FigshareSettings.deadline_s,
    size_slack_bytes: int | None = FigshareSettings.size_slack_bytes,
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
    deadline_s
        Seconds the file may take over all its attempts and waits.
    size_slack_bytes
        Bytes the body may exceed ``remote.size`` by; ``None``: no size bound.

    Returns
    -------
    str
        ``"verified"`` if an existing file already had the right md5, ``"downloaded"`` otherwise.

    Raises
    ------
    FigshareHTTPError
        On 404/403 and other non-retryable statuses (names the file and URL).
    FigshareDownloadError
        On an md5 mismatch, a body larger than listed, a passed deadline, a full
        disk, or when every attempt failed.
    """
    from pooch.core import download_action

    dest_dir, staging = Path(dest_dir), Path(staging_dir)
    final = dest_dir / remote.name
    # pooch's cache check (the one pooch.retrieve runs): "fetch" = present with the right hash.
    action, _ = download_action(final, f"md5:{remote.md5}")
    if action == "fetch":
        log.info("%s: already downloaded, md5 verified, skipped", remote.name)
        return "verified"
    if action == "update":
        log.info("%s: present but md5 differs; removed, downloading again", remote.name)
        final.unlink()
    dest_dir.mkdir(parents=True, exist_ok=True)
    staging.mkdir(parents=True, exist_ok=True)
    size = "unknown size" if remote.size is None else f"{remote.size} bytes"
    log.info("%s: downloading %s from %s", remote.name, size, remote.url)
    deadline = _Deadline(deadline_s)
    what = f"downloading figshare file {remote.name!r} (id {remote.file_id})"

    def wait(delay: float) -> None:
        if delay >= deadline.left():
            raise FigshareDownloadError(
                f"{what}: the next attempt would start after data.figshare.deadline_s = "
                f"{deadline.seconds:g} s; giving up on {remote.url}"
            )
        _sleep(delay)

    try:
        staged = _with_retries(
            lambda: _classify_attempt(
                remote,
                staging,
                timeout_s=timeout_s,
                size_slack_bytes=size_slack_bytes,
                deadline=deadline,
            ),
            what=what,
            url=remote.url,
            retries=retries,
            backoff_s=backoff_s,
            wait=wait,
        )
        os.replace(staged, final)
    finally:
        (staging / remote.name).unlink(missing_ok=True)
    log.info("%s: downloaded, md5 %s verified", remote.name, remote.md5)
    return "downloaded"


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


# --------------------------------------------------------------------------
# Command line: python -m vprun figshare registry LISTING [-o REGISTRY]


def add_figshare_cli(subparsers) -> None:
    """Add ``figshare registry`` to the ``python -m vprun`` argument parser."""
    p_figshare = subparsers.add_parser(
        "figshare", help="figshare helpers (figshare registry: write the private-link registry)"
    )
    figshare_sub = p_figshare.add_subparsers(dest="figshare_command", required=True)
    p_registry = figshare_sub.add_parser(
        "registry",
        help="write the registry CSV (id, name, md5, size) from a saved figshare file listing",
        description=(
            "Write the registry CSV that data.figshare.private_link downloads need, from a "
            "saved JSON list of figshare file records (id, name, size, computed_md5), or an "
            "article record with a 'files' field. See docs/figshare.md."
        ),
    )
    p_registry.add_argument("listing", help="saved listing, e.g. share-files.json")
    p_registry.add_argument(
        "-o",
        "--output",
        default="data/figshare_registry.csv",
        help="registry to write (default: data/figshare_registry.csv)",
    )
    p_registry.add_argument(
        "--max-bytes",
        type=int,
        default=FigshareSettings.max_listing_bytes,
        help="largest listing read, in bytes (default: %(default)s)",
    )
    p_registry.set_defaults(run=_cli_registry)


def _cli_registry(args) -> int:
    try:
        n = write_registry(args.listing, args.output, max_bytes=args.max_bytes)
    except (FigshareError, OSError) as exc:
        print(f"vprun figshare registry: {exc}", file=sys.stderr)
        return 1
    print(f"{args.output}: {n} files (id, name, md5, size) from {args.listing}")
    return 0
