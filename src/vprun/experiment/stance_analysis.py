"""Per-stance quantities: VP (100 % and 90 % fit windows), GRF angles, impulses, gait timing.

A fit window is the part of stance whose GRF lines enter the VP fit: all of it (100) or all but
the first ``drop_fraction`` (90); the paper calls them the 100 % and the 90 % dataset.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vprun.constants import FIT_WINDOWS
from vprun.constants import GRAVITY_M_PER_S2 as GRAVITY
from vprun.experiment.impulses import impulse_scale, stance_impulses
from vprun.experiment.trial_types import StepSeries
from vprun.experiment.virtual_point import grf_angle, line_distances, vp_angle, vp_least_squares

__all__ = ["AnalysisSettings", "FIT_WINDOWS", "fit_window", "stance_vp", "stance_quantities"]


@dataclass(frozen=True)
class AnalysisSettings:
    """Per-stance analysis parameters (config section ``analysis``)."""

    drop_fraction: float = 0.10
    r2_instants: int = 100

    def __post_init__(self):
        if not 0 <= self.drop_fraction < 0.5:
            raise ValueError(f"drop_fraction must lie in [0, 0.5), got {self.drop_fraction}")
        if self.r2_instants < 2:
            raise ValueError("r2_instants must be at least 2")

    @classmethod
    def from_config(cls, analysis: dict) -> AnalysisSettings:
        return cls(
            drop_fraction=float(analysis.get("drop_fraction", 0.10)),
            r2_instants=int(analysis.get("r2_instants", 100)),
        )

    def dropped(self, window: int) -> float:
        """Fraction of stance dropped at the start for a fit window (100 -> 0, 90 -> drop_fraction)."""
        if window == 100:
            return 0.0
        if window == 90:
            return self.drop_fraction
        raise ValueError(f"fit window must be 100 or 90, got {window}")


def fit_window(series: StepSeries, *, dropped: float) -> np.ndarray:
    """Boolean mask of the stance samples in a fit window: t >= TD + dropped * stance time."""
    t = series.time_s
    return t >= t[0] + dropped * (t[-1] - t[0]) - 1e-12


def stance_vp(series: StepSeries, *, dropped: float, instants: int):
    """VP of one stance and the GRF / VP-line angles at ``instants`` equally spaced instants.

    Returns
    -------
    vp : ndarray (2,)
        (x, z) relative to the CoM (m).
    theta_f, theta_vp : ndarray (instants,)
        GRF angle and angle of the line CoP -> VP at the instants (rad).
    spread : float
        RMS perpendicular distance of the fit window's lines to the VP (m).
    n_lines : int
    """
    mask = fit_window(series, dropped=dropped)
    pts = np.column_stack([series.cop_rel_x_m[mask], series.cop_rel_z_m[mask]])
    dirs = np.column_stack([series.grf_x_n[mask], series.grf_z_n[mask]])
    vp = vp_least_squares(pts, dirs)
    spread = float(np.sqrt(np.mean(line_distances(vp, pts, dirs) ** 2)))
    t = series.time_s
    ti = np.linspace(t[mask][0], t[-1], instants)
    fx = np.interp(ti, t, series.grf_x_n)
    fz = np.interp(ti, t, series.grf_z_n)
    cx = np.interp(ti, t, series.cop_rel_x_m)
    cz = np.interp(ti, t, series.cop_rel_z_m)
    return vp, grf_angle(fx, fz), vp_angle(vp, cx, cz), spread, int(mask.sum())


def stance_quantities(series: StepSeries, *, mass_kg: float, leg_length_m: float) -> dict:
    """Impulses (normalised, eq. 2.2), stance time, CoM height above the CoP at touch-down, mean speed.

    Returns a dict with ``touchdown_s, takeoff_s, stance_time_s, impulse_brake_x_norm,
    impulse_brake_z_norm, impulse_prop_x_norm, impulse_prop_z_norm, braking_end_s,
    com_height_td_m, mean_vx_m_per_s, stance_leg, stance_leg_length_m``.
    """
    imp = stance_impulses(
        series.time_s,
        series.grf_unfiltered_x_n,
        series.grf_unfiltered_z_n,
        crossing_fx=series.grf_x_n,
    )
    norm = imp.normalised(
        impulse_scale(mass_kg=mass_kg, leg_length_m=leg_length_m, gravity=GRAVITY)
    )
    return {
        "touchdown_s": series.touchdown_s,
        "takeoff_s": series.takeoff_s,
        "stance_time_s": series.takeoff_s - series.touchdown_s,
        "impulse_brake_x_norm": norm.brake_x,
        "impulse_brake_z_norm": norm.brake_z,
        "impulse_prop_x_norm": norm.prop_x,
        "impulse_prop_z_norm": norm.prop_z,
        "braking_end_s": imp.crossing_s,
        # CoM z minus CoP z at touch-down (docs/data-contract.md §6).
        "com_height_td_m": float(-series.cop_rel_z_m[0]),
        "mean_vx_m_per_s": float(np.mean(series.com_vx_m_per_s)),
        "n_samples": int(series.time_s.size),
        "stance_leg": series.stance_leg,
        "stance_leg_length_m": series.stance_leg_length_m,
    }
