"""The registry CSV of a private share link (``id, name, md5, size``), the list of files to
download, and ``python -m vprun figshare registry``."""

from __future__ import annotations

import csv
import json
import os
import sys
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path
from typing import Any

from vprun.io.figshare.api import (
    _check_unique,
    _file_from_record,
    _records,
    list_article_files_with,
    list_doi_files,
)
from vprun.io.figshare.common import (
    _MD5_RE,
    FigshareAPIError,
    FigshareError,
    FigshareRegistryError,
    FigshareSettings,
    RemoteFile,
    check_file_name,
    log,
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
        return list_article_files_with(settings.article_id, settings)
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
