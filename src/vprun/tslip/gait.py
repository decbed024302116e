"""One step (apex -> flight -> stance -> flight -> apex) and the apex return map.

A step ``i`` starts at apex ``i`` with the controller outputs ``theta_L`` (leg angle at
touch-down) and ``theta_vp`` (VP angle) fixed for the whole step; the foot lands on the ground
of step ``i`` (height ``z_ground``). Falls and solver failures are results (``StepResult.status``
and ``reason``), never exceptions. Conventions: :mod:`vprun.tslip`. The base gait, a fixed
point of the step, is in :mod:`vprun.tslip.base_gait` (importable from here too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from vprun.tslip.engine import SolverSettings, integrate_stance
from vprun.tslip.kernels import N_STATE, leg_checks_nb
from vprun.tslip.model import (
    FallLimits,
    TSLIPParams,
    flight_state,
    flight_theta_integral,
    foot_position,
    stance_param_vector,
    touchdown_time,
)

__all__ = [
    "APEX_STATE",
    "StepResult",
    "step",
    "apex_return_map",
    "trunk_excursion",
]

#: Apex state components passed between steps (x is carried for drawing only).
APEX_STATE = ("x", "z", "theta", "xdot", "zdot", "thetadot")


@dataclass(frozen=True)
class StepResult:
    """Everything one step produced (SI units; times relative to the step's start apex).

    ``status`` is ``"ok"`` or ``"fall"`` / ``"solver_failure"``; ``reason`` names the cause
    (``""`` when ok). States are ``(x, z, theta, xdot, zdot, thetadot)``.
    """

    status: str
    reason: str
    apex: np.ndarray
    theta_l: float
    r_vp: float
    theta_vp: float
    z_ground: float
    t_flight_down: float = math.nan
    touchdown: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    foot: tuple[float, float] = (math.nan, math.nan)
    stance_time: float = math.nan
    takeoff: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    t_flight_up: float = math.nan
    next_apex: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    w_hip: float = math.nan
    w_hip_pos: float = math.nan
    w_damper: float = math.nan
    theta_mean: float = math.nan
    grf_x_zero_time: float = math.nan
    grf_x_zero_state: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    sample_times: np.ndarray = field(default_factory=lambda: np.empty(0))
    samples: np.ndarray = field(default_factory=lambda: np.empty((0, N_STATE)))
    stance_params: np.ndarray = field(default_factory=lambda: np.empty(0))
    n_rhs: int = 0

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def step_time(self) -> float:
        """Apex-to-apex duration (s)."""
        return self.t_flight_down + self.stance_time + self.t_flight_up


_SOLVER_FAILURES = {"step_size_underflow", "too_many_steps"}


def step(
    apex: np.ndarray,
    *,
    params: TSLIPParams,
    theta_l: float,
    r_vp: float,
    theta_vp: float,
    z_ground: float = 0.0,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    n_samples: int = 0,
) -> StepResult:
    """Simulate one step from an apex state.

    Parameters
    ----------
    apex : array (6,)
        Apex state ``(x, z, theta, xdot, zdot, thetadot)`` (m, rad, m/s, rad/s); ``zdot`` is
        normally 0.
    params
        Model parameters.
    theta_l
        Leg angle at touch-down (rad, from the ground, see :mod:`vprun.tslip`).
    r_vp, theta_vp
        VP radius (m) and angle (rad) in the CoM-centred gravity-aligned frame.
    z_ground
        Ground height of this step's contact (m).
    settings
        Solver settings (default: fast engine, 1e-12).
    limits
        Fall limits.
    n_samples
        Equally spaced stance samples to keep (0: none).

    Returns
    -------
    StepResult
    """
    settings = settings or SolverSettings()
    limits = limits or FallLimits()
    apex = np.asarray(apex, dtype=float)
    if apex.shape != (6,):
        raise ValueError(f"apex must have shape (6,), got {apex.shape}")
    base = dict(
        apex=apex.copy(),
        theta_l=float(theta_l),
        r_vp=float(r_vp),
        theta_vp=float(theta_vp),
        z_ground=float(z_ground),
    )
    finite = all(math.isfinite(v) for v in apex.tolist())  # cheaper than numpy on 6 values
    if not finite or not math.isfinite(theta_l) or not math.isfinite(theta_vp):
        return StepResult("solver_failure", "non_finite_state", **base)
    if apex[1] - z_ground < limits.min_com_height_m:
        return StepResult("fall", "com_too_low", **base)
    if abs(apex[2]) > limits.max_trunk_angle_rad:
        return StepResult(
            "fall", "trunk_forward_limit" if apex[2] < 0 else "trunk_backward_limit", **base
        )
    if not 0.0 < theta_l < math.pi:
        return StepResult("fall", "impossible_leg_angle", **base)
    t_td = touchdown_time(apex, theta_l, params=params, z_ground=z_ground)
    if t_td is None:
        return StepResult("fall", "leg_below_ground_at_apex", **base)
    td = flight_state(apex, t_td, g=params.gravity_m_per_s2)
    xf, zf = foot_position(td, theta_l, params=params)
    p = stance_param_vector(
        params, r_vp=r_vp, theta_vp=theta_vp, x_foot=xf, z_foot=zf, limits=limits
    )
    y0 = np.zeros(N_STATE)
    y0[:6] = td
    ld, uw = leg_checks_nb(y0, p)
    base.update(t_flight_down=t_td, touchdown=td, foot=(xf, zf), stance_params=p)
    if not ld < 0.0:
        return StepResult("fall", "leg_not_compressing_at_touchdown", **base)
    if not uw > 0.0:
        return StepResult("fall", "grf_undefined", **base)
    st = integrate_stance(
        td, p, settings=settings, t_max=limits.max_stance_time_s, n_samples=n_samples
    )
    base.update(
        stance_time=st.duration_s,
        n_rhs=st.n_rhs,
        sample_times=st.sample_times_s,
        samples=st.samples,
    )
    if st.status != "ok":
        kind = "solver_failure" if st.status in _SOLVER_FAILURES else "fall"
        return StepResult(kind, st.status, **base)
    to = st.end_state[:6].copy()
    base.update(
        takeoff=to,
        w_hip=float(st.end_state[6]),
        w_hip_pos=float(st.end_state[7]),
        w_damper=float(st.end_state[8]),
        grf_x_zero_time=st.grf_x_zero_s,
        grf_x_zero_state=st.grf_x_zero_state[:6].copy(),
    )
    if not to[4] > 0.0:
        return StepResult("fall", "no_apex_after_takeoff", **base)
    t_up = to[4] / params.gravity_m_per_s2
    nxt = flight_state(to, t_up, g=params.gravity_m_per_s2)
    nxt[4] = 0.0  # exactly at apex
    total = t_td + st.duration_s + t_up
    theta_mean = (
        flight_theta_integral(apex, t_td) + float(st.end_state[9]) + flight_theta_integral(to, t_up)
    ) / total
    base.update(t_flight_up=t_up, next_apex=nxt, theta_mean=theta_mean)
    return StepResult("ok", "", **base)


def apex_return_map(
    apex: np.ndarray,
    *,
    params: TSLIPParams,
    theta_l: float,
    r_vp: float,
    theta_vp: float,
    z_ground: float = 0.0,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
) -> tuple[np.ndarray, str]:
    """Next apex state and the step's status (``"ok"`` or ``"<status>:<reason>"``)."""
    res = step(
        apex,
        params=params,
        theta_l=theta_l,
        r_vp=r_vp,
        theta_vp=theta_vp,
        z_ground=z_ground,
        settings=settings,
        limits=limits,
    )
    return res.next_apex, ("ok" if res.ok else f"{res.status}:{res.reason}")


def trunk_excursion(res: StepResult) -> float:
    """Trunk angular excursion in stance, ``max theta - min theta`` (rad).

    Taken from the stance samples; each interior extreme is refined by the parabola through it
    and its two neighbours (error O(dt^3)), so the value is smooth in the gait parameters.
    """
    th = res.samples[:, 2]
    if th.size < 3:
        raise ValueError("trunk_excursion needs a step simulated with n_samples >= 3")

    def extreme(values, sign):
        i = int(np.argmax(sign * values))
        if 0 < i < values.size - 1:
            a, b, c = values[i - 1], values[i], values[i + 1]
            den = a - 2 * b + c
            if den != 0.0:
                return b - 0.125 * (a - c) ** 2 / den
        return values[i]

    return float(extreme(th, 1.0) - extreme(th, -1.0))


# The base gait (a fixed point of this step) lives in vprun.tslip.base_gait, which uses the step
# above; it is served from here when asked for, so that neither module imports the other while it
# is being imported.
_BASE_GAIT = ("BaseGait", "solve_base_gait")


def __getattr__(name: str):
    if name in _BASE_GAIT:
        from vprun.tslip import base_gait

        return getattr(base_gait, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ += list(_BASE_GAIT)
