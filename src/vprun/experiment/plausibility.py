"""Plausibility checks of one trial: each either passes, corrects the trial and says so, or excludes it.

These checks stand between the reader (:func:`vprun.io.c3d.read_trial`, which
checks the file: units, rates, plate parameters) and the analysis, so that no
silently wrong number reaches a table (issue 10, item 4). Every failing check
raises :class:`~vprun.experiment.errors.TrialUnusableError` with a ``check``
name (the config key under ``preprocess.plausibility`` that sets its threshold,
where there is one) and a message that says what was seen.

All inputs are SI, lab frame of the data contract (docs/data-contract.md §2):
X forward, Y left, Z up. The checks of the force plates are in
:mod:`vprun.experiment.plate_checks` (importable from here too).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vprun import constants
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.signals import true_runs

__all__ = [
    "PlausibilitySettings",
    "PLATE2_DROP_BY_CONDITION",
    "GRF_SIGN_MODES",
    "decide_grf_sign",
    "effective_cutoff",
    "min_filter_frames",
    "check_trial_length",
    "check_marker_scale",
    "running_direction",
    "check_running_stance",
]

#: Modes of ``preprocess.grf_sign``: ``auto`` decides per plate from the data; ``reaction``: the file
#: stores the reaction on the subject (ezc3d's lab-frame Fz > 0 in stance; Vicon, QTM, Motion Analysis);
#: ``action``: the file stores the load on the plate (ezc3d's Fz < 0 in stance; the Peak sample).
GRF_SIGN_MODES = ("auto", "reaction", "action")
_MODE_SIGN = {"reaction": 1, "action": -1}

#: Plate-2 surface height relative to plate 1 by condition, in units of the configured step-down
#: height (data contract §5 and the paper: V0 level; V10 and C10 lowered; C0 lowered too, with a
#: block on it under the sheet that makes the step itself level).
PLATE2_DROP_BY_CONDITION = {
    c: -1.0 if c in constants.PLATE2_LOWERED_CONDITIONS else 0.0 for c in constants.CONDITIONS
}


@dataclass(frozen=True)
class PlausibilitySettings:
    """Thresholds of the plausibility checks (config section ``preprocess.plausibility``).

    Attributes
    ----------
    c7_height_ratio_min, c7_height_ratio_max : float
        Allowed range of (median C7 height above the lowest foot marker) / ``height_m`` of
        subjects.csv. Markers in the wrong unit (m labelled mm, cm labelled mm, ...) are off by
        a factor 10 or 1000.
    min_running_speed_m_per_s : float
        Smallest mean horizontal CoM speed of a running trial (m/s); slower is a walking,
        treadmill or standing trial.
    max_stance_s : float
        Longest contact on one plate for running (s); longer is walking.
    cop_load_n : float
        Vertical load (N) above which the CoP is checked.
    cop_outside_margin_m : float
        How far (m) a loaded CoP may lie outside the plate outline.
    cop_outside_max_fraction : float
        Largest fraction of the loaded samples whose CoP may lie beyond that margin: measured
        plates put a few low-load touch-down samples outside (7 of a contact in the c3d.org
        type-2a sample, all below 160 N).
    grf_line_foot_max_m : float
        Largest median distance (m), in the sagittal plane, between the GRF line through the
        CoP and the stance foot (segment lateral malleolus - fifth toe).
    step_down_m : float
        Height (m) by which plate 2 is lowered for V10, C10 and C0 (the paper: 0.10 m).
    surface_height_tolerance_m : float
        Allowed deviation (m) of plate 2's surface from the height its condition implies.
    dead_moment_rel_residual : float
        A moment channel is dead when the CoP coordinate (or free moment) it gives is an
        affine function of the forces alone, to this relative residual.
    grf_pivot_min_spread_m : float
        Smallest median distance (m) of a plate's lab-frame GRF lines (X-Z plane) from their
        least-squares common point. With moments far too small (N m labelled N mm) every line
        passes through the transducer origin: measured below 0.05 mm, against 3.3-7.7 mm on the
        synthetic trials.
    cutoff_above_nyquist : {"lower", "exclude"}
        What to do with a cut-off at or above the Nyquist frequency of a file.
    nyquist_fraction : float
        The cut-off is lowered to this fraction of the Nyquist frequency.
    """

    c7_height_ratio_min: float = 0.6
    c7_height_ratio_max: float = 1.0
    min_running_speed_m_per_s: float = 2.0
    max_stance_s: float = 0.45
    cop_load_n: float = 50.0
    cop_outside_margin_m: float = 0.02
    cop_outside_max_fraction: float = 0.05
    grf_line_foot_max_m: float = 0.10
    step_down_m: float = -constants.LOWERED_PLATE2_Z_M
    surface_height_tolerance_m: float = 0.02
    dead_moment_rel_residual: float = 1e-9
    grf_pivot_min_spread_m: float = 0.0005
    cutoff_above_nyquist: str = "lower"
    nyquist_fraction: float = 0.8

    def __post_init__(self):
        if not 0 < self.c7_height_ratio_min < self.c7_height_ratio_max:
            raise ValueError("0 < c7_height_ratio_min < c7_height_ratio_max is required")
        if self.cutoff_above_nyquist not in ("lower", "exclude"):
            raise ValueError(
                f"cutoff_above_nyquist must be lower or exclude, got {self.cutoff_above_nyquist!r}"
            )
        if not 0 < self.nyquist_fraction < 1:
            raise ValueError(f"nyquist_fraction must lie in (0, 1), got {self.nyquist_fraction}")
        for name in (
            "min_running_speed_m_per_s",
            "max_stance_s",
            "cop_load_n",
            "cop_outside_margin_m",
            "grf_line_foot_max_m",
            "step_down_m",
            "cop_outside_max_fraction",
            "surface_height_tolerance_m",
            "dead_moment_rel_residual",
            "grf_pivot_min_spread_m",
        ):
            if not getattr(self, name) >= 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")

    @classmethod
    def from_config(cls, section: dict | None) -> PlausibilitySettings:
        section = dict(section or {})
        extra = sorted(set(section) - set(cls.__dataclass_fields__))
        if extra:
            raise ValueError(f"unknown preprocess.plausibility settings: {', '.join(extra)}")
        return cls(**section)


# ---------------------------------------------------------------------------
# GRF sign


def decide_grf_sign(fz_file, /, *, mode: str, threshold_n: float, plate: int | str) -> int:
    """Factor (+1 or -1) that turns a plate's lab-frame vertical force as ezc3d gives it into the GRF on the subject.

    Stance is the large vertical load during a contact, whatever its sign
    (docs/data-contract.md §5): in ``auto`` mode the sign is that of the larger of the
    loads above ``threshold_n`` and below ``-threshold_n`` (summed over samples).

    Parameters
    ----------
    fz_file : array_like (n,)
        Vertical component of ezc3d's lab-frame ``force`` of one plate (N), unfiltered.
    mode : {"auto", "reaction", "action"}
    threshold_n : float
        Stance threshold (N).
    plate : int or str
        Plate number, for the messages.

    Returns
    -------
    int
        +1 (the file stores the reaction on the subject) or -1 (the load on the plate).

    Raises
    ------
    TrialUnusableError
        ``check="grf_sign"``: the plate carries no load, so its sign cannot be decided; or a forced
        mode puts the large load below zero.
    """
    if mode not in GRF_SIGN_MODES:
        raise ValueError(f"grf_sign mode must be one of {GRF_SIGN_MODES}, got {mode!r}")
    f = np.nan_to_num(np.asarray(fz_file, dtype=float), nan=0.0)
    up = float(np.sum(f[f > threshold_n]))
    down = float(-np.sum(f[f < -threshold_n]))
    if up == 0.0 and down == 0.0:
        raise TrialUnusableError(
            f"plate {plate} carries no load (|Fz| never above {threshold_n:g} N): its GRF sign cannot be decided",
            check="grf_sign",
        )
    decided = 1 if up >= down else -1
    if mode == "auto":
        return decided
    sign = _MODE_SIGN[mode]
    if sign != decided:
        peak = float(f[np.argmax(np.abs(f))]) * sign
        other = "action" if mode == "reaction" else "reaction"
        raise TrialUnusableError(
            f"plate {plate}: with preprocess.grf_sign = {mode} the vertical GRF on the subject is negative "
            f"during the contact (peak {peak:.0f} N): the file stores the {other} convention "
            f"(set preprocess.grf_sign to auto or {other})",
            check="grf_sign",
        )
    return sign


# ---------------------------------------------------------------------------
# Filtering limits


def effective_cutoff(
    cutoff_hz: float, sampling_rate_hz: float, /, *, settings: PlausibilitySettings, what: str
) -> tuple[float, str]:
    """The cut-off to apply at this sampling rate, and a note when it had to be lowered.

    Returns ``(cutoff_hz, note)``; ``note`` is empty when the configured cut-off is below Nyquist.

    Raises
    ------
    TrialUnusableError
        ``check="cutoff_above_nyquist"`` when it is at or above Nyquist and the setting says exclude.
    """
    nyquist = sampling_rate_hz / 2.0
    if cutoff_hz < nyquist:
        return float(cutoff_hz), ""
    if settings.cutoff_above_nyquist == "exclude":
        raise TrialUnusableError(
            f"{what} cut-off {cutoff_hz:g} Hz is at or above the Nyquist frequency {nyquist:g} Hz of this file "
            f"({sampling_rate_hz:g} Hz; preprocess.plausibility.cutoff_above_nyquist = exclude)",
            check="cutoff_above_nyquist",
        )
    lowered = settings.nyquist_fraction * nyquist
    return lowered, (
        f"{what} cut-off lowered from {cutoff_hz:g} Hz to {lowered:g} Hz "
        f"({settings.nyquist_fraction:g} x Nyquist of {sampling_rate_hz:g} Hz)"
    )


def min_filter_frames(order: int) -> int:
    """Fewest samples the zero-lag filter of ``order`` can filter: scipy ``sosfiltfilt``'s default padding + 1."""
    n_sections = (int(order) + 1) // 2
    # sosfiltfilt: padlen = 3 * (2 * n_sections + 1 - (number of sections with a zero b2 and a2)),
    # an odd order has one first-order section.
    padlen = 3 * (2 * n_sections + 1 - (int(order) % 2))
    return padlen + 1


