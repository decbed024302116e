"""Generate synthetic running trials and the contract dataset folder with its truths.

One trial covers four contacts: step -2 (off the plates, unmeasured ground),
step -1 on plate 1, step 0 on plate 2, step +1 (off the plates). The CoM is
integrated through all of them (stance: :mod:`vprun.synthetic.dynamics`;
flight: ballistic), so it is never ballistic across the unmeasured contacts.
The file holds the end of step -2, both plate contacts and the start of step +1.

Every truth is defined exactly as docs/data-contract.md §6 defines the measured
quantity, evaluated on the noise-free analog samples (see config/README.md,
"Synthetic dataset and ground truth").
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from vprun.io.c3d import ANALOG_RATE_HZ, POINT_RATE_HZ, contract_plates, plate_channels, write_trial
from vprun.synthetic.dynamics import (
    G,
    StanceSpec,
    ballistic,
    flight_time_to_height,
    scatter_basis,
    shape_scatter,
    simulate_stance,
    stance_cop_x,
    stance_force,
    vertical_amplitude,
    with_scatter,
)
from vprun.synthetic.spec import (
    CONDITIONS,
    FOOT_GROUND_Z_STEP0,
    SubjectTruth,
    SyntheticSettings,
    draw_subjects,
    trial_list,
)
from vprun.synthetic.stick_figure import Contact, build_figure, zero_com_jitter
from vprun.virtual_point import vp_least_squares

__all__ = [
    "STANCE_THRESHOLD_N",
    "DROP_FRACTION",
    "SyntheticTrial",
    "generate_dataset",
    "generate_trial",
    "longest_run_above",
    "r_squared_lines",
]

#: Stance threshold (N) and dropped fraction of the 90 % fit window used for the truths (docs/data-contract.md §6 defaults).
STANCE_THRESHOLD_N = 20.0
DROP_FRACTION = 0.10
#: Highest frequency (Hz) in the GRF-direction scatter (well below the 50 Hz force filter).
SCATTER_MAX_HZ = 25.0
#: Plate transducer origin (m, plate frame): a few mm off centre, 40.5 mm below the surface.
PLATE_ORIGIN_M = (0.0012, -0.0008, -0.0405)
#: Impact force direction relative to the line to the VP at touch-down (rad; negative = more backward).
IMPACT_ANGLE_OFFSET_RAD = -0.2
#: Duration of the impact transient as a fraction of the model stance.
IMPACT_DURATION_FRACTION = 0.05
#: Amplitude (rad) of the one-cycle swing of the impact force's direction about the line to the VP.
IMPACT_SWING_RAD = 0.9
#: Local minima of the cumulative Fx impulse must lie this fraction of the braking impulse above the
#: global one (end of net braking well defined); otherwise the scatter is redrawn, at most this often.
BRAKING_MIN_MARGIN = 0.10
MAX_SCATTER_DRAWS = 6
#: Fraction of stance at which Fx changes sign in the unmeasured steps -2 and +1.
UNMEASURED_ZERO_CROSSING = 0.49


@dataclass(frozen=True)
class SyntheticTrial:
    """One generated trial, in SI units, lab frame.

    Attributes
    ----------
    subject, condition, trial, file : identification (file relative to the dataset folder).
    markers : (12, 3, n_frames) m, as written (with jitter).
    com : (3, n_frames) m, simulated CoM at the point frames (= Winter CoM of ``markers``).
    com_analog : (3, n_analog) m, simulated CoM at the analog samples.
    com_velocity_analog : (3, n_analog) m/s.
    grf : (2, 3, n_analog) N, noise-free GRF on the subject per plate.
    foot_cop : (2, 3, n_analog) m, point of application at the foot (NaN off contact).
    plate_cop : (2, 3, n_analog) m, noise-free CoP the plate reports (on its surface; NaN off contact).
    free_moment : (2, n_analog) N·m, noise-free free moment (lab z).
    plate_signals : (2, 6, n_analog) recorded channels (N, N·m, plate frame, with noise), in the convention
        ``settings.grf_convention``: the reaction on the subject (real exports) or the load on the plate.
    plate_surface_z : (2,) m.
    truth : list of dict, one per step (-1, 0), the ground-truth row.
    """

    subject: str
    condition: str
    trial: int
    file: str
    markers: np.ndarray = field(repr=False)
    com: np.ndarray = field(repr=False)
    com_analog: np.ndarray = field(repr=False)
    com_velocity_analog: np.ndarray = field(repr=False)
    grf: np.ndarray = field(repr=False)
    foot_cop: np.ndarray = field(repr=False)
    plate_cop: np.ndarray = field(repr=False)
    free_moment: np.ndarray = field(repr=False)
    plate_signals: np.ndarray = field(repr=False)
    plate_surface_z: np.ndarray = field(repr=False)
    plates: tuple = field(repr=False)
    truth: list = field(repr=False)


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


def r_squared_lines(theta_f_list, theta_vp_list) -> float:
    """R^2 of docs/data-contract.md §6 over several trials (each pair already resampled)."""
    tf = np.concatenate(theta_f_list)
    tv = np.concatenate(theta_vp_list)
    return float(1.0 - np.sum((tf - tv) ** 2) / np.sum((tf - tf.mean()) ** 2))


def _resample(t, y, n: int) -> np.ndarray:
    return np.interp(np.linspace(t[0], t[-1], n), t, y)


class _Trajectory:
    """Piecewise CoM trajectory: stance segments (dense ODE solutions) and ballistic flights."""

    def __init__(self):
        self.segments = []  # (t0, t1, kind, payload)

    def add_stance(self, t0, t1, sol):
        self.segments.append((t0, t1, "stance", sol))

    def add_flight(self, t0, t1, state0):
        self.segments.append((t0, t1, "flight", np.asarray(state0, dtype=float)))

    def __call__(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        out = np.full((4, t.size), np.nan)
        for t0, t1, kind, payload in self.segments:
            sel = (t >= t0) & (t <= t1)
            if not sel.any():
                continue
            out[:, sel] = payload(t[sel]) if kind == "stance" else ballistic(payload, t0, t[sel])
        if np.isnan(out).any():
            raise ValueError("trajectory evaluated outside the simulated span")
        return out


def _shaped_stance(
    spec: StanceSpec,
    state_td,
    t_grid,
    *,
    unit_draws,
    r2_target: float,
    tol_m: float = 1e-5,
    max_iter: int = 8,
):
    """Integrate a plate stance with GRF-direction scatter shaped for a target R^2 and an unbiased LS VP.

    The scatter delta(s) = sum_k b_k basis_k(s) is scaled so that its RMS over
    the 90 % window is std(theta_line) sqrt((1 - R^2) / R^2) with R^2 =
    ``r2_target``, reshaped (:func:`shape_scatter`) and rescaled alternately,
    then re-integrated and reshaped until the least-squares VP of the 90 %
    lines equals the model VP within ``tol_m``. (The R^2 of docs/data-contract.md §6 then
    comes out about 0.01 below ``r2_target``: the shaped scatter is slightly
    anti-correlated with theta_line.) ``unit_draws`` is a sequence of unit
    coefficient vectors: the first whose shaped scatter leaves the end of net
    braking clear (:func:`_braking_end_is_clear`, judged on the scatter-free
    trajectory) is used; if none does, the last.

    Returns the final spec, the ODE solution and the residual |LS VP - VP| (m).
    """
    fz_grid = stance_force(t_grid, np.zeros_like(t_grid), np.ones_like(t_grid), stance=spec)[1]
    i0, i1 = longest_run_above(fz_grid, STANCE_THRESHOLD_N)
    t_td, t_to = t_grid[i0], t_grid[i1]
    sel = (t_grid >= t_td + DROP_FRACTION * (t_to - t_td)) & (np.arange(t_grid.size) <= i1)
    t90 = t_grid[sel]
    s90 = (t90 - spec.t_td) / spec.duration
    vp = np.array([spec.vp_x, spec.vp_z])
    draws = [np.asarray(u, dtype=float) for u in unit_draws]
    if not draws or draws[0].size == 0 or r2_target >= 1.0:
        return spec, simulate_stance(state_td, stance=spec), 0.0
    sol0 = simulate_stance(state_td, stance=with_scatter(spec, np.zeros(0)))
    y = sol0(t90)
    theta_line = np.arctan2(
        vp[0] - (stance_cop_x(t90, stance=spec) - y[0]), vp[1] - (spec.cop_z - y[1])
    )
    rms_target = float(np.std(theta_line)) * math.sqrt((1.0 - r2_target) / r2_target)
    notch = spec.scatter_notch
    basis = scatter_basis(s90, draws[0].size, notch)
    c = np.vstack([stance_cop_x(t90, stance=spec) - y[0], spec.cop_z - y[1]])
    for unit in draws:
        coeffs = unit * rms_target / float(np.sqrt(np.mean((unit @ basis) ** 2)))
        # Shaping on the scatter-free trajectory (the scatter changes the CoM only by ~0.1 mm);
        # shaping changes the RMS and rescaling keeps the shaped property to first order: alternate.
        for _ in range(3):
            coeffs = shape_scatter(
                coeffs, points=c, theta_line=theta_line, s=s90, vp=vp, notch=notch
            )
            coeffs = coeffs * rms_target / float(np.sqrt(np.mean((coeffs @ basis) ** 2)))
        candidate = with_scatter(
            spec, shape_scatter(coeffs, points=c, theta_line=theta_line, s=s90, vp=vp, notch=notch)
        )
        if _braking_end_is_clear(candidate, sol0, t_grid):
            break
    spec = candidate
    for it in range(max_iter + 1):
        sol = simulate_stance(state_td, stance=spec)
        y = sol(t90)
        c = np.vstack([stance_cop_x(t90, stance=spec) - y[0], spec.cop_z - y[1]])
        fx, fz = stance_force(t90, y[0], y[1], stance=spec)
        err = float(np.hypot(*(vp_least_squares(c.T, np.column_stack([fx, fz])) - vp)))
        if err < tol_m or spec.scatter == () or it == max_iter:
            break
        theta_line = np.arctan2(vp[0] - c[0], vp[1] - c[1])
        spec = with_scatter(
            spec,
            shape_scatter(spec.scatter, points=c, theta_line=theta_line, s=s90, vp=vp, notch=notch),
        )
    return spec, sol, err


class _PlateFitError(ValueError):
    """The simulated step does not put both contacts on their plates."""

    def __init__(self, message: str, too_long: bool):
        super().__init__(message)
        self.too_long = too_long


def _braking_end_is_clear(
    spec: StanceSpec, sol, t_grid, *, margin: float = BRAKING_MIN_MARGIN
) -> bool:
    """True if the cumulative Fx impulse of the stance has one minimum lower than every other by ``margin``.

    ``margin`` is relative to the braking impulse; plate noise changes the
    minima by ~0.1 %, so a clear margin makes the end of net braking (contract
    §6 impulses) the same for the truth and for any analysis.
    """
    fz_grid = stance_force(t_grid, np.zeros_like(t_grid), np.ones_like(t_grid), stance=spec)[1]
    i0, i1 = longest_run_above(fz_grid, STANCE_THRESHOLD_N)
    t = t_grid[i0 : i1 + 1]
    y = sol(np.clip(t, spec.t_td, spec.t_to))
    fx = stance_force(t, y[0], y[1], stance=spec)[0]
    cum = np.concatenate([[0.0], np.cumsum((fx[1:] + fx[:-1]) / 2)])
    k = int(np.argmin(cum))
    inner = cum[1:-1]
    is_min = (inner <= cum[:-2]) & (inner <= cum[2:])
    others = np.flatnonzero(is_min) + 1
    others = others[others != k]
    return bool(np.all(cum[others] - cum[k] > margin * abs(cum[k])))


def generate_trial(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    file: str = "",
) -> SyntheticTrial:
    """Simulate one trial of ``subject`` in ``condition`` (deterministic from the seed).

    A runner adjusts the step to hit the plates: if the simulated step does not
    put both contacts on their plates, the trial is re-simulated with the
    same draws and a lower (step too long) or higher (too short) vertical
    take-off velocity, i.e. a shorter or longer flight.
    """
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {CONDITIONS}, got {condition!r}")
    adjust = 0.0
    for _ in range(8):
        try:
            return _generate_trial(
                subject,
                condition,
                trial,
                settings=settings,
                subject_index=subject_index,
                file=file,
                vz_adjust=adjust,
            )
        except _PlateFitError as exc:
            adjust += -0.06 if exc.too_long else 0.06
            last = exc
    raise ValueError(str(last))


@dataclass
class _Steps:
    """The four simulated contacts of one trial (steps -2, -1, 0, +1) and the CoM trajectory through them."""

    traj: _Trajectory
    specs: dict
    side: dict
    t_w0: float
    y0: float
    shaping_error: dict


#: Steps of a trial: -2 and +1 on unmeasured ground, -1 on plate 1, 0 on plate 2.
TRIAL_STEPS = (-2, -1, 0, 1)


def _simulate_steps(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    vz_adjust: float,
    rng: np.random.Generator,
) -> _Steps:
    """Integrate the CoM through the four contacts (shaped scatter on the two plate contacts) and the flights."""
    m, h = subject.mass_kg, subject.height_m
    speed = subject.speed(condition) + rng.normal(0.0, 0.08)
    vz_mag = 0.80 + vz_adjust + rng.normal(0.0, 0.03)
    y0 = rng.normal(0.0, 0.01)
    ground = {
        -2: 0.0,
        -1: 0.0,
        0: FOOT_GROUND_Z_STEP0[condition],
        1: FOOT_GROUND_Z_STEP0[condition],
    }
    side = {-2: "L", -1: "R", 0: "L", 1: "R"}
    foot_y = {k: y0 + (0.028 * h if side[k] == "L" else -0.028 * h) for k in TRIAL_STEPS}

    def key(k):
        return (condition, -1 if k < 0 else 0) if k in (-1, 0) else (condition, -1)

    traj = _Trajectory()
    specs, t_grid, t_w0 = {}, None, None
    state = np.array(
        [0.0, subject.td_height_m(condition, -1) + rng.normal(0.0, 0.005), speed, -vz_mag]
    )
    t_td = 0.0
    shaping_error = {}
    for k in TRIAL_STEPS:
        ck = key(k)
        duration = subject.stance_s[ck] + rng.normal(0.0, 0.003)
        vp_x = subject.vp_x_m[ck] + rng.normal(0.0, settings.trial_vp_sd_m)
        vp_z = subject.vp_z_m[ck] + rng.normal(0.0, settings.trial_vp_sd_m)
        # Unmeasured steps are near-neutral horizontally (Fx changes sign near mid-stance).
        f0 = (
            subject.zero_crossing(*ck) if k in (-1, 0) else UNMEASURED_ZERO_CROSSING
        ) + rng.normal(0.0, 0.015)
        travel = (0.10 if ck == ("C10", 0) else 0.12) * h / 1.8 + rng.normal(0.0, 0.008)
        impact = max(0.0, settings.impact_peak_bw * m * G * (1.0 + rng.normal(0.0, 0.1)))
        impact_s = IMPACT_DURATION_FRACTION * duration
        vz_to = vz_mag + rng.normal(0.0, 0.02)
        amp = vertical_amplitude(
            mass_kg=m, duration=duration, dvz=vz_to - state[3], impact_n=impact, impact_s=impact_s
        )
        cop_x_td = state[0] + state[2] * duration * f0 + vp_x - travel * f0
        # The impact force points more backward than the line to the VP at touch-down (a braking spike).
        impact_angle = (
            math.atan2(state[0] + vp_x - cop_x_td, state[1] + vp_z - ground[k])
            + IMPACT_ANGLE_OFFSET_RAD
        )
        on_plate = k in (-1, 0)
        n_terms = int(math.floor(2 * duration * SCATTER_MAX_HZ)) - 1
        unit_scatter = rng.normal(0.0, 1.0, n_terms)
        skew = float(np.clip(subject.skew(*ck) + rng.normal(0.0, 0.02), 0.0, 0.45))
        spec = StanceSpec(
            t_td=t_td,
            duration=duration,
            amplitude_n=amp,
            skew=skew,
            cop_x_td=cop_x_td,
            cop_travel=travel,
            cop_y=foot_y[k],
            cop_z=ground[k],
            vp_x=vp_x,
            vp_z=vp_z,
            impact_n=impact,
            impact_s=impact_s,
            impact_angle=impact_angle,
            impact_swing=IMPACT_SWING_RAD,
            scatter=(),
            mass_kg=m,
            scatter_notch=f0,
        )
        if on_plate:
            # Further draws replace a scatter that would make the end of net braking ambiguous.
            scatter_rng = np.random.default_rng(
                np.random.SeedSequence(
                    [
                        settings.seed,
                        3,
                        subject_index,
                        CONDITIONS.index(condition),
                        int(trial),
                        k + 2,
                    ]
                )
            )
            draws = [unit_scatter] + [
                scatter_rng.normal(0.0, 1.0, n_terms) for _ in range(MAX_SCATTER_DRAWS - 1)
            ]
            spec, sol, err = _shaped_stance(
                spec, state, t_grid, unit_draws=draws, r2_target=subject.r2_target
            )
            shaping_error[k] = err
        else:
            sol = simulate_stance(state, stance=spec)
        specs[k] = spec
        traj.add_stance(spec.t_td, spec.t_to, sol)
        state = sol(spec.t_to)
        if k == -2:
            # The file starts shortly before the end of step -2: analog grid from here on.
            t_w0 = spec.t_to - rng.uniform(0.02, 0.05)
            t_grid = t_w0 + np.arange(int(2.0 * ANALOG_RATE_HZ)) / ANALOG_RATE_HZ
        if k < 1:
            nxt = k + 1
            z_target = (
                ground[nxt]
                + subject.td_height_m(condition, 0 if nxt == 0 else -1)
                + rng.normal(0.0, 0.005)
            )
            # Land at the target height, or just after the apex if the CoM does not rise that high.
            z_apex = state[1] + max(state[3], 0.0) ** 2 / (2 * G)
            dt_f = flight_time_to_height(state, min(z_target, z_apex - 0.01))
            traj.add_flight(spec.t_to, spec.t_to + dt_f, state)
            t_td = spec.t_to + dt_f
            state = ballistic(state, spec.t_to, [t_td])[:, 0]
    return _Steps(traj=traj, specs=specs, side=side, t_w0=t_w0, y0=y0, shaping_error=shaping_error)


def _shift_onto_plates(specs: dict, rng: np.random.Generator, *, label: str) -> float:
    """Shift (m) along x that puts both plate contacts on their plates (within the plates' X extent).

    Raises
    ------
    _PlateFitError
        The step does not fit (too long or too short).
    """
    a1, b1 = specs[-1].cop_x_td, specs[-1].cop_x_td + specs[-1].cop_travel
    a2, b2 = specs[0].cop_x_td, specs[0].cop_x_td + specs[0].cop_travel
    lo, hi = max(-0.42 - a1, 1.38 - a2), min(0.42 - b1, 2.22 - b2)
    if lo > hi:
        raise _PlateFitError(
            f"{label}: step length {a2 - a1:.2f} m does not fit the plates",
            too_long=(b2 - a1) > 2.22 + 0.42,
        )
    return lo + (hi - lo) * rng.uniform(0.3, 0.7)


@dataclass
class _PlateLoads:
    grf: np.ndarray
    foot_cop: np.ndarray
    plate_cop: np.ndarray
    free_moment: np.ndarray
    recorded: np.ndarray


def _plate_loads(
    specs: dict,
    ta: np.ndarray,
    state_a: np.ndarray,
    shift: float,
    plates,
    surface_z: np.ndarray,
    *,
    settings: SyntheticSettings,
    rng: np.random.Generator,
) -> _PlateLoads:
    """GRF, CoPs, free moments and the recorded (noisy) channels of both plates at the analog samples."""
    n_analog = ta.size
    grf = np.zeros((2, 3, n_analog))
    foot_cop = np.full((2, 3, n_analog), np.nan)
    plate_cop = np.full((2, 3, n_analog), np.nan)
    free_moment = np.zeros((2, n_analog))
    signals = np.zeros((2, 6, n_analog))
    channel_sign = -1.0 if settings.grf_convention == "reaction" else 1.0
    for p_idx, k in enumerate((-1, 0)):
        spec = specs[k]
        inside = (ta >= spec.t_td) & (ta <= spec.t_to)
        fx, fz = stance_force(ta, state_a[0], state_a[1], stance=spec)
        grf[p_idx, 0], grf[p_idx, 2] = fx, fz
        s = np.clip((ta - spec.t_td) / spec.duration, 0, 1)
        tz_amp = rng.normal(0.0, 1.5)
        free_moment[p_idx] = np.where(
            inside, tz_amp * np.sin(2 * np.pi * s) * np.sin(np.pi * s), 0.0
        )
        cop_all = np.vstack(
            [
                stance_cop_x(ta, stance=spec) + shift,
                np.full(n_analog, spec.cop_y),
                np.full(n_analog, spec.cop_z),
            ]
        )
        # Channels: load applied at the foot's CoP (on the block for C0), zero off contact. plate_channels
        # gives the load on the plate; real exports store the reaction on the subject, its negative.
        signals[p_idx] = plate_channels(
            grf[p_idx], np.where(inside, cop_all, 0.0), free_moment[p_idx], plate=plates[p_idx]
        )
        foot_cop[p_idx][:, inside] = cop_all[:, inside]
        dz = surface_z[p_idx] - spec.cop_z
        with np.errstate(divide="ignore", invalid="ignore"):
            rep = cop_all + dz * np.vstack([fx / fz, np.zeros(n_analog), np.ones(n_analog)])
        plate_cop[p_idx][:, inside & (fz > 0)] = rep[:, inside & (fz > 0)]
    noise_scale = np.array([settings.plate_noise_n] * 3 + [settings.plate_moment_noise_nm] * 3)
    # The noise belongs to the plate's reading: the two conventions store exact negatives of each other.
    recorded = channel_sign * (
        signals + rng.normal(0.0, 1.0, signals.shape) * noise_scale[None, :, None]
    )
    return _PlateLoads(
        grf=grf, foot_cop=foot_cop, plate_cop=plate_cop, free_moment=free_moment, recorded=recorded
    )


def _trial_markers(
    steps: _Steps,
    subject: SubjectTruth,
    com: np.ndarray,
    tp: np.ndarray,
    shift: float,
    *,
    settings: SyntheticSettings,
    rng: np.random.Generator,
) -> np.ndarray:
    """The 12 contract markers (12, 3, n_frames), m: the stick figure around the CoM, feet on the contacts."""
    specs, side, t_w0, h = steps.specs, steps.side, steps.t_w0, subject.height_m
    period = specs[0].t_td - specs[-1].t_td
    step_len = specs[0].cop_x_td - specs[-1].cop_x_td
    ankle_back = 0.02 * h
    ankle_h = 0.039 * h
    contacts = []
    for k in TRIAL_STEPS:
        sp = specs[k]
        contacts.append(
            Contact(
                side[k],
                sp.t_td,
                sp.t_to,
                (sp.cop_x_td + shift - ankle_back, sp.cop_y, sp.cop_z + ankle_h),
            )
        )
    for k, direction in ((-2, -1), (-1, -1), (0, 1), (1, 1)):
        sp = specs[k]
        dt = 2 * period * direction
        contacts.append(
            Contact(
                side[k],
                sp.t_td + dt,
                sp.t_to + dt,
                (
                    sp.cop_x_td + shift - ankle_back + 2 * step_len * direction,
                    sp.cop_y,
                    sp.cop_z + ankle_h,
                ),
            )
        )
    phase = 2 * np.pi * (tp - specs[0].t_td) / period
    gamma = subject.trunk_lean_rad + np.deg2rad(1.5) * np.cos(phase)
    markers = build_figure(
        com,
        gamma,
        tp - t_w0,
        [Contact(c.side, c.t_on - t_w0, c.t_off - t_w0, c.ankle) for c in contacts],
        height_m=h,
    )
    if settings.marker_noise_m > 0:
        markers = markers + zero_com_jitter(rng.normal(0.0, settings.marker_noise_m, markers.shape))
    return markers


def _trial_truths(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    steps: _Steps,
    loads: _PlateLoads,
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
                _resample(t_rel[sel], theta_f, 100),
                _resample(t_rel[sel], theta_vp, 100),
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


def _generate_trial(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    file: str,
    vz_adjust: float,
) -> SyntheticTrial:
    """One attempt at a trial: simulate the steps, fit them onto the plates, record plates and markers, truths."""
    rng = np.random.default_rng(
        np.random.SeedSequence(
            [settings.seed, 2, subject_index, CONDITIONS.index(condition), int(trial)]
        )
    )
    steps = _simulate_steps(
        subject,
        condition,
        trial,
        settings=settings,
        subject_index=subject_index,
        vz_adjust=vz_adjust,
        rng=rng,
    )
    specs, t_w0 = steps.specs, steps.t_w0

    # --- window, analog and point grids
    t_w1 = specs[1].t_td + rng.uniform(0.02, 0.05)
    n_frames = int(math.ceil((t_w1 - t_w0) * POINT_RATE_HZ))
    n_analog = 4 * n_frames
    ta = t_w0 + np.arange(n_analog) / ANALOG_RATE_HZ
    tp = t_w0 + np.arange(n_frames) / POINT_RATE_HZ

    shift = _shift_onto_plates(specs, rng, label=f"{subject.subject} {condition} trial {trial}")
    state_a = steps.traj(ta)
    com_analog = np.vstack([state_a[0] + shift, np.full(n_analog, steps.y0), state_a[1]])
    vel_analog = np.vstack([state_a[2], np.zeros(n_analog), state_a[3]])
    com_frames = steps.traj(tp)
    com = np.vstack([com_frames[0] + shift, np.full(n_frames, steps.y0), com_frames[1]])

    plates = contract_plates(-0.1 if condition != "V0" else 0.0, origin_m=PLATE_ORIGIN_M)
    surface_z = np.array([p.centre_m[2] for p in plates])
    loads = _plate_loads(specs, ta, state_a, shift, plates, surface_z, settings=settings, rng=rng)
    markers = _trial_markers(steps, subject, com, tp, shift, settings=settings, rng=rng)
    truth = _trial_truths(
        subject, condition, trial, steps, loads, ta, com_analog, vel_analog, surface_z
    )
    return SyntheticTrial(
        subject=subject.subject,
        condition=condition,
        trial=int(trial),
        file=file,
        markers=markers,
        com=com,
        com_analog=com_analog,
        com_velocity_analog=vel_analog,
        grf=loads.grf,
        foot_cop=loads.foot_cop,
        plate_cop=loads.plate_cop,
        free_moment=loads.free_moment,
        plate_signals=loads.recorded,
        plate_surface_z=surface_z,
        plates=plates,
        truth=truth,
    )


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


def generate_dataset(out_dir: str | os.PathLike[str], /, *, settings: SyntheticSettings) -> dict:
    """Write the synthetic contract dataset folder.

    Writes ``subjects.csv``, ``trials.csv``, one C3D per trial in a subfolder
    per subject, ``ground_truth.csv`` (one row per trial and step) and
    ``ground_truth_subjects.csv`` (per subject, condition and step: medians
    over trials, the subject-level model VP and the R^2 of the noise-free
    lines).

    Returns
    -------
    dict
        Summary numbers (counts, R^2 range of the noise-free 90 % lines, the
        largest LS-VP residual of the shaped scatter).
    """
    from vprun.logs import progress
    from vprun.outputs import write_csv

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    trials = trial_list(settings)
    # C3D files of an earlier dataset (other scale) would linger in the folder and its manifest.
    keep = {out / f for *_, f in trials}
    for old in out.rglob("*.c3d"):
        if old not in keep:
            old.unlink()
    subjects = draw_subjects(settings)
    by_id = {s.subject: (k, s) for k, s in enumerate(subjects)}
    subj_df = pd.DataFrame(
        [
            {
                "subject": s.subject,
                "mass_kg": s.mass_kg,
                "height_m": s.height_m,
                "leg_length_m": s.leg_length_m,
            }
            for s in subjects
        ]
    )
    rows, lines = [], {}
    for sid, cond, trial, file in progress(trials, "synthetic trials"):
        k, subj = by_id[sid]
        tr = generate_trial(subj, cond, trial, settings=settings, subject_index=k, file=file)
        write_trial(
            out / file,
            markers_m=tr.markers,
            plate_signals=tr.plate_signals,
            plates=tr.plates,
            condition=cond,
        )
        for row in tr.truth:
            lines.setdefault((sid, cond, row["step"]), []).append(row.pop("_lines"))
            rows.append(row)
    truth = pd.DataFrame(rows)[TRUTH_COLUMNS]
    subj_rows = []
    for (sid, cond, step), grp in truth.groupby(["subject", "condition", "step"], sort=False):
        _, subj = by_id[sid]
        rec = {"subject": sid, "condition": cond, "step": step, "n_trials": len(grp)}
        for col in TRUTH_COLUMNS[4:-1]:
            rec[col] = float(grp[col].median())
        rec["vp_x_subject_m"] = subj.vp_x_m[(cond, step)]
        rec["vp_z_subject_m"] = subj.vp_z_m[(cond, step)]
        for name in ("90", "100"):
            ln = lines[(sid, cond, step)]
            rec[f"r2_lines_{name}"] = r_squared_lines(
                [x[name][1] for x in ln], [x[name][2] for x in ln]
            )
        subj_rows.append(rec)
    subj_truth = pd.DataFrame(subj_rows)
    write_csv(subj_df, out / "subjects.csv")
    write_csv(
        pd.DataFrame(trials, columns=["subject", "condition", "trial", "file"]), out / "trials.csv"
    )
    write_csv(truth, out / "ground_truth.csv")
    write_csv(subj_truth, out / "ground_truth_subjects.csv")
    vp_cond = subj_truth[subj_truth.condition != "C0"]
    return {
        "n_subjects": len(subjects),
        "n_trials": len(trials),
        "r2_lines_90_min": float(vp_cond["r2_lines_90"].min()),
        "r2_lines_90_max": float(vp_cond["r2_lines_90"].max()),
        "r2_lines_100_min": float(vp_cond["r2_lines_100"].min()),
        "r2_lines_100_max": float(vp_cond["r2_lines_100"].max()),
        "max_vp_lines_error_m": float(
            np.hypot(truth.vp_x_lines_m - truth.vp_x_m, truth.vp_z_lines_m - truth.vp_z_m).max()
        ),
    }
