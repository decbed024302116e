"""Force-platform loads computed from the raw analog channels of a C3D file (vectorised numpy).

:func:`extract_platforms` turns the analog channels of an opened file
(``ezc3d.c3d`` read *without* ezc3d's force-platform extraction) and the
``FORCE_PLATFORM`` parameters into, per plate, the force, the moment about the
plate's surface centre, the centre of pressure (CoP) and the free moment, all
in the file's lab frame and units. It follows the semantics of ezc3d 1.7.2's
``ForcePlatforms`` module, so that its results agree with ezc3d's to rounding
(``tests/test_c3d_plates.py`` checks 1e-9 of the force scale on every real and
synthetic file), but it works on whole arrays: ezc3d's Python wrapper copies
every sample of every plate one by one, 19 of the 22 ms a synthetic contract
trial takes to read. ezc3d's own extraction stays available as the reference
path (``plate_loads(..., extraction="ezc3d")``).

What a plate measures, per ``FORCE_PLATFORM:TYPE`` (C3D spec, "The
FORCE_PLATFORM group"; channels in ``FORCE_PLATFORM:CHANNEL`` order, 1-based
analog channel numbers, the analog values already scaled by ezc3d with
``ANALOG:OFFSET``, ``ANALOG:SCALE`` and ``ANALOG:GEN_SCALE``):

- TYPE 1: Fx, Fy, Fz, the CoP x and y relative to the surface centre, and
  the free moment Tz (plate coordinates).
- TYPE 2: Fx, Fy, Fz, Mx, My, Mz about the transducer origin (plate coordinates).
- TYPE 3: eight forces of a four-sensor (Kistler) plate, fx12, fx34, fy14,
  fy23, fz1..fz4; ``ORIGIN`` holds the sensor offsets a, b and the height az.
- TYPE 4: as TYPE 2 after multiplication by the 6 x 6 ``CAL_MATRIX``.

Frames: the plate axes follow from ``CORNERS`` (x from corner 2 to corner 1,
y from corner 4 to corner 1, z = x × y), the CoP is placed relative to the
mean of the corners, and ``ORIGIN`` (the vector from the surface centre to
the transducer origin, plate coordinates) is negated when its z is positive,
as ezc3d does.

Baseline (``FORCE_PLATFORM:ZERO``): the spec gives a range of 3D frames
during which the plates are unloaded; an application *may* subtract each
plate channel's mean over those frames. ezc3d does not. Here it is the
explicit option ``baseline=True`` of :func:`extract_platforms` (off by
default); see :func:`zero_frames` for how the range is read.

Why this size (about 430 lines): one job, ezc3d's force-platform semantics on whole arrays;
the docstring above (about 40 lines) is the reference for the four plate TYPEs, and the
parameter checks of :func:`platform_parameters` name each malformed parameter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "PLATFORM_CHANNELS",
    "PlatformError",
    "PlatformParameters",
    "extract_platforms",
    "platform_parameters",
    "platform_signals",
    "plate_axes",
    "zero_frames",
]

#: Number of analog channels per plate, per FORCE_PLATFORM:TYPE.
PLATFORM_CHANNELS: dict[int, int] = {1: 6, 2: 6, 3: 8, 4: 6}
#: Channels of a TYPE-1 plate that carry a load (forces and Tz); 3 and 4 are CoP coordinates.
_TYPE1_LOAD_CHANNELS = (0, 1, 2, 5)


class PlatformError(ValueError):
    """The FORCE_PLATFORM parameters do not describe a plate that can be computed."""


@dataclass(frozen=True)
class PlatformParameters:
    """The parameters of one force plate, as used for the computation (file units, lab frame).

    Attributes
    ----------
    index : int
        0-based plate number in the file.
    type : int
        ``FORCE_PLATFORM:TYPE`` (1-4).
    channels : tuple of int
        0-based analog channel of each plate signal, in ``FORCE_PLATFORM:CHANNEL`` order.
    corners : ndarray, shape (3, 4)
        ``FORCE_PLATFORM:CORNERS`` (position unit), lab frame.
    origin : ndarray, shape (3,)
        ``FORCE_PLATFORM:ORIGIN`` (position unit), plate frame, z <= 0 (negated
        when stored positive; x and y zero for TYPE 1).
    cal_matrix : ndarray, shape (6, 6)
        ``FORCE_PLATFORM:CAL_MATRIX`` of the plate (zeros where the file has none;
        used only for TYPE 4).
    cop_poly : ndarray, shape (12,)
        ``FORCE_PLATFORM:FPCOPPOLY`` of a TYPE-3 plate (zeros when absent).
    zero : tuple of int
        ``FORCE_PLATFORM:ZERO`` as stored (first, last 3D frame), (0, 0) when absent.
    """

    index: int
    type: int
    channels: tuple[int, ...]
    corners: np.ndarray
    origin: np.ndarray
    cal_matrix: np.ndarray
    cop_poly: np.ndarray
    zero: tuple[int, int]


def _values(group, name: str):
    entry = group.get(name)
    return None if entry is None else entry["value"]


def _dims(group, name: str) -> tuple[int, ...]:
    """Dimensions of a parameter as ezc3d returns its value (a list for strings)."""
    return tuple(np.shape(_values(group, name)))


def platform_parameters(parameters) -> list[PlatformParameters]:
    """Every plate of ``FORCE_PLATFORM:USED`` from an ezc3d parameter dict.

    Parameters
    ----------
    parameters : mapping
        ``c3d["parameters"]`` of an ezc3d file.

    Raises
    ------
    PlatformError
        A parameter is missing or too short for the plates it must describe,
        or a TYPE other than 1-4.
    """
    fp = parameters.get("FORCE_PLATFORM", {})
    if "USED" not in fp:
        raise PlatformError("no FORCE_PLATFORM:USED (no force plates)")
    used = int(np.asarray(_values(fp, "USED")).ravel()[0])
    for name in ("TYPE", "CHANNEL", "CORNERS", "ORIGIN"):
        if name not in fp:
            raise PlatformError(f"FORCE_PLATFORM:{name} missing")
    types = np.asarray(_values(fp, "TYPE")).ravel()
    channel = np.asarray(_values(fp, "CHANNEL"))
    if channel.ndim == 1:
        channel = channel[:, None]
    corners = np.asarray(_values(fp, "CORNERS"), dtype=float)
    origins = np.asarray(_values(fp, "ORIGIN"), dtype=float).ravel(order="F")
    corners_flat = corners.ravel(order="F")
    cal = np.asarray(_values(fp, "CAL_MATRIX"), dtype=float) if "CAL_MATRIX" in fp else None
    poly = (
        np.asarray(_values(fp, "FPCOPPOLY"), dtype=float).ravel(order="F")
        if "FPCOPPOLY" in fp
        else np.zeros(0)
    )
    zero_raw = np.asarray(_values(fp, "ZERO")).ravel() if "ZERO" in fp else np.zeros(0)
    zero = (int(zero_raw[0]), int(zero_raw[1])) if zero_raw.size >= 2 else (0, 0)
    out = []
    for idx in range(used):
        if types.size < idx + 1:
            raise PlatformError(
                f"FORCE_PLATFORM:TYPE has {types.size} entries for {used} plates (USED)"
            )
        kind = int(types[idx])
        if kind not in PLATFORM_CHANNELS:
            raise PlatformError(f"plate {idx + 1} has FORCE_PLATFORM:TYPE {kind}; supported: 1-4")
        n_ch = PLATFORM_CHANNELS[kind]
        if channel.shape[0] < n_ch or channel.shape[1] < idx + 1:
            raise PlatformError(
                f"FORCE_PLATFORM:CHANNEL has shape {channel.shape}; plate {idx + 1} "
                f"(TYPE {kind}) needs {n_ch} channels"
            )
        if corners_flat.size < 12 * (idx + 1):
            raise PlatformError(f"FORCE_PLATFORM:CORNERS too short for plate {idx + 1}")
        if origins.size < 3 * (idx + 1):
            raise PlatformError(f"FORCE_PLATFORM:ORIGIN too short for plate {idx + 1}")
        c4 = corners_flat[12 * idx : 12 * (idx + 1)].reshape(4, 3).T.copy()
        origin = origins[3 * idx : 3 * (idx + 1)].copy()
        if kind == 1:
            origin[:2] = 0.0
        if origin[2] > 0.0:
            origin = -origin
        cal_matrix = np.zeros((6, 6))
        if kind == 4:
            if cal is None or cal.ndim < 3 or cal.shape[2] <= idx:
                raise PlatformError(
                    f"plate {idx + 1} is TYPE 4 but FORCE_PLATFORM:CAL_MATRIX has no 6 x 6 "
                    f"matrix for it (shape {None if cal is None else cal.shape})"
                )
            if cal.shape[0] < 6 or cal.shape[1] < 6:
                raise PlatformError(
                    f"FORCE_PLATFORM:CAL_MATRIX has shape {cal.shape}; TYPE 4 needs 6 x 6"
                )
            # ezc3d reads the matrix with the skip of the stored dimensions and rows of 6.
            flat = cal.ravel(order="F")
            skip = cal.shape[0] * cal.shape[1]
            cal_matrix = flat[skip * idx : skip * idx + 36].reshape(6, 6).T.copy()
        cop_poly = np.zeros(12)
        if kind == 3 and poly.size:
            if poly.size < 12 * (idx + 1):
                raise PlatformError(f"FORCE_PLATFORM:FPCOPPOLY too short for plate {idx + 1}")
            cop_poly = poly[12 * idx : 12 * (idx + 1)].copy()
        out.append(
            PlatformParameters(
                index=idx,
                type=kind,
                channels=tuple(int(channel[j, idx]) - 1 for j in range(n_ch)),
                corners=c4,
                origin=origin,
                cal_matrix=cal_matrix,
                cop_poly=cop_poly,
                zero=zero,
            )
        )
    return out


def plate_axes(corners: np.ndarray) -> np.ndarray:
    """Rotation plate -> lab frame (columns: the plate's x, y, z in the lab frame) from CORNERS.

    x points from corner 2 to corner 1, y from corner 4 to corner 1 made
    orthogonal to x, z = x × y.

    Parameters
    ----------
    corners : array_like, shape (3, 4)
        Plate corners, lab frame (any length unit).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """
    c = np.asarray(corners, dtype=float)
    x = c[:, 0] - c[:, 1]
    y = c[:, 0] - c[:, 3]
    z = np.cross(x, y)
    y = np.cross(z, x)
    return np.column_stack([v / np.linalg.norm(v) for v in (x, y, z)])


def zero_frames(zero: tuple[int, int], n_frames: int) -> tuple[int, int] | None:
    """The 0-based, end-exclusive range of point frames that ``FORCE_PLATFORM:ZERO`` names.

    The two values are 1-based frame numbers counted from the first frame stored
    in the file. Following the C3D spec, 0 as the first value means frame 1, and
    (0, 0) means no baseline correction; a range whose last frame precedes its
    first (e.g. (1, 0)) is empty and also means none. The range is cut to the
    frames the file holds.

    Returns
    -------
    (start, stop) or None
        None when no baseline is to be subtracted.
    """
    first, last = int(zero[0]), int(zero[1])
    if first == 0 and last == 0:
        return None
    first = max(first, 1)
    last = min(last, n_frames)
    if last < first:
        return None
    return first - 1, last


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of (3, n) arrays (or a (3, n) and a (3, 1)), written out."""
    return np.stack(
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    )


def platform_signals(
    channels: np.ndarray,
    params: PlatformParameters,
) -> dict[str, np.ndarray]:
    """Force, moment, CoP and free moment of one plate from its analog channels.

    Parameters
    ----------
    channels : ndarray, shape (n_channels, n_samples)
        The plate's analog channels in ``FORCE_PLATFORM:CHANNEL`` order (file
        units: force unit, force unit × position unit, position unit), any
        baseline already subtracted.
    params : PlatformParameters
        The plate.

    Returns
    -------
    dict
        ``force``, ``moment``, ``center_of_pressure``, ``Tz``: each (3, n), lab
        frame, file units, with ezc3d's meanings: ``force`` the load on the
        plate; ``moment`` its moment about the centre of the plate surface
        (the transducer moment moved by ``ORIGIN``, the vector from the
        transducer origin to the surface centre; for TYPE 1, F × CoP - Tz);
        ``center_of_pressure`` on the surface (NaN or inf where the vertical
        force is zero); ``Tz`` the free moment of the load on the plate about
        the CoP (its x and y are zero up to rounding).
    """
    ch = np.asarray(channels, dtype=float)
    rot = plate_axes(params.corners)
    centre = params.corners.mean(axis=1)[:, None]
    origin = params.origin[:, None]
    n = ch.shape[1]
    with np.errstate(divide="ignore", invalid="ignore"):
        if params.type == 1:
            f_raw = ch[0:3]
            cop_raw = np.vstack([ch[3], ch[4], np.zeros(n)])
            tz_raw = np.vstack([np.zeros(n), np.zeros(n), ch[5]])
            force = rot @ f_raw
            cop_lab = rot @ cop_raw
            tz = rot @ tz_raw
            moment = _cross(force, cop_lab) - tz
            return {
                "force": force,
                "moment": moment,
                "center_of_pressure": cop_lab + centre,
                "Tz": tz,
            }
        if params.type == 3:
            a, b, az = params.origin
            f_raw = np.vstack([ch[0] + ch[1], ch[2] + ch[3], ch[4] + ch[5] + ch[6] + ch[7]])
            m_raw = np.vstack(
                [
                    b * (ch[4] + ch[5] - ch[6] - ch[7]),
                    a * (ch[5] + ch[6] - ch[4] - ch[7]),
                    b * (ch[1] - ch[0]) + a * (ch[2] - ch[3]),
                ]
            )
            m_raw = m_raw + _cross(f_raw, np.array([[0.0], [0.0], [az]]))
        else:
            data = ch[0:6]
            if params.type == 4:
                data = params.cal_matrix @ data
            f_raw = data[0:3]
            m_raw = data[3:6] + _cross(data[0:3], origin)
        cop_raw = np.vstack([-m_raw[1] / f_raw[2], m_raw[0] / f_raw[2], np.zeros(n)])
        if params.type == 3 and np.any(params.cop_poly):
            p = params.cop_poly
            x, y = cop_raw[0].copy(), cop_raw[1].copy()
            x_off = (p[0] * y**4 + p[1] * y**2 + p[2]) * x**3 + (
                p[3] * y**4 + p[4] * y**2 + p[5]
            ) * x
            y_off = (p[6] * x**4 + p[7] * x**2 + p[8]) * y**3 + (
                p[9] * x**4 + p[10] * x**2 + p[11]
            ) * y
            cop_raw[0] = x - x_off
            cop_raw[1] = y - y_off
        return {
            "force": rot @ f_raw,
            "moment": rot @ m_raw,
            "center_of_pressure": rot @ cop_raw + centre,
            "Tz": rot @ (m_raw - _cross(f_raw, -cop_raw)),
        }


def _units(parameters) -> tuple[str, str, str]:
    """(force, moment, position) units as ezc3d names them (N and m when absent)."""
    point = parameters.get("POINT", {})
    fp = parameters.get("FORCE_PLATFORM", {})
    pos = list(_values(point, "UNITS") or []) if "UNITS" in point else []
    frc = list(_values(fp, "UNITS") or []) if "UNITS" in fp else []
    position = str(pos[0]) if pos else "m"
    force = str(frc[0]) if frc else "N"
    return force, force + position, position


def extract_platforms(c, *, baseline: bool = False) -> list[dict]:
    """Every force plate of an opened file, computed from its analog channels.

    Parameters
    ----------
    c : ezc3d.c3d
        The file, read with or without ezc3d's extraction (only parameters and
        ``data.analogs`` are used).
    baseline : bool
        Subtract, from each load channel of a plate, its mean over the point
        frames of ``FORCE_PLATFORM:ZERO`` (:func:`zero_frames`) before the
        loads are computed (not the CoP channels of a TYPE-1 plate). Off by
        default, as in ezc3d; with it off the results agree with ezc3d's.

    Returns
    -------
    list of dict
        One dict per plate with the keys of ezc3d's ``c["data"]["platform"]``:
        ``force``, ``moment``, ``center_of_pressure``, ``Tz`` (3, n_analog
        samples); ``corners`` (3, 4); ``origin`` (3,); ``cal_matrix`` (6, 6);
        ``unit_force``, ``unit_moment``, ``unit_position``; plus ``type`` and
        ``baseline`` (the subtracted channel means, or None).

    Raises
    ------
    PlatformError
        Parameters that do not describe the plates, or a channel outside the analog data.
    """
    parameters = c["parameters"]
    plates = platform_parameters(parameters)
    analogs = np.asarray(c["data"]["analogs"], dtype=float)
    analogs = analogs[0] if analogs.ndim == 3 else analogs
    n_channels, n_samples = analogs.shape
    n_frames = int(np.asarray(c["data"]["points"]).shape[2])
    per_frame = n_samples // n_frames if n_frames else 0
    unit_force, unit_moment, unit_position = _units(parameters)
    out = []
    for pl in plates:
        bad = [ch + 1 for ch in pl.channels if not 0 <= ch < n_channels]
        if bad and n_samples:  # without samples there is nothing to read (ezc3d gives empty arrays)
            raise PlatformError(
                f"FORCE_PLATFORM:CHANNEL of plate {pl.index + 1} points at analog channel(s) "
                f"{bad}; the file has {n_channels}"
            )
        ch = analogs[list(pl.channels)] if n_samples else np.zeros((len(pl.channels), 0))
        offset = None
        window = zero_frames(pl.zero, n_frames) if baseline else None
        if window is not None and per_frame:
            start, stop = window
            offset = ch[:, start * per_frame : stop * per_frame].mean(axis=1)
            if pl.type == 1:
                offset[[3, 4]] = 0.0
            ch = ch - offset[:, None]
        sig = platform_signals(ch, pl)
        out.append(
            {
                **sig,
                "corners": pl.corners,
                "origin": pl.origin,
                "cal_matrix": pl.cal_matrix,
                "unit_force": unit_force,
                "unit_moment": unit_moment,
                "unit_position": unit_position,
                "type": pl.type,
                "baseline": offset,
            }
        )
    return out
