"""Preprocessing of one trial: from the reader's dataset to stance series.

Input is the :func:`vprun.io.c3d.read_trial` dataset (SI units, lab frame).
Output holds, for each plate contact (plate 1 = step -1, plate 2 = step 0),
the analog-rate stance samples (GRF, CoP relative to the CoM, CoM velocity)
and the stance-normalised series that later stages and the model comparison use.
The settings and result types are in :mod:`vprun.experiment.trial_types`, the series of one
plate contact in :mod:`vprun.experiment.stance_series`; this module runs the whole trial.
"""

from __future__ import annotations

import inspect

import numpy as np
import xarray as xr

from vprun import constants
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.kinematics import MARKER_LABELS, trunk_angle, winter_com
from vprun.experiment.plausibility import (
    check_grf_line_meets_foot,
    check_marker_scale,
    check_plate_surface,
    check_running_stance,
    check_trial_length,
    decide_grf_sign,
    effective_cutoff,
    running_direction,
)
from vprun.experiment.signals import fill_gaps, low_pass
from vprun.experiment.stance import check_live_channel, check_plate_channels, stance_phase
from vprun.experiment.stance_series import (
    FOOT_MARKERS,
    MARKER_INDEX,
    check_contact_order,
    step_series,
)
from vprun.experiment.trial_types import PreprocessSettings, StepSeries, TrialSeries

__all__ = [
    "PreprocessSettings",
    "StepSeries",
    "TrialSeries",
    "preprocess_trial",
    "signed_grf",
    "mirror_trial",
    "reader_kwargs",
    "GRAVITY",
    "STEPS",
]

GRAVITY = constants.GRAVITY_M_PER_S2  # m/s^2, docs/data-contract.md §2
#: Plate number -> step number (docs/data-contract.md §5).
STEPS = dict(constants.PLATE_STEP)


def _array(ds: xr.Dataset, name: str, dims: tuple[str, ...]) -> np.ndarray:
    """``ds[name].transpose(*dims).values`` without building a DataArray (a view, no copy)."""
    var = ds.variables[name]
    return np.transpose(var.values, [var.dims.index(d) for d in dims])


def reader_kwargs(reader, settings: PreprocessSettings) -> dict:
    """Keyword arguments to pass to ``reader``: ``grf_sign`` when the reader accepts it."""
    try:
        params = inspect.signature(reader).parameters
    except (TypeError, ValueError):
        return {}
    return {"grf_sign": settings.grf_sign} if "grf_sign" in params else {}


def signed_grf(
    ds: xr.Dataset, /, *, mode: str, threshold_n: float
) -> tuple[np.ndarray, tuple[int, ...]]:
    """GRF on the subject of every plate, with the sign decided per plate (docs/data-contract.md §5).

    A reader that reports ``grf_sign`` (plate) has multiplied ezc3d's lab-frame force by it;
    one that does not has negated it (the load-on-plate reading of the first contract). Either
    way the file's own force is recovered and :func:`decide_grf_sign` applied to it.

    Returns
    -------
    grf : ndarray (n_plate, 3, n_analog)
        GRF on the subject (N), lab frame.
    signs : tuple of int
        Factor applied to the file's force per plate (+1 reaction, -1 action).

    Raises
    ------
    TrialUnusableError
        A plate without load (no sign), or a forced mode contradicted by the data.
    """
    grf = _array(ds, "grf", ("plate", "axis", "analog_time")).astype(float)
    plates = [int(p) for p in ds.variables["plate"].values]
    if "grf_sign" in ds:
        reader_sign = np.asarray(ds.variables["grf_sign"].values, dtype=float).reshape(-1)
    else:
        reader_sign = -np.ones(len(plates))
    out, signs = np.empty_like(grf), []
    for k, plate in enumerate(plates):
        # a dead Fz first: the sign decision would call it "no load" instead
        check_live_channel(grf[k, 2], name="Fz", plate=plate)
        if reader_sign[k] == 0:
            why = (
                str(ds["grf_sign_reason"].values[k])
                if "grf_sign_reason" in ds
                else "it carries no load"
            )
            raise TrialUnusableError(
                f"no contact on plate {plate}: its GRF sign cannot be decided ({why})",
                check="grf_sign",
            )
        file_force = grf[k] * reader_sign[k]
        try:
            sign = decide_grf_sign(file_force[2], mode=mode, threshold_n=threshold_n, plate=plate)
        except TrialUnusableError as exc:
            if "carries no load" in exc.reason:
                raise TrialUnusableError(
                    f"no contact on plate {plate}: {exc.reason}", check=exc.check
                ) from None
            raise
        out[k] = sign * file_force
        signs.append(sign)
    return out, tuple(signs)


