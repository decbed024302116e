"""Linearised apex-to-apex return map and its Floquet multipliers at the base gait.

The return map takes the state at apex ``i`` to the state at apex ``i + 1`` on level ground.

* **Open loop** (controllers frozen at the base gait's leg angle and VP angle): state
  :data:`OPEN_LOOP_STATE` = apex height, trunk angle, forward speed, trunk rate (``x`` does not
  enter the dynamics and ``zdot = 0`` at apex).
* **Closed loop** (leg-angle and VP controllers of :mod:`vprun.tslip.control` acting at every
  apex, with the very functions the step-down simulation uses): the open-loop state plus the
  controllers' memory -- last step's leg angle and VP angle, last apex speed, and what the trunk
  measure remembers (last apex trunk angle, or last and second-last step-mean trunk angle).

The Jacobian is taken by central finite differences on the dimensionless state (heights / l0,
speeds / sqrt(g l0), rates / sqrt(g / l0), angles in rad) with step ``h`` (default
:data:`FD_STEP` = 1e-5). The truncation error is O(h^2) ~ 1e-10; the integration noise of the
apex states (tolerances 1e-12) contributes ~1e-12 / h ~ 1e-7. Every Jacobian is recomputed with
a second step ``FD_CHECK_FACTOR * h`` and the largest change of a multiplier is reported
(``multiplier_step_change``).

Physics check: with the VP straight below the CoM (theta_VP = -180 deg) the GRF passes through
a point fixed to the CoM, so the angular momentum about it, ``J thetadot - r_VP m xdot``, is
conserved in flight and stance; the open-loop map keeps it, its fixed points form a family, and
one open-loop multiplier is exactly 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from vprun.tslip.control import (
    ControllerMemory,
    ControllerSettings,
    controller_outputs,
    memory_after_step,
)
from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import BaseGait, step
from vprun.tslip.model import FallLimits
from vprun.tslip.stepdown import base_memory, controller_reference

__all__ = [
    "OPEN_LOOP_STATE",
    "FD_STEP",
    "FD_CHECK_FACTOR",
    "closed_loop_state_names",
    "ReturnMapJacobian",
    "open_loop_jacobian",
    "closed_loop_jacobian",
    "floquet_analysis",
]

OPEN_LOOP_STATE = ("z", "theta", "xdot", "thetadot")
FD_STEP = 1e-5
FD_CHECK_FACTOR = 4.0
_MEMORY_BY_MEASURE = {
    "mean_angle_last_step": ("theta_mean_last",),
    "apex_angle": (),
    "apex_angle_change": ("theta_apex_prev",),
    "mean_angle_change": ("theta_mean_last", "theta_mean_before"),
}
_UNITS = {
    "z": "m",
    "theta": "rad",
    "xdot": "m s-1",
    "thetadot": "rad s-1",
    "theta_l": "rad",
    "theta_vp": "rad",
    "xdot_prev": "m s-1",
    "theta_apex_prev": "rad",
    "theta_mean_last": "rad",
    "theta_mean_before": "rad",
}


def closed_loop_state_names(controller: ControllerSettings) -> tuple[str, ...]:
    """Names of the closed-loop state: apex state, then the controllers' memory."""
    return (
        OPEN_LOOP_STATE
        + ("theta_l", "theta_vp", "xdot_prev")
        + _MEMORY_BY_MEASURE[controller.trunk_measure]
    )


def _scales(names, l0, g):
    s = {
        "z": l0,
        "xdot": math.sqrt(g * l0),
        "xdot_prev": math.sqrt(g * l0),
        "thetadot": math.sqrt(g / l0),
    }
    return np.array([s.get(n, 1.0) for n in names])


@dataclass(frozen=True)
class ReturnMapJacobian:
    """Jacobian of the apex return map (SI state, ``state_names``) and its eigen-decomposition."""

    state_names: tuple[str, ...]
    jacobian: np.ndarray
    multipliers: np.ndarray
    eigenvectors: np.ndarray
    step: float
    multiplier_step_change: float


