"""Per-step gait quantities and per-stance time series from simulated steps (SI inside).

Definitions (see config/README.md, "Simulation"):

* duty factor = stance time / (2 x apex-to-apex step time) -- one model step is one contact,
  a stride has two (as docs/data-contract.md §6 defines it for the experiment);
* impulses are exact from the momentum change: braking = int G dt from touch-down to the first
  rising zero of the horizontal GRF, propulsion from there to take-off; signed (braking x < 0),
  normalised by ``BW sqrt(l0/g)``; the net vertical impulse is over the whole stance;
* trunk excursion = max - min of the trunk angle during stance;
* forward-speed drop = (xdot at touch-down - minimal xdot in stance) / xdot at touch-down, the
  minimum being at the zero of the horizontal GRF;
* leg deflection = max (l0 - l) in stance, spring energy = 1/2 k deflection^2 (its peak);
* hip work (net, positive and negative parts) and damper work (dissipated, >= 0) are integrated
  with the stance ODE;
* VP in the hip-centred frame: least-squares intersection of the GRF lines of the stance samples
  in the non-rotating frame centred at the hip (as the experiment estimates it).

All steps of a gait are processed at once (:func:`gait_quantities`: one compiled pass for the
series, the peaks and the VP's force lines of every sample
(:func:`vprun.tslip.kernels.stance_series_nb`), the VP of every step in one batched
least-squares call, the rest vectorised over steps), so post-processing a gait costs less than
simulating it;
:func:`step_quantities` and :func:`stance_series` are its one-step rows.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from vprun.tslip.gait import StepResult
from vprun.tslip.kernels import PEAK_NAMES, SERIES_NAMES, stance_series_nb
from vprun.tslip.model import TSLIPParams
from vprun.virtual_point import vp_least_squares, vp_least_squares_batch

__all__ = [
    "STEP_VARIABLES",
    "SERIES_VARIABLES",
    "gait_quantities",
    "step_quantities",
    "stance_series",
    "vp_least_squares_hip",
    "vp_least_squares_hip_batch",
]

#: name -> (units, long_name) of the per-step scalars
STEP_VARIABLES: dict[str, tuple[str, str]] = {
    "theta_l_td_deg": ("degree", "leg angle at touch-down (from the ground)"),
    "theta_vp_deg": ("degree", "VP angle (CoM-centred gravity-aligned frame, -180 = below)"),
    "vp_hip_x_m": ("m", "VP x relative to the hip (least squares of GRF lines, hip frame)"),
    "vp_hip_z_m": ("m", "VP z relative to the hip (least squares of GRF lines, hip frame)"),
    "peak_grf_z_bw": ("1", "peak vertical GRF in body weights"),
    "peak_grf_x_bw": ("1", "peak magnitude of the horizontal GRF in body weights"),
    "impulse_z_norm": ("1", "net vertical GRF impulse over stance / (BW sqrt(l0/g))"),
    "impulse_brake_x_norm": ("1", "horizontal braking impulse (signed, <0) / (BW sqrt(l0/g))"),
    "impulse_prop_x_norm": ("1", "horizontal propulsion impulse / (BW sqrt(l0/g))"),
    "impulse_net_x_norm": ("1", "net horizontal impulse / (BW sqrt(l0/g))"),
    "impulse_brake_z_norm": ("1", "vertical impulse of the braking interval / (BW sqrt(l0/g))"),
    "impulse_prop_z_norm": ("1", "vertical impulse of the propulsion interval / (BW sqrt(l0/g))"),
    "stance_time_s": ("s", "stance time"),
    "step_time_s": ("s", "apex-to-apex step time"),
    "duty_factor_pct": ("percent", "duty factor = stance time / (2 step time)"),
    "trunk_excursion_deg": ("degree", "trunk angular excursion in stance (max - min)"),
    "trunk_mean_deg": ("degree", "time-mean trunk angle over the step (apex to apex)"),
    "speed_drop_pct": ("percent", "forward-speed drop in stance relative to touch-down"),
    "leg_deflection_m": ("m", "maximal leg compression l0 - l"),
    "spring_energy_max_j": ("J", "peak spring energy"),
    "damper_work_j": ("J", "energy dissipated by the leg damper in stance"),
    "hip_work_pos_j": ("J", "positive hip work in stance"),
    "hip_work_neg_j": ("J", "negative hip work in stance"),
    "hip_work_net_j": ("J", "net hip work in stance"),
    "energy_apex_j": ("J", "mechanical energy at the step's start apex (z = 0 datum)"),
    "foot_x_m": ("m", "foot x position in stance"),
    "foot_z_m": ("m", "foot z position (ground of the step)"),
    "energy_change_j": ("J", "mechanical energy change apex to next apex"),
}

#: name -> (units, long_name) of the per-stance series
SERIES_VARIABLES: dict[str, tuple[str, str]] = {
    "com_x_m": ("m", "CoM x relative to the foot"),
    "com_z_m": ("m", "CoM height above the ground of the step"),
    "com_xdot_m_per_s": ("m s-1", "CoM horizontal velocity"),
    "com_zdot_m_per_s": ("m s-1", "CoM vertical velocity"),
    "trunk_angle_deg": ("degree", "trunk angle from the vertical, ccw positive"),
    "grf_x_bw": ("1", "horizontal GRF in body weights"),
    "grf_z_bw": ("1", "vertical GRF in body weights"),
    "hip_torque_nm": ("N m", "hip torque on the trunk, ccw positive"),
    "leg_length_m": ("m", "leg length"),
    "kinetic_energy_j": ("J", "kinetic energy (translation and rotation)"),
    "potential_energy_j": ("J", "potential energy above the ground of the step"),
    "spring_energy_j": ("J", "leg spring energy"),
    "hip_work_cum_j": ("J", "hip work since touch-down"),
    "damper_work_cum_j": ("J", "damper dissipation since touch-down"),
}
assert tuple(SERIES_VARIABLES) == SERIES_NAMES  # the rows stance_series_nb fills


def vp_least_squares_hip(
    samples: np.ndarray, out: dict[str, np.ndarray], *, r_hc: float
) -> tuple[float, float]:
    """Least-squares point of the GRF lines in the hip-centred non-rotating frame (m).

    Each line passes through the foot with the GRF direction; the point minimises the sum of
    squared perpendicular distances (:func:`vprun.virtual_point.vp_least_squares`, the one
    estimator of the package). Lines of zero force (touch-down, take-off) are skipped.
    """
    hx = samples[:, 0] + r_hc * np.sin(samples[:, 2])
    hz = samples[:, 1] - r_hc * np.cos(samples[:, 2])
    fx, fz = out["grf_x"], out["grf_z"]
    norm = np.hypot(fx, fz)
    keep = norm > 1e-9 * max(float(norm.max()), 1.0)
    # foot relative to the hip at each sample
    px = out["foot_x"][keep] - hx[keep]
    pz = out["foot_z"][keep] - hz[keep]
    sol = vp_least_squares(np.column_stack([px, pz]), np.column_stack([fx[keep], fz[keep]]))
    return float(sol[0]), float(sol[1])


def vp_least_squares_hip_batch(
    samples: np.ndarray,
    grf_x: np.ndarray,
    grf_z: np.ndarray,
    foot: np.ndarray,
    *,
    r_hc: float,
) -> np.ndarray:
    """:func:`vp_least_squares_hip` of many stances at once (the same numbers, row by row).

    Parameters
    ----------
    samples : array (k, n, >= 3)
        Stance states of ``k`` steps at ``n`` samples (x, z, theta first; m, rad).
    grf_x, grf_z : array (k, n)
        GRF at the samples (N).
    foot : array (k, 2)
        Foot position (x, z) of each step (m).
    r_hc : float
        Hip-to-CoM distance (m).

    Returns
    -------
    numpy.ndarray (k, 2)
        VP (x, z) relative to the hip, hip-centred non-rotating frame (m).

    Notes
    -----
    Steps whose lines of zero force (skipped, as in :func:`vp_least_squares_hip`) sit at the
    same samples are solved together by :func:`vprun.virtual_point.vp_least_squares_batch`; a
    gait has one or two such patterns (touch-down, and take-off when its force is zero).
    """
    samples = np.asarray(samples, dtype=float)
    if samples.shape[0] == 0:
        return np.empty((0, 2))
    hx = samples[..., 0] + r_hc * np.sin(samples[..., 2])
    hz = samples[..., 1] - r_hc * np.cos(samples[..., 2])
    # foot relative to the hip at each sample
    return _vp_of_lines(
        foot[:, 0][:, None] - hx, foot[:, 1][:, None] - hz, np.stack([grf_x, grf_z], axis=-1)
    )


def _vp_of_lines(hip_x: np.ndarray, hip_z: np.ndarray, grf: np.ndarray) -> np.ndarray:
    """VP (k, 2) relative to the hip of ``k`` stances from the foot's position relative to the
    hip (k, n) and the GRF (k, n, 2) at their samples: :func:`vp_least_squares_hip_batch` after
    its geometry (lines of zero force skipped, the steps grouped by the samples they keep)."""
    k = grf.shape[0]
    out = np.empty((k, 2))
    norm = np.hypot(grf[..., 0], grf[..., 1])
    keep = norm > 1e-9 * np.maximum(norm.max(axis=1), 1.0)[:, None]
    groups: dict[bytes, list[int]] = {}
    for row, key in enumerate(np.packbits(keep, axis=1)):
        groups.setdefault(key.tobytes(), []).append(row)
    for members in groups.values():
        rows = _as_slice(np.array(members))
        cols = np.flatnonzero(keep[members[0]])
        cols = _as_slice(cols)
        out[rows] = vp_least_squares_batch(
            np.stack([hip_x[rows][:, cols], hip_z[rows][:, cols]], axis=-1), grf[rows][:, cols]
        )
    return out


def _as_slice(index: np.ndarray) -> np.ndarray | slice:
    """``index`` (ascending row numbers) as a slice when the rows are consecutive (as in a gait
    without failed steps): the same rows, without fancy indexing's copies."""
    if index.size and index[-1] - index[0] + 1 == index.size:
        return slice(int(index[0]), int(index[-1]) + 1)
    return index


