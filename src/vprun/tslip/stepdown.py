"""Perturbed gaits: the base gait over a step-down, a step-up or a pothole, under the apex controllers.

Step -1 is the unperturbed base-gait step on the ground ``z = 0``. The terrain changes at step 0:

* ``terrain="step"``: the ground is at ``z = dz`` from step 0 on (``dz < 0`` a step-down,
  ``dz > 0`` a step-up);
* ``terrain="pothole"``: the ground is at ``z = dz`` for steps ``0 ... pothole_steps - 1`` and
  back at ``z = 0`` after (the experiment's lowered force plate: -10 cm for one step).

The controllers act at the apex that starts each step; at the apex of step 0 nothing has changed
yet, so the VP controller is blind to the drop in step 0 and reacts from step 1 on.

Step-up leg placement. On level ground the base gait's foot hangs 2.6 cm above the ground at
apex. Where the coming ground is higher than the ground of the last contact (a step-up, or the
way out of a pothole), a leg held at the controller's angle can be below the new ground already
at apex -- a terrain artefact, not a fall. The runner sees a step-up, so for that step the leg
angle is lowered (the leg flattened, the foot moved forward and up) just enough that the foot is
``c`` (config ``simulation.terrain.step_up_clearance_m``, 1 mm) above the new ground at apex:
``theta_L = min(theta_L,ctrl, asin((h - c) / l0))`` with ``h`` the hip height above the new
ground at apex; touch-down follows right after apex. A larger clearance means a flatter leg,
more braking and, through the conserved ``J thetadot - r_VP m xdot``, more forward trunk pitch. The controller's memory keeps its own angle (the adjustment is a one-step
placement, not a change of the controller's state). The ground height at each step is stored
with the step.

A fall or solver failure ends the gait with its status, reason and step; the remaining steps are
left empty (NaN).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from vprun.constants import GRAVITY_M_PER_S2
from vprun.tslip.control import (
    ControllerMemory,
    ControllerReference,
    ControllerSettings,
    apex_energy,
    controller_outputs,
    memory_after_step,
)
from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import BaseGait, StepResult, step
from vprun.tslip.model import FallLimits, TSLIPParams

__all__ = [
    "TERRAINS",
    "GaitRun",
    "ground_heights",
    "simulate_stepdown",
    "recovery_step",
    "apex_deviation",
    "apex_deviations",
    "controller_reference",
    "base_memory",
    "foot_clearance",
    "step_up_leg_angle",
]

TERRAINS = ("step", "pothole")


@dataclass(frozen=True)
class GaitRun:
    """A simulated gait: steps -1 ... n_steps-1 (``steps[k]`` is step ``k - 1``).

    ``status``: ``"ok"``, ``"fall"``, ``"solver_failure"`` or ``"base_gait_<status>"`` (no steps:
    the base gait did not converge); ``reason`` and ``failed_step`` say why and where
    (``failed_step`` is ``None`` for ok, -1 for a failed base gait or step -1). ``dz`` is the
    terrain step (m); ``terrain`` and ``pothole_steps`` say what shape it has.
    """

    dz: float
    steps: tuple[StepResult, ...]
    status: str
    reason: str
    failed_step: int | None
    controller: ControllerSettings
    n_steps: int
    terrain: str = "step"
    pothole_steps: int = 0


def ground_heights(
    dz: float, n_steps: int, *, terrain: str = "step", pothole_steps: int = 1
) -> np.ndarray:
    """Ground height (m) of steps ``0 ... n_steps - 1``."""
    if terrain not in TERRAINS:
        raise ValueError(f"terrain must be one of {TERRAINS}, got {terrain!r}")
    z = np.full(n_steps, float(dz))
    if terrain == "pothole":
        if pothole_steps < 1:
            raise ValueError("pothole_steps must be >= 1")
        z[pothole_steps:] = 0.0
    return z


def controller_reference(
    base: BaseGait, controller: ControllerSettings, theta_mean_base: float
) -> ControllerReference:
    """Set points of the controllers from the base gait."""
    theta_des = {
        "mean_angle_last_step": theta_mean_base,
        "apex_angle": float(base.apex[2]),
        "apex_angle_change": 0.0,
        "mean_angle_change": 0.0,
    }[controller.trunk_measure]
    prm = base.params
    ref = ControllerReference(
        xdot_des=float(base.apex[3]),
        theta_des=theta_des,
        energy_base_j=0.0,
        mass_kg=prm.mass_kg,
        inertia_kgm2=prm.inertia_kgm2,
        gravity_m_per_s2=prm.gravity_m_per_s2,
    )
    return ControllerReference(
        **{**ref.__dict__, "energy_base_j": apex_energy(base.apex, z_ground=0.0, ref=ref)}
    )


def base_memory(base: BaseGait, theta_mean_base: float) -> ControllerMemory:
    """Controller memory at the base gait's fixed point (apex 0 after the level step -1)."""
    return ControllerMemory(
        theta_l=base.theta_l,
        theta_vp=base.theta_vp,
        xdot_prev=float(base.apex[3]),
        theta_apex_prev=float(base.apex[2]),
        theta_mean_last=theta_mean_base,
        theta_mean_before=theta_mean_base,
        z_ground_last=0.0,
    )


