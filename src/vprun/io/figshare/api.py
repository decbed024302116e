"""The figshare REST API v2: bounded JSON answers with retries, file names, and the listing
of an article's files (by article id or DOI)."""

from __future__ import annotations

import http.client
import json
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Sequence
from typing import Any

from vprun.io.figshare import common
from vprun.io.figshare.common import (
    _MD5_RE,
    _READ_PIECE,
    _T,
    MAX_PAGES,
    RETRYABLE_STATUS,
    FigshareAPIError,
    FigshareDownloadError,
    FigshareHTTPError,
    FigshareSettings,
    RemoteFile,
    _TransientError,
    _unversioned_doi,
    check_file_name,
    log,
    parse_figshare_doi,
)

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
            (wait or common._sleep)(delay)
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


def list_article_files_with(article_id: int, settings: FigshareSettings) -> list[RemoteFile]:
    """:func:`list_article_files` with the URLs, paging, retries and bounds of ``settings``."""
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
        return list_article_files_with(article_id, settings)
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