def _central_jacobian(fun, x0, scales, h):
    n = x0.size
    jac = np.empty((n, n))
    for j in range(n):
        dx = np.zeros(n)
        dx[j] = h * scales[j]
        jac[:, j] = (fun(x0 + dx) - fun(x0 - dx)) / (2 * dx[j])
    return jac


def _sorted_eig(jac):
    w, v = np.linalg.eig(jac)
    order = np.lexsort((-w.imag, -np.abs(w)))
    return w[order], v[:, order]


def _decompose(names, fun, x0, scales, h) -> ReturnMapJacobian:
    jac = _central_jacobian(fun, x0, scales, h)
    w, v = _sorted_eig(jac)
    w2, _ = _sorted_eig(_central_jacobian(fun, x0, scales, FD_CHECK_FACTOR * h))
    change = float(np.max(np.abs(np.sort_complex(w) - np.sort_complex(w2))))
    return ReturnMapJacobian(tuple(names), jac, w, v, h, change)


def _step_map(base, settings, limits):
    def apex_of(z, th, xd, thd):
        return np.array([0.0, z, th, xd, 0.0, thd])

    def run(apex, theta_l, theta_vp):
        res = step(
            apex,
            params=base.params,
            theta_l=theta_l,
            r_vp=base.r_vp,
            theta_vp=theta_vp,
            z_ground=0.0,
            settings=settings,
            limits=limits,
        )
        if not res.ok:
            raise RuntimeError(
                f"return map left the domain: {res.status} ({res.reason}); use a "
                "smaller finite-difference step"
            )
        return res

    return apex_of, run


def open_loop_jacobian(
    base: BaseGait,
    *,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    h: float = FD_STEP,
) -> ReturnMapJacobian:
    """Open-loop Jacobian (leg angle and VP angle frozen at the base gait's)."""
    apex_of, run = _step_map(base, settings, limits)

    def fun(s):
        nxt = run(apex_of(*s), base.theta_l, base.theta_vp).next_apex
        return nxt[[1, 2, 3, 5]]

    x0 = base.apex[[1, 2, 3, 5]].astype(float)
    return _decompose(
        OPEN_LOOP_STATE,
        fun,
        x0,
        _scales(OPEN_LOOP_STATE, base.params.leg_length_m, base.params.gravity_m_per_s2),
        h,
    )


def closed_loop_jacobian(
    base: BaseGait,
    controller: ControllerSettings,
    *,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    h: float = FD_STEP,
) -> ReturnMapJacobian:
    """Closed-loop Jacobian: apex state plus controller memory (:func:`closed_loop_state_names`)."""
    apex_of, run = _step_map(base, settings, limits)
    first = run(base.apex, base.theta_l, base.theta_vp)
    ref = controller_reference(base, controller, first.theta_mean)
    mem0 = base_memory(base, first.theta_mean)
    names = closed_loop_state_names(controller)
    mem_names = names[4:]

    def pack(apex, mem: ControllerMemory):
        return np.array(
            [apex[1], apex[2], apex[3], apex[5]] + [getattr(mem, n) for n in mem_names], dtype=float
        )

    def fun(s):
        apex = apex_of(*s[:4])
        mem = ControllerMemory(**{**mem0.__dict__, **dict(zip(mem_names, s[4:], strict=True))})
        theta_l, theta_vp = controller_outputs(controller, ref, mem, apex)
        res = run(apex, theta_l, theta_vp)
        new = memory_after_step(
            mem,
            theta_l=theta_l,
            theta_vp=theta_vp,
            apex=apex,
            theta_mean=res.theta_mean,
            z_ground=0.0,
        )
        return pack(res.next_apex, new)

    x0 = pack(base.apex, mem0)
    return _decompose(
        names, fun, x0, _scales(names, base.params.leg_length_m, base.params.gravity_m_per_s2), h
    )


