"""Plausibility checks of the force plates of one trial (part of
:mod:`vprun.experiment.plausibility`, which re-exports them): the plate surfaces against the
condition, the moment channels against the forces, the pivot of the GRF line, the CoP inside
its plate and the GRF line through the foot. Each passes or raises
:class:`~vprun.experiment.errors.TrialUnusableError` with its ``check`` name.

All inputs are SI, lab frame of the data contract (docs/data-contract.md §2).
"""

from __future__ import annotations

import numpy as np

from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.plausibility import PLATE2_DROP_BY_CONDITION, PlausibilitySettings

__all__ = [
    "check_plate_surface",
    "check_moment_channels",
    "check_grf_pivot",
    "check_cop_inside_plate",
    "grf_line_foot_distance",
    "check_grf_line_meets_foot",
]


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
