"""Apex controllers: leg angle at touch-down (paper eq. thetaL) and VP angle (eq. thetaVP).

Both act at the apex that starts step ``i`` and hold for the whole step.

Leg angle (velocity-form PI law on the apex speed, angles in rad, gains in s/m)::

    theta_L[i] = theta_L[i-1] + k_xdot0 * (xdot[-1] - xdot[i]) + k_xdot * (xdot[i-1] - xdot[i])

``Delta xdot |_a^b`` of the paper is read as ``xdot[a] - xdot[b]`` (apex speeds): a faster apex
flattens the leg (smaller theta_L, foot further ahead) and brakes, which is the stabilising sign.
``xdot[-1]`` is the apex speed of the unperturbed step -1 (the desired speed).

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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["TRUNK_MEASURES", "ControllerSettings", "leg_angle_gains", "leg_angle_update",
           "vp_angle_update", "trunk_measure_value"]

TRUNK_MEASURES = ("mean_angle_last_step", "apex_angle", "apex_angle_change", "mean_angle_change")


@dataclass(frozen=True)
class ControllerSettings:
    """Gains and reading of the two apex controllers.

    Parameters
    ----------
    k_vp
        VP-angle gain (rad of VP angle per rad of trunk-angle error, dimensionless).
    trunk_measure
        Reading of ``dtheta_C`` (one of :data:`TRUNK_MEASURES`).
    k_xdot, k_xdot0
        Leg-angle gains (rad per m/s = s/m).
    """

    k_vp: float
    trunk_measure: str
    k_xdot: float
    k_xdot0: float

    def __post_init__(self) -> None:
        if self.trunk_measure not in TRUNK_MEASURES:
            raise ValueError(f"trunk_measure must be one of {TRUNK_MEASURES}, got {self.trunk_measure!r}")
        for name in ("k_vp", "k_xdot", "k_xdot0"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"ControllerSettings.{name} must be finite")


def leg_angle_gains(dz: float, *, k_xdot_at_10cm: float, k_xdot0_ratio_at_10cm: float,
                    k_xdot_at_40cm: float, k_xdot0_ratio_at_40cm: float) -> tuple[float, float]:
    """Leg-angle gains ``(k_xdot, k_xdot0)`` for a drop ``dz`` (m, <= 0).

    The appendix gives (0.25, 0.5 k_xdot) at -10 cm and (0.2, 0.3 k_xdot) at -40 cm; in between
    both the gain and the ratio are interpolated linearly in ``|dz|``, outside they are held.
    """
    if dz > 0:
        raise ValueError(f"dz must be <= 0 (a step-down), got {dz}")
    w = min(max((abs(dz) - 0.10) / 0.30, 0.0), 1.0)
    k = (1 - w) * k_xdot_at_10cm + w * k_xdot_at_40cm
    ratio = (1 - w) * k_xdot0_ratio_at_10cm + w * k_xdot0_ratio_at_40cm
    return k, ratio * k


def leg_angle_update(theta_l_prev: float, *, xdot_ref: float, xdot_prev: float, xdot_now: float,
                     k_xdot: float, k_xdot0: float) -> float:
    """Leg angle for the coming step (rad), paper eq. thetaL."""
    return theta_l_prev + k_xdot0 * (xdot_ref - xdot_now) + k_xdot * (xdot_prev - xdot_now)


def trunk_measure_value(measure: str, *, theta_mean_last: float, theta_apex_now: float,
                        theta_apex_prev: float, theta_mean_before: float = math.nan) -> float:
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


def vp_angle_update(theta_vp_prev: float, *, k_vp: float, theta_des: float, dtheta_c: float) -> float:
    """VP angle for the coming step (rad), paper eq. thetaVP."""
    return theta_vp_prev + k_vp * (theta_des - dtheta_c)