def foot_clearance(
    apex: np.ndarray, theta_l: float, *, params: TSLIPParams, z_ground: float
) -> float:
    """Height (m) of the foot above ``z_ground`` at apex for a leg at rest length and angle ``theta_l``."""
    return (
        float(apex[1])
        - params.hip_to_com_m * math.cos(float(apex[2]))
        - params.leg_length_m * math.sin(theta_l)
        - z_ground
    )


def step_up_leg_angle(
    apex: np.ndarray, theta_l: float, *, params: TSLIPParams, z_ground: float, clearance: float
) -> float:
    """Leg angle (rad) that keeps at least ``clearance`` (m) of foot height above a higher ground."""
    if foot_clearance(apex, theta_l, params=params, z_ground=z_ground) >= clearance:
        return theta_l
    reach = (
        float(apex[1]) - params.hip_to_com_m * math.cos(float(apex[2])) - z_ground - clearance
    ) / params.leg_length_m
    if not 0.0 < reach < 1.0:
        return theta_l  # the leg cannot reach the new ground: the step fails on its own terms
    return min(theta_l, math.asin(reach))


def simulate_stepdown(
    base: BaseGait,
    *,
    dz: float,
    n_steps: int,
    controller: ControllerSettings,
    settings: SolverSettings | None = None,
    limits: FallLimits | None = None,
    n_samples: int = 101,
    terrain: str = "step",
    pothole_steps: int = 1,
    step_up_clearance: float = 0.001,
    theta_vp_offset: float = 0.0,
) -> GaitRun:
    """Run the base gait over a terrain change of ``dz`` (m) at step 0.

    Parameters
    ----------
    base
        Converged base gait (fixed point, leg and VP angle, parameters).
    dz
        Terrain step (m, negative down).
    n_steps
        Steps after step -1.
    controller
        Gains and readings.
    settings, limits
        Solver settings, fall limits.
    n_samples
        Stance samples kept per step (0 for none).
    terrain, pothole_steps
        Terrain shape (:data:`TERRAINS`) and, for a pothole, its length in steps.
    step_up_clearance
        Foot height above a higher ground at apex that the step-up placement keeps (m).
    theta_vp_offset
        Offset (rad) added to the VP angle from step 0 on (the controller's memory starts at
        ``theta_vp_base + offset``); 0 for the pure terrain perturbation.
    """
    if n_steps < 1:
        raise ValueError("n_steps must be >= 1")
    grounds = ground_heights(dz, n_steps, terrain=terrain, pothole_steps=pothole_steps)
    k_hole = pothole_steps if terrain == "pothole" else 0
    if base.status != "ok":  # nothing to perturb: a result, so that sweeps carry on
        return GaitRun(
            dz,
            (),
            f"base_gait_{base.status}",
            base.reason or "none",
            -1,
            controller,
            n_steps,
            terrain,
            k_hole,
        )
    prm = base.params
    first = step(
        base.apex,
        params=prm,
        theta_l=base.theta_l,
        r_vp=base.r_vp,
        theta_vp=base.theta_vp,
        z_ground=0.0,
        settings=settings,
        limits=limits,
        n_samples=n_samples,
    )
    steps = [first]
    if not first.ok:
        return GaitRun(
            dz, tuple(steps), first.status, first.reason, -1, controller, n_steps, terrain, k_hole
        )
    ref = controller_reference(base, controller, first.theta_mean)
    memory = base_memory(base, first.theta_mean)
    if theta_vp_offset:
        memory = replace(memory, theta_vp=memory.theta_vp + float(theta_vp_offset))
    for i in range(n_steps):
        apex = steps[-1].next_apex
        theta_l, theta_vp = controller_outputs(controller, ref, memory, apex)
        placed = theta_l
        if grounds[i] > memory.z_ground_last:
            placed = step_up_leg_angle(
                apex, theta_l, params=prm, z_ground=float(grounds[i]), clearance=step_up_clearance
            )
        res = step(
            apex,
            params=prm,
            theta_l=placed,
            r_vp=base.r_vp,
            theta_vp=theta_vp,
            z_ground=float(grounds[i]),
            settings=settings,
            limits=limits,
            n_samples=n_samples,
        )
        steps.append(res)
        if not res.ok:
            return GaitRun(
                dz, tuple(steps), res.status, res.reason, i, controller, n_steps, terrain, k_hole
            )
        memory = memory_after_step(
            memory,
            theta_l=theta_l,
            theta_vp=theta_vp,
            apex=apex,
            theta_mean=res.theta_mean,
            z_ground=float(grounds[i]),
        )
    return GaitRun(dz, tuple(steps), "ok", "", None, controller, n_steps, terrain, k_hole)


