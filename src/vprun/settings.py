"""Settings: one typed, frozen object per stage, built once from the validated config.

``Settings.from_config(config)`` turns the merged and validated configuration (the dict that
``vprun.config`` checks against ``workflow/schemas/config.schema.yaml``) into:

=================  ===================================  ===================================
attribute          class                                config
=================  ===================================  ===================================
``data``           :class:`DataSettings`                ``data``, ``synthetic``
``lab``            :class:`LabSettings`                 ``lab``
``preprocessing``  :class:`~vprun.experiment.trial.PreprocessSettings`
                                                        ``preprocess``, ``analysis.n_normalised``
``analysis``       :class:`~vprun.experiment.stance_analysis.AnalysisSettings`
                                                        ``analysis``
``statistics``     :class:`StatisticsSettings`          ``analysis.stats_conditions``, ``stats``
``model``          :class:`ModelSettings`               ``simulation.model``, ``base_gait``,
                                                        ``solver``, ``falls``, ``n_normalised``
``controller``     :class:`ControllerScheduleSettings`  ``simulation.controller``
``studies``        :class:`StudiesSettings`             ``simulation.stepdown``, ``terrain``,
                                                        ``k_vp_scan``, ``max_drop``,
                                                        ``claims``, ``floquet``,
                                                        ``stability_map``, ``sweep``
``comparison``     :class:`ComparisonSettings`          ``compare``
=================  ===================================  ===================================

Library functions take these objects (or their fields), never raw config dicts. Snakemake
rules still pass plain values in ``params:`` (Snakemake detects a changed parameter only for
built-in types, so a dataclass in ``params:`` would never rerun anything); a script rebuilds
its stage's object from them with the class's ``from_config``. Lists become tuples, so that
every object is immutable and hashable.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, fields
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from vprun.studies.sweep import SweepSettings

if TYPE_CHECKING:
    from vprun.experiment.stance_analysis import AnalysisSettings
    from vprun.experiment.trial import PreprocessSettings
    from vprun.io.figshare import FigshareSettings
    from vprun.synthetic.spec import SyntheticSettings
    from vprun.tslip.engine import SolverSettings

# The stages' own settings classes, imported when first asked for: a job that imports this
# module loads only the packages of its own stage (no experiment packages in a simulation job,
# no numba in an experiment job).
_LAZY = {
    "AnalysisSettings": "vprun.experiment.stance_analysis",
    "FigshareSettings": "vprun.io.figshare",
    "PreprocessSettings": "vprun.experiment.trial",
    "SolverSettings": "vprun.tslip.engine",
    "SyntheticSettings": "vprun.synthetic.spec",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "AnalysisSettings",
    "BaseGaitSettings",
    "ClaimsSettings",
    "ComparisonSettings",
    "ControllerScheduleSettings",
    "DataSettings",
    "FallSettings",
    "FloquetSettings",
    "KvpScanSettings",
    "LabSettings",
    "MaxDropSettings",
    "ModelSettings",
    "PreprocessSettings",
    "Settings",
    "SolverSettings",
    "StabilityMapSettings",
    "StatisticsSettings",
    "StepdownSettings",
    "StudiesSettings",
    "SweepSettings",
    "SyntheticSettings",
    "TerrainSettings",
]


def _frozen(value: Any) -> Any:
    """Lists to tuples and dicts to read-only mappings, recursively."""
    if isinstance(value, list | tuple):
        return tuple(_frozen(v) for v in value)
    if isinstance(value, Mapping):
        return MappingProxyType({k: _frozen(v) for k, v in value.items()})
    return value


def _section(cls, section: Mapping[str, Any], where: str):
    """Build the dataclass ``cls`` from the keys of ``section`` that are its fields.

    Keys the class does not know are left to the stages that own them (the config schema
    has already rejected unknown keys); a field missing from ``section`` is an error that
    names the config key.
    """
    if not isinstance(section, Mapping):
        raise TypeError(f"config {where} must be a mapping, got {type(section).__name__}")
    required = [
        f.name for f in fields(cls) if f.default is MISSING and f.default_factory is MISSING
    ]
    missing = [n for n in required if n not in section]
    if missing:
        raise KeyError(f"config {where} lacks {', '.join(f'{where}.{n}' for n in missing)}")
    return cls(**{f.name: _frozen(section[f.name]) for f in fields(cls) if f.name in section})


# --- data -----------------------------------------------------------------------------


@dataclass(frozen=True)
class DataSettings:
    """Where the dataset comes from (config ``data`` and ``synthetic``).

    Attributes
    ----------
    source : str
        ``synthetic``, ``figshare`` or ``local``.
    local_path : str or None
        Dataset folder of a local source.
    figshare : vprun.io.figshare.FigshareSettings
        Where and how to download (``data.figshare``).
    synthetic : SyntheticSettings
        Settings of the synthetic generator.
    """

    source: str
    local_path: str | None
    figshare: FigshareSettings
    synthetic: SyntheticSettings

    def __post_init__(self) -> None:
        if self.source not in ("synthetic", "figshare", "local"):
            raise ValueError(
                f"data.source must be synthetic, figshare or local, got {self.source!r}"
            )
        if self.source == "local" and not self.local_path:
            raise ValueError("data.source is local but data.local_path is not set")

    @classmethod
    def from_config(cls, data: Mapping[str, Any], synthetic: Mapping[str, Any]) -> DataSettings:
        return cls(
            source=str(data["source"]),
            local_path=None if data.get("local_path") is None else str(data["local_path"]),
            figshare=__getattr__("FigshareSettings").from_config(dict(data.get("figshare", {}))),
            synthetic=__getattr__("SyntheticSettings").from_config(dict(synthetic)),
        )


@dataclass(frozen=True)
class LabSettings:
    """The lab that recorded the C3D files (config ``lab``).

    Attributes
    ----------
    profile : str
        Lab profile name under ``config/labs/`` or path of a profile YAML file.
    plates : str or tuple of int
        ``auto``, or the 1-based plate numbers of step -1 and step 0.
    plate_level_tolerance_m : float
        Largest height difference between a plate's corners (m).
    """

    profile: str = "contract"
    plates: str | tuple[int, ...] = "auto"
    plate_level_tolerance_m: float = 0.005

    @classmethod
    def from_config(cls, lab: Mapping[str, Any] | None) -> LabSettings:
        """From the ``lab`` section (absent keys take the defaults)."""
        return _section(cls, lab or {}, "lab")


# --- statistics and comparison --------------------------------------------------------


@dataclass(frozen=True)
class StatisticsSettings:
    """The rm-ANOVA, post hoc tests and Table 1 (config ``analysis.stats_conditions``, ``stats``).

    Attributes
    ----------
    conditions : tuple of str
        Conditions compared, in table order (e.g. V0, V10, C10).
    alpha : float
        Significance level of the tests and the Table 1 superscripts.
    """

    conditions: tuple[str, ...]
    alpha: float

    def __post_init__(self) -> None:
        if len(self.conditions) < 2 or len(set(self.conditions)) != len(self.conditions):
            raise ValueError(
                f"statistics need at least two distinct conditions, got {self.conditions}"
            )
        if not 0.0 < self.alpha < 1.0:
            raise ValueError(f"stats.alpha must lie in (0, 1), got {self.alpha}")

    @classmethod
    def from_config(
        cls, conditions: Any, stats: Mapping[str, Any] | None = None
    ) -> StatisticsSettings:
        """From ``analysis.stats_conditions`` and the ``stats`` section (alpha 0.05 if absent)."""
        alpha = 0.05 if stats is None else float(stats["alpha"])
        return cls(conditions=tuple(str(c) for c in conditions), alpha=alpha)


@dataclass(frozen=True)
class ComparisonSettings:
    """Experiment vs. model (config ``compare``).

    Attributes
    ----------
    dz_m : float
        The simulated drop (m, negative down) compared with the experiment's 10 cm drop.
    """

    dz_m: float

    def __post_init__(self) -> None:
        if not self.dz_m < 0.0:
            raise ValueError(f"compare.dz_m must be a drop (negative, m), got {self.dz_m}")

    @classmethod
    def from_config(cls, compare: Mapping[str, Any]) -> ComparisonSettings:
        return cls(dz_m=float(compare["dz_m"]))


# --- simulation -----------------------------------------------------------------------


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
        model = simulation["model"]
        names = [f.name for f in fields(cls)][:7]
        missing = [n for n in names if n not in model]
        if missing:
            raise KeyError(f"config simulation.model lacks {', '.join(missing)}")
        return cls(
            **{n: float(model[n]) for n in names},
            base_gait=_section(BaseGaitSettings, simulation["base_gait"], "simulation.base_gait"),
            solver=_section(
                __getattr__("SolverSettings"), simulation["solver"], "simulation.solver"
            ),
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


# --- all stages -----------------------------------------------------------------------


@dataclass(frozen=True)
class Settings:
    """Every stage's settings, built once from the validated config."""

    data: DataSettings
    lab: LabSettings
    preprocessing: PreprocessSettings
    analysis: AnalysisSettings
    statistics: StatisticsSettings
    model: ModelSettings
    controller: ControllerScheduleSettings
    studies: StudiesSettings
    comparison: ComparisonSettings

    @classmethod
    def from_config(cls, config: Mapping[str, Any]) -> Settings:
        """Build every stage's settings from a validated config (``vprun.config``)."""
        from vprun.experiment.stance_analysis import AnalysisSettings
        from vprun.experiment.trial import PreprocessSettings

        sim = config["simulation"]
        analysis = config["analysis"]
        return cls(
            data=DataSettings.from_config(config["data"], config["synthetic"]),
            lab=LabSettings.from_config(config.get("lab")),
            preprocessing=PreprocessSettings.from_config(
                dict(config["preprocess"]), dict(analysis)
            ),
            analysis=AnalysisSettings.from_config(dict(analysis)),
            statistics=StatisticsSettings.from_config(
                analysis["stats_conditions"], config["stats"]
            ),
            model=ModelSettings.from_config(sim),
            controller=ControllerScheduleSettings.from_config(sim["controller"]),
            studies=StudiesSettings.from_config(sim),
            comparison=ComparisonSettings.from_config(config["compare"]),
        )
