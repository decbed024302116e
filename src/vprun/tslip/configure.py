"""From the model's settings objects to the model, solver, fall-limit and controller objects.

The settings come from :mod:`vprun.settings` (built once from the validated config by
``ModelSettings.from_config`` and neighbours); nothing here reads a config dict.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from vprun.settings import ControllerScheduleSettings, ModelSettings
from vprun.tslip.control import ControllerSettings, leg_angle_gains
from vprun.tslip.engine import SolverSettings
from vprun.tslip.gait import BaseGait, solve_base_gait
from vprun.tslip.model import FallLimits, TSLIPParams

__all__ = [
    "CONTROLLER_KEYS",
    "LEG_GAIN_SCHEDULE",
    "tslip_params",
    "solver_settings",
    "fall_limits",
    "controller_schedule",
    "drop_controller",
    "solve_model_base_gait",
]

#: fields of :class:`vprun.settings.ControllerScheduleSettings` (config ``simulation.controller``)
CONTROLLER_KEYS = tuple(f.name for f in dataclasses.fields(ControllerScheduleSettings))

#: The studies set a leg-gain setting by its -10 cm values; the -40 cm values keep the
#: appendix's schedule: k_xdot(-40 cm) = 0.8 k_xdot(-10 cm), ratio(-40 cm) = 0.6 ratio(-10 cm)
#: (0.25 -> 0.2 and 0.5 -> 0.3).
LEG_GAIN_SCHEDULE = {"k_xdot": 0.2 / 0.25, "k_xdot0_ratio": 0.3 / 0.5}


def tslip_params(model: ModelSettings) -> TSLIPParams:
    """The model parameters (SI units) of ``model``."""
    return TSLIPParams(
        **{f.name: float(getattr(model, f.name)) for f in dataclasses.fields(TSLIPParams)}
    )


def solver_settings(model: ModelSettings, *, engine: str | None = None) -> SolverSettings:
    """The integrator settings of ``model``, with another ``engine`` if given."""
    s = model.solver
    return SolverSettings(rtol=float(s.rtol), atol=float(s.atol), engine=engine or s.engine)


def fall_limits(model: ModelSettings) -> FallLimits:
    """When a gait of ``model`` counts as a fall (angles converted to rad)."""
    f = model.falls
    return FallLimits(
        min_com_height_m=float(f.min_com_height_m),
        max_trunk_angle_rad=math.radians(float(f.max_trunk_angle_deg)),
        max_stance_time_s=float(f.max_stance_time_s),
    )


def controller_schedule(
    schedule: ControllerScheduleSettings | None = None, **overrides: Any
) -> ControllerScheduleSettings:
    """``schedule`` with ``overrides`` (a study's setting); ``None`` values are ignored.

    Overriding ``k_xdot_at_10cm`` or ``k_xdot0_ratio_at_10cm`` alone also sets the -40 cm value
    by :data:`LEG_GAIN_SCHEDULE` (unless that is overridden too). Without ``schedule`` the
    overrides give every value (``speed_reference`` defaults to ``fixed``, the -40 cm gains
    follow the schedule).
    """
    c: dict[str, Any] = {"speed_reference": "fixed"}
    if schedule is not None:
        c.update(dataclasses.asdict(schedule))
    over = {k: v for k, v in overrides.items() if v is not None}
    unknown = sorted(set(over) - set(CONTROLLER_KEYS))
    if unknown:
        raise ValueError(f"unknown controller keys {unknown}; known: {list(CONTROLLER_KEYS)}")
    if "k_xdot_at_10cm" in over and "k_xdot_at_40cm" not in over:
        over["k_xdot_at_40cm"] = float(over["k_xdot_at_10cm"]) * LEG_GAIN_SCHEDULE["k_xdot"]
    if "k_xdot0_ratio_at_10cm" in over and "k_xdot0_ratio_at_40cm" not in over:
        over["k_xdot0_ratio_at_40cm"] = (
            float(over["k_xdot0_ratio_at_10cm"]) * LEG_GAIN_SCHEDULE["k_xdot0_ratio"]
        )
    c.update(over)
    missing = [k for k in CONTROLLER_KEYS if k not in c]
    if missing:
        raise ValueError(f"controller lacks {missing} (no schedule and no override)")
    return ControllerScheduleSettings(**{k: c[k] for k in CONTROLLER_KEYS})


def drop_controller(
    schedule: ControllerScheduleSettings, dz: float, **overrides: Any
) -> ControllerSettings:
    """The controller for a terrain step ``dz`` (m): leg gains interpolated from ``schedule``.

    ``overrides`` as in :func:`controller_schedule`.
    """
    c = controller_schedule(schedule, **overrides) if overrides else schedule
    kx, kx0 = leg_angle_gains(
        dz,
        k_xdot_at_10cm=float(c.k_xdot_at_10cm),
        k_xdot0_ratio_at_10cm=float(c.k_xdot0_ratio_at_10cm),
        k_xdot_at_40cm=float(c.k_xdot_at_40cm),
        k_xdot0_ratio_at_40cm=float(c.k_xdot0_ratio_at_40cm),
    )
    return ControllerSettings(
        k_vp=float(c.k_vp),
        trunk_measure=str(c.trunk_measure),
        k_xdot=kx,
        k_xdot0=kx0,
        speed_reference=str(c.speed_reference),
    )


def solve_model_base_gait(
    model: ModelSettings,
    *,
    speed: float | None = None,
    r_vp: float | None = None,
    theta_vp_deg: float | None = None,
    engine: str | None = None,
) -> BaseGait:
    """Solve the base gait of ``model.base_gait`` (optionally at another speed and VP)."""
    b = model.base_gait
    theta_l = math.radians(b.leg_angle_deg) if b.tune == "damping" else None
    return solve_base_gait(
        params=tslip_params(model),
        speed=float(b.speed_m_per_s if speed is None else speed),
        r_vp=float(b.r_vp_m if r_vp is None else r_vp),
        theta_vp=math.radians(float(b.theta_vp_deg if theta_vp_deg is None else theta_vp_deg)),
        trunk_excursion_target=math.radians(float(b.trunk_excursion_deg)),
        theta_l=theta_l,
        settings=solver_settings(model, engine=engine),
        limits=fall_limits(model),
        n_samples=int(model.n_normalised),
    )
