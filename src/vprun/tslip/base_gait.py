"""The base gait: the periodic apex-to-apex gait (a fixed point of :func:`vprun.tslip.gait.step`)
that the step-downs perturb, found by least squares on the apex return map. Conventions:
:mod:`vprun.tslip`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import StepResult, step, trunk_excursion
from vprun.tslip.model import (
    FallLimits,
    TSLIPParams,
)

__all__ = ["BaseGait", "solve_base_gait"]


@dataclass(frozen=True)
class BaseGait:
    """Periodic apex-to-apex gait (the paper's base gait).

    Attributes
    ----------
    status
        ``"ok"`` or ``"not_converged"`` / ``"fall"``.
    reason
        Why not ok (solver message), ``""`` when ok.
    apex
        Fixed-point apex state ``(x=0, z, theta, xdot, 0, thetadot)``.
    theta_l, r_vp, theta_vp
        Leg angle at touch-down (rad), VP radius (m) and angle (rad).
    params
        Model parameters (damping possibly tuned, see ``tuned``).
    residual
        Max-norm of ``P(apex) - apex`` over ``(z, theta, xdot, thetadot)``.
    excursion
        Trunk angular excursion in stance (rad).
    tuned
        Which quantities the solver adjusted.
    step
        The step from the fixed point (with stance samples).
    """

    status: str
    reason: str
    apex: np.ndarray
    theta_l: float
    r_vp: float
    theta_vp: float
    params: TSLIPParams
    residual: float
    excursion: float
    tuned: tuple[str, ...]
    step: StepResult | None


def solve_base_gait(
    *,
    params: TSLIPParams,
    speed: float,
    r_vp: float,
    theta_vp: float,
    trunk_excursion_target: float,
    theta_l: float | None = None,
    guess: dict[str, float] | None = None,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    n_samples: int = 101,
    xtol: float = 1e-14,
) -> BaseGait:
    """Periodic gait at apex speed ``speed`` with the given trunk excursion.

    The apex return map with the VP straight below the CoM conserves ``J thetadot - r_vp m
    xdot``, so periodic gaits form a family; the trunk excursion picks one member. Unknowns
    (``least_squares`` on the return-map residual, trust-region reflective, ``xtol``):

    * ``theta_l is None``: apex height, trunk angle and rate, and the leg angle ``theta_l``
      (damping from ``params``);
    * ``theta_l`` given: apex height, trunk angle and rate, and the damping coefficient ``c``
      (the leg angle is then an input, e.g. Table 2's 66 deg).

    Parameters
    ----------
    params
        Model parameters.
    speed
        Apex forward speed (m/s).
    r_vp, theta_vp
        VP radius (m) and angle (rad).
    trunk_excursion_target
        Stance trunk excursion (rad).
    theta_l
        Fixed leg angle (rad) or ``None`` (solved for).
    guess
        Start values: any of ``z``, ``theta``, ``thetadot``, ``theta_l``, ``c``.
    settings, limits
        Solver settings and fall limits.
    n_samples
        Stance samples (excursion and outputs).
    xtol
        Tolerance of the optimiser on the unknowns.

    Returns
    -------
    BaseGait
        With ``status != "ok"`` when the search fails (never raises for a failed search).
    """
    if speed <= 0 or r_vp < 0 or trunk_excursion_target <= 0:
        raise ValueError("speed and trunk_excursion_target must be > 0 and r_vp >= 0")
    g0 = {
        "z": 1.04,
        "theta": 0.0,
        "thetadot": 0.5,
        "theta_l": math.radians(66.0),
        "c": params.damping_n_s_per_m2,
    }
    g0.update(guess or {})
    tune_c = theta_l is not None
    free = ("z", "theta", "thetadot", "c" if tune_c else "theta_l")
    # scales: unknowns are solved in O(1) units
    scale = {"z": 0.01, "theta": 0.01, "thetadot": 0.1, "theta_l": 0.01, "c": 100.0}
    x0 = np.array([g0[k] / scale[k] for k in free])
    fails: list[str] = []

    def unpack(u):
        vals = {k: float(v) * scale[k] for k, v in zip(free, u, strict=True)}
        prm = params
        if tune_c:
            prm = TSLIPParams(**{**params.as_dict(), "damping_n_s_per_m2": max(vals["c"], 0.0)})
        tl = theta_l if tune_c else vals["theta_l"]
        apex = np.array([0.0, vals["z"], vals["theta"], speed, 0.0, vals["thetadot"]])
        return prm, tl, apex

    def step_from(u):
        """The stance of the unknowns ``u``, with the parameters and apex they stand for."""
        prm, tl, apex = unpack(u)
        return (
            prm,
            tl,
            apex,
            step(
                apex,
                params=prm,
                theta_l=tl,
                r_vp=r_vp,
                theta_vp=theta_vp,
                settings=settings,
                limits=limits,
                n_samples=n_samples,
            ),
        )

    def residual(u):
        _, _, apex, res = step_from(u)
        if not res.ok:
            fails.append(res.reason)
            return np.full(4, 1e3)
        nxt = res.next_apex
        return np.array(
            [
                (nxt[1] - apex[1]) / 0.01,
                (nxt[3] - apex[3]) / 0.01,
                (nxt[2] - apex[2]) / 0.01,
                (trunk_excursion(res) - trunk_excursion_target) / 0.01,
            ]
        )

    try:
        sol = least_squares(
            residual, x0, method="lm", xtol=xtol, ftol=1e-15, gtol=1e-15, max_nfev=400
        )
        u = sol.x
        message = sol.message
    except (ValueError, FloatingPointError) as exc:  # pragma: no cover - defensive
        u, message = x0, str(exc)
    prm, tl, apex, res = step_from(u)
    if not res.ok:
        return BaseGait(
            "fall",
            f"{res.reason} (search: {message})",
            apex,
            tl,
            r_vp,
            theta_vp,
            prm,
            math.inf,
            math.nan,
            free,
            res,
        )
    nxt = res.next_apex
    resid = float(np.max(np.abs((nxt - apex)[[1, 2, 3, 5]])))
    exc = trunk_excursion(res)
    ok = resid < 1e-9 and abs(exc - trunk_excursion_target) < 1e-9
    return BaseGait(
        "ok" if ok else "not_converged",
        "" if ok else f"residual {resid:.3g}: {message}",
        apex,
        tl,
        r_vp,
        theta_vp,
        prm,
        resid,
        exc,
        free,
        res,
    )
