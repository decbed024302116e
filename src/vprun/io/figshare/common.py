"""What the figshare modules share: constants, errors, :class:`FigshareSettings`,
:class:`RemoteFile` and the parsing of figshare DOIs."""

from __future__ import annotations

import logging
import re
import time
import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

log = logging.getLogger("vprun.io.figshare")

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
# File names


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


# --------------------------------------------------------------------------
# figshare DOIs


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