def floquet_analysis(
    base: BaseGait,
    controller: ControllerSettings,
    *,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    h: float = FD_STEP,
) -> xr.Dataset:
    """``results/sim/floquet.nc``: multipliers and eigenvectors of the open and closed loop.

    Dims ``loop`` (``open``, ``closed``), ``mode`` (sorted by decreasing modulus) and ``state``
    (the closed-loop state names; the open loop uses the first four, the rest NaN).
    """
    op = open_loop_jacobian(base, settings=settings, limits=limits, h=h)
    cl = closed_loop_jacobian(base, controller, settings=settings, limits=limits, h=h)
    names = list(cl.state_names)
    n = len(names)
    mult = np.full((2, n), np.nan + 0j)
    vec = np.full((2, n, n), np.nan + 0j)
    jac = np.full((2, n, n), np.nan)
    mult[0, :4], vec[0, :4, :4], jac[0, :4, :4] = op.multipliers, op.eigenvectors.T, op.jacobian
    mult[1], vec[1], jac[1] = cl.multipliers, cl.eigenvectors.T, cl.jacobian
    units = [_UNITS.get(s, "1") for s in names]
    ds = xr.Dataset(
        coords={
            "loop": (
                "loop",
                ["open", "closed"],
                {"long_name": "controllers frozen (open) or acting (closed)"},
            ),
            "mode": (
                "mode",
                np.arange(n),
                {"units": "1", "long_name": "mode, by decreasing |multiplier|"},
            ),
            "state": ("state", names, {"long_name": "return-map state component"}),
            "state_units": ("state", units, {"long_name": "SI units of the state component"}),
            "state_in": ("state_in", names, {"long_name": "return-map state component (column)"}),
        }
    )
    ds["multiplier_real"] = (
        ("loop", "mode"),
        mult.real,
        {"units": "1", "long_name": "real part of the Floquet multiplier"},
    )
    ds["multiplier_imag"] = (
        ("loop", "mode"),
        mult.imag,
        {"units": "1", "long_name": "imaginary part of the Floquet multiplier"},
    )
    ds["multiplier_abs"] = (
        ("loop", "mode"),
        np.abs(mult),
        {"units": "1", "long_name": "modulus of the Floquet multiplier (< 1: the mode decays)"},
    )
    ds["eigenvector_real"] = (
        ("loop", "mode", "state"),
        vec.real,
        {"units": "1", "long_name": "real part of the unit eigenvector (SI state components)"},
    )
    ds["eigenvector_imag"] = (
        ("loop", "mode", "state"),
        vec.imag,
        {"units": "1", "long_name": "imaginary part of the unit eigenvector (SI state components)"},
    )
    ds["eigenvector"] = (
        ("loop", "mode", "state"),
        np.abs(vec) * np.sign(vec.real + (vec.real == 0)),
        {
            "units": "1",
            "long_name": "eigenvector, signed modulus of each SI component (real "
            "and imaginary parts in eigenvector_real/_imag)",
        },
    )
    ds["jacobian"] = (
        ("loop", "state", "state_in"),
        jac,
        {
            "units": "1",
            "long_name": "Jacobian d state(i+1) / d state_in(i) in SI components "
            "(units: state / state_in)",
        },
    )
    ds["multiplier_step_change"] = (
        "loop",
        [op.multiplier_step_change, cl.multiplier_step_change],
        {
            "units": "1",
            "long_name": f"largest change of a multiplier when the finite-difference "
            f"step is multiplied by {FD_CHECK_FACTOR:g}",
        },
    )
    ds["spectral_radius"] = (
        "loop",
        [float(np.max(np.abs(op.multipliers))), float(np.max(np.abs(cl.multipliers)))],
        {"units": "1", "long_name": "largest |multiplier|"},
    )
    prm = base.params
    lam = float(prm.inertia_kgm2 * base.apex[5] - base.r_vp * prm.mass_kg * base.apex[3])
    ds.attrs.update(
        title="Floquet multipliers of the apex return map at the base gait",
        controller_k_vp=controller.k_vp,
        controller_trunk_measure=controller.trunk_measure,
        controller_k_xdot=controller.k_xdot,
        controller_k_xdot0=controller.k_xdot0,
        controller_speed_reference=controller.speed_reference,
        finite_difference_step=h,
        finite_difference_check_factor=FD_CHECK_FACTOR,
        base_theta_l_deg=math.degrees(base.theta_l),
        base_theta_vp_deg=math.degrees(base.theta_vp),
        base_r_vp_m=base.r_vp,
        angular_momentum_about_vp_kg_m2_per_s=lam,
    )
    return ds
