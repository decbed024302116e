"""Settings, scales and the subject-level truths of the synthetic dataset.

The truths are drawn around the paper's Table 1 (Drama et al. 2020): VP
positions relative to the CoM per condition and step, stance times, speed. All
values are SI (m, s, kg, m/s) and relative to the CoM in a gravity-aligned,
non-rotating sagittal frame (x forward, z up).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from vprun import constants

__all__ = [
    "CONDITIONS",
    "FOOT_GROUND_Z_STEP0",
    "GRF_CONVENTIONS",
    "PLATE2_Z",
    "SCALES",
    "STEPS",
    "SubjectTruth",
    "SyntheticSettings",
    "draw_subjects",
    "trial_list",
]

CONDITIONS: tuple[str, ...] = constants.CONDITIONS
#: What the synthetic plate channels store: the reaction on the subject (real exports) or the load on the plate.
GRF_CONVENTIONS: tuple[str, ...] = ("reaction", "action")
STEPS: tuple[int, ...] = (-1, 0)
#: Subjects and trials per condition of each scale.
SCALES: dict[str, tuple[int, dict[str, int]]] = {
    "paper": (10, {"V0": 15, "V10": 15, "C0": 12, "C10": 8}),
    "small": (3, {"V0": 4, "V10": 4, "C0": 3, "C10": 3}),
}
#: Height of plate 2's surface (m): lowered 100 mm for V10, C10 and, under the block, C0.
PLATE2_Z: dict[str, float] = {
    c: constants.LOWERED_PLATE2_Z_M if c in constants.PLATE2_LOWERED_CONDITIONS else 0.0
    for c in CONDITIONS
}
#: Height of the surface the foot meets at step 0 (m): C0 has the block on the lowered plate.
FOOT_GROUND_Z_STEP0: dict[str, float] = {
    c: constants.LOWERED_PLATE2_Z_M if c in constants.DROP_CONDITIONS else 0.0 for c in CONDITIONS
}

# Means (m) of the subject-level VP around Table 1 (90 % fit window). C0 is not in
# the table: its step -1 is like C10's (the subject does not know which comes),
# its step 0 (level, on the block) like V0's.
_VP_X_MEAN = {
    ("V0", -1): -0.030,
    ("V10", -1): -0.085,
    ("C0", -1): -0.085,
    ("C10", -1): -0.085,
    ("V0", 0): -0.027,
    ("V10", 0): -0.042,
    ("C0", 0): -0.027,
    ("C10", 0): -0.070,
}
_VP_Z_MEAN = {
    ("V0", -1): -0.31,
    ("V10", -1): -0.31,
    ("C0", -1): -0.31,
    ("C10", -1): -0.31,
    ("V0", 0): -0.35,
    ("V10", 0): -0.35,
    ("C0", 0): -0.35,
    ("C10", 0): -0.24,
}
#: Condition-specific spread (m) of VPz across subjects on top of the subject effect.
_VP_Z_COND_SD = {("C10", 0): 0.13}
#: Model stance duration (s) of the vertical force shape, by condition and step.
_STANCE_MEAN = {
    ("V0", -1): 0.175,
    ("V10", -1): 0.175,
    ("C0", -1): 0.175,
    ("C10", -1): 0.175,
    ("V0", 0): 0.180,
    ("V10", 0): 0.170,
    ("C0", 0): 0.180,
    ("C10", 0): 0.140,
}
#: Fraction of stance at which Fx changes sign (sets the braking/propulsion split).
_ZERO_CROSSING = {
    ("V0", -1): 0.43,
    ("V10", -1): 0.43,
    ("C0", -1): 0.43,
    ("C10", -1): 0.43,
    ("V0", 0): 0.47,
    ("V10", 0): 0.48,
    ("C0", 0): 0.47,
    ("C10", 0): 0.50,
}
#: Skew of the vertical force shape sin(pi s) (1 + 2 kappa cos(pi s)); > 0 peaks early.
_SKEW = {
    ("V0", -1): 0.02,
    ("V10", -1): 0.02,
    ("C0", -1): 0.02,
    ("C10", -1): 0.02,
    ("V0", 0): 0.16,
    ("V10", 0): 0.22,
    ("C0", 0): 0.16,
    ("C10", 0): 0.18,
}
#: Extra CoM height (m) above the touch-down surface at step 0 (drops: longer leg at touch-down).
_TD_HEIGHT_EXTRA_STEP0 = {"V0": 0.0, "V10": 0.035, "C0": 0.0, "C10": 0.045}
#: Extra forward speed (m/s) by condition.
_SPEED_EXTRA = {"V0": 0.0, "V10": 0.0, "C0": 0.1, "C10": 0.15}


@dataclass(frozen=True)
class SyntheticSettings:
    """Settings of the generator (config section ``synthetic``).

    Attributes
    ----------
    seed : int
        Seed of every random draw.
    scale : str
        ``paper`` or ``small`` (see :data:`SCALES`).
    plate_noise_n : float
        S.d. of white noise on each force channel (N).
    plate_moment_noise_nm : float
        S.d. of white noise on each moment channel (N·m).
    marker_noise_m : float
        S.d. of marker jitter (m); the jitter has zero Winter-weighted mean, so
        the Winter CoM of the markers stays exactly the simulated CoM.
    r2_90_target : float
        Target R^2 of the 90 % fit window that sets the GRF-direction scatter;
        each subject draws its own value around it (s.d. 0.008, within
        +-0.02); R^2 of docs/data-contract.md §6 of the noise-free lines comes out about
        0.01 lower. 1 = no scatter.
    impact_peak_bw : float
        Peak of the impact transient in the first 8 % of stance (body weights).
    trial_vp_sd_m : float
        S.d. (m) of the trial-to-trial variation of the model VP about the subject's VP.
    grf_convention : {"reaction", "action"}
        What the plate channels store (docs/data-contract.md §5): ``reaction``, the reaction on
        the subject in plate coordinates, as real exports do (the raw Fz of the z-down plate is
        negative in stance, ezc3d's lab-frame Fz positive); ``action``, the load on the plate.
    """

    seed: int = 20200527
    scale: str = "paper"
    plate_noise_n: float = 2.0
    plate_moment_noise_nm: float = 0.2
    marker_noise_m: float = 0.0002
    r2_90_target: float = 0.90
    impact_peak_bw: float = 0.8
    trial_vp_sd_m: float = 0.008
    grf_convention: str = "reaction"

    def __post_init__(self):
        if self.grf_convention not in GRF_CONVENTIONS:
            raise ValueError(
                f"grf_convention must be one of {GRF_CONVENTIONS}, got {self.grf_convention!r}"
            )
        if self.scale not in SCALES:
            raise ValueError(f"scale must be one of {sorted(SCALES)}, got {self.scale!r}")
        for name in (
            "plate_noise_n",
            "plate_moment_noise_nm",
            "marker_noise_m",
            "impact_peak_bw",
            "trial_vp_sd_m",
        ):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")
        if not 0.5 <= self.r2_90_target <= 1.0:
            raise ValueError(f"r2_90_target must be in [0.5, 1], got {self.r2_90_target}")
        if int(self.seed) != self.seed or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")

    @classmethod
    def from_config(cls, section: Mapping[str, Any]) -> SyntheticSettings:
        """Build from the ``synthetic`` config section (unknown keys are an error)."""
        known = set(cls.__dataclass_fields__)
        extra = sorted(set(section) - known)
        if extra:
            raise ValueError(f"unknown synthetic settings: {', '.join(extra)}")
        return cls(**dict(section))


@dataclass(frozen=True)
class SubjectTruth:
    """One synthetic subject: anthropometry and the truths per condition and step.

    Attributes
    ----------
    subject : str
        Id, e.g. ``S01``.
    mass_kg, height_m, leg_length_m : float
        Body mass, height, and the static lateral-malleolus to greater-trochanter
        distance (= thigh + shank length of the marker figure).
    speed_m_per_s : float
        Self-selected speed (before condition offsets).
    vp_x_m, vp_z_m : dict
        Subject-level VP relative to the CoM (m), keyed by (condition, step).
    stance_s : dict
        Model stance duration (s), keyed by (condition, step).
    r2_target : float
        This subject's target R^2 of the noise-free 90 % lines (sets the scatter; 1 = none).
    trunk_lean_rad : float
        Mean trunk angle gamma (rad, forward lean negative).
    """

    subject: str
    mass_kg: float
    height_m: float
    leg_length_m: float
    speed_m_per_s: float
    vp_x_m: dict = field(hash=False)
    vp_z_m: dict = field(hash=False)
    stance_s: dict = field(hash=False)
    r2_target: float = 0.88
    trunk_lean_rad: float = -0.15

    def zero_crossing(self, condition: str, step: int) -> float:
        return _ZERO_CROSSING[(condition, step)]

    def skew(self, condition: str, step: int) -> float:
        return _SKEW[(condition, step)]

    def td_height_m(self, condition: str, step: int) -> float:
        """CoM height above the touch-down surface at touch-down (m)."""
        base = 0.565 * self.height_m
        return base + (_TD_HEIGHT_EXTRA_STEP0[condition] if step == 0 else 0.0)

    def speed(self, condition: str) -> float:
        return self.speed_m_per_s + _SPEED_EXTRA[condition]


def draw_subjects(settings: SyntheticSettings) -> list[SubjectTruth]:
    """Draw the subjects of ``settings.scale`` deterministically from ``settings.seed``."""
    n_subjects, _ = SCALES[settings.scale]
    subjects = []
    for k in range(n_subjects):
        rng = np.random.default_rng(np.random.SeedSequence([settings.seed, 1, k]))
        height = float(np.clip(rng.normal(1.799, 0.07), 1.62, 1.98))
        bmi = float(np.clip(rng.normal(22.8, 1.5), 19.5, 26.5))
        mass = bmi * height**2
        leg = 0.491 * height  # Winter: thigh 0.245 H + shank 0.246 H
        speed = float(np.clip(rng.normal(4.9, 0.45), 4.0, 5.8))
        u_x, u_z = rng.normal(0.0, 0.025), rng.normal(0.0, 0.045)
        vp_x, vp_z, stance = {}, {}, {}
        u_t = rng.normal(0.0, 0.010)
        for cond in CONDITIONS:
            for step in STEPS:
                key = (cond, step)
                vp_x[key] = float(_VP_X_MEAN[key] + u_x + rng.normal(0.0, 0.015))
                vz = _VP_Z_MEAN[key] + u_z + rng.normal(0.0, _VP_Z_COND_SD.get(key, 0.02))
                vp_z[key] = float(np.clip(vz, -0.55, -0.08))
                stance[key] = float(
                    np.clip(_STANCE_MEAN[key] + u_t + rng.normal(0.0, 0.006), 0.12, 0.22)
                )
        r2 = (
            1.0
            if settings.r2_90_target >= 1.0
            else float(
                np.clip(
                    rng.normal(settings.r2_90_target, 0.008),
                    settings.r2_90_target - 0.02,
                    min(settings.r2_90_target + 0.02, 1.0),
                )
            )
        )
        lean = float(rng.normal(np.deg2rad(-9.0), np.deg2rad(2.0)))
        subjects.append(
            SubjectTruth(
                subject=f"S{k + 1:02d}",
                mass_kg=round(mass, 1),
                height_m=round(height, 3),
                leg_length_m=round(leg, 4),
                speed_m_per_s=speed,
                vp_x_m=vp_x,
                vp_z_m=vp_z,
                stance_s=stance,
                r2_target=r2,
                trunk_lean_rad=lean,
            )
        )
    return subjects


def trial_list(settings: SyntheticSettings) -> list[tuple[str, str, int, str]]:
    """``(subject, condition, trial, file)`` of every trial, file relative to the dataset folder."""
    n_subjects, counts = SCALES[settings.scale]
    rows = []
    for k in range(n_subjects):
        sid = f"S{k + 1:02d}"
        for cond in CONDITIONS:
            for trial in range(1, counts[cond] + 1):
                rows.append((sid, cond, trial, f"{sid}/{sid}_{cond}_{trial:02d}.c3d"))
    return rows