def mirror_trial(markers: np.ndarray, grf: np.ndarray, cop: np.ndarray, corners: np.ndarray | None):
    """Turn a trial 180 degrees about the vertical axis (x -> -x, y -> -y): a runner in -X then runs in +X.

    Parameters: markers (marker, 3, time), grf and cop (plate, 3, analog), corners (plate, 3, 4) or None.
    Returns new arrays; the frame stays right-handed and left stays left.
    """
    flip = np.array([-1.0, -1.0, 1.0])
    return (
        markers * flip[None, :, None],
        grf * flip[None, :, None],
        cop * flip[None, :, None],
        None if corners is None else corners * flip[None, :, None],
    )


def _plate_corners(ds: xr.Dataset) -> np.ndarray | None:
    """Plate corners (plate, axis, corner) in m from the reader, when it gives them."""
    for name in ("plate_corners", "corners"):
        if name in ds and {"plate", "axis"} <= set(ds[name].dims):
            other = [d for d in ds[name].dims if d not in ("plate", "axis")]
            return _array(ds, name, ("plate", "axis", *other)).astype(float)
    return None


def _free_moment_z(ds: xr.Dataset, n_plate: int, n_analog: int) -> np.ndarray:
    if "free_moment" not in ds:
        return np.full((n_plate, n_analog), np.nan)
    fm = ds.variables["free_moment"]
    if "axis" in fm.dims:
        z = ds.indexes["axis"].get_loc("z")
        return _array(ds, "free_moment", ("plate", "analog_time", "axis"))[..., z].astype(float)
    return _array(ds, "free_moment", ("plate", "analog_time")).astype(float)


