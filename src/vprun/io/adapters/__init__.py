"""Adapters: turn a downloaded dataset into a contract folder (docs/data-contract.md §1).

The figshare files are not in the contract's format, and their exact layout
cannot be known without them. An adapter therefore states the layout it
expects, checks the download against it, and converts only a download that
matches. A download that does not match stops with
``figshare layout not recognised: found …; expected …`` — never with a
guessed mapping.

Interface of an adapter (see :class:`Adapter`):

``name``
    registry key (``data.figshare.adapter``);
``expected``
    one paragraph describing the layout it converts;
``problems(files) -> list[str]``
    what in the file list does not fit (empty when it fits);
``detect(files) -> bool``
    ``not problems(files)``;
``convert(raw_dir, out_dir)``
    writes ``subjects.csv``, the C3D files and, last, ``trials.csv`` into ``out_dir``.

``files`` are POSIX paths relative to the raw folder. :func:`adapt_download`
is what the workflow calls: it lists the downloaded files (from the figshare
manifest), unpacks ``.zip`` archives into a scratch folder so that their
members are listed as ``<archive>.zip/<member>``, runs the adapter into a
fresh folder and only then swaps that folder into place, so a failed
conversion leaves no half-written dataset behind.

Archives are checked before anything is extracted (:mod:`.archives`, :class:`ZipLimits`,
config ``data.figshare.max_member_bytes`` and ``max_compression_ratio``):
every member's declared uncompressed size and compression ratio, encryption
and compression method, and its name (no control or bidirectional characters,
each part short enough for the file system). A member that fails gives an
:class:`AdapterError` naming the archive and the member; extraction then
copies at most the declared size, so a member that inflates beyond what its
header says is refused too.
"""

from __future__ import annotations

import logging
import os
import shutil
import tempfile
from collections import Counter
from collections.abc import Sequence
from pathlib import Path, PurePosixPath
from typing import Protocol, runtime_checkable

from vprun.io.adapters.archives import ZipLimits, list_files
from vprun.io.adapters.errors import AdapterError, LayoutNotRecognisedError

__all__ = [
    "ADAPTERS",
    "Adapter",
    "AdapterError",
    "LayoutNotRecognisedError",
    "ZipLimits",
    "adapt_download",
    "describe_files",
    "get_adapter",
    "layout_error",
    "list_files",
    "register",
]

log = logging.getLogger(__name__)


@runtime_checkable
class Adapter(Protocol):
    """What every adapter provides (see the module docstring)."""

    name: str
    expected: str

    def problems(self, files: Sequence[str]) -> list[str]: ...

    def detect(self, files: Sequence[str]) -> bool: ...

    def convert(self, raw_dir: Path, out_dir: Path) -> None: ...


#: Registered adapters by name.
ADAPTERS: dict[str, Adapter] = {}


def register(adapter: Adapter) -> Adapter:
    """Add ``adapter`` to :data:`ADAPTERS` under ``adapter.name``."""
    if not isinstance(adapter, Adapter):
        raise TypeError(f"{adapter!r} does not provide the adapter interface")
    if adapter.name in ADAPTERS:
        raise ValueError(f"an adapter named {adapter.name!r} is already registered")
    ADAPTERS[adapter.name] = adapter
    return adapter


def get_adapter(name: str) -> Adapter:
    """The registered adapter ``name`` (clear error listing the known ones)."""
    try:
        return ADAPTERS[name]
    except KeyError:
        raise ValueError(
            f"unknown adapter {name!r}; registered adapters: {', '.join(sorted(ADAPTERS))}"
        ) from None


def describe_files(files: Sequence[str], *, limit: int = 12) -> str:
    """Short summary of a file list: count, counts by extension, the first names."""
    if not files:
        return "no files"
    by_ext = Counter(PurePosixPath(f).suffix.lower() or "(no extension)" for f in files)
    kinds = ", ".join(f"{n} {ext}" for ext, n in sorted(by_ext.items()))
    shown = ", ".join(sorted(files)[:limit])
    more = f", … ({len(files) - limit} more)" if len(files) > limit else ""
    return f"{len(files)} file{'s' if len(files) != 1 else ''} ({kinds}): {shown}{more}"


def layout_error(adapter: Adapter, files: Sequence[str]) -> LayoutNotRecognisedError:
    """The error for a download that ``adapter`` does not recognise."""
    problems = adapter.problems(files)
    why = "; ".join(problems) if problems else "no reason given"
    return LayoutNotRecognisedError(
        f"figshare layout not recognised: found {describe_files(files)}; "
        f"adapter {adapter.name!r} expected {adapter.expected}; not matching: {why}. "
        "Nothing was converted: write an adapter for this layout in src/vprun/io/adapters/ "
        "or convert the files into the contract layout and use data.source: local"
    )


def _swap_into_place(build: Path, out_dir: Path) -> None:
    old = out_dir.with_name(f".{out_dir.name}.old")
    if old.exists():
        shutil.rmtree(old)
    if out_dir.exists():
        os.replace(out_dir, old)
    os.replace(build, out_dir)
    if old.exists():
        shutil.rmtree(old)


def adapt_download(
    raw_dir: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    *,
    adapter: str = "drama2020",
    names: Sequence[str] | None = None,
    limits: ZipLimits | None = None,
) -> list[str]:
    """Convert a figshare download into a contract folder.

    Parameters
    ----------
    raw_dir
        Download folder (``data/raw/figshare``) with ``MANIFEST.csv`` and ``files/``.
    out_dir
        Contract folder to (re)create (``results/dataset``); replaced as a whole
        only when the conversion succeeded.
    adapter
        Registered adapter name.
    names
        Downloaded file names; default: the ``name`` column of ``raw_dir/MANIFEST.csv``.
    limits
        Bounds on zip members (default :class:`ZipLimits`).

    Returns
    -------
    list of str
        The files the adapter saw (relative POSIX paths).

    Raises
    ------
    LayoutNotRecognisedError
        If the files do not have the adapter's layout (message lists found and expected).
    AdapterError
        If a file of a recognised layout is unusable, or an archive member is
        refused (see :func:`list_files`).
    """
    from vprun.io.figshare import FILES_DIR, read_manifest

    raw_dir, out_dir = Path(raw_dir), Path(out_dir)
    chosen = get_adapter(adapter)
    if names is None:
        names = [str(n) for n in read_manifest(raw_dir / "MANIFEST.csv")["name"]]
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    for debris in out_dir.parent.glob(f".{out_dir.name}.*"):  # left by a killed conversion
        shutil.rmtree(debris, ignore_errors=True)
    with tempfile.TemporaryDirectory(prefix=f".{out_dir.name}.", dir=out_dir.parent) as tmp:
        view, files = list_files(raw_dir / FILES_DIR, names, Path(tmp) / "view", limits=limits)
        log.info("adapter %r: %s", chosen.name, describe_files(files))
        if not chosen.detect(files):
            raise layout_error(chosen, files)
        build = Path(tmp) / "build"
        build.mkdir()
        chosen.convert(view, build)
        if not (build / "trials.csv").is_file():
            raise AdapterError(f"adapter {chosen.name!r} wrote no trials.csv")
        _swap_into_place(build, out_dir)
    log.info("adapter %r: contract folder %s written", chosen.name, out_dir)
    return files


# Register the built-in adapters (imported last: they use the names above).
from vprun.io.adapters import drama2020 as _drama2020  # noqa: E402

register(_drama2020.ADAPTER)
