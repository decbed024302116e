"""Settings of the studies on the model (config ``simulation.stepdown``, ``terrain``,
``k_vp_scan``, ``max_drop``, ``claims``, ``floquet``, ``stability_map`` and ``sweep``);
re-exported by :mod:`vprun.settings`. Drops in m, negative down.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from vprun._sections import section_of as _section
from vprun.studies.sweep import SweepSettings

__all__ = [
    "MAPS",
    "ClaimsSettings",
    "FloquetSettings",
    "KvpScanSettings",
    "MaxDropSettings",
    "StabilityMapSettings",
    "StepdownSettings",
    "StudiesSettings",
    "SweepSettings",
    "TerrainSettings",
]


@dataclass(frozen=True)
class StepdownSettings:
    """Step-down runs (config ``simulation.stepdown``); drops in m, negative down.

    ``dz_m`` is empty in a job that simulates one drop (its height comes from the wildcard, so
    the list of drops is not among its parameters).
    """

    n_steps: int
    recovery_tol: float
    dz_m: tuple[float, ...] = ()

    @classmethod
    def from_config(cls, stepdown: Mapping[str, Any]) -> StepdownSettings:
        return _section(cls, stepdown, "simulation.stepdown")


@dataclass(frozen=True)
class TerrainSettings:
    """Terrain shapes besides the step-down (config ``simulation.terrain``).

    Attributes
    ----------
    step_up_clearance_m : float
        On a higher ground the leg is flattened so that the foot is this far above the new
        ground at apex (m).
    pothole_steps : int
        Steps the runner spends in the pothole before the ground comes back up.
    pothole_dz_m : float
        Depth of the pothole (m, negative down).
    """

    step_up_clearance_m: float = 0.001
    pothole_steps: int = 1
    pothole_dz_m: float = -0.10

    @classmethod
    def from_config(cls, terrain: Mapping[str, Any] | None) -> TerrainSettings:
        """From ``simulation.terrain`` (or the part of it a rule passes); absent keys default."""
        return _section(cls, terrain or {}, "simulation.terrain")


@dataclass(frozen=True)
class MaxDropSettings:
    """The largest-recoverable-drop search (config ``simulation.max_drop``); drops in m."""

    lowest_m: float
    resolution_m: float
    n_steps: int

    @classmethod
    def from_config(cls, max_drop: Mapping[str, Any]) -> MaxDropSettings:
        return _section(cls, max_drop, "simulation.max_drop")


@dataclass(frozen=True)
class ClaimsSettings:
    """The verdict on the paper's recovery claim (config ``simulation.claims``)."""

    dz_m: float
    within_steps: int
    max_step1_residual: float

    @classmethod
    def from_config(cls, claims: Mapping[str, Any]) -> ClaimsSettings:
        return _section(cls, claims, "simulation.claims")


@dataclass(frozen=True)
class FloquetSettings:
    """The linearised apex return map (config ``simulation.floquet``)."""

    fd_step: float
    gain_dz_m: float

    @classmethod
    def from_config(cls, floquet: Mapping[str, Any]) -> FloquetSettings:
        return _section(cls, floquet, "simulation.floquet")


#: The stability maps (:mod:`vprun.studies.maps`): map name -> (first axis, second axis), each axis a
#: field of :class:`StabilityMapSettings`. Here, not in the maps module, so that the workflow can
#: name the map jobs at parse time without importing the model.
MAPS = {
    "drop_radius": ("dz_m", "r_vp_m"),
    "drop_share": ("dz_m", "k_xdot0_share"),
    "kvp_kxdot": ("k_vp", "k_xdot"),
}


@dataclass(frozen=True)
class StabilityMapSettings:
    """The stability maps (config ``simulation.stability_map``); drops and radii in m."""

    dz_m: tuple[float, ...]
    r_vp_m: tuple[float, ...]
    k_xdot0_share: tuple[float, ...]
    k_vp: tuple[float, ...]
    k_xdot: tuple[float, ...]
    kvp_kxdot_dz_m: float
    n_steps: int
    parts: int = 1

    @classmethod
    def from_config(cls, stability_map: Mapping[str, Any]) -> StabilityMapSettings:
        return _section(cls, stability_map, "simulation.stability_map")


@dataclass(frozen=True)
class KvpScanSettings:
    """The VP-gain scan (config ``simulation.k_vp_scan``)."""

    k_vp: tuple[float, ...]
    trunk_measures: tuple[str, ...]
    within_steps: int
    speed_references: tuple[str, ...] = ("fixed",)
    k_xdot_at_10cm: tuple[float, ...] = (0.25,)
    k_xdot0_ratio_at_10cm: tuple[float, ...] = (0.5,)

    @classmethod
    def from_config(cls, k_vp_scan: Mapping[str, Any]) -> KvpScanSettings:
        return _section(cls, k_vp_scan, "simulation.k_vp_scan")


@dataclass(frozen=True)
class StudiesSettings:
    """The studies on the model: step-downs and their terrain, the k_vp scan, the largest
    recoverable drop, the claims' verdict, the Floquet analysis, the stability maps and the sweep."""

    stepdown: StepdownSettings
    terrain: TerrainSettings
    k_vp_scan: KvpScanSettings
    max_drop: MaxDropSettings
    claims: ClaimsSettings
    floquet: FloquetSettings
    stability_map: StabilityMapSettings
    sweep: SweepSettings

    @classmethod
    def from_config(cls, simulation: Mapping[str, Any]) -> StudiesSettings:
        return cls(
            stepdown=StepdownSettings.from_config(simulation["stepdown"]),
            terrain=TerrainSettings.from_config(simulation.get("terrain")),
            k_vp_scan=KvpScanSettings.from_config(simulation["k_vp_scan"]),
            max_drop=MaxDropSettings.from_config(simulation["max_drop"]),
            claims=ClaimsSettings.from_config(simulation["claims"]),
            floquet=FloquetSettings.from_config(simulation["floquet"]),
            stability_map=StabilityMapSettings.from_config(simulation["stability_map"]),
            sweep=SweepSettings.from_config(simulation["sweep"]),
        )