def preprocess_trial(
    ds: xr.Dataset,
    /,
    *,
    settings: PreprocessSettings,
    mass_kg: float,
    height_m: float | None = None,
    condition: str | None = None,
) -> TrialSeries:
    """Preprocess one trial read by :func:`vprun.io.c3d.read_trial`.

    Steps, each check an exclusion that says what it saw (:mod:`vprun.experiment.plausibility`):
    length and cut-offs against the file's rates (a cut-off at or above Nyquist is lowered, and
    recorded, or excludes); the GRF sign per plate; plate-channel checks (dead, saturated,
    non-finite); contacts per plate (walking, treadmill, double support); marker gap filling
    (cubic spline, at most ``max_gap_frames``); the running direction from the CoM velocity (a
    runner in -X is mirrored, and recorded); the marker scale against ``height_m``; plate 2's
    surface against ``condition``; zero-lag Butterworth low-pass of markers and GRF; Winter CoM,
    its velocity (cubic spline derivative) at the analog samples; per contact the moment channels,
    the CoP inside the plate, the GRF line against the stance foot; CoP relative to the CoM; trunk
    angle; stance leg and its length.

    Parameters
    ----------
    ds : xarray.Dataset
        Reader dataset (markers (marker, axis, time) m; grf, cop (plate, axis,
        analog_time) N, m; plate_surface_z (plate) m; optional grf_sign (plate),
        plate_corners (plate, axis, corner) m, free_moment).
    settings : PreprocessSettings
    mass_kg : float
        Body mass (kg) for BW normalisation and energies.
    height_m : float, optional
        Standing height (m) of subjects.csv, for the marker-scale check (skipped without it).
    condition : str, optional
        Condition of trials.csv, for the plate-surface check (default: the file's own).

    Returns
    -------
    TrialSeries

    Raises
    ------
    TrialUnusableError
        With the reason the trial cannot be used.
    """
    if mass_kg <= 0:
        raise ValueError(f"mass_kg must be positive, got {mass_kg}")
    for var in ("markers", "grf", "cop", "plate_surface_z"):
        if var not in ds:
            raise ValueError(f"trial dataset lacks variable {var!r}")
    s, pl = settings, settings.plausibility
    fs_point = float(ds.attrs["point_rate_hz"])
    fs_analog = float(ds.attrs["analog_rate_hz"])
    t_point = ds.variables["time"].values.astype(float)
    t_analog = ds.variables["analog_time"].values.astype(float)
    check_trial_length(t_point.size, t_analog.size, order=s.filter_order)
    marker_cutoff, note_m = effective_cutoff(
        s.marker_cutoff_hz, fs_point, settings=pl, what="marker"
    )
    force_cutoff, note_f = effective_cutoff(s.force_cutoff_hz, fs_analog, settings=pl, what="force")
    notes = [n for n in (note_m, note_f) if n]

    grf, signs = signed_grf(ds, mode=s.grf_sign, threshold_n=s.stance_threshold_n)
    plate_index = {int(p): k for k, p in enumerate(ds.variables["plate"].values)}
    for plate in STEPS:
        if plate not in plate_index:
            raise TrialUnusableError(f"the trial has no plate {plate}")
    for plate in STEPS:
        check_plate_channels(
            grf[plate_index[plate]], saturation_run=s.saturation_run_samples, plate=plate
        )
    stances = {}
    for plate in STEPS:
        fz = grf[plate_index[plate], 2]
        check_running_stance(
            fz,
            threshold_n=s.stance_threshold_n,
            sampling_rate_hz=fs_analog,
            min_contact_s=s.min_contact_s,
            settings=pl,
            plate=plate,
        )
        stances[plate] = stance_phase(
            fz,
            threshold_n=s.stance_threshold_n,
            sampling_rate_hz=fs_analog,
            min_contact_s=s.min_contact_s,
            plate=plate,
        )
    check_contact_order(stances, fs_analog)

    # the contract landmarks in MARKER_LABELS order, positions looked up once (as .sel would)
    wanted = ds.indexes["marker"].get_indexer(list(MARKER_LABELS))
    if (wanted < 0).any():
        raise KeyError(
            f"markers not in the dataset: {[m for m, k in zip(MARKER_LABELS, wanted, strict=True) if k < 0]}"
        )
    markers_raw = _array(ds, "markers", ("marker", "axis", "time"))[wanted]
    gaps = fill_gaps(markers_raw, max_gap=s.max_gap_frames, names=MARKER_LABELS)
    cop_all = _array(ds, "cop", ("plate", "axis", "analog_time")).astype(float)
    corners = _plate_corners(ds)
    markers_unf = gaps.data
    ratio = float("nan")
    if height_m is not None and np.isfinite(height_m):
        ratio = check_marker_scale(
            markers_unf[MARKER_INDEX["C7"], 2],
            markers_unf[[MARKER_INDEX[m] for m in FOOT_MARKERS], 2],
            height_m=float(height_m),
            settings=pl,
            marker_units=str(ds.attrs.get("marker_units", "")),
        )
    direction = running_direction(winter_com(markers_unf)[0], t_point, settings=pl)
    mirrored = direction < 0
    if mirrored:
        markers_unf, grf, cop_all, corners = mirror_trial(markers_unf, grf, cop_all, corners)
        notes.append(
            "runner in -X: trial turned 180 degrees about the vertical axis into the contract frame"
        )
    surface = {
        p: float(ds.variables["plate_surface_z"].values[ds.indexes["plate"].get_loc(p)])
        for p in STEPS
    }
    cond = condition if condition is not None else str(ds.attrs.get("condition", ""))
    check_plate_surface(surface[1], surface[2], condition=cond, settings=pl)

    markers = low_pass(
        markers_unf, sampling_rate_hz=fs_point, cutoff_hz=marker_cutoff, order=s.filter_order
    )
    com = winter_com(markers)
    from scipy.interpolate import CubicSpline  # on first use: jobs that only read series skip it

    com_spline = CubicSpline(t_point, com, axis=1)
    com_vel_spline = com_spline.derivative()
    gamma = trunk_angle(markers[MARKER_INDEX["L5"]], markers[MARKER_INDEX["C7"]])
    tz_all = _free_moment_z(ds, grf.shape[0], t_analog.size)

    out, foot_distance = [], []
    for plate, step in STEPS.items():
        k = plate_index[plate]
        series, dist = step_series(
            plate=plate,
            step=step,
            stance=stances[plate],
            raw=grf[k],
            cop_raw=cop_all[k],
            corners=None if corners is None else corners[k],
            tz=tz_all[k],
            markers=markers,
            t_point=t_point,
            t_analog=t_analog,
            com_spline=com_spline,
            com_vel_spline=com_vel_spline,
            gamma=gamma,
            plate_z=surface[plate],
            force_cutoff=force_cutoff,
            fs_analog=fs_analog,
            mass_kg=mass_kg,
            s=s,
        )
        out.append(series)
        foot_distance.append(dist)
    if out[0].stance_leg == out[1].stance_leg:
        raise TrialUnusableError(f"the same foot ({out[0].stance_leg}) is on both plates")
    for plate, series, dist in zip(STEPS, out, foot_distance, strict=True):
        check_grf_line_meets_foot(dist, settings=pl, plate=plate, leg=series.stance_leg)
    return TrialSeries(
        steps=(out[0], out[1]),
        n_gap_samples_filled=gaps.n_filled,
        longest_gap_frames=gaps.longest_gap,
        grf_sign=(signs[plate_index[1]], signs[plate_index[2]]),
        mirrored=bool(mirrored),
        marker_cutoff_hz=marker_cutoff,
        force_cutoff_hz=force_cutoff,
        c7_height_ratio=ratio,
        notes=tuple(notes),
    )
