"""Grid of the general sweep and its chunks (pure Python: imported by the Snakefile at parse time).

Axes (:data:`SWEEP_KEYS`): drop height, VP radius, VP-angle offset, speed, and the controller:
``k_vp`` (0 holds the VP angle fixed), ``trunk_measure``, ``speed_reference``, ``k_xdot_at_10cm``
and ``k_xdot0_ratio_at_10cm`` (the -40 cm gains follow the appendix's schedule,
:data:`vprun.tslip.configure.LEG_GAIN_SCHEDULE`); an absent controller axis takes
:data:`CONTROLLER_AXIS_DEFAULTS` (the appendix's gains). ``theta_vp_offset_deg`` is an offset of
the VP angle applied from step 0 on the -180 deg base gait (a VP angle other than -180 deg has no
periodic base gait: the hip would do net work every step), so every value of every axis has a
base gait to perturb. The simulation of the chunks is in :mod:`vprun.studies.sweep_run`.

The points of a chunk share their values on every axis except the ``chunk_axes`` (default:
only ``dz_m``, so a chunk is a piece of one line of drop heights at fixed values of the other
axes), at most ``chunk_size`` of them. A chunk is named by a hash of the grid points
it holds -- not by list positions -- so adding a value to an axis that is not a chunk axis adds
new chunks and leaves the existing ones (and their files) untouched; adding a value to a chunk
axis changes the chunks it extends. More chunk axes make bigger chunks possible (fewer jobs, as
a cluster wants) at the price of reruns when those lists grow.
"""

from __future__ import annotations

import hashlib
import itertools
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Any

__all__ = [
    "SWEEP_KEYS",
    "STRING_KEYS",
    "CONTROLLER_AXIS_DEFAULTS",
    "SweepSettings",
    "sweep_points",
    "chunk_id",
    "chunk_points",
]

SWEEP_KEYS = (
    "dz_m",
    "r_vp_m",
    "theta_vp_offset_deg",
    "speed_m_per_s",
    "k_vp",
    "trunk_measure",
    "speed_reference",
    "k_xdot_at_10cm",
    "k_xdot0_ratio_at_10cm",
)
STRING_KEYS = ("trunk_measure", "speed_reference")
CONTROLLER_AXIS_DEFAULTS = {
    "trunk_measure": ["apex_angle_change"],
    "speed_reference": ["fixed"],
    "k_xdot_at_10cm": [0.25],
    "k_xdot0_ratio_at_10cm": [0.5],
    "theta_vp_offset_deg": [0.0],
}


@dataclass(frozen=True)
class SweepSettings:
    """The general sweep (config ``simulation.sweep``): one value list per axis.

    Attributes
    ----------
    dz_m, r_vp_m : tuple of float
        Drop heights and VP radii (m).
    speed_m_per_s : tuple of float
        Base-gait speeds (m s-1).
    k_vp : tuple of float
        VP gains (1).
    theta_vp_offset_deg, trunk_measure, speed_reference, k_xdot_at_10cm, k_xdot0_ratio_at_10cm
        The other axes; absent from the config they take :data:`CONTROLLER_AXIS_DEFAULTS`.
    chunk_size : int
        Grid points per job.
    chunk_axes : tuple of str
        Axes a chunk may span (its points share every other axis).

    Defined here rather than in :mod:`vprun.settings` (which re-exports it) so that the
    Snakefile can cut the grid into chunks at parse time without importing the model.
    """

    dz_m: tuple[float, ...]
    r_vp_m: tuple[float, ...]
    speed_m_per_s: tuple[float, ...]
    k_vp: tuple[float, ...]
    chunk_size: int
    theta_vp_offset_deg: tuple[float, ...] = tuple(CONTROLLER_AXIS_DEFAULTS["theta_vp_offset_deg"])
    trunk_measure: tuple[str, ...] = tuple(CONTROLLER_AXIS_DEFAULTS["trunk_measure"])
    speed_reference: tuple[str, ...] = tuple(CONTROLLER_AXIS_DEFAULTS["speed_reference"])
    k_xdot_at_10cm: tuple[float, ...] = tuple(CONTROLLER_AXIS_DEFAULTS["k_xdot_at_10cm"])
    k_xdot0_ratio_at_10cm: tuple[float, ...] = tuple(
        CONTROLLER_AXIS_DEFAULTS["k_xdot0_ratio_at_10cm"]
    )
    chunk_axes: tuple[str, ...] = ("dz_m",)

    def __post_init__(self) -> None:
        unknown = sorted(set(self.chunk_axes) - set(SWEEP_KEYS))
        if unknown or not self.chunk_axes:
            raise ValueError(
                f"chunk_axes must be a non-empty subset of {SWEEP_KEYS}, got {list(self.chunk_axes)}"
            )
        if int(self.chunk_size) < 1:
            raise ValueError(f"simulation.sweep.chunk_size must be >= 1, got {self.chunk_size}")

    @classmethod
    def from_config(cls, sweep: Mapping[str, Any]) -> SweepSettings:
        """From ``simulation.sweep``; lists become tuples, absent axes take their defaults."""
        names = [f.name for f in fields(cls)]
        missing = [
            n for n in ("dz_m", "r_vp_m", "speed_m_per_s", "k_vp", "chunk_size") if n not in sweep
        ]
        if missing:
            raise KeyError(
                f"config simulation.sweep lacks {', '.join(f'simulation.sweep.{n}' for n in missing)}"
            )
        return cls(
            **{
                n: tuple(sweep[n]) if isinstance(sweep[n], list | tuple) else sweep[n]
                for n in names
                if n in sweep
            }
        )


def _axis(sweep: SweepSettings, key: str) -> list:
    values = getattr(sweep, key)
    return (
        sorted(str(v) for v in values) if key in STRING_KEYS else sorted(float(v) for v in values)
    )


def sweep_points(sweep: SweepSettings) -> list[tuple]:
    """All grid points (values in the order of :data:`SWEEP_KEYS`), sorted."""
    return sorted(itertools.product(*(_axis(sweep, k) for k in SWEEP_KEYS)))


def _canonical(v):
    return v if isinstance(v, str) else float(f"{float(v):.12g}")


def chunk_id(points: Sequence[Sequence]) -> str:
    """Identity of a chunk: a hash of the grid points it holds (not of list positions)."""
    blob = json.dumps([[_canonical(v) for v in p] for p in points])
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def chunk_points(sweep: SweepSettings) -> dict[str, list[tuple]]:
    """Split the grid into chunks of at most ``chunk_size`` points keyed by :func:`chunk_id`.

    Points are grouped by their values on the axes that are not in ``sweep.chunk_axes``
    (default ``dz_m``); each group, sorted, is cut into pieces of ``chunk_size``. Adding a
    value to a list that is not a chunk axis only creates new chunks: existing chunk ids stay.
    """
    size = int(sweep.chunk_size)
    axes = list(sweep.chunk_axes)
    fixed = [i for i, key in enumerate(SWEEP_KEYS) if key not in axes]
    groups: dict[tuple, list[tuple]] = {}
    for p in sweep_points(sweep):
        groups.setdefault(tuple(p[i] for i in fixed), []).append(p)
    chunks = {}
    for _, pts in sorted(groups.items()):
        for start in range(0, len(pts), size):
            part = pts[start : start + size]
            chunks[chunk_id(part)] = part
    return chunks
