"""The loads on the force plates of an opened C3D file, in the contract frame, and the GRF sign.

:func:`plate_loads` turns every force plate of a file opened by
:func:`vprun.io.c3d_file.open_c3d` into a :class:`PlateLoad` in SI units and
the contract frame: the channel units are checked (:func:`_channel_units`),
the loads are computed from the analog channels (:mod:`vprun.io.c3d_plates`)
or by ezc3d (the reference path), and the sign that makes the stance load a
ground reaction on the subject is decided (:func:`_decide_sign`).
:func:`_select_plates` picks the plates of step -1 and step 0. Every public
name here is also importable from :mod:`vprun.io.c3d`.

Why this size (about 410 lines): one job, from the channels of a file to the
signed loads of its plates; :func:`plate_loads` and :func:`_channel_units`
check every parameter a lab export can get wrong, each with its own message.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vprun.io.c3d_file import (
    FORCE_UNITS_TO_N,
    LENGTH_UNITS_TO_M,
    MOMENT_UNITS,
    TrialFileError,
    _unit_key,
)

__all__ = [
    "COP_MIN_LOAD_N",
    "GRF_SIGN_MODES",
    "PLATE_EXTRACTIONS",
    "SIGN_MIN_LOAD_N",
    "PlateLoad",
    "plate_loads",
]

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