def apex_deviation(
    apex: np.ndarray, fixed_point: np.ndarray, *, z_ground: float, l0: float, g: float
) -> float:
    """Dimensionless max-norm distance of an apex state from the fixed point.

    Components: apex height above the current ground / l0, forward speed / sqrt(g l0), trunk
    angle (rad), trunk angular velocity / sqrt(g / l0).
    """
    d = np.array(
        [
            (apex[1] - z_ground - fixed_point[1]) / l0,
            (apex[3] - fixed_point[3]) / math.sqrt(g * l0),
            apex[2] - fixed_point[2],
            (apex[5] - fixed_point[5]) / math.sqrt(g / l0),
        ]
    )
    return float(np.max(np.abs(d)))


def apex_deviations(
    run: GaitRun, fixed_point: np.ndarray, *, l0: float = 1.0, g: float = GRAVITY_M_PER_S2
) -> np.ndarray:
    """Deviation of every apex from step 0 on: the apex that starts step ``i`` (height above that
    step's ground), for the steps simulated, then the apex after the last successful step."""
    later = run.steps[1:]
    apexes = [res.apex for res in later]
    grounds = [res.z_ground for res in later]
    if later and run.steps[-1].ok:
        apexes.append(run.steps[-1].next_apex)
        grounds.append(run.steps[-1].z_ground)
    if not apexes:
        return np.array([], dtype=float)
    # apex_deviation of every row at once (the same operations, element by element)
    a = np.array(apexes, dtype=float)
    fp = np.asarray(fixed_point, dtype=float)
    d = np.stack(
        [
            (a[:, 1] - np.array(grounds, dtype=float) - fp[1]) / l0,
            (a[:, 3] - fp[3]) / math.sqrt(g * l0),
            a[:, 2] - fp[2],
            (a[:, 5] - fp[5]) / math.sqrt(g / l0),
        ]
    )
    return np.max(np.abs(d), axis=0)


def recovery_step(
    run: GaitRun,
    fixed_point: np.ndarray,
    *,
    tol: float,
    l0: float = 1.0,
    g: float = GRAVITY_M_PER_S2,
) -> int | None:
    """First step from which every later apex stays within ``tol`` of the fixed point.

    The apex of step ``i`` is the one that starts it; the apex after the last step counts too.
    ``None`` if the gait fell or never settles.
    """
    if run.status != "ok":
        return None
    devs = apex_deviations(run, fixed_point, l0=l0, g=g)
    bad = np.nonzero(devs > tol)[0]
    if bad.size == 0:
        return 0
    first_good = int(bad[-1]) + 1
    return first_good if first_good < len(run.steps) - 1 else None
