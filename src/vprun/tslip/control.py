"""Apex controllers: leg angle at touch-down (paper eq. thetaL) and VP angle (eq. thetaVP).

Both act at the apex that starts step ``i`` and hold for the whole step.

Leg angle (velocity-form PI law on the apex speed, angles in rad, gains in s/m)::

    theta_L[i] = theta_L[i-1] + k_xdot0 * (xdot_ref[i] - xdot[i]) + k_xdot * (xdot[i-1] - xdot[i])

``Delta xdot |_a^b`` of the paper is read as ``xdot[a] - xdot[b]`` (apex speeds): a faster apex
flattens the leg (smaller theta_L, foot further ahead) and brakes, which is the stabilising sign.

Desired speed ``xdot_ref[i]`` (config ``simulation.controller.speed_reference``). The paper
(section 3.2) says "we need to update the desired forward speed in the leg angle control until
all excess energy is converted to kinetic energy"; the readings:

* ``fixed``: the apex speed of the unperturbed step -1 (5 m/s), never updated;
* ``previous_apex``: the apex speed of the previous apex, ``xdot[i-1]`` -- the desired speed
  follows the runner, so the law only damps step-to-step speed changes with the gain
  ``k_xdot + k_xdot0`` and has no fixed target speed;
* ``energy_equivalent``: the speed the runner would have at the base gait's apex height and
  trunk rate if all the excess mechanical energy at apex ``i`` were kinetic,
  ``xdot_ref = sqrt(xdot_-1^2 + 2 (E[i] - E_base) / m)``, with the energies at apex above the
  ground of the last contact (the runner does not know the ground ahead). It starts above
  5 m/s after a drop and returns to 5 m/s as the hip and the damper remove the excess energy --
  the paper's "until all excess energy is converted".

VP angle (integral law)::

    theta_vp[i] = theta_vp[i-1] + k_vp * (theta_des - dtheta_C[i])

The paper leaves ``dtheta_C`` ("the mean body angle observed in the last step") open; the
readings (config ``simulation.controller.trunk_measure``):

* ``mean_angle_last_step``: time-mean trunk angle over step ``i-1`` (apex ``i-1`` to apex ``i``),
  ``theta_des`` the same mean in the base gait;
* ``apex_angle``: trunk angle at apex ``i``, ``theta_des`` the base gait's apex angle;
* ``apex_angle_change``: change of the apex trunk angle over step ``i-1``, ``theta_des = 0``;
* ``mean_angle_change``: change of the time-mean trunk angle from step ``i-2`` to step ``i-1``,
  ``theta_des = 0``.

The controllers' memory (what they remember from earlier steps) is a :class:`ControllerMemory`;
:func:`controller_outputs` and :func:`memory_after_step` are the one implementation used by the
step-down simulation and by the linearised closed-loop return map (:mod:`vprun.studies.floquet`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = [
    "TRUNK_MEASURES",
    "SPEED_REFERENCES",
    "ControllerSettings",
    "ControllerReference",
    "ControllerMemory",
    "leg_angle_gains",
    "leg_angle_update",
    "vp_angle_update",
    "trunk_measure_value",
    "speed_reference_value",
    "controller_outputs",
    "memory_after_step",
    "apex_energy",
]

TRUNK_MEASURES = ("mean_angle_last_step", "apex_angle", "apex_angle_change", "mean_angle_change")
SPEED_REFERENCES = ("fixed", "previous_apex", "energy_equivalent")


@dataclass(frozen=True)
class ControllerSettings:
    """Gains and readings of the two apex controllers.

    Parameters
    ----------
    k_vp
        VP-angle gain (rad of VP angle per rad of trunk-angle error, dimensionless); 0 holds
        the VP angle fixed.
    trunk_measure
        Reading of ``dtheta_C`` (one of :data:`TRUNK_MEASURES`).
    k_xdot, k_xdot0
        Leg-angle gains (rad per m/s = s/m).
    speed_reference
        Desired-speed update (one of :data:`SPEED_REFERENCES`).
    """

    k_vp: float
    trunk_measure: str
    k_xdot: float
    k_xdot0: float
    speed_reference: str = "fixed"

    def __post_init__(self) -> None:
        if self.trunk_measure not in TRUNK_MEASURES:
            raise ValueError(
                f"trunk_measure must be one of {TRUNK_MEASURES}, got {self.trunk_measure!r}"
            )
        if self.speed_reference not in SPEED_REFERENCES:
            raise ValueError(
                f"speed_reference must be one of {SPEED_REFERENCES}, got {self.speed_reference!r}"
            )
        for name in ("k_vp", "k_xdot", "k_xdot0"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"ControllerSettings.{name} must be finite")

    def as_dict(self) -> dict[str, float | str]:
        return {
            "k_vp": self.k_vp,
            "trunk_measure": self.trunk_measure,
            "k_xdot": self.k_xdot,
            "k_xdot0": self.k_xdot0,
            "speed_reference": self.speed_reference,
        }


@dataclass(frozen=True)
class ControllerReference:
    """Set points taken from the base gait.

    Parameters
    ----------
    xdot_des
        Apex speed of the base gait (m/s).
    theta_des
        ``theta_C^Des`` of the chosen trunk measure (rad).
    energy_base_j
        Mechanical energy at the base gait's apex above its ground (J).
    mass_kg, inertia_kgm2, gravity_m_per_s2
        For :func:`apex_energy`.
    """

    xdot_des: float
    theta_des: float
    energy_base_j: float
    mass_kg: float
    inertia_kgm2: float
    gravity_m_per_s2: float


@dataclass(frozen=True)
class ControllerMemory:
    """What the controllers remember when they act at apex ``i``.

    Attributes
    ----------
    theta_l, theta_vp
        Leg angle (rad) and VP angle (rad) of step ``i-1``.
    xdot_prev
        Apex speed at apex ``i-1`` (m/s).
    theta_apex_prev
        Trunk angle at apex ``i-1`` (rad).
    theta_mean_last, theta_mean_before
        Time-mean trunk angle over steps ``i-1`` and ``i-2`` (rad).
    z_ground_last
        Ground height of the last contact, step ``i-1`` (m).
    """

    theta_l: float
    theta_vp: float
    xdot_prev: float
    theta_apex_prev: float
    theta_mean_last: float
    theta_mean_before: float
    z_ground_last: float = 0.0


def leg_angle_gains(
    dz: float,
    *,
    k_xdot_at_10cm: float,
    k_xdot0_ratio_at_10cm: float,
    k_xdot_at_40cm: float,
    k_xdot0_ratio_at_40cm: float,
) -> tuple[float, float]:
    """Leg-angle gains ``(k_xdot, k_xdot0)`` for a terrain step of height ``dz`` (m).

    The appendix gives (0.25, 0.5 k_xdot) at -10 cm and (0.2, 0.3 k_xdot) at -40 cm; in between
    both the gain and the ratio are interpolated linearly in ``|dz|``, outside they are held.
    A step-up (``dz > 0``) uses the gains of the drop of the same size.
    """
    w = min(max((abs(dz) - 0.10) / 0.30, 0.0), 1.0)
    k = (1 - w) * k_xdot_at_10cm + w * k_xdot_at_40cm
    ratio = (1 - w) * k_xdot0_ratio_at_10cm + w * k_xdot0_ratio_at_40cm
    return k, ratio * k


def leg_angle_update(
    theta_l_prev: float,
    *,
    xdot_ref: float,
    xdot_prev: float,
    xdot_now: float,
    k_xdot: float,
    k_xdot0: float,
) -> float:
    """Leg angle for the coming step (rad), paper eq. thetaL."""
    return theta_l_prev + k_xdot0 * (xdot_ref - xdot_now) + k_xdot * (xdot_prev - xdot_now)


def trunk_measure_value(
    measure: str,
    *,
    theta_mean_last: float,
    theta_apex_now: float,
    theta_apex_prev: float,
    theta_mean_before: float = math.nan,
) -> float:
    """``dtheta_C`` for the chosen reading (rad)."""
    if measure == "mean_angle_last_step":
        return theta_mean_last
    if measure == "apex_angle":
        return theta_apex_now
    if measure == "apex_angle_change":
        return theta_apex_now - theta_apex_prev
    if measure == "mean_angle_change":
        return theta_mean_last - theta_mean_before
    raise ValueError(f"unknown trunk measure {measure!r}")


def vp_angle_update(
    theta_vp_prev: float, *, k_vp: float, theta_des: float, dtheta_c: float
) -> float:
    """VP angle for the coming step (rad), paper eq. thetaVP."""
    return theta_vp_prev + k_vp * (theta_des - dtheta_c)


def apex_energy(apex, *, z_ground: float, ref: ControllerReference) -> float:
    """Mechanical energy (J) of an apex state ``(x, z, theta, xdot, zdot, thetadot)`` above ``z_ground``."""
    m = ref.mass_kg
    return (
        0.5 * m * (float(apex[3]) ** 2 + float(apex[4]) ** 2)
        + 0.5 * ref.inertia_kgm2 * float(apex[5]) ** 2
        + m * ref.gravity_m_per_s2 * (float(apex[1]) - z_ground)
    )


def speed_reference_value(
    reading: str, *, ref: ControllerReference, memory: ControllerMemory, apex
) -> float:
    """Desired apex speed ``xdot_ref[i]`` (m/s) of the chosen reading."""
    if reading == "fixed":
        return ref.xdot_des
    if reading == "previous_apex":
        return memory.xdot_prev
    if reading == "energy_equivalent":
        excess = apex_energy(apex, z_ground=memory.z_ground_last, ref=ref) - ref.energy_base_j
        return math.sqrt(max(ref.xdot_des**2 + 2.0 * excess / ref.mass_kg, 0.0))
    raise ValueError(f"unknown speed reference {reading!r}")


def controller_outputs(
    ctrl: ControllerSettings, ref: ControllerReference, memory: ControllerMemory, apex
) -> tuple[float, float]:
    """Leg angle and VP angle (rad) for the step that starts at ``apex``."""
    xdot = float(apex[3])
    theta_l = leg_angle_update(
        memory.theta_l,
        xdot_ref=speed_reference_value(ctrl.speed_reference, ref=ref, memory=memory, apex=apex),
        xdot_prev=memory.xdot_prev,
        xdot_now=xdot,
        k_xdot=ctrl.k_xdot,
        k_xdot0=ctrl.k_xdot0,
    )
    dtheta = trunk_measure_value(
        ctrl.trunk_measure,
        theta_mean_last=memory.theta_mean_last,
        theta_apex_now=float(apex[2]),
        theta_apex_prev=memory.theta_apex_prev,
        theta_mean_before=memory.theta_mean_before,
    )
    theta_vp = vp_angle_update(
        memory.theta_vp, k_vp=ctrl.k_vp, theta_des=ref.theta_des, dtheta_c=dtheta
    )
    return theta_l, theta_vp


def memory_after_step(
    memory: ControllerMemory,
    *,
    theta_l: float,
    theta_vp: float,
    apex,
    theta_mean: float,
    z_ground: float,
) -> ControllerMemory:
    """Memory at the next apex after a step from ``apex`` with these controls."""
    # every field given: the constructor itself (dataclasses.replace introspects the fields,
    # a few microseconds per step of a gait)
    return ControllerMemory(
        theta_l=float(theta_l),
        theta_vp=float(theta_vp),
        xdot_prev=float(apex[3]),
        theta_apex_prev=float(apex[2]),
        theta_mean_last=float(theta_mean),
        theta_mean_before=memory.theta_mean_last,
        z_ground_last=float(z_ground),
    )