def check_trial_length(n_frames: int, n_analog: int, /, *, order: int) -> None:
    """Exclude a trial too short for the zero-lag filter (``check="too_short"``)."""
    need = min_filter_frames(order)
    if n_frames < need:
        raise TrialUnusableError(
            f"trial too short to filter: {n_frames} point frame(s); the order-{order} zero-lag filter needs "
            f"at least {need}",
            check="too_short",
        )
    if n_analog < need:
        raise TrialUnusableError(
            f"trial too short to filter: {n_analog} analog sample(s); the order-{order} zero-lag filter needs "
            f"at least {need}",
            check="too_short",
        )


# ---------------------------------------------------------------------------
# Markers


def check_marker_scale(
    c7_z, foot_z, /, *, height_m: float, settings: PlausibilitySettings, marker_units: str = ""
) -> float:
    """Compare the standing height implied by C7 and the feet with ``height_m`` of subjects.csv.

    Parameters
    ----------
    c7_z : array_like (n_frames,)
        C7 height (m).
    foot_z : array_like (k, n_frames)
        Heights (m) of the foot markers (LMAL, TOE5 of both sides).
    height_m : float
        Standing height of the subject (m).

    Returns
    -------
    float
        The ratio median(C7 - lowest foot marker) / height_m.

    Raises
    ------
    TrialUnusableError
        ``check="c7_height_ratio"`` outside the configured range: the markers are not in the unit
        ``POINT:UNITS`` says.
    """
    if not height_m > 0:
        raise ValueError(f"height_m must be positive, got {height_m}")
    lowest = np.nanmin(np.asarray(foot_z, dtype=float), axis=0)
    ratio = float(np.nanmedian(np.asarray(c7_z, dtype=float) - lowest)) / height_m
    if not settings.c7_height_ratio_min <= ratio <= settings.c7_height_ratio_max:
        unit = f" (POINT:UNITS {marker_units!r})" if marker_units else ""
        raise TrialUnusableError(
            f"marker scale implausible: C7 stands {ratio * height_m:.4g} m above the feet, {ratio:.3g} x the "
            f"subject's height {height_m:g} m (allowed {settings.c7_height_ratio_min:g}-"
            f"{settings.c7_height_ratio_max:g}): the markers are not in the unit the file says{unit}",
            check="c7_height_ratio",
        )
    return ratio


