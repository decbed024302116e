"""Preprocessing of one trial: from the reader's dataset to stance series.

Input is the :func:`vprun.io.c3d.read_trial` dataset (SI units, lab frame).
Output holds, for each plate contact (plate 1 = step -1, plate 2 = step 0),
the analog-rate stance samples (GRF, CoP relative to the CoM, CoM velocity)
and the stance-normalised series that later stages and the model comparison use.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from scipy.interpolate import CubicSpline

from vprun import constants
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.kinematics import MARKER_LABELS, segment_length, trunk_angle, winter_com
from vprun.experiment.plausibility import (
    GRF_SIGN_MODES,
    PlausibilitySettings,
    check_cop_inside_plate,
    check_grf_line_meets_foot,
    check_grf_pivot,
    check_marker_scale,
    check_moment_channels,
    check_plate_surface,
    check_running_stance,
    check_trial_length,
    decide_grf_sign,
    effective_cutoff,
    grf_line_foot_distance,
    running_direction,
)
from vprun.experiment.signals import fill_gaps, low_pass
from vprun.experiment.stance import (
    Stance,
    check_live_channel,
    check_plate_channels,
    stance_phase,
)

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


@dataclass(frozen=True)
class PreprocessSettings:
    """Preprocessing parameters (config section ``preprocess`` plus ``analysis.n_normalised``).

    Attributes
    ----------
    filter_order : int
        Butterworth order of one pass (zero-lag filter has twice the order).
    marker_cutoff_hz, force_cutoff_hz : float
        Low-pass cut-offs (Hz).
    stance_threshold_n : float
        Vertical GRF threshold of stance (N).
    max_gap_frames : int
        Longest marker gap that is filled (point frames).
    min_contact_s : float
        Shortest run above threshold that counts as a contact (s).
    saturation_run_samples : int
        Identical consecutive extreme samples that count as saturation.
    n_normalised : int
        Samples of the stance-normalised series (0..100 % of stance).
    grf_sign : {"auto", "reaction", "action"}
        How the sign of each plate's force is decided (docs/data-contract.md §5): from the data
        (``auto``), or forced: ``reaction`` = the file stores the reaction on the subject (real
        exports), ``action`` = the load on the plate.
    plausibility : PlausibilitySettings
        Thresholds of the plausibility checks (``preprocess.plausibility``).
    """

    filter_order: int = 4
    marker_cutoff_hz: float = 12.0
    force_cutoff_hz: float = 300.0
    stance_threshold_n: float = 20.0
    max_gap_frames: int = 10
    min_contact_s: float = 0.03
    saturation_run_samples: int = 5
    n_normalised: int = 101
    grf_sign: str = "auto"
    plausibility: PlausibilitySettings = field(default_factory=PlausibilitySettings)

    def __post_init__(self):
        if self.grf_sign not in GRF_SIGN_MODES:
            raise ValueError(f"grf_sign must be one of {GRF_SIGN_MODES}, got {self.grf_sign!r}")
        if self.filter_order < 1 or self.n_normalised < 3 or self.max_gap_frames < 0:
            raise ValueError(
                "filter_order >= 1, n_normalised >= 3 and max_gap_frames >= 0 are required"
            )
        if self.marker_cutoff_hz <= 0 or self.force_cutoff_hz <= 0 or self.stance_threshold_n <= 0:
            raise ValueError("cut-offs and the stance threshold must be positive")

    @classmethod
    def from_config(cls, preprocess: dict, analysis: dict) -> PreprocessSettings:
        keys = {f for f in cls.__dataclass_fields__ if f not in ("n_normalised", "plausibility")}
        return cls(
            **{k: v for k, v in preprocess.items() if k in keys},
            plausibility=PlausibilitySettings.from_config(preprocess.get("plausibility")),
            n_normalised=int(analysis.get("n_normalised", 101)),
        )


@dataclass(frozen=True)
class StepSeries:
    """One plate contact.

    Attributes
    ----------
    step : int
        -1 (plate 1) or 0 (plate 2).
    time_s : ndarray (n,)
        Analog sample times of the stance (s), touch-down first, take-off last.
    grf_x_n, grf_z_n : ndarray (n,)
        Filtered GRF on the subject (N).
    grf_unfiltered_x_n, grf_unfiltered_z_n : ndarray (n,)
        Unfiltered GRF on the subject (N), for the impulses.
    cop_rel_x_m, cop_rel_z_m : ndarray (n,)
        CoP minus CoM (m), gravity-aligned, CoM-centred frame.
    com_vx_m_per_s, com_vz_m_per_s : ndarray (n,)
        CoM velocity (m/s).
    plate_surface_z_m : float
        Plate surface height (m).
    stance_leg : str
        "R" or "L": side whose foot is on the plate.
    stance_leg_length_m : float
        Mean LMAL-GTR distance of the stance leg during stance (m).
    normalised : dict[str, ndarray (n_normalised,)]
        Stance-normalised series: com_height_m (above the plate surface),
        com_vx_m_per_s, com_vz_m_per_s, trunk_angle_rad, grf_x_bw, grf_z_bw,
        kinetic_energy_j, potential_energy_j (m g height above the plate).
    """

    step: int
    time_s: np.ndarray
    grf_x_n: np.ndarray
    grf_z_n: np.ndarray
    grf_unfiltered_x_n: np.ndarray
    grf_unfiltered_z_n: np.ndarray
    cop_rel_x_m: np.ndarray
    cop_rel_z_m: np.ndarray
    com_vx_m_per_s: np.ndarray
    com_vz_m_per_s: np.ndarray
    plate_surface_z_m: float
    stance_leg: str
    stance_leg_length_m: float
    normalised: dict

    @property
    def touchdown_s(self) -> float:
        return float(self.time_s[0])

    @property
    def takeoff_s(self) -> float:
        return float(self.time_s[-1])


@dataclass(frozen=True)
class TrialSeries:
    """Both contacts of one trial plus bookkeeping.

    Attributes
    ----------
    steps : (StepSeries, StepSeries)
        Step -1 (plate 1) and step 0 (plate 2).
    n_gap_samples_filled, longest_gap_frames : int
        Marker gap filling.
    grf_sign : (int, int)
        Factor applied to each plate's lab-frame force as the file gives it (ezc3d ``force``):
        +1 the file stores the reaction on the subject, -1 the load on the plate.
    mirrored : bool
        The runner went in -X; the trial was turned 180 degrees about the vertical axis into
        the contract frame.
    marker_cutoff_hz, force_cutoff_hz : float
        Cut-offs applied (lowered below Nyquist when the configured ones were not).
    c7_height_ratio : float
        Median C7 height above the feet / subject height (NaN when no height was given).
    notes : tuple of str
        Corrections made to this trial (lowered cut-offs, mirroring).
    """

    steps: tuple[StepSeries, StepSeries]
    n_gap_samples_filled: int
    longest_gap_frames: int
    grf_sign: tuple[int, int] = (1, 1)
    mirrored: bool = False
    marker_cutoff_hz: float = float("nan")
    force_cutoff_hz: float = float("nan")
    c7_height_ratio: float = float("nan")
    notes: tuple[str, ...] = ()


_FOOT_MARKERS = ("R_LMAL", "R_TOE5", "L_LMAL", "L_TOE5")
_IDX = {m: k for k, m in enumerate(MARKER_LABELS)}


def _filter_segment(x: np.ndarray, *, fs: float, cutoff: float, order: int) -> np.ndarray:
    """Low-pass a short stance segment; segments too short for the filter's padding stay raw."""
    padlen = 3 * (2 * ((order + 1) // 2) + 1)
    if x.shape[-1] <= padlen:
        return x.copy()
    return low_pass(x, sampling_rate_hz=fs, cutoff_hz=cutoff, order=order)


def _stance_leg(markers: np.ndarray, frames: np.ndarray, cop_xz: np.ndarray) -> str:
    """Side whose foot (midpoint LMAL-TOE5) is nearest the CoP in the sagittal plane over the stance frames.

    The distance uses x and z: around mid-stance the swing foot passes the stance
    foot in x, but it is well above the plate.
    """
    dist = {}
    for side in ("R", "L"):
        foot = 0.5 * (
            markers[_IDX[f"{side}_LMAL"]][:, frames] + markers[_IDX[f"{side}_TOE5"]][:, frames]
        )
        dist[side] = float(np.mean(np.hypot(foot[0] - cop_xz[0], foot[2] - cop_xz[1])))
    return min(dist, key=dist.get)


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
    grf = ds["grf"].transpose("plate", "axis", "analog_time").values.astype(float)
    plates = [int(p) for p in ds["plate"].values]
    if "grf_sign" in ds:
        reader_sign = np.asarray(ds["grf_sign"].values, dtype=float).reshape(-1)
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
            return ds[name].transpose("plate", "axis", *other).values.astype(float)
    return None


def _free_moment_z(ds: xr.Dataset, n_plate: int, n_analog: int) -> np.ndarray:
    if "free_moment" not in ds:
        return np.full((n_plate, n_analog), np.nan)
    fm = ds["free_moment"]
    if "axis" in fm.dims:
        fm = fm.sel(axis="z")
    return fm.transpose("plate", "analog_time").values.astype(float)


def _check_contact_order(stances: dict[int, Stance], fs: float) -> None:
    s1, s2 = stances[1], stances[2]
    if s2.start <= s1.stop:
        if s2.stop < s1.start:
            raise TrialUnusableError(
                "contact on plate 2 starts before the contact on plate 1 ends "
                "(plate 2 is hit first: a runner in the other direction?)",
                check="contact_order",
            )
        overlap = (min(s1.stop, s2.stop) - max(s1.start, s2.start) + 1) / fs
        raise TrialUnusableError(
            f"double support: plates 1 and 2 are loaded together for {overlap:.2f} s (contact on plate 2 starts "
            "before the contact on plate 1 ends): a walking trial, not running",
            check="walking_or_treadmill",
        )


def _step_series(
    *,
    plate: int,
    step: int,
    stance: Stance,
    raw: np.ndarray,
    cop_raw: np.ndarray,
    corners: np.ndarray | None,
    tz: np.ndarray,
    markers: np.ndarray,
    t_point: np.ndarray,
    t_analog: np.ndarray,
    com_spline,
    com_vel_spline,
    gamma: np.ndarray,
    plate_z: float,
    force_cutoff: float,
    fs_analog: float,
    mass_kg: float,
    s: PreprocessSettings,
) -> tuple[StepSeries, np.ndarray]:
    """One plate contact: plate checks, filtered stance samples and the stance-normalised series.

    Also returns the distance (m) of the GRF line from the stance foot at every loaded sample.
    """
    pl = s.plausibility
    check_moment_channels(raw, cop_raw, tz, settings=pl, plate=plate)
    check_grf_pivot(raw, cop_raw, plate_z, settings=pl, plate=plate)
    filtered = low_pass(
        raw, sampling_rate_hz=fs_analog, cutoff_hz=force_cutoff, order=s.filter_order
    )
    win = slice(stance.start, stance.stop + 1)
    t = t_analog[win]
    if t[0] < t_point[0] or t[-1] > t_point[-1]:
        raise TrialUnusableError(f"contact on plate {plate} extends beyond the marker recording")
    cop = cop_raw[:, win]
    if not np.all(np.isfinite(cop[[0, 2]])):
        raise TrialUnusableError(f"CoP of plate {plate} undefined during stance")
    if corners is not None:
        check_cop_inside_plate(cop[:2], raw[2, win], corners[:2], settings=pl, plate=plate)
    cop = _filter_segment(cop, fs=fs_analog, cutoff=force_cutoff, order=s.filter_order)
    com_t = com_spline(t)
    vel_t = com_vel_spline(t)
    fx, fz = filtered[0, win], filtered[2, win]

    frames = np.flatnonzero((t_point >= t[0]) & (t_point <= t[-1]))
    if frames.size < 2:
        raise TrialUnusableError(f"contact on plate {plate} shorter than two marker frames")
    cop_frames = np.vstack(
        [np.interp(t_point[frames], t, cop[0]), np.interp(t_point[frames], t, cop[2])]
    )
    leg = _stance_leg(markers, frames, cop_frames)
    loaded = raw[2, win] > pl.cop_load_n
    heel = np.vstack([np.interp(t, t_point, markers[_IDX[f"{leg}_LMAL"], a]) for a in (0, 2)])
    toe = np.vstack([np.interp(t, t_point, markers[_IDX[f"{leg}_TOE5"], a]) for a in (0, 2)])
    dist = grf_line_foot_distance(cop[[0, 2]], np.vstack([fx, fz]), heel, toe)[loaded]
    leg_len = float(
        np.mean(
            segment_length(
                markers[_IDX[f"{leg}_LMAL"]][:, frames], markers[_IDX[f"{leg}_GTR"]][:, frames]
            )
        )
    )

    phase_t = np.linspace(t[0], t[-1], s.n_normalised)
    com_p = com_spline(phase_t)
    vel_p = com_vel_spline(phase_t)
    weight = mass_kg * GRAVITY
    height = com_p[2] - plate_z
    normalised = {
        "com_height_m": height,
        "com_vx_m_per_s": vel_p[0],
        "com_vz_m_per_s": vel_p[2],
        "trunk_angle_rad": np.interp(phase_t, t_point, gamma),
        "grf_x_bw": np.interp(phase_t, t, fx) / weight,
        "grf_z_bw": np.interp(phase_t, t, fz) / weight,
        "kinetic_energy_j": 0.5 * mass_kg * (vel_p[0] ** 2 + vel_p[2] ** 2),
        "potential_energy_j": weight * height,
    }
    return StepSeries(
        step=step,
        time_s=t,
        grf_x_n=fx,
        grf_z_n=fz,
        grf_unfiltered_x_n=raw[0, win].copy(),
        grf_unfiltered_z_n=raw[2, win].copy(),
        cop_rel_x_m=cop[0] - com_t[0],
        cop_rel_z_m=cop[2] - com_t[2],
        com_vx_m_per_s=vel_t[0],
        com_vz_m_per_s=vel_t[2],
        plate_surface_z_m=plate_z,
        stance_leg=leg,
        stance_leg_length_m=leg_len,
        normalised=normalised,
    ), dist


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
    t_point = ds["time"].values.astype(float)
    t_analog = ds["analog_time"].values.astype(float)
    check_trial_length(t_point.size, t_analog.size, order=s.filter_order)
    marker_cutoff, note_m = effective_cutoff(
        s.marker_cutoff_hz, fs_point, settings=pl, what="marker"
    )
    force_cutoff, note_f = effective_cutoff(s.force_cutoff_hz, fs_analog, settings=pl, what="force")
    notes = [n for n in (note_m, note_f) if n]

    grf, signs = signed_grf(ds, mode=s.grf_sign, threshold_n=s.stance_threshold_n)
    plate_index = {int(p): k for k, p in enumerate(ds["plate"].values)}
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
    _check_contact_order(stances, fs_analog)

    markers_raw = (
        ds["markers"].sel(marker=list(MARKER_LABELS)).transpose("marker", "axis", "time").values
    )
    gaps = fill_gaps(markers_raw, max_gap=s.max_gap_frames, names=MARKER_LABELS)
    cop_all = ds["cop"].transpose("plate", "axis", "analog_time").values.astype(float)
    corners = _plate_corners(ds)
    markers_unf = gaps.data
    ratio = float("nan")
    if height_m is not None and np.isfinite(height_m):
        ratio = check_marker_scale(
            markers_unf[_IDX["C7"], 2],
            markers_unf[[_IDX[m] for m in _FOOT_MARKERS], 2],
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
    surface = {p: float(ds["plate_surface_z"].sel(plate=p)) for p in STEPS}
    cond = condition if condition is not None else str(ds.attrs.get("condition", ""))
    check_plate_surface(surface[1], surface[2], condition=cond, settings=pl)

    markers = low_pass(
        markers_unf, sampling_rate_hz=fs_point, cutoff_hz=marker_cutoff, order=s.filter_order
    )
    com = winter_com(markers)
    com_spline = CubicSpline(t_point, com, axis=1)
    com_vel_spline = com_spline.derivative()
    gamma = trunk_angle(markers[_IDX["L5"]], markers[_IDX["C7"]])
    tz_all = _free_moment_z(ds, grf.shape[0], t_analog.size)

    out, foot_distance = [], []
    for plate, step in STEPS.items():
        k = plate_index[plate]
        series, dist = _step_series(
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
