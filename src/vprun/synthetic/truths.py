"""The truths of a synthetic trial, defined exactly as docs/data-contract.md §6 defines the
measured quantities and evaluated on the noise-free analog samples: stance by threshold, impulses
split at the end of net braking, the VP by least squares, R^2 of the GRF lines."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from vprun.io.c3d import ANALOG_RATE_HZ
from vprun.synthetic.dynamics import (
    G,
)
from vprun.synthetic.spec import (
    SubjectTruth,
)
from vprun.virtual_point import vp_least_squares

if TYPE_CHECKING:
    from vprun.synthetic.recording import PlateLoads
    from vprun.synthetic.steps import Steps


#: Stance threshold (N) and dropped fraction of the 90 % fit window used for the truths (docs/data-contract.md §6 defaults).
STANCE_THRESHOLD_N = 20.0
DROP_FRACTION = 0.10


def longest_run_above(values, threshold: float) -> tuple[int, int]:
    """First and last index (inclusive) of the longest run with ``values > threshold``."""
    above = np.asarray(values) > threshold
    if not above.any():
        raise ValueError(f"no sample above {threshold} N")
    edges = np.flatnonzero(np.diff(np.r_[0, above.astype(np.int8), 0]))
    starts, stops = edges[::2], edges[1::2]
    k = int(np.argmax(stops - starts))
    return int(starts[k]), int(stops[k] - 1)


def _impulses(f, dt: float, i0: int, i1: int) -> tuple[np.ndarray, np.ndarray]:
    """Braking and propulsion impulses (N s) of f = (Fx, Fz) (2, n) over stance [i0, i1].

    Trapezoid integrals of the piecewise-linear samples. The split is the
    zero crossing of Fx (negative to positive) at which the cumulative
    horizontal impulse from touch-down is smallest, i.e. the end of net
    braking (brief sign flips of the scatter or the impact do not count),
    located by linear interpolation between the two samples around it.
    """
    fs = f[:, i0 : i1 + 1]
    fx = fs[0]
    seg = (fs[:, :-1] + fs[:, 1:]) * dt / 2
    cum_x = np.r_[0.0, np.cumsum(seg[0])]
    k = int(np.argmin(cum_x))
    if k == 0 or k == fx.size - 1:
        raise ValueError("no braking-to-propulsion crossing of Fx inside the stance")
    i = k - 1 if fx[k] > 0 else k  # fx[i] <= 0 < fx[i + 1]
    frac = -fx[i] / (fx[i + 1] - fx[i])
    f_zc = fs[:, i] + frac * (fs[:, i + 1] - fs[:, i])
    part = (fs[:, i] + f_zc) * frac * dt / 2
    brake = seg[:, :i].sum(axis=1) + part
    prop = seg[:, i:].sum(axis=1) - part
    return brake, prop


def resample(t, y, n: int) -> np.ndarray:
    """``y(t)`` at ``n`` evenly spaced times over ``t``."""
    return np.interp(np.linspace(t[0], t[-1], n), t, y)


def r_squared_lines(theta_f_list, theta_vp_list) -> float:
    """R^2 of docs/data-contract.md §6 over several trials (each pair already resampled)."""
    tf = np.concatenate(theta_f_list)
    tv = np.concatenate(theta_vp_list)
    return float(1.0 - np.sum((tf - tv) ** 2) / np.sum((tf - tf.mean()) ** 2))


def trial_truths(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    steps: Steps,
    loads: PlateLoads,
    ta: np.ndarray,
    com_analog: np.ndarray,
    vel_analog: np.ndarray,
    surface_z: np.ndarray,
) -> list[dict]:
    """Ground-truth rows of steps -1 and 0, by the definitions of docs/data-contract.md §6 on the noise-free samples."""
    m, t_w0 = subject.mass_kg, steps.t_w0
    grf, plate_cop = loads.grf, loads.plate_cop
    dt = 1.0 / ANALOG_RATE_HZ
    norm = m * G * math.sqrt(subject.leg_length_m / G)
    truth, stance_idx = [], {}
    for p_idx, k in enumerate((-1, 0)):
        i0, i1 = longest_run_above(grf[p_idx, 2], STANCE_THRESHOLD_N)
        stance_idx[k] = (i0, i1)
        brake, prop = _impulses(grf[p_idx][[0, 2]], dt, i0, i1)
        t_rel = ta - t_w0
        idx = np.arange(i0, i1 + 1)
        keep90 = idx[t_rel[idx] >= t_rel[i0] + DROP_FRACTION * (t_rel[i1] - t_rel[i0])]
        lines = {}
        for name, sel in (("90", keep90), ("100", idx)):
            c = plate_cop[p_idx][[0, 2]][:, sel] - com_analog[[0, 2]][:, sel]
            theta_f = np.arctan2(grf[p_idx, 0, sel], grf[p_idx, 2, sel])
            vp_ls = vp_least_squares(c.T, grf[p_idx][[0, 2]][:, sel].T)
            theta_vp = np.arctan2(vp_ls[0] - c[0], vp_ls[1] - c[1])
            lines[name] = (
                vp_ls,
                resample(t_rel[sel], theta_f, 100),
                resample(t_rel[sel], theta_vp, 100),
            )
        spec = steps.specs[k]
        truth.append(
            {
                "subject": subject.subject,
                "condition": condition,
                "trial": int(trial),
                "step": k,
                "vp_x_m": spec.vp_x,
                "vp_z_m": spec.vp_z,
                "vp_x_lines_m": lines["90"][0][0],
                "vp_z_lines_m": lines["90"][0][1],
                "vp_x_lines_100_m": lines["100"][0][0],
                "vp_z_lines_100_m": lines["100"][0][1],
                "touchdown_s": t_rel[i0],
                "takeoff_s": t_rel[i1],
                "stance_time_s": t_rel[i1] - t_rel[i0],
                "impulse_brake_x_norm": brake[0] / norm,
                "impulse_brake_z_norm": brake[1] / norm,
                "impulse_prop_x_norm": prop[0] / norm,
                "impulse_prop_z_norm": prop[1] / norm,
                "peak_fz_bw": float(grf[p_idx, 2].max() / (m * G)),
                "scatter_shaping_residual_m": steps.shaping_error[k],
                "_lines": lines,
            }
        )
    both = np.r_[
        np.arange(stance_idx[-1][0], stance_idx[-1][1] + 1),
        np.arange(stance_idx[0][0], stance_idx[0][1] + 1),
    ]
    speed_true = float(vel_analog[0, both].mean())
    td_m1, td0 = truth[0]["touchdown_s"], truth[1]["touchdown_s"]
    for row in truth:
        row["speed_m_per_s"] = speed_true
        row["duty_factor"] = (
            row["stance_time_s"] / (2 * (td0 - td_m1)) if row["step"] == 0 else np.nan
        )
        row["com_height_td_m"] = (
            float(np.interp(row["touchdown_s"], ta - t_w0, com_analog[2])) - surface_z[1]
            if row["step"] == 0
            else np.nan
        )
    return truth


TRUTH_COLUMNS = [
    "subject",
    "condition",
    "trial",
    "step",
    "vp_x_m",
    "vp_z_m",
    "vp_x_lines_m",
    "vp_z_lines_m",
    "vp_x_lines_100_m",
    "vp_z_lines_100_m",
    "stance_time_s",
    "touchdown_s",
    "takeoff_s",
    "impulse_brake_x_norm",
    "impulse_brake_z_norm",
    "impulse_prop_x_norm",
    "impulse_prop_z_norm",
    "speed_m_per_s",
    "duty_factor",
    "com_height_td_m",
    "peak_fz_bw",
    "scatter_shaping_residual_m",
]
