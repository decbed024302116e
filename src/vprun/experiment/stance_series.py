"""The stance series of one plate contact: the stance found on the analog samples, the leg
that stands on the plate, the filtered GRF and CoP, and the stance-normalised series
(:class:`~vprun.experiment.trial_types.StepSeries`). Used by
:func:`vprun.experiment.trial.preprocess_trial`."""

from __future__ import annotations

import numpy as np

from vprun import constants
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.kinematics import MARKER_LABELS, segment_length
from vprun.experiment.plausibility import (
    check_cop_inside_plate,
    check_grf_pivot,
    check_moment_channels,
    grf_line_foot_distance,
)
from vprun.experiment.signals import low_pass
from vprun.experiment.stance import Stance
from vprun.experiment.trial_types import PreprocessSettings, StepSeries

__all__ = ["FOOT_MARKERS", "MARKER_INDEX", "check_contact_order", "step_series"]

#: the markers of both feet (ankle and fifth toe)
FOOT_MARKERS = ("R_LMAL", "R_TOE5", "L_LMAL", "L_TOE5")
#: row of each contract marker in the markers array
MARKER_INDEX = {m: k for k, m in enumerate(MARKER_LABELS)}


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
            markers[MARKER_INDEX[f"{side}_LMAL"]][:, frames]
            + markers[MARKER_INDEX[f"{side}_TOE5"]][:, frames]
        )
        dist[side] = float(np.mean(np.hypot(foot[0] - cop_xz[0], foot[2] - cop_xz[1])))
    return min(dist, key=dist.get)


def check_contact_order(stances: dict[int, Stance], fs: float) -> None:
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


def step_series(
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
    heel = np.vstack(
        [np.interp(t, t_point, markers[MARKER_INDEX[f"{leg}_LMAL"], a]) for a in (0, 2)]
    )
    toe = np.vstack(
        [np.interp(t, t_point, markers[MARKER_INDEX[f"{leg}_TOE5"], a]) for a in (0, 2)]
    )
    dist = grf_line_foot_distance(cop[[0, 2]], np.vstack([fx, fz]), heel, toe)[loaded]
    leg_len = float(
        np.mean(
            segment_length(
                markers[MARKER_INDEX[f"{leg}_LMAL"]][:, frames],
                markers[MARKER_INDEX[f"{leg}_GTR"]][:, frames],
            )
        )
    )

    phase_t = np.linspace(t[0], t[-1], s.n_normalised)
    com_p = com_spline(phase_t)
    vel_p = com_vel_spline(phase_t)
    weight = mass_kg * constants.GRAVITY_M_PER_S2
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
