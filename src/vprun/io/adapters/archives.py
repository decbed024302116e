"""Zip archives of a download, checked before anything is extracted, and the folder an adapter
sees (:func:`list_files`: the downloaded files with every archive unpacked).

Every member's declared uncompressed size and compression ratio (:class:`ZipLimits`, config
``data.figshare.max_member_bytes`` and ``max_compression_ratio``), its encryption and
compression method, and its name (no control or bidirectional characters, each part short
enough for the file system) are checked first; a member that fails gives an
:class:`~vprun.io.adapters.errors.AdapterError` naming the archive and the member. Extraction
then copies at most the declared size, so a member that inflates beyond what its header says
is refused too.
"""

from __future__ import annotations

import os
import shutil
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from vprun.io.adapters.errors import AdapterError

__all__ = ["ZipLimits", "list_files"]


@dataclass(frozen=True)
class ZipLimits:
    """Bounds on zip members, checked before extraction.

    Attributes
    ----------
    max_member_bytes
        Largest uncompressed size of one member (bytes).
    max_compression_ratio
        Largest ratio of uncompressed to compressed size, for members above
        ``ratio_floor_bytes`` (small files of repeated text compress well and
        cannot fill a disk).
    ratio_floor_bytes
        Members up to this uncompressed size (bytes) are exempt from the ratio check.
    """

    max_member_bytes: int = 1024 * 1024 * 1024
    max_compression_ratio: float = 200.0
    ratio_floor_bytes: int = 1024 * 1024


#: Compression methods :mod:`zipfile` can read.
_READABLE_METHODS = frozenset(
    {zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED, zipfile.ZIP_BZIP2, zipfile.ZIP_LZMA}
)
#: Names of other methods of the zip specification (APPNOTE 4.4.5), for messages.
_METHOD_NAMES = {
    1: "Shrink",
    2: "Reduce",
    3: "Reduce",
    4: "Reduce",
    5: "Reduce",
    6: "Implode",
    9: "Deflate64",
    10: "PKWARE DCL Implode",
    18: "IBM TERSE",
    19: "IBM LZ77",
    93: "Zstandard",
    94: "MP3",
    95: "XZ",
    96: "JPEG",
    97: "WavPack",
    98: "PPMd",
    99: "AES encryption (WinZip)",
}


def _check_name_part(where: str, part: str) -> None:
    from vprun.io.figshare import FigshareAPIError, check_file_name

    try:
        check_file_name(part, where=where)
    except FigshareAPIError as exc:
        raise AdapterError(str(exc)) from None


def _safe_member(name: str, *, archive: str = "?") -> PurePosixPath | None:
    """The member's relative path, ``None`` for folders and non-data, or an error for bad names."""
    path = PurePosixPath(name)
    if name.endswith("/") or path.is_absolute() or ".." in path.parts:
        return None
    if any(part.startswith(".") or part == "__MACOSX" for part in path.parts):
        return None  # hidden files and macOS resource forks are not data
    for part in path.parts:
        _check_name_part(f"downloaded archive {archive!r}, member {name!r}", part)
    return path


def _check_member(archive: str, info: zipfile.ZipInfo, limits: ZipLimits) -> None:
    """Refuse an encrypted, unreadable or oversized member before anything is extracted."""
    where = f"downloaded archive {archive!r}, member {info.filename!r}"
    if info.flag_bits & 0x1 or info.compress_type == 99:
        raise AdapterError(
            f"{where} is encrypted (password-protected); vprun cannot read it. "
            "Unpack it with the password and put the files in a contract folder (data.source: local)"
        )
    if info.compress_type not in _READABLE_METHODS:
        method = _METHOD_NAMES.get(info.compress_type, "unknown")
        raise AdapterError(
            f"{where} uses compression method {info.compress_type} ({method}), which Python's "
            "zipfile cannot read (it reads stored, deflate, bzip2 and LZMA); unpack the archive "
            "with a tool that can (e.g. 7-Zip) and use data.source: local"
        )
    if info.file_size > limits.max_member_bytes:
        raise AdapterError(
            f"{where} unpacks to {info.file_size} bytes, more than data.figshare.max_member_bytes "
            f"= {limits.max_member_bytes}; nothing was extracted"
        )
    if info.file_size > limits.ratio_floor_bytes:
        ratio = info.file_size / max(info.compress_size, 1)
        if ratio > limits.max_compression_ratio:
            raise AdapterError(
                f"{where} unpacks {info.compress_size} bytes into {info.file_size} "
                f"(ratio {ratio:.0f}), more than data.figshare.max_compression_ratio = "
                f"{limits.max_compression_ratio:g}; refused as a possible zip bomb, nothing was extracted"
            )


