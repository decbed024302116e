"""Settings of the TSLIP model and its controller (config ``simulation.model``, ``base_gait``,
``solver``, ``falls``, ``n_normalised`` and ``controller``); re-exported by :mod:`vprun.settings`.

Nothing here imports the engine at import time (the solver settings class is loaded when a
:class:`ModelSettings` is built), so the Snakefile and the experiment's jobs can import
:mod:`vprun.settings` without numba.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING, Any

from vprun._sections import section_of as _section

if TYPE_CHECKING:
    from vprun.tslip.engine import SolverSettings

__all__ = ["BaseGaitSettings", "ControllerScheduleSettings", "FallSettings", "ModelSettings"]


@dataclass(frozen=True)
class BaseGaitSettings:
    """The periodic base gait (config ``simulation.base_gait``); speeds m s-1, angles degree."""

    speed_m_per_s: float
    r_vp_m: float
    theta_vp_deg: float
    trunk_excursion_deg: float
    tune: str
    leg_angle_deg: float


@dataclass(frozen=True)
class FallSettings:
    """When a gait counts as a fall (config ``simulation.falls``)."""

    min_com_height_m: float
    max_trunk_angle_deg: float
    max_stance_time_s: float


@dataclass(frozen=True)
class ModelSettings:
    """The TSLIP model and how it is solved (config ``simulation.model`` and neighbours).

    Attributes
    ----------
    mass_kg, inertia_kgm2, stiffness_n_per_m, damping_n_s_per_m2, leg_length_m, hip_to_com_m,
    gravity_m_per_s2 : float
        Model parameters in SI units (``simulation.model``).
    base_gait : BaseGaitSettings
    solver : vprun.tslip.engine.SolverSettings
    falls : FallSettings
    n_normalised : int
        Samples of a normalised stance in the outputs.
    """

    mass_kg: float
    inertia_kgm2: float
    stiffness_n_per_m: float
    damping_n_s_per_m2: float
    leg_length_m: float
    hip_to_com_m: float
    gravity_m_per_s2: float
    base_gait: BaseGaitSettings
    solver: SolverSettings
    falls: FallSettings
    n_normalised: int

    @classmethod
    def from_config(cls, simulation: Mapping[str, Any]) -> ModelSettings:
        """From the ``simulation`` section (or the part of it with the model's keys)."""
        from vprun.tslip.engine import SolverSettings

        model = simulation["model"]
        names = [f.name for f in fields(cls)][:7]
        missing = [n for n in names if n not in model]
        if missing:
            raise KeyError(f"config simulation.model lacks {', '.join(missing)}")
        return cls(
            **{n: float(model[n]) for n in names},
            base_gait=_section(BaseGaitSettings, simulation["base_gait"], "simulation.base_gait"),
            solver=_section(SolverSettings, simulation["solver"], "simulation.solver"),
            falls=_section(FallSettings, simulation["falls"], "simulation.falls"),
            n_normalised=int(simulation["n_normalised"]),
        )


@dataclass(frozen=True)
class ControllerScheduleSettings:
    """The apex controllers over all drops (config ``simulation.controller``).

    k_vp and the reading of dtheta_C, and the leg-angle gains at -10 and -40 cm from which
    each drop's gains are interpolated. One drop's controller is
    :class:`vprun.tslip.control.ControllerSettings`.
    """

    k_vp: float
    trunk_measure: str
    speed_reference: str
    k_xdot_at_10cm: float
    k_xdot0_ratio_at_10cm: float
    k_xdot_at_40cm: float
    k_xdot0_ratio_at_40cm: float

    @classmethod
    def from_config(cls, controller: Mapping[str, Any]) -> ControllerScheduleSettings:
        """From ``simulation.controller`` (``speed_reference`` defaults to ``fixed``)."""
        return _section(cls, {"speed_reference": "fixed", **controller}, "simulation.controller")