def _energy(states: np.ndarray, params: TSLIPParams) -> np.ndarray:
    """Kinetic + potential energy (z = 0 datum, J) of states ``(..., 6)``."""
    xd, zd, thd = states[..., 3], states[..., 4], states[..., 5]
    return (
        0.5 * params.mass_kg * (xd * xd + zd * zd)
        + 0.5 * params.inertia_kgm2 * thd * thd
        + params.mass_kg * params.gravity_m_per_s2 * states[..., 1]
    )


def gait_quantities(
    steps: Sequence[StepResult],
    params: TSLIPParams,
    *,
    n_rows: int | None = None,
    n_samples: int | None = None,
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Per-step scalars and per-stance series of a sequence of steps, all steps at once.

    Parameters
    ----------
    steps
        Simulated steps (all with the same model parameters ``params``).
    params
        Model parameters.
    n_rows
        Rows of the result (``>= len(steps)``; the rows after the steps are NaN).
    n_samples
        Samples per series row; a step with another number of samples has a NaN row
        (default: the samples of the first finished step).

    Returns
    -------
    quantities : dict of arrays (n_rows,)
        Keys of :data:`STEP_VARIABLES`; NaN where a step did not finish.
    series : dict of arrays (n_rows, n_samples)
        Keys of :data:`SERIES_VARIABLES`; NaN rows where a step did not finish.
    """
    n_steps = len(steps)
    n_rows = n_steps if n_rows is None else n_rows
    if n_samples is None:
        n_samples = next((s.samples.shape[0] for s in steps if s.ok), 0)
    q = {k: np.full(n_rows, np.nan) for k in STEP_VARIABLES}
    series_rows = np.full((len(SERIES_NAMES), n_rows, n_samples), np.nan)
    series = dict(zip(SERIES_NAMES, series_rows, strict=True))
    if n_steps == 0:
        return q, series
    m, g, k_leg = params.mass_kg, params.gravity_m_per_s2, params.stiffness_n_per_m
    bw, iu = params.body_weight_n, params.impulse_unit_n_s
    rows = np.arange(n_steps)
    apex = np.array([s.apex for s in steps])
    q["theta_l_td_deg"][rows] = np.degrees([s.theta_l for s in steps])
    q["theta_vp_deg"][rows] = np.degrees([s.theta_vp for s in steps])
    e_apex = _energy(apex, params)
    q["energy_apex_j"][rows] = e_apex
    foot = np.array([s.foot for s in steps], dtype=float)
    q["foot_x_m"][rows] = foot[:, 0]
    q["foot_z_m"][rows] = foot[:, 1]
    ok = np.array([s.ok for s in steps])
    if not ok.any():
        return q, series
    idx = _as_slice(rows[ok])
    done = [steps[i] for i in rows[ok]]
    td = np.array([s.touchdown for s in done])
    to = np.array([s.takeoff for s in done])
    gxs = np.array([s.grf_x_zero_state for s in done])
    t_st = np.array([s.stance_time for s in done])
    t_step = np.array([s.step_time for s in done])
    tg = np.array([s.grf_x_zero_time for s in done])
    w_hip = np.array([s.w_hip for s in done])
    w_pos = np.array([s.w_hip_pos for s in done])
    q["stance_time_s"][idx] = t_st
    q["step_time_s"][idx] = t_step
    q["duty_factor_pct"][idx] = 100.0 * t_st / (2.0 * t_step)
    imp_z = (m * (to[:, 4] - td[:, 4]) + m * g * t_st) / iu
    q["impulse_z_norm"][idx] = imp_z
    has_gx = np.isfinite(tg)
    # where the horizontal GRF never turns positive: braking all through stance
    q["impulse_brake_x_norm"][idx] = (
        np.where(has_gx, m * (gxs[:, 3] - td[:, 3]), m * (to[:, 3] - td[:, 3])) / iu
    )
    q["impulse_prop_x_norm"][idx] = np.where(has_gx, m * (to[:, 3] - gxs[:, 3]) / iu, 0.0)
    q["impulse_brake_z_norm"][idx] = np.where(
        has_gx, (m * (gxs[:, 4] - td[:, 4]) + m * g * tg) / iu, imp_z
    )
    q["impulse_prop_z_norm"][idx] = np.where(
        has_gx, (m * (to[:, 4] - gxs[:, 4]) + m * g * (t_st - tg)) / iu, 0.0
    )
    xdot_min = np.where(has_gx, gxs[:, 3], np.minimum(td[:, 3], to[:, 3]))
    q["impulse_net_x_norm"][idx] = m * (to[:, 3] - td[:, 3]) / iu
    q["speed_drop_pct"][idx] = 100.0 * (td[:, 3] - xdot_min) / td[:, 3]
    q["trunk_mean_deg"][idx] = np.degrees([s.theta_mean for s in done])
    q["damper_work_j"][idx] = [s.w_damper for s in done]
    q["hip_work_pos_j"][idx] = w_pos
    q["hip_work_net_j"][idx] = w_hip
    q["hip_work_neg_j"][idx] = w_hip - w_pos
    q["energy_change_j"][idx] = _energy(np.array([s.next_apex for s in done]), params) - e_apex[idx]
    # quantities from the stance samples: steps with the common number of samples
    sampled = [i for i in rows[ok] if steps[i].samples.shape[0] == n_samples]
    if n_samples == 0 or not sampled:
        return q, series
    sampled_rows = np.array(sampled)
    y = np.stack([steps[i].samples for i in sampled_rows])
    p = np.stack([steps[i].stance_params for i in sampled_rows])
    zg = np.array([steps[i].z_ground for i in sampled_rows], dtype=float)
    k = len(sampled_rows)
    peaks = np.full((n_rows, len(PEAK_NAMES)), np.nan)
    hip_x, hip_z = np.empty((k, n_samples)), np.empty((k, n_samples))
    grf = np.empty((k, n_samples, 2))
    # the series (into their rows), the peaks and the VP's lines: one compiled pass
    stance_series_nb(
        y, p, sampled_rows, zg, bw, params.hip_to_com_m, series_rows, peaks, hip_x, hip_z, grf
    )
    if n_samples >= 3:
        sampled = _as_slice(sampled_rows)
        pk = peaks[sampled]
        q["peak_grf_z_bw"][sampled] = pk[:, 0] / bw
        q["peak_grf_x_bw"][sampled] = pk[:, 1] / bw
        q["trunk_excursion_deg"][sampled] = np.degrees(pk[:, 2] + pk[:, 3])
        defl = pk[:, 4]
        q["leg_deflection_m"][sampled] = defl
        q["spring_energy_max_j"][sampled] = 0.5 * k_leg * defl * defl
        # the package's VP estimator, batched over the steps (the same result as step by step)
        vp = _vp_of_lines(hip_x, hip_z, grf)
        q["vp_hip_x_m"][sampled] = vp[:, 0]
        q["vp_hip_z_m"][sampled] = vp[:, 1]
    return q, series


def step_quantities(
    res: StepResult, params: TSLIPParams, out: dict[str, np.ndarray] | None = None
) -> dict[str, float]:
    """Per-step scalars (keys of :data:`STEP_VARIABLES`); NaN where the step did not finish.

    One row of :func:`gait_quantities`. ``out`` (precomputed
    :func:`~vprun.tslip.model.stance_outputs` of the samples) is accepted for compatibility;
    the outputs are recomputed from the samples.
    """
    q, _ = gait_quantities([res], params, n_samples=res.samples.shape[0])
    return {k: float(v[0]) for k, v in q.items()}


def stance_series(
    res: StepResult, params: TSLIPParams, out: dict[str, np.ndarray] | None = None
) -> dict[str, np.ndarray]:
    """Per-stance series (keys of :data:`SERIES_VARIABLES`) at the stored samples.

    One row of :func:`gait_quantities` (``out`` is accepted for compatibility).
    """
    _, series = gait_quantities([res], params, n_samples=res.samples.shape[0])
    return {k: v[0] for k, v in series.items()}
