"""The CoM through the trial's four contacts: each stance simulated and shaped to its subject's
scatter and R^2 (:mod:`vprun.synthetic.dynamics`), the flights ballistic, and the contacts placed
on their plates."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vprun.io.c3d import ANALOG_RATE_HZ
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
)
from vprun.synthetic.truths import DROP_FRACTION, STANCE_THRESHOLD_N, longest_run_above
from vprun.virtual_point import vp_least_squares

#: Highest frequency (Hz) in the GRF-direction scatter (well below the 50 Hz force filter).
SCATTER_MAX_HZ = 25.0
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
                coeffs, points=c, theta_line=theta_line, s=s90, vp=vp, notch=notch, basis=basis
            )
            coeffs = coeffs * rms_target / float(np.sqrt(np.mean((coeffs @ basis) ** 2)))
        candidate = with_scatter(
            spec,
            shape_scatter(
                coeffs, points=c, theta_line=theta_line, s=s90, vp=vp, notch=notch, basis=basis
            ),
        )
        if _braking_end_is_clear(candidate, sol0, t_grid[i0 : i1 + 1]):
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
            shape_scatter(
                spec.scatter,
                points=c,
                theta_line=theta_line,
                s=s90,
                vp=vp,
                notch=notch,
                basis=basis,
            ),
        )
    return spec, sol, err


class PlateFitError(ValueError):
    """The simulated step does not put both contacts on their plates."""

    def __init__(self, message: str, too_long: bool):
        super().__init__(message)
        self.too_long = too_long


def _braking_end_is_clear(spec: StanceSpec, sol, t, *, margin: float = BRAKING_MIN_MARGIN) -> bool:
    """True if the cumulative Fx impulse of the stance has one minimum lower than every other by ``margin``.

    ``t`` are the analog sample times (s) of the stance (the longest run of Fz above
    :data:`STANCE_THRESHOLD_N`; Fz does not depend on the scatter). ``margin`` is relative to
    the braking impulse; plate noise changes the minima by ~0.1 %, so a clear margin makes the
    end of net braking (contract §6 impulses) the same for the truth and for any analysis.
    """
    y = sol(np.clip(t, spec.t_td, spec.t_to))
    fx = stance_force(t, y[0], y[1], stance=spec)[0]
    cum = np.concatenate([[0.0], np.cumsum((fx[1:] + fx[:-1]) / 2)])
    k = int(np.argmin(cum))
    inner = cum[1:-1]
    is_min = (inner <= cum[:-2]) & (inner <= cum[2:])
    others = np.flatnonzero(is_min) + 1
    others = others[others != k]
    return bool(np.all(cum[others] - cum[k] > margin * abs(cum[k])))


@dataclass
class Steps:
    """The four simulated contacts of one trial (steps -2, -1, 0, +1) and the CoM trajectory through them."""

    traj: _Trajectory
    specs: dict[int, StanceSpec]  # step -> its stance
    side: dict[int, str]  # step -> "L" or "R"
    t_w0: float
    y0: float
    shaping_error: dict[int, float]  # step -> residual of the scatter shaping (m)


#: Steps of a trial: -2 and +1 on unmeasured ground, -1 on plate 1, 0 on plate 2.
TRIAL_STEPS = (-2, -1, 0, 1)


def simulate_steps(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    vz_adjust: float,
    rng: np.random.Generator,
) -> Steps:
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
    return Steps(traj=traj, specs=specs, side=side, t_w0=t_w0, y0=y0, shaping_error=shaping_error)


def shift_onto_plates(
    specs: dict[int, StanceSpec], rng: np.random.Generator, *, label: str
) -> float:
    """Shift (m) along x that puts both plate contacts on their plates (within the plates' X extent).

    Raises
    ------
    PlateFitError
        The step does not fit (too long or too short).
    """
    a1, b1 = specs[-1].cop_x_td, specs[-1].cop_x_td + specs[-1].cop_travel
    a2, b2 = specs[0].cop_x_td, specs[0].cop_x_td + specs[0].cop_travel
    lo, hi = max(-0.42 - a1, 1.38 - a2), min(0.42 - b1, 2.22 - b2)
    if lo > hi:
        raise PlateFitError(
            f"{label}: step length {a2 - a1:.2f} m does not fit the plates",
            too_long=(b2 - a1) > 2.22 + 0.42,
        )
    return lo + (hi - lo) * rng.uniform(0.3, 0.7)
