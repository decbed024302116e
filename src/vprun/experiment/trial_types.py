"""The settings of preprocessing a trial and what it gives: per-step stance series
(:class:`StepSeries`) and the trial's (:class:`TrialSeries`); importable from
:mod:`vprun.experiment.trial` too."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vprun.experiment.plausibility import (
    GRF_SIGN_MODES,
    PlausibilitySettings,
)

__all__ = ["PreprocessSettings", "StepSeries", "TrialSeries"]


@dataclass(frozen=True)
class PreprocessSettings:
    """Preprocessing parameters (config section ``preprocess`` plus ``analysis.n_normalised``).

    Attributes
    ----------
    filter_order : int
        Butterworth order of one pass (zero-lag filter has twice the order).
    marker_cutoff_hz, force_cutoff_hz : float
        Low-pass cut-offs (Hz).
    stance_threshold_n : float
        Vertical GRF threshold of stance (N).
    max_gap_frames : int
        Longest marker gap that is filled (point frames).
    min_contact_s : float
        Shortest run above threshold that counts as a contact (s).
    saturation_run_samples : int
        Identical consecutive extreme samples that count as saturation.
    n_normalised : int
        Samples of the stance-normalised series (0..100 % of stance).
    grf_sign : {"auto", "reaction", "action"}
        How the sign of each plate's force is decided (docs/data-contract.md §5): from the data
        (``auto``), or forced: ``reaction`` = the file stores the reaction on the subject (real
        exports), ``action`` = the load on the plate.
    plausibility : PlausibilitySettings
        Thresholds of the plausibility checks (``preprocess.plausibility``).
    """

    filter_order: int = 4
    marker_cutoff_hz: float = 12.0
    force_cutoff_hz: float = 300.0
    stance_threshold_n: float = 20.0
    max_gap_frames: int = 10
    min_contact_s: float = 0.03
    saturation_run_samples: int = 5
    n_normalised: int = 101
    grf_sign: str = "auto"
    plausibility: PlausibilitySettings = field(default_factory=PlausibilitySettings)

    def __post_init__(self):
        if self.grf_sign not in GRF_SIGN_MODES:
            raise ValueError(f"grf_sign must be one of {GRF_SIGN_MODES}, got {self.grf_sign!r}")
        if self.filter_order < 1 or self.n_normalised < 3 or self.max_gap_frames < 0:
            raise ValueError(
                "filter_order >= 1, n_normalised >= 3 and max_gap_frames >= 0 are required"
            )
        if self.marker_cutoff_hz <= 0 or self.force_cutoff_hz <= 0 or self.stance_threshold_n <= 0:
            raise ValueError("cut-offs and the stance threshold must be positive")

    @classmethod
    def from_config(cls, preprocess: dict, analysis: dict) -> PreprocessSettings:
        keys = {f for f in cls.__dataclass_fields__ if f not in ("n_normalised", "plausibility")}
        return cls(
            **{k: v for k, v in preprocess.items() if k in keys},
            plausibility=PlausibilitySettings.from_config(preprocess.get("plausibility")),
            n_normalised=int(analysis.get("n_normalised", 101)),
        )


@dataclass(frozen=True)
class StepSeries:
    """One plate contact.

    Attributes
    ----------
    step : int
        -1 (plate 1) or 0 (plate 2).
    time_s : ndarray (n,)
        Analog sample times of the stance (s), touch-down first, take-off last.
    grf_x_n, grf_z_n : ndarray (n,)
        Filtered GRF on the subject (N).
    grf_unfiltered_x_n, grf_unfiltered_z_n : ndarray (n,)
        Unfiltered GRF on the subject (N), for the impulses.
    cop_rel_x_m, cop_rel_z_m : ndarray (n,)
        CoP minus CoM (m), gravity-aligned, CoM-centred frame.
    com_vx_m_per_s, com_vz_m_per_s : ndarray (n,)
        CoM velocity (m/s).
    plate_surface_z_m : float
        Plate surface height (m).
    stance_leg : str
        "R" or "L": side whose foot is on the plate.
    stance_leg_length_m : float
        Mean LMAL-GTR distance of the stance leg during stance (m).
    normalised : dict[str, ndarray (n_normalised,)]
        Stance-normalised series: com_height_m (above the plate surface),
        com_vx_m_per_s, com_vz_m_per_s, trunk_angle_rad, grf_x_bw, grf_z_bw,
        kinetic_energy_j, potential_energy_j (m g height above the plate).
    """

    step: int
    time_s: np.ndarray
    grf_x_n: np.ndarray
    grf_z_n: np.ndarray
    grf_unfiltered_x_n: np.ndarray
    grf_unfiltered_z_n: np.ndarray
    cop_rel_x_m: np.ndarray
    cop_rel_z_m: np.ndarray
    com_vx_m_per_s: np.ndarray
    com_vz_m_per_s: np.ndarray
    plate_surface_z_m: float
    stance_leg: str
    stance_leg_length_m: float
    normalised: dict

    @property
    def touchdown_s(self) -> float:
        return float(self.time_s[0])

    @property
    def takeoff_s(self) -> float:
        return float(self.time_s[-1])


@dataclass(frozen=True)
class TrialSeries:
    """Both contacts of one trial plus bookkeeping.

    Attributes
    ----------
    steps : (StepSeries, StepSeries)
        Step -1 (plate 1) and step 0 (plate 2).
    n_gap_samples_filled, longest_gap_frames : int
        Marker gap filling.
    grf_sign : (int, int)
        Factor applied to each plate's lab-frame force as the file gives it (ezc3d ``force``):
        +1 the file stores the reaction on the subject, -1 the load on the plate.
    mirrored : bool
        The runner went in -X; the trial was turned 180 degrees about the vertical axis into
        the contract frame.
    marker_cutoff_hz, force_cutoff_hz : float
        Cut-offs applied (lowered below Nyquist when the configured ones were not).
    c7_height_ratio : float
        Median C7 height above the feet / subject height (NaN when no height was given).
    notes : tuple of str
        Corrections made to this trial (lowered cut-offs, mirroring).
    """

    steps: tuple[StepSeries, StepSeries]
    n_gap_samples_filled: int
    longest_gap_frames: int
    grf_sign: tuple[int, int] = (1, 1)
    mirrored: bool = False
    marker_cutoff_hz: float = float("nan")
    force_cutoff_hz: float = float("nan")
    c7_height_ratio: float = float("nan")
    notes: tuple[str, ...] = ()
