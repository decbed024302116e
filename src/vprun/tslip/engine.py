"""Stance integration through the fast engine or the scipy reference path.

Both paths integrate the same right-hand side (:mod:`vprun.tslip.kernels`) with the same
method (DOP853), tolerances and event table (``kernels.EVENTS``); ``engine="fast"`` runs the
numba-compiled integrator (positive hip work from located hip-power roots, events on the dense
output), ``engine="reference"`` runs ``scipy.integrate.solve_ivp`` on the pure-Python
right-hand side as it stands (``max(P_hip, 0)`` integrated).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from vprun.tslip.kernels import (
    EVENTS,
    N_STATE,
    STATUS,
    stance_events_into,
    stance_nb,
    stance_rhs_into,
)

__all__ = [
    "SolverSettings",
    "StanceResult",
    "integrate_stance",
    "stance_buffers",
    "check_root_count",
    "compile_kernels",
    "ENGINES",
]

ENGINES = ("fast", "reference")


@dataclass(frozen=True)
class SolverSettings:
    """Integrator settings.

    Parameters
    ----------
    rtol, atol
        Relative and absolute tolerances (the paper's ode113 used 1e-12 for both).
    engine
        ``"fast"`` (numba DOP853) or ``"reference"`` (``solve_ivp`` DOP853, pure-Python RHS).
    max_steps
        Most accepted steps per stance before the status ``too_many_steps``.
    first_step_s
        First trial step of the fast engine (s); the controller adapts it.
    """

    rtol: float = 1e-12
    atol: float = 1e-12
    engine: str = "fast"
    max_steps: int = 5000
    first_step_s: float = 1e-4

    def __post_init__(self) -> None:
        if self.engine not in ENGINES:
            raise ValueError(f"SolverSettings.engine must be one of {ENGINES}, got {self.engine!r}")
        for name in ("rtol", "atol", "first_step_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"SolverSettings.{name} must be > 0, got {value!r}")
        if self.max_steps < 10:
            raise ValueError("SolverSettings.max_steps must be >= 10")


@dataclass(frozen=True)
class StanceResult:
    """Outcome of one stance integration (times from touch-down, s)."""

    status: str
    duration_s: float
    end_state: np.ndarray
    grf_x_zero_s: float
    grf_x_zero_state: np.ndarray
    sample_times_s: np.ndarray
    samples: np.ndarray
    n_rhs: int


#: Most hip-power roots recorded per stance (the base gait has a handful).
MAX_HIP_POWER_ROOTS = 256

_BUFFERS: dict[int, tuple[np.ndarray, ...]] = {}


def stance_buffers(max_steps: int) -> tuple[np.ndarray, ...]:
    """Node and root buffers of the fast integrator (reused: one stance at a time)."""
    if max_steps not in _BUFFERS:
        _BUFFERS[max_steps] = (
            np.empty(max_steps),
            np.empty((max_steps, N_STATE)),
            np.empty((max_steps, 13, N_STATE)),
            np.empty(MAX_HIP_POWER_ROOTS),
            np.empty(MAX_HIP_POWER_ROOTS),
        )
    return _BUFFERS[max_steps]


def check_root_count(n_roots: int) -> None:
    """Fail loudly where a stance had more hip-power roots than the buffer holds."""
    if n_roots >= MAX_HIP_POWER_ROOTS:  # pragma: no cover - a chattering hip power
        raise RuntimeError(f"more than {MAX_HIP_POWER_ROOTS} hip-power roots in one stance")


def _fast(y0, p, settings, t_max, n_samples):
    node_t, node_y, node_k, root_t, root_w = stance_buffers(settings.max_steps)
    times = np.empty(n_samples)
    samples = np.empty((n_samples, N_STATE))
    status, t_end, y_end, t_gx, y_gx, n_rhs, n_roots = stance_nb(
        y0,
        p,
        settings.rtol,
        settings.atol,
        t_max,
        settings.first_step_s,
        settings.max_steps,
        node_t,
        node_y,
        node_k,
        root_t,
        root_w,
        times,
        samples,
    )
    check_root_count(n_roots)
    return STATUS[status], t_end, y_end, t_gx, y_gx, times, samples, n_rhs


def _event(index, direction, terminal):
    buf = np.empty(5)

    def fun(t, y, p):
        stance_events_into(y, p, buf)
        return buf[index]

    fun.direction = direction
    fun.terminal = terminal
    return fun


def _rhs(t, y, p):
    out = np.empty(N_STATE)
    stance_rhs_into(y, p, out)
    return out


def _reference(y0, p, settings, t_max, n_samples):
    events = [
        _event(j, direction, terminal) for j, (_, direction, terminal, _) in enumerate(EVENTS)
    ]
    sol = solve_ivp(
        _rhs,
        (0.0, t_max),
        y0,
        method="DOP853",
        rtol=settings.rtol,
        atol=settings.atol,
        events=events,
        dense_output=True,
        args=(p,),
    )
    status = "no_takeoff" if sol.status == 0 else ("step_size_underflow" if sol.status < 0 else "")
    t_end = float(sol.t[-1])
    y_end = sol.y[:, -1].copy()
    if sol.status == 1:
        for j, (name, _, terminal, _) in enumerate(EVENTS):
            if terminal and sol.t_events[j].size:
                status = "ok" if name == "takeoff" else name
                t_end = float(sol.t_events[j][0])
                y_end = sol.y_events[j][0].copy()
    j_gx = [e[0] for e in EVENTS].index("grf_x_zero")
    gx = sol.t_events[j_gx][sol.t_events[j_gx] <= t_end]
    t_gx = float(gx[0]) if gx.size else math.nan
    y_gx = sol.y_events[j_gx][0].copy() if gx.size else np.full(N_STATE, np.nan)
    times = np.linspace(0.0, t_end, n_samples) if n_samples else np.empty(0)
    samples = sol.sol(times).T.copy() if times.size else np.empty((0, N_STATE))
    if times.size:
        samples[0] = y0
        samples[-1] = y_end
    return status, t_end, y_end, t_gx, y_gx, times, samples, int(sol.nfev)


def integrate_stance(
    td_state: np.ndarray,
    p: np.ndarray,
    *,
    settings: SolverSettings,
    t_max: float,
    n_samples: int = 0,
) -> StanceResult:
    """Integrate one stance from the touch-down state.

    Parameters
    ----------
    td_state : array (6,)
        ``(x, z, theta, xdot, zdot, thetadot)`` at touch-down (m, rad, m/s, rad/s).
    p : array (16,)
        Parameter vector (:func:`vprun.tslip.model.stance_param_vector`).
    settings
        Engine and tolerances.
    t_max
        Longest stance (s).
    n_samples
        Number of equally spaced samples from touch-down to the end (0: none).
    """
    y0 = np.zeros(N_STATE)
    y0[:6] = np.asarray(td_state, dtype=float)[:6]
    run = _fast if settings.engine == "fast" else _reference
    status, t_end, y_end, t_gx, y_gx, times, samples, n_rhs = run(y0, p, settings, t_max, n_samples)
    return StanceResult(status, t_end, y_end, t_gx, y_gx, times, samples, n_rhs)


def compile_kernels() -> int:
    """Compile (or load from numba's on-disk cache) every kernel a simulation job uses.

    Runs one step of the default model from an apex near the base gait through the fast engine
    (the compiled step with its stance), with samples and their post-processing, and that
    stance on its own, so that the workflow's warm-up job (rule ``numba_warmup``) writes the
    cache before the simulation jobs fan out. Kernels that only tests and analyses call
    (``stance_outputs``, ``leg_checks_nb``) compile where they are used. Returns the
    right-hand-side evaluations of the stance.
    """
    from vprun.tslip.gait import step
    from vprun.tslip.model import TSLIPParams, touchdown_time
    from vprun.tslip.quantities import gait_quantities

    prm = TSLIPParams()
    apex = np.array([0.0, 1.043, -0.177, 5.0, 0.0, 0.419])
    theta_l = math.radians(66.0)
    touchdown_time(apex, theta_l, params=prm, z_ground=0.0)
    res = step(
        apex, params=prm, theta_l=theta_l, r_vp=0.3, theta_vp=math.radians(-180.0), n_samples=5
    )
    if not res.ok:  # pragma: no cover - a fixed, tested state
        raise RuntimeError(f"warm-up step did not finish: {res.status} {res.reason}")
    gait_quantities([res], prm)
    st = integrate_stance(
        res.touchdown, res.stance_params, settings=SolverSettings(), t_max=1.0, n_samples=5
    )
    return st.n_rhs
