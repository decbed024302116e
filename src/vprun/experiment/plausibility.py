"""Plausibility checks of one trial: each either passes, corrects the trial and says so, or excludes it.

These checks stand between the reader (:func:`vprun.io.c3d.read_trial`, which
checks the file: units, rates, plate parameters) and the analysis, so that no
silently wrong number reaches a table (issue 10, item 4). Every failing check
raises :class:`~vprun.experiment.errors.TrialUnusableError` with a ``check``
name (the config key under ``preprocess.plausibility`` that sets its threshold,
where there is one) and a message that says what was seen.

All inputs are SI, lab frame of the data contract (docs/data-contract.md §2):
X forward, Y left, Z up.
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
    "check_plate_surface",
    "check_moment_channels",
    "check_grf_pivot",
    "check_cop_inside_plate",
    "grf_line_foot_distance",
    "check_grf_line_meets_foot",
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
# Plates


def check_plate_surface(
    plate1_z_m: float, plate2_z_m: float, /, *, condition: str, settings: PlausibilitySettings
) -> None:
    """Plate 2's surface against the trial's condition: level for V0, lowered for V10, C10 and C0.

    Raises
    ------
    TrialUnusableError
        ``check="surface_height_tolerance_m"``.
    """
    if condition not in PLATE2_DROP_BY_CONDITION:
        return
    expected = PLATE2_DROP_BY_CONDITION[condition] * settings.step_down_m
    rel = plate2_z_m - plate1_z_m
    if abs(rel - expected) > settings.surface_height_tolerance_m:
        kind = "level" if expected == 0 else f"lowered by {settings.step_down_m:g} m"
        raise TrialUnusableError(
            f"plate 2 surface at {rel:+.3f} m relative to plate 1, but condition {condition} has it {kind} "
            f"(expected {expected:+.3f} +- {settings.surface_height_tolerance_m:g} m)",
            check="surface_height_tolerance_m",
        )


def _fit_residual(target: np.ndarray, regressors: np.ndarray) -> float:
    """RMS residual of an affine least-squares fit of ``target`` on ``regressors`` (k, n)."""
    a = np.vstack([np.ones(target.size), regressors]).T
    coef, *_ = np.linalg.lstsq(a, target, rcond=None)
    return float(np.sqrt(np.mean((target - a @ coef) ** 2)))


def _rel_residual(target: np.ndarray, regressors: np.ndarray) -> float:
    """Relative RMS residual of an affine least-squares fit of ``target`` on ``regressors`` (k, n)."""
    scale = float(np.sqrt(np.mean(target**2)))
    return _fit_residual(target, regressors) / scale if scale > 0 else 0.0


def check_moment_channels(
    grf, cop, free_moment_z, /, *, settings: PlausibilitySettings, plate: int | str
) -> None:
    """Detect a dead (constant) moment channel Mx, My or Mz from the reader's CoP and free moment.

    A plate's CoP is CoPx = (-My + a Fx + b Fz) / Fz (and likewise CoPy with Mx, the free moment
    with Mz) for constants a, b of the plate's geometry. When a moment channel is constant, the CoP
    coordinate times Fz (or the free moment plus the CoP's moment of the horizontal force) is an
    affine function of the forces alone; a live channel, with its noise, is not. Only samples with
    a vertical load above ``cop_load_n`` are used (ezc3d's CoP is undefined off load).

    Parameters
    ----------
    grf, cop : array_like (3, n)
        GRF on the subject (N) and CoP (m), lab frame.
    free_moment_z : array_like (n,)
        Vertical free moment (N m) as the reader gives it.

    Raises
    ------
    TrialUnusableError
        ``check="dead_channel"`` naming the channel.
    """
    f = np.asarray(grf, dtype=float)
    p = np.asarray(cop, dtype=float)
    tz = np.asarray(free_moment_z, dtype=float)
    loaded = (np.abs(f[2]) > settings.cop_load_n) & np.all(np.isfinite(p), axis=0) & np.isfinite(tz)
    if loaded.sum() < 20:
        return
    fx, fy, fz = f[:, loaded]
    x, y = p[0, loaded], p[1, loaded]
    forces = np.vstack([fx, fy, fz])
    tol = settings.dead_moment_rel_residual
    for name, coord, target in (("My", "x", x * fz), ("Mx", "y", y * fz)):
        r = _rel_residual(target, forces)
        if r < tol:
            raise TrialUnusableError(
                f"plate {plate} {name} is a dead channel: the CoP {coord} is a function of the forces alone "
                f"(relative residual {r:.1e})",
                check="dead_channel",
            )
    tzl = tz[loaded]
    r = min(
        _rel_residual(tzl + x * fy - y * fx, forces[:2]),
        _rel_residual(tzl - x * fy + y * fx, forces[:2]),
    )
    if r < tol:
        raise TrialUnusableError(
            f"plate {plate} Mz is a dead channel: the free moment is a function of the forces and the CoP alone "
            f"(relative residual {r:.1e})",
            check="dead_channel",
        )


def check_grf_pivot(
    grf, cop, surface_z_m: float, /, *, settings: PlausibilitySettings, plate: int | str
) -> None:
    """Moments far too small (N m labelled N mm): every GRF line of the plate passes through one fixed point.

    With (nearly) zero moments about the transducer origin, ezc3d's CoP is where the force's line
    through that origin meets the surface, so in the lab X-Z plane all lines share one point a few
    centimetres below the surface. A runner's lines pass near a virtual point that moves with the
    body, never through a point fixed in the lab.

    Parameters
    ----------
    grf, cop : array_like (3, n)
        GRF on the subject (N) and CoP (m), lab frame.
    surface_z_m : float
        Plate surface height (m), for the message.

    Raises
    ------
    TrialUnusableError
        ``check="grf_pivot_min_spread_m"``.
    """
    from vprun.experiment.errors import DegenerateLinesError
    from vprun.experiment.virtual_point import line_distances
    from vprun.virtual_point import vp_least_squares

    f = np.asarray(grf, dtype=float)
    p = np.asarray(cop, dtype=float)
    loaded = (f[2] > settings.cop_load_n) & np.isfinite(p[0]) & np.isfinite(p[2])
    if loaded.sum() < 20:
        return
    pts = np.vstack([p[0, loaded], p[2, loaded]]).T
    dirs = np.vstack([f[0, loaded], f[2, loaded]]).T
    try:
        pivot = vp_least_squares(pts, dirs)
    except DegenerateLinesError:
        return
    spread = float(np.median(line_distances(pivot, pts, dirs)))
    if spread < settings.grf_pivot_min_spread_m:
        raise TrialUnusableError(
            f"the GRF lines of plate {plate} all pass within {spread * 1e3:.3f} mm of one point fixed in the lab, "
            f"{surface_z_m - pivot[1]:.3f} m below its surface (the transducer): its moments carry almost nothing "
            f"(< preprocess.plausibility.grf_pivot_min_spread_m = {settings.grf_pivot_min_spread_m:g} m): moments "
            "in the wrong unit (N m labelled N mm?)",
            check="grf_pivot_min_spread_m",
        )


def check_cop_inside_plate(
    cop_xy, fz, corners_xy, /, *, settings: PlausibilitySettings, plate: int | str
) -> float:
    """Fraction of loaded samples whose CoP lies inside the plate outline; excludes when too many lie beyond the margin.

    Parameters
    ----------
    cop_xy : array_like (2, n)
        CoP x, y (m), lab frame.
    fz : array_like (n,)
        Vertical GRF on the subject (N).
    corners_xy : array_like (2, 4)
        Plate corners x, y (m), lab frame, in order around the outline.

    Raises
    ------
    TrialUnusableError
        ``check="cop_outside_margin_m"``: plate CORNERS rotated relative to the data, or moments
        in the wrong unit.
    """
    c = np.asarray(cop_xy, dtype=float)
    loaded = (np.asarray(fz, dtype=float) > settings.cop_load_n) & np.all(np.isfinite(c), axis=0)
    if not loaded.any():
        return 1.0
    corners = np.asarray(corners_xy, dtype=float)
    centre = corners.mean(axis=1)
    # outline axes from the corners: edge 0->1 and 1->2
    e1 = corners[:, 1] - corners[:, 0]
    e2 = corners[:, 2] - corners[:, 1]
    d = c[:, loaded] - centre[:, None]
    out = np.zeros(d.shape[1])
    for e in (e1, e2):
        length = float(np.hypot(*e))
        u = e / length
        out = np.maximum(out, np.abs(u @ d) - length / 2)
    worst = float(out.max())
    share = float(np.mean(out > settings.cop_outside_margin_m))
    if share > settings.cop_outside_max_fraction:
        k = int(np.argmax(out))
        raise TrialUnusableError(
            f"CoP outside plate {plate}: {share:.0%} of the loaded samples (more than "
            f"preprocess.plausibility.cop_outside_max_fraction = {settings.cop_outside_max_fraction:g}) "
            f"lie more than {settings.cop_outside_margin_m:g} m outside its outline (up to {worst:.3f} m, at "
            f"x = {c[0, loaded][k]:.3f}, y = {c[1, loaded][k]:.3f} m): plate CORNERS rotated relative to the data, "
            "or moments in the wrong unit",
            check="cop_outside_margin_m",
        )
    return float(np.mean(out <= 0))


def grf_line_foot_distance(cop_xz, grf_xz, heel_xz, toe_xz, /) -> np.ndarray:
    """Sagittal distance (m) between the GRF line through the CoP and the foot segment, per sample.

    Parameters
    ----------
    cop_xz, grf_xz : array_like (2, n)
        CoP (m) and GRF (N) in the X-Z plane.
    heel_xz, toe_xz : array_like (2, n)
        End points of the foot segment (m), e.g. lateral malleolus and fifth toe.

    Returns
    -------
    ndarray (n,)
        0 where the line crosses the segment, else the distance of the nearer end point.
    """
    p = np.asarray(cop_xz, dtype=float)
    f = np.asarray(grf_xz, dtype=float)
    a = np.asarray(heel_xz, dtype=float)
    b = np.asarray(toe_xz, dtype=float)
    norm = np.hypot(f[0], f[1])
    with np.errstate(invalid="ignore", divide="ignore"):
        nx, nz = -f[1] / norm, f[0] / norm  # unit normal of the line
    da = (a[0] - p[0]) * nx + (a[1] - p[1]) * nz
    db = (b[0] - p[0]) * nx + (b[1] - p[1]) * nz
    crosses = da * db <= 0
    return np.where(crosses, 0.0, np.minimum(np.abs(da), np.abs(db)))


def check_grf_line_meets_foot(
    distance_m, /, *, settings: PlausibilitySettings, plate: int | str, leg: str
) -> float:
    """Exclude a trial whose GRF lines miss the stance foot (``check="grf_line_foot_max_m"``); returns the median."""
    d = np.asarray(distance_m, dtype=float)
    d = d[np.isfinite(d)]
    if d.size == 0:
        return float("nan")
    med = float(np.median(d))
    if med > settings.grf_line_foot_max_m:
        raise TrialUnusableError(
            f"GRF line of plate {plate} misses the stance foot ({leg}): median distance {med:.3f} m "
            f"> preprocess.plausibility.grf_line_foot_max_m = {settings.grf_line_foot_max_m:g} m (plate CORNERS "
            "rotated relative to the data, or moments in the wrong unit)",
            check="grf_line_foot_max_m",
        )
    return med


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