def _extract_member(
    archive: zipfile.ZipFile, name: str, info: zipfile.ZipInfo, target: Path
) -> None:
    """Copy one member, never more than its declared uncompressed size."""
    left = info.file_size
    with archive.open(info) as fin, open(target, "wb") as fout:
        while chunk := fin.read(min(1 << 20, left + 1)):
            if len(chunk) > left:
                raise AdapterError(
                    f"downloaded archive {name!r}, member {info.filename!r} unpacks to more than "
                    f"the {info.file_size} bytes its header declares; refused"
                )
            fout.write(chunk)
            left -= len(chunk)


def list_files(
    raw_files_dir: Path,
    names: Sequence[str],
    scratch: Path,
    *,
    limits: ZipLimits | None = None,
) -> tuple[Path, list[str]]:
    """Make a folder that holds the downloaded files with zip archives unpacked.

    Parameters
    ----------
    raw_files_dir
        Folder of the downloaded files.
    names
        The downloaded file names (from the manifest).
    scratch
        Empty folder for the view; plain files are linked (or copied), archives unpacked
        into ``scratch/<archive name>/``.
    limits
        Bounds on zip members (default :class:`ZipLimits`), checked for every member
        of an archive before any is extracted.

    Returns
    -------
    (Path, list of str)
        The view folder and the POSIX paths of every file in it, sorted.

    Raises
    ------
    AdapterError
        For a missing download, a broken zip, or a member that is encrypted, uses an
        unreadable compression method, is too large or too compressed, or has a
        name with control or bidirectional characters (archive and member named).
    """
    limits = limits or ZipLimits()
    scratch.mkdir(parents=True, exist_ok=True)
    listed: list[str] = []
    for name in names:
        _check_name_part("downloaded file", name)
        src = raw_files_dir / name
        if not src.is_file():
            raise AdapterError(f"downloaded file {src} is listed in the manifest but missing")
        if name.lower().endswith(".zip"):
            try:
                with zipfile.ZipFile(src) as archive:
                    members = []
                    for info in archive.infolist():
                        member = _safe_member(info.filename, archive=name)
                        if member is None:
                            continue
                        _check_member(name, info, limits)
                        members.append((info, member))
                    for info, member in members:
                        target = scratch / name / member
                        target.parent.mkdir(parents=True, exist_ok=True)
                        try:
                            _extract_member(archive, name, info, target)
                        except (
                            RuntimeError,
                            NotImplementedError,
                            zipfile.BadZipFile,
                            EOFError,
                        ) as exc:
                            raise AdapterError(
                                f"downloaded archive {name!r}, member {info.filename!r} cannot be "
                                f"extracted: {type(exc).__name__}: {exc}"
                            ) from None
                        listed.append(f"{name}/{member.as_posix()}")
            except zipfile.BadZipFile as exc:
                raise AdapterError(
                    f"downloaded archive {src} is not a valid zip file: {exc}"
                ) from None
        else:
            target = scratch / name
            try:
                os.link(src, target)
            except OSError:
                shutil.copy2(src, target)
            listed.append(name)
    return scratch, sorted(listed)
