"""Reading and writing contract C3D trial files with ezc3d (data contract §2-§5).

A contract trial file holds the 12 markers of contract §3 (``POINT:UNITS`` mm,
250 Hz) and two force plates of ``TYPE`` 2 (channels ``Fx1..Mz1``,
``Fx2..Mz2`` in N and N·mm, 1000 Hz). :func:`read_trial` turns one file into an
:class:`xarray.Dataset` in SI units; :func:`write_trial` writes one from SI
arrays (used by the synthetic generator); :func:`plate_channels` converts a
load given in the lab frame (GRF on the subject, CoP, free moment) into the six
channels a plate records (load on the plate, plate frame, moments about the
transducer origin; the C3D/AMTI convention).

Plate frame (contract §5, AMTI, z down): Xp = +X, Yp = -Y, Zp = -Z.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

__all__ = [
    "ANALOG_LABELS",
    "ANALOG_RATE_HZ",
    "MARKER_LABELS",
    "PLATE_TO_LAB",
    "POINT_RATE_HZ",
    "PlateGeometry",
    "TrialFileError",
    "contract_plates",
    "plate_channels",
    "read_trial",
    "write_trial",
]

#: Marker labels of contract §3, in contract order.
MARKER_LABELS: tuple[str, ...] = (
    "R_TOE5", "L_TOE5", "R_LMAL", "L_LMAL", "R_LFE", "L_LFE",
    "R_GTR", "L_GTR", "R_ACR", "L_ACR", "L5", "C7",
)
#: Analog channel labels: plate 1 then plate 2, each Fx, Fy, Fz, Mx, My, Mz.
ANALOG_LABELS: tuple[str, ...] = tuple(
    f"{name}{plate}" for plate in (1, 2) for name in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
)
POINT_RATE_HZ = 250.0
ANALOG_RATE_HZ = 1000.0
#: Rotation lab -> plate frame (and back: it is its own inverse).
PLATE_TO_LAB = np.diag([1.0, -1.0, -1.0])

# Unit conversion factors to SI, explicit. Anything else is an error.
_LENGTH_TO_M = {"mm": 1e-3, "m": 1.0}
_FORCE_TO_N = {"N": 1.0}
_MOMENT_TO_NM = {"Nmm": 1e-3, "N.mm": 1e-3, "N*mm": 1e-3, "Nm": 1.0, "N.m": 1.0, "N*m": 1.0}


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
            raise ValueError(f"origin_m z must be negative (surface above transducer), got {self.origin_m}")
        if min(self.size_m) <= 0:
            raise ValueError(f"size_m must be positive, got {self.size_m}")

    def corners_m(self) -> np.ndarray:
        """CORNERS (3, 4), m, lab frame, order (+Xp,+Yp), (-Xp,+Yp), (-Xp,-Yp), (+Xp,-Yp)."""
        cx, cy, cz = self.centre_m
        hx, hy = self.size_m[0] / 2, self.size_m[1] / 2
        # Yp = -Y, so +Yp is the lab's -Y side.
        return np.array([
            [cx + hx, cy - hy, cz],
            [cx - hx, cy - hy, cz],
            [cx - hx, cy + hy, cz],
            [cx + hx, cy + hy, cz],
        ]).T


def contract_plates(plate2_z_m: float, *, origin_m=(0.0, 0.0, -0.040)) -> tuple[PlateGeometry, PlateGeometry]:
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
    r = np.asarray(plate.origin_m)[:, None] + PLATE_TO_LAB @ (p - np.asarray(plate.centre_m)[:, None])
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
    res = np.zeros((n_marker, n_frames)) if residuals is None else np.asarray(residuals, dtype=float)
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
    c.add_parameter("FORCE_PLATFORM", "ORIGIN", np.stack([np.asarray(p.origin_m) for p in plates], axis=1) * 1e3)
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


def _check_complete(path: Path) -> None:
    """Compare the file size with what the C3D header promises (ezc3d silently reads truncated files).

    Only for Intel-format files (processor type 84), the format ezc3d writes.
    """
    with open(path, "rb") as fh:
        head = fh.read(512)
        if len(head) < 512:
            raise TrialFileError(f"{path}: truncated C3D file ({len(head)} bytes, no complete header)")
        param_block = head[0]
        if param_block < 2:
            raise TrialFileError(f"{path}: not a C3D file (parameter section pointer {param_block})")
        fh.seek((param_block - 1) * 512)
        param_head = fh.read(4)
    if len(param_head) < 4 or head[1] != 0x50:
        raise TrialFileError(f"{path}: not a C3D file (bad header)")
    if param_head[3] != 84:
        return
    words = np.frombuffer(head[:20], dtype="<i2")
    n_points, analog_per_frame, first, last = (int(w) for w in words[1:5])
    scale = float(np.frombuffer(head[12:16], dtype="<f4")[0])
    data_start = int(np.frombuffer(head[16:18], dtype="<u2")[0])
    n_frames = last - first + 1
    word = 4 if scale < 0 else 2
    expected = (data_start - 1) * 512 + n_frames * (4 * n_points + analog_per_frame) * word
    size = path.stat().st_size
    if size < expected:
        raise TrialFileError(f"{path}: truncated C3D file ({size} bytes, the header promises {expected})")


_PARAM_TYPE_BYTES = {-1: 1, 1: 1, 2: 2, 4: 4}


def _int8(byte: int) -> int:
    """A byte read as a signed 8-bit integer."""
    return byte - 256 if byte > 127 else byte


def _check_parameter_section(path: Path) -> None:
    """Walk the C3D parameter section and refuse a structurally broken one.

    ezc3d 1.7.2 trusts the record offsets and dimensions of the parameter
    section: some corruptions there make it loop for ever or allocate
    gigabytes instead of raising. This walk checks, before ezc3d sees the
    file, that every record lies inside the section, moves forward, has a
    printable name, a known data type and data that fit before the next record.
    """
    with open(path, "rb") as fh:
        head = fh.read(512)
        fh.seek((head[0] - 1) * 512)
        section_head = fh.read(4)
        n_blocks, processor = section_head[2], section_head[3]
        if processor not in (84, 85, 86):
            raise TrialFileError(f"{path}: corrupt C3D parameter section (processor type {processor})")
        fh.seek((head[0] - 1) * 512)
        section = fh.read(max(n_blocks, 1) * 512)
    if len(section) < n_blocks * 512 or n_blocks == 0:
        raise TrialFileError(f"{path}: truncated C3D parameter section")
    order = ">" if processor == 86 else "<"
    end = len(section)
    pos = 4
    n_records = 0
    while pos + 2 <= end:
        n_chars = _int8(section[pos])
        if n_chars == 0:
            return
        rec_id = _int8(section[pos + 1])
        name = section[pos + 2 : pos + 2 + abs(n_chars)]
        field = pos + 2 + abs(n_chars)
        if field + 2 > end or not all(32 < b < 127 for b in name) or rec_id == 0:
            raise TrialFileError(f"{path}: corrupt C3D parameter section (bad record at byte {pos})")
        offset = int(np.frombuffer(section[field : field + 2], dtype=f"{order}i2")[0])
        nxt = field + offset if offset else end
        if offset < 0 or nxt > end or (offset and offset < 2):
            raise TrialFileError(f"{path}: corrupt C3D parameter section (record offset {offset} at byte {field})")
        if rec_id > 0:  # a parameter: type, dimensions, data, description
            body = field + 2
            if body + 2 > nxt:
                raise TrialFileError(f"{path}: corrupt C3D parameter section (short parameter at byte {pos})")
            kind, n_dims = _int8(section[body]), section[body + 1]
            if kind not in _PARAM_TYPE_BYTES or n_dims > 7:
                raise TrialFileError(f"{path}: corrupt C3D parameter section (type {kind}, {n_dims} dims)")
            dims = section[body + 2 : body + 2 + n_dims]
            size = _PARAM_TYPE_BYTES[kind] * int(np.prod([int(d) for d in dims])) if n_dims else _PARAM_TYPE_BYTES[kind]
            if body + 2 + n_dims + size > nxt:
                raise TrialFileError(f"{path}: corrupt C3D parameter section (data overrun at byte {pos})")
        n_records += 1
        if not offset:
            return
        pos = nxt
    if n_records == 0:
        raise TrialFileError(f"{path}: corrupt C3D parameter section (no records)")


def read_trial(path: str | os.PathLike[str], /, *, max_gap_frames: int | None = None) -> xr.Dataset:
    """Read a contract C3D trial into an :class:`xarray.Dataset` in SI units.

    Parameters
    ----------
    path : path-like
        C3D file following the data contract.
    max_gap_frames : int, optional
        When given, a marker gap (NaN or residual < 0) longer than this many
        point frames raises :class:`TrialFileError`. Gaps are never filled here
        (experiment preprocessing does that); they are NaN in ``markers``.

    Returns
    -------
    xarray.Dataset
        coords ``marker`` (contract order), ``axis`` (x, y, z), ``time`` (s,
        t = i/250), ``analog_time`` (s, t = j/1000), ``plate`` (1, 2); variables
        ``markers`` (marker, axis, time) m, lab frame, NaN in gaps;
        ``marker_residual`` (marker, time) as stored (negative = gap);
        ``grf`` (plate, axis, analog_time) N, force on the subject, lab frame;
        ``cop`` (plate, axis, analog_time) m, lab frame, z = plate surface
        height, NaN where ezc3d gives NaN (zero load); ``free_moment``
        (plate, axis, analog_time) N·m, lab frame: ezc3d ``Tz``, the free
        moment of the load ON THE PLATE (the one on the subject is its negative);
        ``plate_surface_z`` (plate) m, from ``CORNERS``. attrs
        ``point_rate_hz``, ``analog_rate_hz``, ``condition``, ``source_file``,
        ``marker_units``, ``force_units``, ``moment_units``.

    Raises
    ------
    TrialFileError
        Unreadable/corrupt/truncated file, missing or misspelt marker label,
        unknown units, bad plate parameters, or a gap longer than
        ``max_gap_frames``; the message names the file.
    """
    import ezc3d

    p = Path(path)
    if max_gap_frames is not None and (int(max_gap_frames) != max_gap_frames or max_gap_frames < 0):
        raise ValueError(f"max_gap_frames must be a non-negative integer or None, got {max_gap_frames!r}")
    if not p.is_file():
        raise TrialFileError(f"{p}: trial file not found")
    _check_complete(p)
    _check_parameter_section(p)
    try:
        c = ezc3d.c3d(str(p), extract_forceplat_data=True)
    except Exception as exc:  # ezc3d raises RuntimeError/IOError/... for corrupt files
        raise TrialFileError(f"{p}: cannot read C3D file (corrupt or truncated?): {exc}") from None

    # --- markers
    labels = [str(s).strip() for s in _param(c, "POINT", "LABELS", p)]
    missing = [m for m in MARKER_LABELS if m not in labels]
    if missing:
        raise TrialFileError(
            f"{p}: marker label(s) missing or misspelt: {', '.join(missing)}; file has: {', '.join(labels)}"
        )
    units = [str(u).strip() for u in _param(c, "POINT", "UNITS", p)]
    marker_units = units[0] if units else ""
    if marker_units not in _LENGTH_TO_M:
        raise TrialFileError(f"{p}: POINT:UNITS {marker_units!r} not supported (allowed: {sorted(_LENGTH_TO_M)})")
    point_rate = float(_param(c, "POINT", "RATE", p)[0])
    analog_rate = float(_param(c, "ANALOG", "RATE", p)[0])
    if point_rate <= 0 or analog_rate <= 0 or not np.isclose(analog_rate / point_rate, round(analog_rate / point_rate)):
        raise TrialFileError(f"{p}: bad rates POINT:RATE={point_rate}, ANALOG:RATE={analog_rate}")
    idx = [labels.index(m) for m in MARKER_LABELS]
    pts = np.asarray(c["data"]["points"], dtype=float)[:3, idx, :]
    n_frames = pts.shape[2]
    if n_frames == 0:
        raise TrialFileError(f"{p}: no point frames")
    residual = np.asarray(c["data"]["meta_points"]["residuals"], dtype=float)[0, idx, :]
    gap = (residual < 0) | np.isnan(pts).any(axis=0)
    markers = np.transpose(pts, (1, 0, 2)) * _LENGTH_TO_M[marker_units]
    markers[np.broadcast_to(gap[:, None, :], markers.shape)] = np.nan
    if max_gap_frames is not None:
        for k, name in enumerate(MARKER_LABELS):
            longest = _gap_runs(~gap[k])
            if longest > max_gap_frames:
                raise TrialFileError(
                    f"{p}: marker {name} has a gap of {longest} frames (max_gap_frames = {max_gap_frames})"
                )

    # --- plates
    fp = c["parameters"].get("FORCE_PLATFORM", {})
    if "USED" not in fp:
        raise TrialFileError(f"{p}: no FORCE_PLATFORM group")
    from ezc3d import ezc3d as swig

    for name in ("USED", "TYPE", "CHANNEL"):
        if name not in fp or fp[name]["type"] != swig.INT:
            raise TrialFileError(f"{p}: FORCE_PLATFORM:{name} missing or not stored as INT")
    used = int(np.asarray(fp["USED"]["value"]).ravel()[0])
    types = [int(t) for t in np.asarray(fp["TYPE"]["value"]).ravel()]
    if used != 2 or types[:2] != [2, 2]:
        raise TrialFileError(f"{p}: need 2 force plates of TYPE 2, got USED={used}, TYPE={types}")
    channel = np.asarray(fp["CHANNEL"]["value"])
    if channel.shape[0] < 6 or channel.shape[1] < 2:
        raise TrialFileError(f"{p}: FORCE_PLATFORM:CHANNEL must be 6x2, got shape {channel.shape}")
    analog_labels = [str(s).strip() for s in _param(c, "ANALOG", "LABELS", p)]
    analog_units = [str(s).strip() for s in _param(c, "ANALOG", "UNITS", p)]
    if len(analog_units) != len(analog_labels):
        raise TrialFileError(f"{p}: ANALOG:UNITS has {len(analog_units)} entries for {len(analog_labels)} channels")
    force_units, moment_units = set(), set()
    for k in range(2):
        for row, kind in enumerate(("F",) * 3 + ("M",) * 3):
            ch = int(channel[row, k]) - 1
            if not 0 <= ch < len(analog_labels):
                raise TrialFileError(f"{p}: FORCE_PLATFORM:CHANNEL points at analog {ch + 1}, file has {len(analog_labels)}")
            (force_units if kind == "F" else moment_units).add(analog_units[ch])
    if len(force_units) != 1 or next(iter(force_units)) not in _FORCE_TO_N:
        raise TrialFileError(f"{p}: force channel units {sorted(force_units)} not supported (allowed: N)")
    if len(moment_units) != 1 or next(iter(moment_units)) not in _MOMENT_TO_NM:
        raise TrialFileError(f"{p}: moment channel units {sorted(moment_units)} not supported (allowed: Nmm, Nm)")
    f_unit, m_unit = next(iter(force_units)), next(iter(moment_units))
    platforms = c["data"].get("platform", [])
    if len(platforms) != 2:
        raise TrialFileError(f"{p}: ezc3d extracted {len(platforms)} platforms, expected 2")
    n_analog = int(np.asarray(c["data"]["analogs"]).shape[2])
    if n_analog != round(n_frames * analog_rate / point_rate):
        raise TrialFileError(f"{p}: {n_analog} analog samples for {n_frames} point frames (truncated?)")
    corners_unit = _LENGTH_TO_M.get(str(platforms[0]["unit_position"]).strip())
    if corners_unit is None:
        raise TrialFileError(f"{p}: plate position unit {platforms[0]['unit_position']!r} not supported")
    # ezc3d's force/CoP/moment are already in the file's units (N, mm, N·mm).
    grf = np.stack([-np.asarray(pl["force"], dtype=float) for pl in platforms]) * _FORCE_TO_N[f_unit]
    cop = np.stack([np.asarray(pl["center_of_pressure"], dtype=float) for pl in platforms]) * corners_unit
    tz = np.stack([np.asarray(pl["Tz"], dtype=float) for pl in platforms]) * _MOMENT_TO_NM[m_unit]
    surface_z = []
    for k, pl in enumerate(platforms):
        corners = np.asarray(pl["corners"], dtype=float)
        if corners.shape != (3, 4) or not np.all(np.isfinite(corners)):
            raise TrialFileError(f"{p}: FORCE_PLATFORM:CORNERS of plate {k + 1} malformed (shape {corners.shape})")
        if np.ptp(corners[2]) > 1e-6 / corners_unit:
            raise TrialFileError(f"{p}: plate {k + 1} CORNERS are not level (z = {corners[2].tolist()})")
        surface_z.append(float(corners[2].mean()) * corners_unit)

    condition_raw = c["parameters"].get("TRIAL_INFO", {}).get("CONDITION", {}).get("value", [""])
    condition = str(condition_raw[0]).strip() if len(condition_raw) else ""

    ds = xr.Dataset(
        data_vars={
            "markers": (("marker", "axis", "time"), markers,
                        {"units": "m", "long_name": "marker position, lab frame (NaN = gap)"}),
            "marker_residual": (("marker", "time"), residual,
                                {"units": marker_units, "long_name": "marker residual as stored (negative = gap)"}),
            "grf": (("plate", "axis", "analog_time"), grf,
                    {"units": "N", "long_name": "ground reaction force on the subject, lab frame"}),
            "cop": (("plate", "axis", "analog_time"), cop,
                    {"units": "m", "long_name": "centre of pressure, lab frame (z = plate surface)"}),
            "free_moment": (("plate", "axis", "analog_time"), tz,
                            {"units": "N m", "long_name": "free moment of the load on the plate (ezc3d Tz), lab frame; "
                             "the free moment on the subject is its negative"}),
            "plate_surface_z": (("plate",), np.asarray(surface_z),
                                {"units": "m", "long_name": "height of the plate surface (from CORNERS)"}),
        },
        coords={
            "marker": list(MARKER_LABELS),
            "axis": ["x", "y", "z"],
            "time": ("time", np.arange(n_frames) / point_rate, {"units": "s", "long_name": "point frame time"}),
            "analog_time": ("analog_time", np.arange(n_analog) / analog_rate,
                            {"units": "s", "long_name": "analog sample time"}),
            "plate": [1, 2],
        },
        attrs={
            "point_rate_hz": point_rate,
            "analog_rate_hz": analog_rate,
            "condition": condition,
            "source_file": str(p),
            "marker_units": marker_units,
            "force_units": f_unit,
            "moment_units": m_unit,
        },
    )
    return ds
