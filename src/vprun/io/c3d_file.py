"""Opening a C3D file safely: the structural checks ezc3d does not make, and the unit spellings.

ezc3d 1.7.2 trusts a file's header and parameter section: some corruptions
make it loop for ever, allocate gigabytes or silently read a truncated file.
:func:`open_c3d` first checks the header (:func:`_header`), walks the
parameter section by its record offsets (:func:`_walk_parameters`) and checks
that the data section holds the frames it promises (:func:`_check_complete`),
then opens the file with ezc3d. Every problem of a file becomes a
:class:`TrialFileError` that names the file and the reason. The spellings of
length, force and moment units real labs export (:data:`LENGTH_UNITS_TO_M`,
:data:`FORCE_UNITS_TO_N`, :data:`MOMENT_UNITS`) and small parameter readers
(:func:`_param`, :func:`file_software`) live here so that the plate loads
(:mod:`vprun.io.c3d_loads`) and the reader (:mod:`vprun.io.c3d`) share them;
every public name here is also importable from :mod:`vprun.io.c3d`.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

__all__ = [
    "FORCE_UNITS_TO_N",
    "LENGTH_UNITS_TO_M",
    "MOMENT_UNITS",
    "TrialFileError",
    "file_software",
    "open_c3d",
]


class TrialFileError(ValueError):
    """A trial file cannot be used; the message names the file and the problem."""


#: Spellings of length units real files use (``POINT:UNITS``, plate geometry) -> metres.
#: Matching ignores case and surrounding blanks. "mete" is the Peak Performance export (4 characters).
LENGTH_UNITS_TO_M: dict[str, float] = {
    "mm": 1e-3,
    "millimeter": 1e-3,
    "millimeters": 1e-3,
    "millimetre": 1e-3,
    "millimetres": 1e-3,
    "m": 1.0,
    "mete": 1.0,
    "meter": 1.0,
    "meters": 1.0,
    "metre": 1.0,
    "metres": 1.0,
}
#: Spellings of force units -> newtons ("nt": c3d.org AMTI samples, "Newtons": Peak Performance).
FORCE_UNITS_TO_N: dict[str, float] = {"n": 1.0, "nt": 1.0, "newton": 1.0, "newtons": 1.0}
#: Spellings of moment units -> (newtons, metres per length unit) ("ntmm": c3d.org AMTI samples).
MOMENT_UNITS: dict[str, tuple[float, float]] = {
    **{
        s: (1.0, 1e-3)
        for s in (
            "nmm",
            "n.mm",
            "n*mm",
            "n·mm",
            "n mm",
            "n-mm",
            "ntmm",
            "nt.mm",
            "nt*mm",
            "newton.mm",
            "newton*mm",
            "newton mm",
            "newton-mm",
            "newtonmm",
        )
    },
    **{
        s: (1.0, 1.0)
        for s in (
            "nm",
            "n.m",
            "n*m",
            "n·m",
            "n m",
            "n-m",
            "ntm",
            "nt.m",
            "nt*m",
            "newton.m",
            "newton*m",
            "newton m",
            "newton-m",
            "newtonmeter",
            "newton-meter",
            "newton-metre",
            "nmete",
        )
    },
}


def _unit_key(unit) -> str:
    return str(unit).strip().lower()


def _param(c3d, group: str, name: str, path: Path):
    try:
        return c3d["parameters"][group][name]["value"]
    except KeyError:
        raise TrialFileError(f"{path}: missing C3D parameter {group}:{name}") from None


_PARAM_TYPE_BYTES = {-1: 1, 1: 1, 2: 2, 4: 4}


def _int8(byte: int) -> int:
    """A byte read as a signed 8-bit integer."""
    return byte - 256 if byte > 127 else byte


def _header(path: Path) -> dict:
    """Header words of a C3D file, checked for plausibility (ezc3d trusts them blindly)."""
    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(512)
        if len(head) < 512:
            raise TrialFileError(
                f"{path}: truncated C3D file ({len(head)} bytes, no complete header)"
            )
        param_block = head[0]
        if param_block < 2 or head[1] != 0x50:
            raise TrialFileError(
                f"{path}: not a C3D file (bad header: parameter block {param_block}, "
                f"key byte {head[1]})"
            )
        fh.seek((param_block - 1) * 512)
        param_head = fh.read(4)
    if len(param_head) < 4:
        raise TrialFileError(f"{path}: truncated C3D file ({size} bytes, no parameter section)")
    processor = param_head[3]
    if processor not in (84, 85, 86):
        raise TrialFileError(f"{path}: corrupt C3D parameter section (processor type {processor})")
    order = ">" if processor == 86 else "<"
    words = np.frombuffer(head[:20], dtype=f"{order}u2")

    def real(b: bytes) -> float:
        if processor == 85:  # DEC: 16-bit words swapped, exponent bias 2 more than IEEE
            return float(np.frombuffer(bytes(b[2:4] + b[0:2]), dtype="<f4")[0]) / 4.0
        return float(np.frombuffer(b, dtype=f"{order}f4")[0])

    scale = real(head[12:16])
    rate = real(head[20:24])
    return {
        "size": size,
        "param_block": param_block,
        "processor": processor,
        "order": order,
        "n_points": int(words[1]),
        "analog_per_frame": int(words[2]),
        "first_frame": int(words[3]),
        "last_frame": int(words[4]),
        "data_block": int(words[8]),
        "float": scale < 0,
        "frame_rate": rate,
    }


def _walk_parameters(
    path: Path, head: dict
) -> dict[tuple[str, str], tuple[int, tuple[int, ...], bytes]]:
    """Walk the parameter section by its chained record offsets; refuse a structurally broken one.

    ezc3d 1.7.2 trusts the record offsets and dimensions of the parameter
    section: some corruptions there make it loop for ever or allocate
    gigabytes instead of raising. This walk checks, before ezc3d sees the
    file, that every record lies inside the file, moves forward, has a
    printable name (spaces allowed: QTM and Vicon Workstation write names
    such as "Marker Diameter"), a known data type and data that fit before
    the next record. The header's count of parameter blocks is not trusted
    (BTS and Peak Performance exports understate it); the walk follows the
    offsets up to the end of the file.

    Returns
    -------
    dict
        ``(GROUP, NAME) -> (type, dims, data bytes)`` of every parameter.
    """
    start = (head["param_block"] - 1) * 512
    with open(path, "rb") as fh:
        fh.seek(start)
        section = fh.read()
    order = head["order"]
    end = len(section)
    pos = 4
    groups: dict[int, str] = {}
    params: dict[tuple[int, str], tuple[int, tuple[int, ...], bytes]] = {}
    n_records = 0
    while True:
        if pos + 2 > end:
            raise TrialFileError(
                f"{path}: corrupt C3D parameter section (runs past the end of the file)"
            )
        n_chars = _int8(section[pos])
        if n_chars == 0:
            break
        rec_id = _int8(section[pos + 1])
        name = section[pos + 2 : pos + 2 + abs(n_chars)]
        field = pos + 2 + abs(n_chars)
        if (
            field + 2 > end
            or not all(32 <= b < 127 for b in name)
            or not name.strip()
            or rec_id == 0
        ):
            raise TrialFileError(
                f"{path}: corrupt C3D parameter section (bad record at byte {pos})"
            )
        offset = int(np.frombuffer(section[field : field + 2], dtype=f"{order}i2")[0])
        nxt = field + offset if offset else end
        if offset < 0 or nxt > end or (offset and offset < 2):
            raise TrialFileError(
                f"{path}: corrupt C3D parameter section (record offset {offset} at byte {field})"
            )
        text = name.decode("ascii").strip().upper()
        if rec_id > 0:  # a parameter: type, dimensions, data, description
            body = field + 2
            if body + 2 > nxt:
                raise TrialFileError(
                    f"{path}: corrupt C3D parameter section (short parameter at byte {pos})"
                )
            kind, n_dims = _int8(section[body]), section[body + 1]
            if kind not in _PARAM_TYPE_BYTES or n_dims > 7:
                raise TrialFileError(
                    f"{path}: corrupt C3D parameter section (type {kind}, {n_dims} dims)"
                )
            dims = tuple(int(d) for d in section[body + 2 : body + 2 + n_dims])
            size = _PARAM_TYPE_BYTES[kind] * (int(np.prod(dims)) if n_dims else 1)
            if body + 2 + n_dims + size > nxt:
                raise TrialFileError(
                    f"{path}: corrupt C3D parameter section (data overrun at byte {pos})"
                )
            data = section[body + 2 + n_dims : body + 2 + n_dims + size]
            params.setdefault((rec_id, text), (kind, dims, data))
        else:
            groups.setdefault(-rec_id, text)
        n_records += 1
        if not offset:
            break
        pos = nxt
    if n_records == 0:
        raise TrialFileError(f"{path}: corrupt C3D parameter section (no records)")
    return {(groups.get(gid, f"#{gid}"), name): v for (gid, name), v in params.items()}


def _param_number(params, group: str, name: str, order: str, processor: int) -> float | None:
    """First value of a numeric parameter from the raw walk (None if absent)."""
    rec = params.get((group, name))
    if rec is None:
        return None
    kind, _, data = rec
    if kind == 2 and len(data) >= 2:
        # C3D stores counts above 32767 as unsigned 16-bit words.
        return float(np.frombuffer(data[:2], dtype=f"{order}u2")[0])
    if kind == 4 and len(data) >= 4:
        if processor == 85:
            return float(np.frombuffer(bytes(data[2:4] + data[0:2]), dtype="<f4")[0]) / 4.0
        return float(np.frombuffer(data[:4], dtype=f"{order}f4")[0])
    return None


def _check_complete(path: Path, head: dict, params) -> dict:
    """Check that the file holds the frames it promises (ezc3d silently reads truncated files).

    The header's frame count and ``POINT:FRAMES`` may disagree. ezc3d reads
    ``POINT:FRAMES`` frames, so the file is truncated when it is too short for
    those (for the header's count when ``POINT:FRAMES`` is absent); a header
    count that differs is only a note.

    Returns
    -------
    dict
        ``header_frames``, ``point_frames`` (None if absent).
    """
    header_frames = head["last_frame"] - head["first_frame"] + 1
    point_frames = _param_number(params, "POINT", "FRAMES", head["order"], head["processor"])
    point_frames = None if point_frames is None or point_frames < 1 else int(point_frames)
    word = 4 if head["float"] else 2
    frame_bytes = (4 * head["n_points"] + head["analog_per_frame"]) * word
    data_start = (head["data_block"] - 1) * 512
    frames = point_frames if point_frames is not None else header_frames
    if frames < 0:
        raise TrialFileError(
            f"{path}: corrupt C3D header (first frame {head['first_frame']} after last frame "
            f"{head['last_frame']})"
        )
    need = data_start + frames * frame_bytes
    if head["data_block"] < 2 or head["size"] < need:
        raise TrialFileError(
            f"{path}: truncated C3D file ({head['size']} bytes, the header promises {need})"
        )
    return {
        "header_frames": header_frames,
        "point_frames": point_frames,
        "header_rate": head["frame_rate"],
    }


def open_c3d(path: str | os.PathLike[str], *, ezc3d_platforms: bool = False):
    """Open a C3D file with ezc3d after the structural checks.

    Parameters
    ----------
    path : path-like
        C3D file.
    ezc3d_platforms : bool
        Also run ezc3d's force-platform extraction (``c["data"]["platform"]``,
        the reference path of :func:`plate_loads`). Off by default: it copies
        every plate sample one at a time and costs about 6 times the reading.

    Returns
    -------
    c3d : ezc3d.c3d
    checks : dict
        ``header_frames``, ``point_frames`` (from the raw header and
        parameter section).

    Raises
    ------
    TrialFileError
        Missing, empty, truncated, corrupt or unreadable file; never any other type.
    """
    p = Path(path)
    try:
        if not p.is_file():
            raise TrialFileError(f"{p}: trial file not found")
        head = _header(p)
        params = _walk_parameters(p, head)
        checks = _check_complete(p, head, params)
        import ezc3d

        try:
            c = ezc3d.c3d(str(p), extract_forceplat_data=bool(ezc3d_platforms))
        except Exception as exc:  # ezc3d raises RuntimeError/IOError/... for corrupt files
            raise TrialFileError(
                f"{p}: cannot read C3D file (corrupt or truncated?): {exc}"
            ) from None
        return c, checks
    except TrialFileError:
        raise
    except Exception as exc:  # anything else (I/O errors, numpy on garbage) is still a file problem
        raise TrialFileError(f"{p}: cannot read C3D file: {type(exc).__name__}: {exc}") from None


def file_software(c) -> str:
    """``MANUFACTURER:SOFTWARE`` (and ``VERSION_LABEL``) of a file, or ""."""
    man = c["parameters"].get("MANUFACTURER", {})
    parts = []
    for key in ("SOFTWARE", "VERSION_LABEL"):
        v = man.get(key, {}).get("value", [])
        if len(v):
            parts.append(str(np.asarray(v).ravel()[0]).strip())
    if not parts:
        v = man.get("COMPANY", {}).get("value", [])
        if len(v):
            parts.append(str(np.asarray(v).ravel()[0]).strip())
    return " ".join(s for s in parts if s)
