"""Reading and writing C3D trial files with ezc3d (docs/data-contract.md).

A contract trial file holds the 12 landmark markers (``POINT:UNITS`` mm,
250 Hz) and two force plates of ``TYPE`` 2 (channels ``Fx1..Mz1``,
``Fx2..Mz2`` in N and N·mm, 1000 Hz). :func:`read_trial` turns one file into an
:class:`xarray.Dataset` in SI units and the contract frame; it also reads what
real labs export (any number of plates of TYPE 1-4, either sign convention,
other axes and marker sets through a lab profile, :mod:`vprun.io.lab`), or
refuses the file with a :class:`TrialFileError` that names it and the reason.
:func:`write_trial` writes a contract file from SI arrays (used by the
synthetic generator); :func:`plate_channels` converts a load given in the lab
frame (GRF on the subject, CoP, free moment) into the six channels a plate
records (plate frame, moments about the transducer origin).

The force plates are computed from the raw analog channels by
:mod:`vprun.io.c3d_plates` (vectorised; the same results as ezc3d's
extraction to rounding, at a fraction of its cost). ezc3d's own extraction is
the reference path: ``read_trial(..., plate_extraction="ezc3d")``.

Plate frame (docs/data-contract.md, AMTI, z down): Xp = +X, Yp = -Y, Zp = -Z.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from vprun.constants import ANALOG_RATE_HZ, LANDMARK_LABELS, POINT_RATE_HZ

__all__ = [
    "ANALOG_LABELS",
    "ANALOG_RATE_HZ",
    "COP_MIN_LOAD_N",
    "FORCE_UNITS_TO_N",
    "GRF_SIGN_MODES",
    "PLATE_EXTRACTIONS",
    "LENGTH_UNITS_TO_M",
    "MARKER_LABELS",
    "MOMENT_UNITS",
    "PLATE_TO_LAB",
    "POINT_RATE_HZ",
    "SIGN_MIN_LOAD_N",
    "PlateGeometry",
    "PlateLoad",
    "TrialFileError",
    "contract_plates",
    "file_software",
    "open_c3d",
    "plate_channels",
    "plate_loads",
    "read_trial",
    "write_trial",
]

#: Landmark labels of the contract, in contract order (alias of vprun.constants.LANDMARK_LABELS).
MARKER_LABELS: tuple[str, ...] = LANDMARK_LABELS
#: Analog channel labels: plate 1 then plate 2, each Fx, Fy, Fz, Mx, My, Mz.
ANALOG_LABELS: tuple[str, ...] = tuple(
    f"{name}{plate}" for plate in (1, 2) for name in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
)
#: Rotation lab -> plate frame (and back: it is its own inverse).
PLATE_TO_LAB = np.diag([1.0, -1.0, -1.0])


class TrialFileError(ValueError):
    """A trial file cannot be used; the message names the file and the problem."""


@dataclass(frozen=True)
class PlateGeometry:
    """Geometry of one force plate (SI, lab frame).

    Attributes
    ----------
    centre_m : tuple of float
        Centre of the top surface (x, y, z), m, lab frame.
    size_m : tuple of float
        Length along X and width along Y, m.
    origin_m : tuple of float
        Vector from the transducer origin to the surface centre in plate
        coordinates (m); its z is negative (the surface is above the transducer).
    """

    centre_m: tuple[float, float, float]
    size_m: tuple[float, float] = (0.9, 0.6)
    origin_m: tuple[float, float, float] = (0.0, 0.0, -0.040)

    def __post_init__(self):
        if self.origin_m[2] >= 0:
            raise ValueError(
                f"origin_m z must be negative (surface above transducer), got {self.origin_m}"
            )
        if min(self.size_m) <= 0:
            raise ValueError(f"size_m must be positive, got {self.size_m}")

    def corners_m(self) -> np.ndarray:
        """CORNERS (3, 4), m, lab frame, order (+Xp,+Yp), (-Xp,+Yp), (-Xp,-Yp), (+Xp,-Yp)."""
        cx, cy, cz = self.centre_m
        hx, hy = self.size_m[0] / 2, self.size_m[1] / 2
        # Yp = -Y, so +Yp is the lab's -Y side.
        return np.array(
            [
                [cx + hx, cy - hy, cz],
                [cx - hx, cy - hy, cz],
                [cx - hx, cy + hy, cz],
                [cx + hx, cy + hy, cz],
            ]
        ).T


def contract_plates(
    plate2_z_m: float, *, origin_m=(0.0, 0.0, -0.040)
) -> tuple[PlateGeometry, PlateGeometry]:
    """The two contract plates: plate 1 at (0, 0, 0), plate 2 at (1.8, 0, ``plate2_z_m``) m."""
    origin = tuple(float(v) for v in origin_m)
    return (
        PlateGeometry(centre_m=(0.0, 0.0, 0.0), origin_m=origin),
        PlateGeometry(centre_m=(1.8, 0.0, float(plate2_z_m)), origin_m=origin),
    )


def plate_channels(grf_on_subject, cop, free_moment_z, /, *, plate: PlateGeometry) -> np.ndarray:
    """Six channels a TYPE-2 plate records for a given load.

    Parameters
    ----------
    grf_on_subject : array_like, shape (3, n)
        Ground reaction force on the subject (N), lab frame.
    cop : array_like, shape (3, n)
        Point of application of the load (m), lab frame. It need not lie on the
        plate surface: a load applied through a rigid block on the plate is
        given at the block's top, and the plate then reports a CoP on its own
        surface along the same line of action.
    free_moment_z : array_like, shape (n,)
        Free moment about the vertical axis on the subject's foot (N·m), lab frame.
    plate : PlateGeometry
        Plate geometry.

    Returns
    -------
    numpy.ndarray, shape (6, n)
        Fx, Fy, Fz (N) and Mx, My, Mz (N·m) of the load ON THE PLATE, plate frame,
        moments about the transducer origin.
    """
    f = np.asarray(grf_on_subject, dtype=float)
    p = np.asarray(cop, dtype=float)
    tz = np.asarray(free_moment_z, dtype=float)
    if f.ndim != 2 or f.shape[0] != 3 or p.shape != f.shape or tz.shape != f.shape[1:]:
        raise ValueError(
            f"grf_on_subject and cop must have shape (3, n) and free_moment_z (n,); got {f.shape}, {p.shape}, {tz.shape}"
        )
    f_plate = PLATE_TO_LAB @ (-f)
    # Position of the point of application relative to the transducer origin, plate frame.
    r = np.asarray(plate.origin_m)[:, None] + PLATE_TO_LAB @ (
        p - np.asarray(plate.centre_m)[:, None]
    )
    moment = np.cross(r, f_plate, axis=0)
    # Free moment on the plate is the reaction of the one on the foot; lab z = -Zp,
    # so the two sign changes cancel.
    moment[2] += tz
    return np.vstack([f_plate, moment])


# ---------------------------------------------------------------------------
# Writing


def _int_parameter(c3d, group: str, name: str, values, description: str = "") -> None:
    """Add an INT parameter (ezc3d's ``add_parameter`` stores int lists as FLOAT)."""
    from ezc3d import ezc3d as swig

    arr = np.asarray(values)
    param = swig.Parameter(name, description)
    param.set(swig.VecInt([int(v) for v in arr.ravel(order="F")]), [int(s) for s in arr.shape])
    c3d["parameters"].add_parameter(group, param)


def write_trial(
    path: str | os.PathLike[str],
    /,
    *,
    markers_m,
    plate_signals,
    plates: Sequence[PlateGeometry],
    condition: str,
    residuals=None,
    marker_labels: Sequence[str] = MARKER_LABELS,
) -> None:
    """Write a contract C3D file with ezc3d.

    Parameters
    ----------
    path : path-like
        Output file (written to a temporary sibling, then renamed).
    markers_m : array_like, shape (n_marker, 3, n_frames)
        Marker positions (m), lab frame, at 250 Hz; stored in mm.
    plate_signals : array_like, shape (2, 6, 4 * n_frames)
        Channels of each plate as returned by :func:`plate_channels`
        (N and N·m, plate frame), at 1000 Hz; stored in N and N·mm.
    plates : sequence of two PlateGeometry
        Plate geometry (CORNERS and ORIGIN are stored in mm).
    condition : str
        Stored in ``TRIAL_INFO:CONDITION``.
    residuals : array_like, shape (n_marker, n_frames), optional
        Marker residuals (mm); negative marks a gap. Zeros by default.
    marker_labels : sequence of str
        ``POINT:LABELS``.
    """
    import ezc3d

    from vprun.outputs import atomic_path

    mk = np.asarray(markers_m, dtype=float)
    sig = np.asarray(plate_signals, dtype=float)
    n_marker, n_frames = len(marker_labels), mk.shape[-1]
    if mk.shape != (n_marker, 3, n_frames):
        raise ValueError(f"markers_m must have shape ({n_marker}, 3, n_frames), got {mk.shape}")
    if sig.shape != (2, 6, 4 * n_frames):
        raise ValueError(f"plate_signals must have shape (2, 6, {4 * n_frames}), got {sig.shape}")
    if len(plates) != 2:
        raise ValueError(f"two plates are required, got {len(plates)}")
    res = (
        np.zeros((n_marker, n_frames)) if residuals is None else np.asarray(residuals, dtype=float)
    )
    if res.shape != (n_marker, n_frames):
        raise ValueError(f"residuals must have shape ({n_marker}, {n_frames}), got {res.shape}")

    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = np.array([POINT_RATE_HZ])
    c["parameters"]["POINT"]["LABELS"]["value"] = list(marker_labels)
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    points = np.ones((4, n_marker, n_frames))
    points[:3] = np.transpose(mk, (1, 0, 2)) * 1e3
    c["data"]["points"] = points
    c["data"]["meta_points"]["residuals"] = res[None, :, :]

    c["parameters"]["ANALOG"]["RATE"]["value"] = np.array([ANALOG_RATE_HZ])
    c["parameters"]["ANALOG"]["LABELS"]["value"] = list(ANALOG_LABELS)
    c["parameters"]["ANALOG"]["UNITS"]["value"] = (["N"] * 3 + ["Nmm"] * 3) * 2
    c.add_parameter("ANALOG", "SCALE", np.ones(len(ANALOG_LABELS)))
    c.add_parameter("ANALOG", "GEN_SCALE", np.array([1.0]))
    analogs = sig.reshape(12, -1).copy()
    for k in (3, 4, 5, 9, 10, 11):  # N·m -> N·mm
        analogs[k] *= 1e3
    c["data"]["analogs"] = analogs[None, :, :]

    _int_parameter(c, "FORCE_PLATFORM", "USED", [2])
    _int_parameter(c, "FORCE_PLATFORM", "TYPE", [2, 2])
    _int_parameter(c, "FORCE_PLATFORM", "ZERO", [1, 0])
    _int_parameter(c, "FORCE_PLATFORM", "CHANNEL", np.arange(1, 13).reshape(2, 6).T)
    corners = np.stack([p.corners_m() for p in plates], axis=2) * 1e3
    c.add_parameter("FORCE_PLATFORM", "CORNERS", corners)
    c.add_parameter(
        "FORCE_PLATFORM", "ORIGIN", np.stack([np.asarray(p.origin_m) for p in plates], axis=1) * 1e3
    )
    c.add_parameter("TRIAL_INFO", "CONDITION", [str(condition)])

    final = Path(path)
    with atomic_path(final) as tmp:
        # ezc3d decides the format from the suffix; write to a .c3d temporary name.
        tmp_c3d = tmp.with_suffix(".c3d")
        try:
            c.write(str(tmp_c3d))
            os.replace(tmp_c3d, tmp)
        finally:
            tmp_c3d.unlink(missing_ok=True)


# ---------------------------------------------------------------------------
# Reading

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
#: Channels per plate TYPE and what each channel holds (F force, M moment, L length: TYPE 1 stores the CoP).
_PLATE_CHANNEL_KINDS = {1: "FFFLLM", 2: "FFFMMM", 3: "FFFFFFFF", 4: "FFFMMM"}

#: Default vertical load (N) below which a plate counts as unloaded when the GRF sign is decided.
SIGN_MIN_LOAD_N = 50.0
#: Default vertical load (N) below which CoP and free moment are set to NaN (noise-only load).
COP_MIN_LOAD_N = 10.0
#: A sign is decided only when the larger of the two peak vertical loads is this many times the other.
_SIGN_DOMINANCE = 3.0
GRF_SIGN_MODES = ("auto", "reaction", "action")
#: How the plate loads are computed: "vprun" (:mod:`vprun.io.c3d_plates`, from the analog channels) or
#: "ezc3d" (ezc3d's force-platform module, the reference path; slower).
PLATE_EXTRACTIONS = ("vprun", "ezc3d")


def _unit_key(unit) -> str:
    return str(unit).strip().lower()


def _param(c3d, group: str, name: str, path: Path):
    try:
        return c3d["parameters"][group][name]["value"]
    except KeyError:
        raise TrialFileError(f"{path}: missing C3D parameter {group}:{name}") from None


def _gap_runs(valid: np.ndarray) -> int:
    """Longest run of False in a boolean vector."""
    longest = run = 0
    for ok in valid:
        run = 0 if ok else run + 1
        longest = max(longest, run)
    return longest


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


@dataclass
class PlateLoad:
    """The load on one force plate of a file, in the contract frame (SI).

    Attributes
    ----------
    index : int
        1-based plate number in the file (``FORCE_PLATFORM`` order).
    type : int
        ``FORCE_PLATFORM:TYPE`` (1-4).
    grf_sign : int
        Sign applied to ezc3d's ``force`` to get the GRF on the subject: +1
        (the file stores the reaction on the subject), -1 (it stores the
        load on the plate), 0 (undecided: the plate carries no load).
    sign_reason : str
        How the sign was decided, or why it could not be.
    grf : ndarray (3, n)
        Ground reaction force on the subject (N), contract frame; as stored
        (sign +1) when ``grf_sign`` is 0.
    cop : ndarray (3, n)
        Centre of pressure (m), contract frame; NaN where the vertical load is
        below the CoP threshold.
    free_moment : ndarray (3, n)
        Free moment of the load ON THE PLATE (N·m), contract frame (the one on
        the subject is its negative); NaN where the CoP is.
    corners : ndarray (3, 4)
        Plate corners (m), contract frame.
    surface_z_m : float
        Mean height of the corners (m), contract frame.
    level_spread_m : float
        Height difference between the highest and lowest corner (m).
    force_units, moment_units : str
        Units of the plate channels as used.
    """

    index: int
    type: int
    grf_sign: int
    sign_reason: str
    grf: np.ndarray
    cop: np.ndarray
    free_moment: np.ndarray
    corners: np.ndarray
    surface_z_m: float
    level_spread_m: float
    force_units: str
    moment_units: str

    @property
    def peak_fz_n(self) -> float:
        """Largest vertical GRF on the subject (N), after the sign is applied."""
        fz = self.grf[2]
        return float(np.nanmax(fz)) if fz.size and np.isfinite(fz).any() else float("nan")

    def cop_inside_fraction(
        self, *, min_load_n: float = SIGN_MIN_LOAD_N, margin_m: float = 0.02
    ) -> float:
        """Fraction of samples with more than ``min_load_n`` whose CoP lies inside the plate outline (±margin).

        NaN when no sample carries that load.
        """
        loaded = self.grf[2] > min_load_n
        if not loaded.any():
            return float("nan")
        xy = self.cop[:2, loaded]
        corners = self.corners[:2]
        centre = corners.mean(axis=1)
        # plate axes from the corner order (+Xp,+Yp), (-Xp,+Yp), (-Xp,-Yp), (+Xp,-Yp)
        ex = corners[:, 0] - corners[:, 1]
        ey = corners[:, 0] - corners[:, 3]
        half = np.array([np.linalg.norm(ex), np.linalg.norm(ey)]) / 2
        if np.any(half <= 0):
            return float("nan")
        basis = np.vstack([ex / (2 * half[0]), ey / (2 * half[1])])
        local = basis @ (xy - centre[:, None])
        inside = np.all(np.isfinite(local), axis=0) & np.all(
            np.abs(local) <= half[:, None] + margin_m, axis=0
        )
        return float(inside.mean())


def _decide_sign(fz: np.ndarray, mode: str, min_load_n: float) -> tuple[int, str]:
    """Sign that makes the stance load positive, from the vertical component of ezc3d's ``force``."""
    finite = fz[np.isfinite(fz)]
    top = float(finite.max()) if finite.size else 0.0
    bottom = float(-finite.min()) if finite.size else 0.0
    if mode == "reaction":
        return 1, "reaction (given: the file stores the ground reaction on the subject)"
    if mode == "action":
        return -1, "action (given: the file stores the load on the plate)"
    peak = max(top, bottom)
    if peak < min_load_n:
        return 0, (
            f"no load: peak vertical force {peak:.1f} N is below {min_load_n:g} N, so the GRF sign "
            "cannot be decided"
        )
    if top >= _SIGN_DOMINANCE * max(bottom, 0.0):
        return (
            1,
            f"auto: stance load is positive (peak {top:+.1f} N, most negative {-bottom:+.1f} N)",
        )
    if bottom >= _SIGN_DOMINANCE * max(top, 0.0):
        return (
            -1,
            f"auto: stance load is negative (peak {-bottom:+.1f} N, most positive {top:+.1f} N); flipped",
        )
    return 0, (
        f"ambiguous: vertical force reaches both {top:+.1f} N and {-bottom:+.1f} N, so the GRF sign "
        "cannot be decided"
    )


def _channel_units(c, path: Path, lab, n_plates: int) -> list[tuple[str, float, str, float]]:
    """(force unit, N per unit, moment unit, length unit of the moments in m) of each plate."""
    fp = c["parameters"]["FORCE_PLATFORM"]
    types = [int(t) for t in np.asarray(fp["TYPE"]["value"]).ravel()]
    if len(types) < n_plates:
        raise TrialFileError(
            f"{path}: FORCE_PLATFORM:TYPE has {len(types)} entries for {n_plates} plates (USED)"
        )
    channel = np.asarray(fp["CHANNEL"]["value"])
    if channel.ndim == 1:
        channel = channel[:, None]
    analog_labels = [
        str(s).strip() for s in c["parameters"]["ANALOG"].get("LABELS", {}).get("value", [])
    ]
    analog_units = [
        str(s).strip() for s in c["parameters"]["ANALOG"].get("UNITS", {}).get("value", [])
    ]
    declared = dict(lab.plate_units) if lab.plate_units else {}
    out = []
    known_f = ", ".join(sorted(FORCE_UNITS_TO_N))
    known_m = ", ".join(sorted(MOMENT_UNITS))
    for k in range(n_plates):
        kinds = _PLATE_CHANNEL_KINDS.get(types[k])
        if kinds is None:
            raise TrialFileError(
                f"{path}: plate {k + 1} has FORCE_PLATFORM:TYPE {types[k]}; supported: 1, 2, 3, 4"
            )
        if channel.shape[0] < len(kinds) or channel.shape[1] <= k:
            raise TrialFileError(
                f"{path}: FORCE_PLATFORM:CHANNEL has shape {channel.shape}; plate {k + 1} "
                f"(TYPE {types[k]}) needs {len(kinds)} channels"
            )
        f_units, m_units = set(), set()
        for row, kind in enumerate(kinds):
            ch = int(channel[row, k]) - 1
            if not 0 <= ch < max(len(analog_labels), len(analog_units), 1):
                raise TrialFileError(
                    f"{path}: FORCE_PLATFORM:CHANNEL of plate {k + 1} points at analog channel "
                    f"{ch + 1}; the file has {len(analog_labels)}"
                )
            unit = analog_units[ch] if ch < len(analog_units) else ""
            if kind == "F":
                f_units.add(unit)
            elif kind == "M":
                m_units.add(unit)
        f_unit = f_units.pop() if len(f_units) == 1 else None
        if f_unit is None:
            raise TrialFileError(
                f"{path}: plate {k + 1} force channels have mixed units {sorted(f_units)}"
            )
        if _unit_key(f_unit) not in FORCE_UNITS_TO_N and "force" in declared:
            f_unit = declared["force"]
        if _unit_key(f_unit) not in FORCE_UNITS_TO_N:
            raise TrialFileError(
                f"{path}: force channel units [{f_unit!r}] not supported (plate {k + 1}; known: {known_f}); if the "
                "channels are calibrated in N despite the label, declare plate_units in the lab profile"
            )
        if m_units:
            m_unit = m_units.pop() if len(m_units) == 1 else None
            if m_unit is None:
                raise TrialFileError(f"{path}: plate {k + 1} moment channels have mixed units")
            if _unit_key(m_unit) not in MOMENT_UNITS and "moment" in declared:
                m_unit = declared["moment"]
            if _unit_key(m_unit) not in MOMENT_UNITS:
                raise TrialFileError(
                    f"{path}: moment channel units [{m_unit!r}] not supported (plate {k + 1}; known: {known_m}); "
                    "if the channels are calibrated despite the label, declare plate_units in the lab profile"
                )
            m_length = MOMENT_UNITS[_unit_key(m_unit)][1]
        else:  # TYPE 3: ezc3d computes the moments from the forces and the position unit
            m_unit, m_length = "", None
        out.append((f_unit, FORCE_UNITS_TO_N[_unit_key(f_unit)], m_unit, m_length))
    return out


def plate_loads(
    c,
    path: str | os.PathLike[str],
    *,
    lab=None,
    grf_sign: str = "auto",
    sign_min_load_n: float = SIGN_MIN_LOAD_N,
    cop_min_load_n: float = COP_MIN_LOAD_N,
    extraction: str = "vprun",
    baseline: bool = False,
) -> list[PlateLoad]:
    """Every force plate of an opened file (:func:`open_c3d`), in the contract frame, sign applied.

    Parameters
    ----------
    extraction : {"vprun", "ezc3d"}
        ``"vprun"``: the plate loads are computed from the analog channels
        (:func:`vprun.io.c3d_plates.extract_platforms`). ``"ezc3d"``: ezc3d's
        extraction is used (the reference path; the file must have been
        opened with ``open_c3d(path, ezc3d_platforms=True)``).
    baseline : bool
        Subtract the ``FORCE_PLATFORM:ZERO`` baseline of each plate channel
        first (:func:`vprun.io.c3d_plates.extract_platforms`); only with
        ``extraction="vprun"``. Off by default (ezc3d does not subtract it).

    Raises
    ------
    TrialFileError
        No plate data, unknown units, malformed corners, mismatched units.
    """
    from vprun.io.lab import CONTRACT_PROFILE

    p = Path(path)
    lab = CONTRACT_PROFILE if lab is None else lab
    if grf_sign not in GRF_SIGN_MODES:
        raise ValueError(f"grf_sign must be one of {GRF_SIGN_MODES}, got {grf_sign!r}")
    if extraction not in PLATE_EXTRACTIONS:
        raise ValueError(f"extraction must be one of {PLATE_EXTRACTIONS}, got {extraction!r}")
    if baseline and extraction != "vprun":
        raise ValueError("baseline subtraction needs extraction='vprun' (ezc3d does not do it)")
    fp = c["parameters"].get("FORCE_PLATFORM", {})
    if "USED" not in fp:
        raise TrialFileError(f"{p}: no FORCE_PLATFORM group (no force plates)")
    from ezc3d import ezc3d as swig

    for name in ("USED", "TYPE", "CHANNEL"):
        if name not in fp or fp[name]["type"] != swig.INT:
            raise TrialFileError(f"{p}: FORCE_PLATFORM:{name} missing or not stored as INT")
    used = int(np.asarray(fp["USED"]["value"]).ravel()[0])
    if used < 1:
        raise TrialFileError(f"{p}: FORCE_PLATFORM:USED = {used}: no force plates")
    analog = c["parameters"].get("ANALOG", {})
    n_analog_channels = int(np.asarray(c["data"]["analogs"]).shape[1])
    analog_rate = (
        float(np.asarray(analog.get("RATE", {}).get("value", [0.0])).ravel()[0])
        if len(np.asarray(analog.get("RATE", {}).get("value", [])))
        else 0.0
    )
    if n_analog_channels == 0 or analog_rate <= 0:
        raise TrialFileError(
            f"{p}: the force plates have no analog data (ANALOG:USED = {n_analog_channels}, "
            f"ANALOG:RATE = {analog_rate:g})"
        )
    units = _channel_units(c, p, lab, used)
    if extraction == "ezc3d":
        if "platform" not in c["data"]:
            raise ValueError(
                "extraction='ezc3d' needs a file opened with open_c3d(path, ezc3d_platforms=True)"
            )
        platforms = c["data"]["platform"]
    else:
        from vprun.io.c3d_plates import PlatformError, extract_platforms

        try:
            platforms = extract_platforms(c, baseline=baseline)
        except PlatformError as exc:
            raise TrialFileError(f"{p}: {exc}") from None
    if len(platforms) != used:
        raise TrialFileError(
            f"{p}: FORCE_PLATFORM:USED = {used} but {extraction} extracted {len(platforms)} plates"
        )
    point_units = [
        str(u).strip() for u in c["parameters"]["POINT"].get("UNITS", {}).get("value", [])
    ]
    pos_unit = str(platforms[0]["unit_position"]).strip() or (point_units[0] if point_units else "")
    pos_to_m = LENGTH_UNITS_TO_M.get(_unit_key(pos_unit))
    if pos_to_m is None:
        raise TrialFileError(
            f"{p}: plate position unit {pos_unit!r} (POINT:UNITS) not supported "
            f"(known: {', '.join(sorted(LENGTH_UNITS_TO_M))})"
        )
    rot = lab.rotation()
    types = [int(t) for t in np.asarray(fp["TYPE"]["value"]).ravel()]
    out = []
    for k, pl in enumerate(platforms):
        f_unit, f_to_n, m_unit, m_length = units[k]
        if m_length is not None and not np.isclose(m_length, pos_to_m):
            raise TrialFileError(
                f"{p}: plate {k + 1} moments are in {m_unit!r} but the plate geometry is in {pos_unit!r}; "
                "ezc3d's CoP would mix the two units"
            )
        force = np.asarray(pl["force"], dtype=float)
        cop = np.asarray(pl["center_of_pressure"], dtype=float)
        tz = np.asarray(pl["Tz"], dtype=float)
        corners = np.asarray(pl["corners"], dtype=float)
        if corners.shape != (3, 4) or not np.all(np.isfinite(corners)):
            raise TrialFileError(
                f"{p}: FORCE_PLATFORM:CORNERS of plate {k + 1} malformed (shape {corners.shape})"
            )
        force_c = rot @ force * f_to_n
        sign, reason = _decide_sign(force_c[2], grf_sign, sign_min_load_n)
        applied = sign if sign != 0 else 1
        grf = applied * force_c
        # Moments in N * (position unit): to N·m. CoP is unchanged by a flip of both force and moment.
        moment_to_nm = f_to_n * pos_to_m
        free = -applied * (rot @ tz) * moment_to_nm
        cop_c = rot @ cop * pos_to_m
        unloaded = ~(np.abs(grf[2]) > cop_min_load_n) if sign == 0 else ~(grf[2] > cop_min_load_n)
        cop_c[:, unloaded] = np.nan
        free[:, unloaded] = np.nan
        corners_c = rot @ corners * pos_to_m
        out.append(
            PlateLoad(
                index=k + 1,
                type=types[k],
                grf_sign=int(sign),
                sign_reason=reason,
                grf=grf,
                cop=cop_c,
                free_moment=free,
                corners=corners_c,
                surface_z_m=float(corners_c[2].mean()),
                level_spread_m=float(np.ptp(corners_c[2])),
                force_units=f_unit,
                moment_units=m_unit,
            )
        )
    return out


def _select_plates(
    loads: list[PlateLoad], lab, path: Path, sign_min_load_n: float
) -> tuple[list[PlateLoad], str]:
    """The plates of step -1 and step 0: from ``lab.plates`` or in the order the runner loads them."""
    if len(loads) < 2:
        raise TrialFileError(
            f"{path}: only {len(loads)} force plate(s) in the file; two are needed "
            "(step -1 and step 0)"
        )
    if lab.plates != "auto":
        i, j = lab.plates
        if max(i, j) > len(loads):
            raise TrialFileError(
                f"{path}: lab.plates = [{i}, {j}] but the file has {len(loads)} plates"
            )
        return [loads[i - 1], loads[j - 1]], f"lab.plates = [{i}, {j}]"

    def onset(pl: PlateLoad) -> float:
        above = (
            np.flatnonzero(pl.grf[2] > sign_min_load_n)
            if pl.grf_sign != 0
            else np.array([], dtype=int)
        )
        return float(above[0]) if above.size else np.inf

    if len(loads) == 2 and not all(np.isfinite(onset(pl)) for pl in loads):
        return list(loads), "auto: file order (a plate is unloaded)"
    order = sorted(loads, key=lambda pl: (onset(pl), pl.index))
    return order[:2], "auto: plates in the order they are loaded, " + ", ".join(
        f"{pl.index}" for pl in order if np.isfinite(onset(pl))
    )


def _rates(c, path: Path, n_frames: int, n_analog: int, header_rate: float) -> tuple[float, float]:
    """POINT:RATE and ANALOG:RATE, checked against the header's rate (as stored) and the samples per frame."""
    point_rate = float(np.asarray(_param(c, "POINT", "RATE", path)).ravel()[0])
    if not np.isfinite(point_rate) or point_rate <= 0:
        raise TrialFileError(f"{path}: POINT:RATE = {point_rate} is not a rate")
    if (
        np.isfinite(header_rate)
        and header_rate > 0
        and abs(header_rate - point_rate) > 1e-3 * point_rate
    ):
        raise TrialFileError(
            f"{path}: POINT:RATE = {point_rate:g} Hz disagrees with the header's {header_rate:g} Hz"
        )
    analog_rate = float(np.asarray(_param(c, "ANALOG", "RATE", path)).ravel()[0])
    if not np.isfinite(analog_rate) or analog_rate <= 0:
        raise TrialFileError(f"{path}: ANALOG:RATE = {analog_rate:g}: no force-plate signals")
    ratio = analog_rate / point_rate
    if not np.isclose(ratio, round(ratio)) or round(ratio) < 1:
        raise TrialFileError(
            f"{path}: ANALOG:RATE / POINT:RATE = {analog_rate:g} / {point_rate:g} is not a "
            "whole number of analog samples per frame"
        )
    if n_analog != round(ratio) * n_frames:
        raise TrialFileError(
            f"{path}: {n_analog} analog samples for {n_frames} point frames, but the rates "
            f"say {round(ratio)} per frame (ANALOG:RATE {analog_rate:g}, POINT:RATE "
            f"{point_rate:g})"
        )
    return point_rate, analog_rate


def _marker_labels(c, path: Path, n_points: int) -> tuple[list[str], str]:
    """POINT:LABELS (with LABELS2, ... appended), cut to the number of points, and a note when cut."""
    group = c["parameters"]["POINT"]
    labels = [str(s).strip() for s in _param(c, "POINT", "LABELS", path)]
    k = 2
    while f"LABELS{k}" in group and len(labels) < n_points:
        labels += [str(s).strip() for s in group[f"LABELS{k}"]["value"]]
        k += 1
    note = ""
    if len(labels) > n_points:
        note = (
            f"POINT:LABELS has {len(labels)} entries for {n_points} points; the labels beyond the point "
            f"count ({', '.join(s for s in labels[n_points:] if s) or 'all blank'}) were ignored"
        )
        labels = labels[:n_points]
    elif len(labels) < n_points:
        labels += [""] * (n_points - len(labels))
    return labels, note


def read_trial(
    path: str | os.PathLike[str],
    /,
    *,
    max_gap_frames: int | None = None,
    grf_sign: str = "auto",
    lab=None,
    sign_min_load_n: float = SIGN_MIN_LOAD_N,
    cop_min_load_n: float = COP_MIN_LOAD_N,
    plate_extraction: str = "vprun",
    plate_baseline: bool = False,
) -> xr.Dataset:
    """Read a C3D trial into an :class:`xarray.Dataset` in SI units, in the contract frame.

    See docs/data-contract.md for the frame, the units and the sign rule.

    Parameters
    ----------
    path : path-like
        C3D file.
    max_gap_frames : int, optional
        When given, a marker gap (NaN or residual < 0) longer than this many
        point frames raises :class:`TrialFileError`. Gaps are never filled here
        (experiment preprocessing does that); they are NaN in ``markers``.
    grf_sign : {"auto", "reaction", "action"}
        How the file stores the plate load. ``"reaction"``: the ground reaction
        on the subject (ezc3d's lab-frame ``force`` already has Fz > 0 in
        stance; sign +1; Vicon, Qualisys, Motion Analysis). ``"action"``: the
        load on the plate (sign -1; the Peak Performance sample). ``"auto"``:
        per plate, the sign that makes the large vertical load positive.
    lab : LabProfile or str or path-like, optional
        Lab profile (:func:`vprun.io.lab.load_lab_profile`; a name or YAML
        path is loaded with it): marker mapping, axes, condition names, plate
        selection and level tolerance. Default: the contract profile.
    sign_min_load_n : float
        In ``"auto"`` mode, a plate whose vertical force never exceeds this
        (N) in magnitude has an undecidable sign (``grf_sign`` 0).
    cop_min_load_n : float
        CoP and free moment are NaN where the vertical GRF on the subject is
        at or below this (N): ezc3d's CoP is NaN or meaningless there.
    plate_extraction : {"vprun", "ezc3d"}
        How the plate loads are computed (:func:`plate_loads`): from the analog
        channels with :mod:`vprun.io.c3d_plates` (default), or by ezc3d's
        force-platform module (the reference path; the same values to
        rounding, about 6 times slower than reading the file).
    plate_baseline : bool
        Subtract each plate channel's mean over the ``FORCE_PLATFORM:ZERO``
        frames before the loads are computed (C3D spec; ezc3d does not).
        Off by default; needs ``plate_extraction="vprun"``.

    Returns
    -------
    xarray.Dataset
        coords ``marker`` (contract order), ``axis`` (x, y, z), ``time`` (s,
        t = i / POINT:RATE), ``analog_time`` (s, t = j / ANALOG:RATE),
        ``plate`` (1, 2: the contract plates, step -1 and step 0).
        Variables, all in the contract frame:
        ``markers`` (marker, axis, time) m, NaN in gaps (a landmark that is the
        mean of several markers is NaN where any of them is);
        ``marker_residual`` (marker, time) as stored (negative = gap);
        ``grf`` (plate, axis, analog_time) N, force on the subject;
        ``cop`` (plate, axis, analog_time) m, z = plate surface height, NaN
        where the load is at or below ``cop_min_load_n``;
        ``free_moment`` (plate, axis, analog_time) N·m: the free moment of the
        load ON THE PLATE (ezc3d ``Tz`` with the sign applied, negated; the one
        on the subject is its negative), NaN where the CoP is;
        ``plate_surface_z`` (plate) m, the mean of the ``CORNERS`` heights;
        ``grf_sign`` (plate) int8: the sign applied to ezc3d's ``force``: +1,
        -1, or **0 when it could not be decided** (the plate carries no load,
        or loads of both signs); ``grf`` then holds the force as stored and the
        trial code must exclude the trial, quoting ``grf_sign_reason``;
        ``grf_sign_reason`` (plate) str: how the sign was decided or why not;
        ``plate_index`` (plate) int: the 1-based plate number in the file.
        attrs ``point_rate_hz``, ``analog_rate_hz``, ``condition`` (contract
        name via the profile), ``condition_in_file``, ``source_file``,
        ``software``, ``lab_profile``, ``marker_units``, ``force_units``,
        ``moment_units``, ``grf_sign_mode``, ``plate_selection``,
        ``reader_notes`` ("; "-joined notes: labels ignored, frame counts, ...).

    Raises
    ------
    TrialFileError
        Unreadable/corrupt/truncated file, landmarks missing under the
        profile, unknown units, inconsistent rates, bad or unlevel plates,
        fewer than two plates, or a gap longer than ``max_gap_frames``; the
        message names the file and the reason. No other exception type
        leaves the reader for a problem of the file.
    """
    from vprun.io.lab import CONTRACT_PROFILE, LabProfile

    if max_gap_frames is not None and (int(max_gap_frames) != max_gap_frames or max_gap_frames < 0):
        raise ValueError(
            f"max_gap_frames must be a non-negative integer or None, got {max_gap_frames!r}"
        )
    if grf_sign not in GRF_SIGN_MODES:
        raise ValueError(f"grf_sign must be one of {GRF_SIGN_MODES}, got {grf_sign!r}")
    if plate_extraction not in PLATE_EXTRACTIONS:
        raise ValueError(
            f"plate_extraction must be one of {PLATE_EXTRACTIONS}, got {plate_extraction!r}"
        )
    if plate_baseline and plate_extraction != "vprun":
        raise ValueError("plate_baseline needs plate_extraction='vprun' (ezc3d does not do it)")
    from vprun.io.lab import load_lab_profile

    lab = CONTRACT_PROFILE if lab is None else lab
    if isinstance(lab, (str, os.PathLike)):
        lab = load_lab_profile(lab)  # LabProfileError (a ValueError) for an unknown name
    if not isinstance(lab, LabProfile):
        raise TypeError(
            f"lab must be a LabProfile, a profile name or a YAML path, got {type(lab).__name__}"
        )
    p = Path(path)
    try:
        return _read_trial(
            p,
            max_gap_frames=max_gap_frames,
            grf_sign=grf_sign,
            lab=lab,
            sign_min_load_n=float(sign_min_load_n),
            cop_min_load_n=float(cop_min_load_n),
            plate_extraction=plate_extraction,
            plate_baseline=bool(plate_baseline),
        )
    except TrialFileError:
        raise
    except (
        Exception
    ) as exc:  # a file ezc3d reads but that breaks an assumption: still a file problem
        raise TrialFileError(f"{p}: cannot use C3D file: {type(exc).__name__}: {exc}") from None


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


def _read_trial(
    p: Path,
    *,
    max_gap_frames,
    grf_sign,
    lab,
    sign_min_load_n,
    cop_min_load_n,
    opened=None,
    plate_extraction: str = "vprun",
    plate_baseline: bool = False,
) -> xr.Dataset:
    c, checks = (
        open_c3d(p, ezc3d_platforms=plate_extraction == "ezc3d") if opened is None else opened
    )
    notes = []

    # --- markers
    pts_all = np.asarray(c["data"]["points"], dtype=float)
    n_points, n_frames = pts_all.shape[1], pts_all.shape[2]
    if n_frames == 0:
        raise TrialFileError(f"{p}: no point frames")
    labels, label_note = _marker_labels(c, p, n_points)
    if label_note:
        notes.append(label_note)
    for key in ("header_frames", "point_frames"):
        if checks[key] is not None and checks[key] != n_frames:
            notes.append(
                f"{'header frame count' if key == 'header_frames' else 'POINT:FRAMES'} = {checks[key]}, "
                f"the file holds {n_frames} frames"
            )
    found, missing = lab.resolve_landmarks(labels)
    if missing:
        wanted = (
            "; ".join(f"{m} (needs {need})" for m, need in missing.items())
            if lab.name != "contract"
            else ""
        )
        raise TrialFileError(
            f"{p}: marker label(s) missing or misspelt: {', '.join(missing)}; lab profile {lab.name!r}"
            + (f" looks for {wanted}" if wanted else "")
            + f"; file has: {', '.join(s for s in labels if s)}"
        )
    units = [str(u).strip() for u in _param(c, "POINT", "UNITS", p)]
    marker_units = units[0] if units else ""
    if _unit_key(marker_units) not in LENGTH_UNITS_TO_M:
        raise TrialFileError(
            f"{p}: POINT:UNITS {marker_units!r} not supported "
            f"(allowed: {', '.join(sorted(LENGTH_UNITS_TO_M))})"
        )
    to_m = LENGTH_UNITS_TO_M[_unit_key(marker_units)]
    n_analog = int(np.asarray(c["data"]["analogs"]).shape[2])
    point_rate, analog_rate = _rates(
        c, p, n_frames, n_analog, checks.get("header_rate", float("nan"))
    )
    res_all = np.asarray(c["data"]["meta_points"]["residuals"], dtype=float)[0]
    rot = lab.rotation()
    markers = np.empty((len(LANDMARK_LABELS), 3, n_frames))
    residual = np.empty((len(LANDMARK_LABELS), n_frames))
    for k, mark in enumerate(LANDMARK_LABELS):
        idx = list(found[mark])
        pts = pts_all[:3, idx, :]  # (3, n_src, frames)
        res = res_all[idx, :]
        bad = (res < 0) | np.isnan(pts).any(axis=0)
        mean = np.where(bad.any(axis=0)[None, :], np.nan, pts.mean(axis=1))
        markers[k] = rot @ mean * to_m
        residual[k] = np.where(bad.any(axis=0), -1.0, res.mean(axis=0)) if len(idx) > 1 else res[0]
    gap = np.isnan(markers).any(axis=1) | (residual < 0)
    markers[np.broadcast_to(gap[:, None, :], markers.shape)] = np.nan
    if max_gap_frames is not None:
        for k, name in enumerate(LANDMARK_LABELS):
            longest = _gap_runs(~gap[k])
            if longest > max_gap_frames:
                raise TrialFileError(
                    f"{p}: marker {name} has a gap of {longest} frames (max_gap_frames = {max_gap_frames})"
                )

    # --- plates
    loads = plate_loads(
        c,
        p,
        lab=lab,
        grf_sign=grf_sign,
        sign_min_load_n=sign_min_load_n,
        cop_min_load_n=cop_min_load_n,
        extraction=plate_extraction,
        baseline=plate_baseline,
    )
    chosen, selection = _select_plates(loads, lab, p, sign_min_load_n)
    for pl in chosen:
        if pl.level_spread_m > lab.plate_level_tolerance_m:
            raise TrialFileError(
                f"{p}: plate {pl.index} CORNERS are not level: heights differ by {pl.level_spread_m * 1e3:.2f} mm "
                f"(z = {', '.join(f'{z * 1e3:.2f}' for z in pl.corners[2])} mm), more than the "
                f"{lab.plate_level_tolerance_m * 1e3:g} mm of lab.plate_level_tolerance_m"
            )
        if pl.level_spread_m > 0:
            notes.append(
                f"plate {pl.index} corners differ in height by {pl.level_spread_m * 1e3:.2f} mm; "
                "surface height = their mean"
            )
        if pl.grf.shape[1] != n_analog:
            raise TrialFileError(
                f"{p}: plate {pl.index} has {pl.grf.shape[1]} samples for {n_analog} analog samples"
            )
    if len(loads) > 2:
        notes.append(
            f"{len(loads)} plates in the file; steps -1 and 0 use plates {chosen[0].index} and "
            f"{chosen[1].index} ({selection})"
        )
    declared = [
        pl.index
        for pl in chosen
        if lab.plate_units and pl.force_units == lab.plate_units.get("force")
    ]
    if declared:
        notes.append(
            f"plate channel units taken from lab profile {lab.name!r} (ANALOG:UNITS do not name them)"
        )

    condition_raw = c["parameters"].get("TRIAL_INFO", {}).get("CONDITION", {}).get("value", [""])
    condition_in_file = str(condition_raw[0]).strip() if len(condition_raw) else ""
    condition = lab.contract_condition(condition_in_file) if condition_in_file else ""
    f_units = sorted({pl.force_units for pl in chosen})
    m_units = sorted({pl.moment_units for pl in chosen})

    ds = xr.Dataset(
        data_vars={
            "markers": (
                ("marker", "axis", "time"),
                markers,
                {"units": "m", "long_name": "marker position, lab frame (NaN = gap)"},
            ),
            "marker_residual": (
                ("marker", "time"),
                residual,
                {"units": marker_units, "long_name": "marker residual as stored (negative = gap)"},
            ),
            "grf": (
                ("plate", "axis", "analog_time"),
                np.stack([pl.grf for pl in chosen]),
                {"units": "N", "long_name": "ground reaction force on the subject, lab frame"},
            ),
            "cop": (
                ("plate", "axis", "analog_time"),
                np.stack([pl.cop for pl in chosen]),
                {
                    "units": "m",
                    "long_name": "centre of pressure, lab frame (z = plate surface; NaN = no load)",
                },
            ),
            "free_moment": (
                ("plate", "axis", "analog_time"),
                np.stack([pl.free_moment for pl in chosen]),
                {
                    "units": "N m",
                    "long_name": "free moment of the load on the plate (ezc3d Tz), lab "
                    "frame; the free moment on the subject is its negative (NaN = no load)",
                },
            ),
            "plate_surface_z": (
                ("plate",),
                np.asarray([pl.surface_z_m for pl in chosen]),
                {"units": "m", "long_name": "height of the plate surface (mean of CORNERS)"},
            ),
            "grf_sign": (
                ("plate",),
                np.asarray([pl.grf_sign for pl in chosen], dtype=np.int8),
                {
                    "units": "1",
                    "long_name": "sign applied to ezc3d's force to get the GRF on the subject "
                    "(+1 reaction stored, -1 action stored, 0 undecided: no load)",
                    "flag_values": np.array([-1, 0, 1], dtype=np.int8),
                    "flag_meanings": "action undecided reaction",
                },
            ),
            "grf_sign_reason": (
                ("plate",),
                np.asarray([pl.sign_reason for pl in chosen], dtype=object),
                {"long_name": "how the GRF sign was decided, or why it could not be"},
            ),
            "plate_corners": (
                ("plate", "axis", "corner"),
                np.stack([pl.corners for pl in chosen]),
                {"units": "m", "long_name": "plate corners (CORNERS), lab frame"},
            ),
            "plate_index": (
                ("plate",),
                np.asarray([pl.index for pl in chosen], dtype=np.int16),
                {"units": "1", "long_name": "1-based force plate number in the C3D file"},
            ),
        },
        coords={
            "marker": list(LANDMARK_LABELS),
            "axis": ["x", "y", "z"],
            "time": (
                "time",
                np.arange(n_frames) / point_rate,
                {"units": "s", "long_name": "point frame time"},
            ),
            "analog_time": (
                "analog_time",
                np.arange(n_analog) / analog_rate,
                {"units": "s", "long_name": "analog sample time"},
            ),
            "plate": [1, 2],
        },
        attrs={
            "point_rate_hz": point_rate,
            "analog_rate_hz": analog_rate,
            "condition": condition,
            "condition_in_file": condition_in_file,
            "source_file": str(p),
            "software": file_software(c),
            "lab_profile": lab.name,
            "marker_units": marker_units,
            "force_units": f_units[0] if len(f_units) == 1 else ",".join(f_units),
            "moment_units": m_units[0] if len(m_units) == 1 else ",".join(m_units),
            "grf_sign_mode": grf_sign,
            "plate_selection": selection,
            "reader_notes": "; ".join(notes),
        },
    )
    return ds
