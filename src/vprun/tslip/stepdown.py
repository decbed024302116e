"""Step-down gaits: the base gait perturbed by a drop at step 0, run under the apex controllers.

Step -1 is the unperturbed base-gait step on the ground ``z = 0``; steps 0 ... n_steps-1 land on
the lowered ground ``z = dz`` (no step-up). The controllers act at the apex that starts each
step; at the apex of step 0 nothing has changed yet, so the VP controller is blind to the drop
in step 0 and reacts from step 1 on. A fall or solver failure ends the gait with its status,
reason and step; the remaining steps are left empty (NaN).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vprun.tslip.control import (
    ControllerSettings,
    leg_angle_update,
    trunk_measure_value,
    vp_angle_update,
)
from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import BaseGait, StepResult, step
from vprun.tslip.model import FallLimits

__all__ = ["GaitRun", "simulate_stepdown", "recovery_step", "apex_deviation"]


@dataclass(frozen=True)
class GaitRun:
    """A simulated gait: steps -1 ... n_steps-1 (``steps[k]`` is step ``k - 1``).

    ``status``: ``"ok"``, ``"fall"``, ``"solver_failure"`` or ``"base_gait_<status>"`` (no steps:
    the base gait did not converge); ``reason`` and ``failed_step`` say why and where
    (``failed_step`` is ``None`` for ok, -1 for a failed base gait or step -1).
    """

    dz: float
    steps: tuple[StepResult, ...]
    status: str
    reason: str
    failed_step: int | None
    controller: ControllerSettings
    n_steps: int


def simulate_stepdown(base: BaseGait, *, dz: float, n_steps: int, controller: ControllerSettings,
                      settings: SolverSettings | None = None, limits: FallLimits | None = None,
                      n_samples: int = 101) -> GaitRun:
    """Run the base gait over a step-down of ``dz`` (m, <= 0) at step 0.

    Parameters
    ----------
    base
        Converged base gait (fixed point, leg and VP angle, parameters).
    dz
        Drop height (m, negative down); the ground stays at ``dz`` from step 0 on.
    n_steps
        Steps after step -1.
    controller
        Gains and trunk-measure reading.
    settings, limits
        Solver settings, fall limits.
    n_samples
        Stance samples kept per step (0 for none).
    """
    if dz > 0 or n_steps < 1:
        raise ValueError("dz must be <= 0 and n_steps >= 1")
    if base.status != "ok":  # nothing to perturb: a result, so that sweeps carry on
        return GaitRun(dz, (), f"base_gait_{base.status}", base.reason or "none", -1, controller,
                       n_steps)
    prm = base.params
    first = step(base.apex, params=prm, theta_l=base.theta_l, r_vp=base.r_vp,
                 theta_vp=base.theta_vp, z_ground=0.0, settings=settings, limits=limits,
                 n_samples=n_samples)
    steps = [first]
    if not first.ok:
        return GaitRun(dz, tuple(steps), first.status, first.reason, -1, controller, n_steps)
    theta_des = {"mean_angle_last_step": first.theta_mean, "apex_angle": float(base.apex[2]),
                 "apex_angle_change": 0.0, "mean_angle_change": 0.0}[controller.trunk_measure]
    xdot_ref = float(base.apex[3])
    theta_l, theta_vp = base.theta_l, base.theta_vp
    for i in range(n_steps):
        prev = steps[-1]
        apex = prev.next_apex
        theta_l = leg_angle_update(theta_l, xdot_ref=xdot_ref, xdot_prev=float(prev.apex[3]),
                                   xdot_now=float(apex[3]), k_xdot=controller.k_xdot,
                                   k_xdot0=controller.k_xdot0)
        dtheta = trunk_measure_value(controller.trunk_measure, theta_mean_last=prev.theta_mean,
                                     theta_apex_now=float(apex[2]),
                                     theta_apex_prev=float(prev.apex[2]),
                                     theta_mean_before=(steps[-2].theta_mean if len(steps) > 1
                                                        else first.theta_mean))
        theta_vp = vp_angle_update(theta_vp, k_vp=controller.k_vp, theta_des=theta_des,
                                   dtheta_c=dtheta)
        res = step(apex, params=prm, theta_l=theta_l, r_vp=base.r_vp, theta_vp=theta_vp,
                   z_ground=dz, settings=settings, limits=limits, n_samples=n_samples)
        steps.append(res)
        if not res.ok:
            return GaitRun(dz, tuple(steps), res.status, res.reason, i, controller, n_steps)
    return GaitRun(dz, tuple(steps), "ok", "", None, controller, n_steps)


def apex_deviation(apex: np.ndarray, fixed_point: np.ndarray, *, z_ground: float, l0: float,
                   g: float) -> float:
    """Dimensionless max-norm distance of an apex state from the fixed point.

    Components: apex height above the current ground / l0, forward speed / sqrt(g l0), trunk
    angle (rad), trunk angular velocity / sqrt(g / l0).
    """
    d = np.array([(apex[1] - z_ground - fixed_point[1]) / l0,
                  (apex[3] - fixed_point[3]) / math.sqrt(g * l0),
                  apex[2] - fixed_point[2],
                  (apex[5] - fixed_point[5]) / math.sqrt(g / l0)])
    return float(np.max(np.abs(d)))


def recovery_step(run: GaitRun, fixed_point: np.ndarray, *, tol: float, l0: float = 1.0,
                  g: float = 9.81) -> int | None:
    """First step from which every later apex stays within ``tol`` of the fixed point.

    The apex of step ``i`` is the one that starts it; the apex after the last step counts too.
    ``None`` if the gait fell or never settles.
    """
    if run.status != "ok":
        return None
    prm_l0 = l0
    devs = []
    for k, res in enumerate(run.steps[1:]):
        devs.append(apex_deviation(res.apex, fixed_point, z_ground=res.z_ground, l0=prm_l0, g=g))
        if k == len(run.steps) - 2:
            devs.append(apex_deviation(res.next_apex, fixed_point, z_ground=res.z_ground, l0=prm_l0,
                                       g=g))
    devs = np.array(devs)
    bad = np.nonzero(devs > tol)[0]
    if bad.size == 0:
        return 0
    first_good = int(bad[-1]) + 1
    return first_good if first_good < len(run.steps) - 1 else None
