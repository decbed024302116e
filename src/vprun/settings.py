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

The classes live with their stages and are all importable from here: the model's in
:mod:`vprun.tslip.settings`, the studies' in :mod:`vprun.studies.settings`, the experiment's,
the synthetic generator's and the downloader's in their modules (imported on first use, so that
a job loads only its own stage's packages); data, lab, statistics and comparison here.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from vprun._sections import section_of as _section
from vprun.studies.settings import (
    ClaimsSettings,
    FloquetSettings,
    KvpScanSettings,
    MaxDropSettings,
    StabilityMapSettings,
    StepdownSettings,
    StudiesSettings,
    SweepSettings,
    TerrainSettings,
)
from vprun.tslip.settings import (
    BaseGaitSettings,
    ControllerScheduleSettings,
    FallSettings,
    ModelSettings,
)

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
