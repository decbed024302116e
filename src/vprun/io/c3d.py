"""Reading C3D trial files into the contract dataset (docs/data-contract.md); the C3D package's front door.

A contract trial file holds the 12 landmark markers (``POINT:UNITS`` mm,
250 Hz) and two force plates of ``TYPE`` 2 (channels ``Fx1..Mz1``,
``Fx2..Mz2`` in N and N·mm, 1000 Hz). :func:`read_trial` turns one file into an
:class:`xarray.Dataset` in SI units and the contract frame; it also reads what
real labs export (any number of plates of TYPE 1-4, either sign convention,
other axes and marker sets through a lab profile, :mod:`vprun.io.lab`), or
refuses the file with a :class:`TrialFileError` that names it and the reason.

The reader is split along its seams; every public name of these modules is
re-exported here, so ``from vprun.io.c3d import X`` works for all of them:

- :mod:`vprun.io.c3d_file`: :func:`open_c3d` and the structural checks of a
  file (header, parameter section, completeness), :class:`TrialFileError`,
  the unit spellings, :func:`file_software`;
- :mod:`vprun.io.c3d_loads`: :func:`plate_loads`, :class:`PlateLoad`, the GRF
  sign rule and the plate selection;
- :mod:`vprun.io.c3d_plates`: the plate loads computed from the raw analog
  channels (vectorised; the same results as ezc3d's extraction to rounding,
  at a fraction of its cost). ezc3d's own extraction is the reference path:
  ``read_trial(..., plate_extraction="ezc3d")``;
- :mod:`vprun.io.c3d_write`: :func:`write_trial` (used by the synthetic
  generator), :class:`PlateGeometry`, :func:`contract_plates`,
  :func:`plate_channels`;
- :mod:`vprun.io.c3d_report`: the per-file report of ``vprun c3d``.

This module keeps :func:`read_trial` and its helpers. :func:`_read_trial`
runs the steps in order, one helper each: the landmark sources among the
file's labels, the point units, the rates, the landmark markers and their
gaps, the two plates (:func:`plate_loads` and the selection), the condition,
and the dataset (its variables, coordinates and attributes).

Why this size (about 700 lines): it does one job, turning an opened file into
the trial dataset, and about half of it is the interface of that job: the
docstring of :func:`read_trial` is the reference for every variable,
coordinate and attribute of the dataset (docs/data-contract.md points to it),
and the dataset helpers (:func:`_marker_variables`, :func:`_plate_variables`,
:func:`_trial_coords`) state each variable's units and long name. The file
checks, the plate loads and the writer, which are separate jobs, live in
their own modules.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import xarray as xr

from vprun.constants import ANALOG_RATE_HZ, LANDMARK_LABELS, POINT_RATE_HZ
from vprun.io.c3d_file import (
    FORCE_UNITS_TO_N,
    LENGTH_UNITS_TO_M,
    MOMENT_UNITS,
    TrialFileError,
    _param,
    _unit_key,
    file_software,
    open_c3d,
)
from vprun.io.c3d_loads import (
    COP_MIN_LOAD_N,
    GRF_SIGN_MODES,
    PLATE_EXTRACTIONS,
    SIGN_MIN_LOAD_N,
    PlateLoad,
    _select_plates,
    plate_loads,
)
from vprun.io.c3d_write import (
    ANALOG_LABELS,
    PLATE_TO_LAB,
    PlateGeometry,
    contract_plates,
    plate_channels,
    write_trial,
)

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


def _gap_runs(valid: np.ndarray) -> int:
    """Longest run of False in a boolean vector."""
    longest = run = 0
    for ok in valid:
        run = 0 if ok else run + 1
        longest = max(longest, run)
    return longest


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
    """Read the trial at ``p`` (arguments checked by :func:`read_trial`) into the contract dataset.

    ``opened`` is ``(c, checks)`` of :func:`open_c3d` when the caller has
    already opened the file (the ``vprun c3d`` report). The steps run in this
    order, so a file with several problems is refused for the first of them.
    """
    c, checks = (
        open_c3d(p, ezc3d_platforms=plate_extraction == "ezc3d") if opened is None else opened
    )
    notes: list[str] = []
    pts_all, found = _landmark_sources(c, checks, p, lab, notes)
    marker_units, to_m = _marker_units(c, p)
    n_frames = pts_all.shape[2]
    n_analog = int(np.asarray(c["data"]["analogs"]).shape[2])
    point_rate, analog_rate = _rates(
        c, p, n_frames, n_analog, checks.get("header_rate", float("nan"))
    )
    markers, residual = _landmark_markers(c, pts_all, found, lab, to_m)
    _check_gaps(markers, residual, max_gap_frames, p)
    chosen, selection = _trial_plates(
        c,
        p,
        lab=lab,
        grf_sign=grf_sign,
        sign_min_load_n=sign_min_load_n,
        cop_min_load_n=cop_min_load_n,
        plate_extraction=plate_extraction,
        plate_baseline=plate_baseline,
        n_analog=n_analog,
        notes=notes,
    )
    condition_in_file, condition = _condition(c, lab)
    f_units = sorted({pl.force_units for pl in chosen})
    m_units = sorted({pl.moment_units for pl in chosen})
    ds = xr.Dataset(
        data_vars={
            **_marker_variables(markers, residual, marker_units),
            **_plate_variables(chosen),
        },
        coords=_trial_coords(n_frames, point_rate, n_analog, analog_rate),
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


def _landmark_sources(c, checks: dict, p: Path, lab, notes: list[str]) -> tuple[np.ndarray, dict]:
    """The stored points and, per contract landmark, the indices of the file's markers that make it.

    Parameters
    ----------
    c : ezc3d.c3d
        The opened file.
    checks : dict
        The structural checks of :func:`open_c3d` (``header_frames``,
        ``point_frames``: the frame counts the file declares, or None).
    p : Path
        The file, for the messages.
    lab : LabProfile
        Maps the file's labels to the contract landmarks.
    notes : list of str
        Reader notes; labels beyond the point count and declared frame counts
        that differ from the stored ones are appended.

    Returns
    -------
    pts_all : ndarray, shape (4, n_points, n_frames)
        ``c["data"]["points"]`` as float: the file's units and axes, not yet
        the contract's.
    found : dict
        Landmark name -> indices into the file's points (several for a
        landmark that is their mean).

    Raises
    ------
    TrialFileError
        No point frames, or landmarks the profile cannot find in the labels.
    """
    pts_all = np.asarray(c["data"]["points"], dtype=float)
    n_points, n_frames = pts_all.shape[1], pts_all.shape[2]
    if n_frames == 0:
        raise TrialFileError(f"{p}: no point frames")
    labels, label_note = _marker_labels(c, p, n_points)  # the module global (tests patch it)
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
    return pts_all, found


def _marker_units(c, p: Path) -> tuple[str, float]:
    """``POINT:UNITS`` as stored (first entry) and its length in m (e.g. ``"mm"``, 0.001).

    Raises
    ------
    TrialFileError
        A length unit that is not in :data:`LENGTH_UNITS_TO_M`.
    """
    units = [str(u).strip() for u in _param(c, "POINT", "UNITS", p)]
    marker_units = units[0] if units else ""
    if _unit_key(marker_units) not in LENGTH_UNITS_TO_M:
        raise TrialFileError(
            f"{p}: POINT:UNITS {marker_units!r} not supported "
            f"(allowed: {', '.join(sorted(LENGTH_UNITS_TO_M))})"
        )
    return marker_units, LENGTH_UNITS_TO_M[_unit_key(marker_units)]


def _landmark_markers(
    c, pts_all: np.ndarray, found: dict, lab, to_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """The contract landmarks in m, in the contract frame, with NaN in the gaps.

    Parameters
    ----------
    c : ezc3d.c3d
        The opened file (for the point residuals).
    pts_all : ndarray, shape (4, n_points, n_frames)
        The stored points, file units and lab axes.
    found : dict
        Landmark name -> indices into the points (:func:`_landmark_sources`).
    lab : LabProfile
        Its ``rotation()`` (3 x 3) turns the file's axes into the contract frame.
    to_m : float
        Length of the file's point unit in m.

    Returns
    -------
    markers : ndarray, shape (n_landmarks, 3, n_frames)
        Positions in m, contract frame, in :data:`LANDMARK_LABELS` order; a
        landmark that is the mean of several markers is NaN where any of them
        is missing or has a negative residual.
    residual : ndarray, shape (n_landmarks, n_frames)
        The residual as stored (point units; the mean of the sources, -1 where
        any of them is a gap).
    """
    res_all = np.asarray(c["data"]["meta_points"]["residuals"], dtype=float)[0]
    rot = lab.rotation()
    n_frames = pts_all.shape[2]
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
    return markers, residual


def _check_gaps(
    markers: np.ndarray, residual: np.ndarray, max_gap_frames: int | None, p: Path
) -> None:
    """Refuse the file if a landmark has a gap longer than ``max_gap_frames`` point frames.

    A gap is a frame where ``markers`` (m, contract frame) is NaN or
    ``residual`` is negative; nothing is checked when ``max_gap_frames`` is None.

    Raises
    ------
    TrialFileError
        Names the first landmark (contract order) with a longer gap.
    """
    if max_gap_frames is None:
        return
    gap = np.isnan(markers).any(axis=1) | (residual < 0)
    for k, name in enumerate(LANDMARK_LABELS):
        longest = _gap_runs(~gap[k])
        if longest > max_gap_frames:
            raise TrialFileError(
                f"{p}: marker {name} has a gap of {longest} frames (max_gap_frames = {max_gap_frames})"
            )


def _trial_plates(
    c,
    p: Path,
    *,
    lab,
    grf_sign: str,
    sign_min_load_n: float,
    cop_min_load_n: float,
    plate_extraction: str,
    plate_baseline: bool,
    n_analog: int,
    notes: list[str],
) -> tuple[list[PlateLoad], str]:
    """The two plates of steps -1 and 0: loads (:func:`plate_loads`), selection and checks.

    Parameters as for :func:`read_trial` (loads in N, N·m and m, contract
    frame); ``n_analog`` is the file's analog sample count, which every chosen
    plate must have. Notes on corners that are level only within tolerance,
    on the choice among more than two plates and on units taken from the
    profile are appended to ``notes``.

    Returns
    -------
    chosen : list of PlateLoad
        The plates of steps -1 and 0, in that order.
    selection : str
        How they were chosen (the ``plate_selection`` attribute).

    Raises
    ------
    TrialFileError
        Bad plates, fewer than two, corners less level than
        ``lab.plate_level_tolerance_m`` (m), or another sample count.
    """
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
    return chosen, selection


def _condition(c, lab) -> tuple[str, str]:
    """``TRIAL_INFO:CONDITION`` as stored (``""`` if absent) and its contract name via ``lab``."""
    condition_raw = c["parameters"].get("TRIAL_INFO", {}).get("CONDITION", {}).get("value", [""])
    condition_in_file = str(condition_raw[0]).strip() if len(condition_raw) else ""
    condition = lab.contract_condition(condition_in_file) if condition_in_file else ""
    return condition_in_file, condition


def _marker_variables(markers: np.ndarray, residual: np.ndarray, marker_units: str) -> dict:
    """The ``markers`` (m, contract frame) and ``marker_residual`` (point units) variables."""
    return {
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
    }


def _plate_variables(chosen: list[PlateLoad]) -> dict:
    """The per-plate variables of the dataset, plate axis in the order of ``chosen``.

    ``grf`` (N, on the subject), ``cop`` (m), ``free_moment`` (N·m, on the
    plate) and ``plate_corners`` (m) are in the contract frame;
    ``plate_surface_z`` (m), ``grf_sign``, ``grf_sign_reason`` and
    ``plate_index`` are one value per plate (see :func:`read_trial`).
    """
    return {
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
    }


def _trial_coords(n_frames: int, point_rate: float, n_analog: int, analog_rate: float) -> dict:
    """Coordinates: ``marker``, ``axis``, ``time`` (s, i / POINT:RATE in Hz), ``analog_time`` (s), ``plate``."""
    return {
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
    }