def running_direction(com_x, time_s, /, *, settings: PlausibilitySettings) -> int:
    """+1 for a runner going in +X, -1 in -X (then the trial is mirrored), from the mean CoM velocity.

    Raises
    ------
    TrialUnusableError
        ``check="min_running_speed_m_per_s"``: the mean horizontal CoM speed is below the running
        minimum (a treadmill, walking or standing trial).
    """
    x = np.asarray(com_x, dtype=float)
    t = np.asarray(time_s, dtype=float)
    speed = float(np.polyfit(t, x, 1)[0]) if t.size > 1 else 0.0
    if abs(speed) < settings.min_running_speed_m_per_s:
        raise TrialUnusableError(
            f"not a running trial over the plates: mean horizontal CoM speed {abs(speed):.2f} m/s is below "
            f"preprocess.plausibility.min_running_speed_m_per_s = {settings.min_running_speed_m_per_s:g} m/s "
            "(treadmill, walking or standing trial?)",
            check="min_running_speed_m_per_s",
        )
    return 1 if speed > 0 else -1


# ---------------------------------------------------------------------------
# Gait


def check_running_stance(
    fz,
    /,
    *,
    threshold_n: float,
    sampling_rate_hz: float,
    min_contact_s: float,
    settings: PlausibilitySettings,
    plate: int | str,
) -> None:
    """Exclude walking / treadmill patterns on one plate: many contacts, or a contact too long for running.

    Raises
    ------
    TrialUnusableError
        ``check="walking_or_treadmill"``, saying how many contacts and how long.
    """
    f = np.nan_to_num(np.asarray(fz, dtype=float), nan=-np.inf)
    runs = true_runs(f > threshold_n)
    min_len = max(2, int(round(min_contact_s * sampling_rate_hz)))
    contacts = [(a, b) for a, b in runs if b - a >= min_len]
    if len(contacts) > 2:
        durations = ", ".join(f"{(b - a) / sampling_rate_hz:.2f}" for a, b in contacts[:6])
        raise TrialUnusableError(
            f"{len(contacts)} separate contacts on plate {plate} (durations {durations}"
            f"{', ...' if len(contacts) > 6 else ''} s): a treadmill or overground walking trial, not one "
            "running step per plate",
            check="walking_or_treadmill",
        )
    longest = max(((b - a) / sampling_rate_hz for a, b in contacts), default=0.0)
    if longest > settings.max_stance_s:
        raise TrialUnusableError(
            f"contact of {longest:.2f} s on plate {plate} is longer than "
            f"preprocess.plausibility.max_stance_s = {settings.max_stance_s:g} s for running: a walking trial?",
            check="walking_or_treadmill",
        )


# The plate checks live in vprun.experiment.plate_checks (which uses the settings and the table
# above); they are served from here when asked for, so that neither module imports the other
# while it is being imported.
_PLATE_CHECKS = (
    "check_plate_surface",
    "check_moment_channels",
    "check_grf_pivot",
    "check_cop_inside_plate",
    "grf_line_foot_distance",
    "check_grf_line_meets_foot",
)
__all__ += list(_PLATE_CHECKS)


def __getattr__(name: str):
    if name in _PLATE_CHECKS:
        from vprun.experiment import plate_checks

        return getattr(plate_checks, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
