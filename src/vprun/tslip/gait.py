"""One step (apex -> flight -> stance -> flight -> apex) and the apex return map.

A step ``i`` starts at apex ``i`` with the controller outputs ``theta_L`` (leg angle at
touch-down) and ``theta_vp`` (VP angle) fixed for the whole step; the foot lands on the ground
of step ``i`` (height ``z_ground``). Falls and solver failures are results (``StepResult.status``
and ``reason``), never exceptions. Conventions: :mod:`vprun.tslip`. The base gait, a fixed
point of the step, is in :mod:`vprun.tslip.base_gait` (importable from here too).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from vprun.tslip import kernels as K
from vprun.tslip.engine import (
    SolverSettings,
    check_root_count,
    integrate_stance,
    stance_buffers,
)
from vprun.tslip.kernels import N_STATE, STATUS
from vprun.tslip.model import FallLimits, TSLIPParams, body_parameters

__all__ = [
    "APEX_STATE",
    "StepResult",
    "step",
    "model_vector",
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


def model_vector(params: TSLIPParams, *, r_vp: float, limits: FallLimits) -> np.ndarray:
    """The model vector of the compiled step (layout :data:`vprun.tslip.kernels.MODEL_NAMES`)."""
    return np.array(
        [
            *body_parameters(params),
            float(r_vp),
            limits.min_com_height_m,
            limits.max_trunk_angle_rad,
            limits.max_stance_time_s,
        ]
    )


@functools.lru_cache(maxsize=64)
def _model_vector(params: TSLIPParams, r_vp: float, limits: FallLimits) -> np.ndarray:
    """:func:`model_vector`, kept per model (every step of a gait shares it; the compiled step
    only reads it)."""
    return model_vector(params, r_vp=r_vp, limits=limits)


def _result(base, stage, reason, stance_status: str, n_rhs, rec, p, times, samples) -> StepResult:
    """The :class:`StepResult` of a compiled step's record (fields the step did not reach keep
    their defaults)."""
    if stage == K.STAGE_APEX:
        return StepResult(
            "fall" if reason > 1 else "solver_failure", K.STEP_REASONS[reason], **base
        )
    v = rec.tolist()
    base.update(
        t_flight_down=v[K.REC_T_DOWN],
        touchdown=rec[K.REC_TOUCHDOWN],
        foot=(v[7], v[8]),
        stance_params=p,
    )
    if stage == K.STAGE_TOUCHDOWN:
        return StepResult("fall", K.STEP_REASONS[reason], **base)
    base.update(stance_time=v[K.REC_STANCE], n_rhs=n_rhs, sample_times=times, samples=samples)
    if stage == K.STAGE_STANCE:
        status = stance_status
        return StepResult(
            "solver_failure" if status in _SOLVER_FAILURES else "fall", status, **base
        )
    base.update(
        takeoff=rec[K.REC_TAKEOFF],
        w_hip=v[K.REC_W_HIP],
        w_hip_pos=v[K.REC_W_HIP_POS],
        w_damper=v[K.REC_W_DAMPER],
        grf_x_zero_time=v[K.REC_T_GX],
        grf_x_zero_state=rec[K.REC_GX_STATE],
    )
    if stage == K.STAGE_TAKEOFF:
        return StepResult("fall", K.STEP_REASONS[reason], **base)
    base.update(
        t_flight_up=v[K.REC_T_UP], next_apex=rec[K.REC_NEXT_APEX], theta_mean=v[K.REC_THETA_MEAN]
    )
    return StepResult("ok", "", **base)


def _ok_result(apex, theta_l, r_vp, theta_vp, z_ground, n_rhs, rec, p, times, samples):
    """:func:`_result` of a step that reached its next apex (every field, positionally: the
    step-down's hot path)."""
    v = rec.tolist()
    return StepResult(
        "ok",
        "",
        apex,
        theta_l,
        r_vp,
        theta_vp,
        z_ground,
        v[K.REC_T_DOWN],
        rec[K.REC_TOUCHDOWN],
        (v[7], v[8]),
        v[K.REC_STANCE],
        rec[K.REC_TAKEOFF],
        v[K.REC_T_UP],
        rec[K.REC_NEXT_APEX],
        v[K.REC_W_HIP],
        v[K.REC_W_HIP_POS],
        v[K.REC_W_DAMPER],
        v[K.REC_THETA_MEAN],
        v[K.REC_T_GX],
        rec[K.REC_GX_STATE],
        times,
        samples,
        p,
        n_rhs,
    )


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

    The checks at apex, the flight down, the leg placement and its checks, the flight up and
    the step's time-mean trunk angle are compiled (:func:`vprun.tslip.kernels.step_prepare_nb`,
    :func:`~vprun.tslip.kernels.step_finish_nb`); the fast engine runs them with the stance in
    one call (:func:`~vprun.tslip.kernels.step_nb`), the reference engine around its
    ``solve_ivp`` stance.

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
    apex = np.array(apex, dtype=float)
    if apex.shape != (6,):
        raise ValueError(f"apex must have shape (6,), got {apex.shape}")
    theta_l, r_vp, theta_vp, z_ground = (
        float(theta_l),
        float(r_vp),
        float(theta_vp),
        float(z_ground),
    )
    base = dict(apex=apex, theta_l=theta_l, r_vp=r_vp, theta_vp=theta_vp, z_ground=z_ground)
    model = _model_vector(params, r_vp, limits)
    p = np.empty(K.N_PARAM)
    rec = np.empty(K.N_REC)
    if settings.engine == "fast":
        node_t, node_y, node_k, root_t, root_w = stance_buffers(settings.max_steps)
        times = np.empty(n_samples)
        samples = np.empty((n_samples, N_STATE))
        stage, reason, status, n_rhs, n_roots = K.step_nb(
            apex,
            theta_l,
            theta_vp,
            z_ground,
            model,
            settings.rtol,
            settings.atol,
            settings.first_step_s,
            settings.max_steps,
            node_t,
            node_y,
            node_k,
            root_t,
            root_w,
            times,
            samples,
            p,
            rec,
        )
        check_root_count(n_roots)
        if stage == K.STAGE_APEX_NEXT:
            return _ok_result(
                apex, theta_l, r_vp, theta_vp, z_ground, n_rhs, rec, p, times, samples
            )
        return _result(base, stage, reason, STATUS.get(status, ""), n_rhs, rec, p, times, samples)
    rec[:] = np.nan
    stage, reason = K.step_prepare_nb(apex, theta_l, theta_vp, z_ground, model, p, rec)
    if reason:
        return _result(base, stage, reason, "", 0, rec, p, None, None)
    st = integrate_stance(
        rec[K.REC_TOUCHDOWN],
        p,
        settings=settings,
        t_max=limits.max_stance_time_s,
        n_samples=n_samples,
    )
    rec[K.REC_STANCE] = st.duration_s
    if st.status != "ok":
        return _result(
            base, K.STAGE_STANCE, 0, st.status, st.n_rhs, rec, p, st.sample_times_s, st.samples
        )
    stage, reason = K.step_finish_nb(
        apex, model, rec, st.duration_s, st.end_state, st.grf_x_zero_s, st.grf_x_zero_state
    )
    return _result(base, stage, reason, "ok", st.n_rhs, rec, p, st.sample_times_s, st.samples)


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
