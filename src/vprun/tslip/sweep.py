"""Grid of the general sweep and its chunks (pure Python: imported by the Snakefile at parse time).

The points of a chunk share their values on every axis except the ``chunk_axes`` (default:
only ``dz_m``, so a chunk is a piece of one line of drop heights at fixed VP radius, VP angle,
speed and k_vp), at most ``chunk_size`` of them. A chunk is named by a hash of the grid points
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
from typing import Any

__all__ = ["SWEEP_KEYS", "sweep_points", "chunk_id", "chunk_points"]

SWEEP_KEYS = ("dz_m", "r_vp_m", "theta_vp_deg", "speed_m_per_s", "k_vp")


def sweep_points(sweep: Mapping[str, Any]) -> list[tuple[float, ...]]:
    """All grid points ``(dz, r_vp, theta_vp_deg, speed, k_vp)``, sorted."""
    lists = [sorted(float(v) for v in sweep[k]) for k in SWEEP_KEYS]
    return sorted(itertools.product(*lists))


def chunk_id(points: Sequence[Sequence[float]]) -> str:
    """Identity of a chunk: a hash of the grid points it holds (not of list positions)."""
    blob = json.dumps([[float(f"{v:.12g}") for v in p] for p in points])
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def chunk_points(sweep: Mapping[str, Any]) -> dict[str, list[tuple[float, ...]]]:
    """Split the grid into chunks of at most ``chunk_size`` points keyed by :func:`chunk_id`.

    Points are grouped by their values on the axes that are not in ``sweep["chunk_axes"]``
    (default ``["dz_m"]``); each group, sorted, is cut into pieces of ``chunk_size``. Adding a
    value to a list that is not a chunk axis only creates new chunks: existing chunk ids stay.
    """
    size = int(sweep["chunk_size"])
    axes = list(sweep.get("chunk_axes", ["dz_m"]))
    unknown = sorted(set(axes) - set(SWEEP_KEYS))
    if unknown or not axes:
        raise ValueError(f"chunk_axes must be a non-empty subset of {SWEEP_KEYS}, got {axes}")
    fixed = [i for i, key in enumerate(SWEEP_KEYS) if key not in axes]
    groups: dict[tuple[float, ...], list[tuple[float, ...]]] = {}
    for p in sweep_points(sweep):
        groups.setdefault(tuple(p[i] for i in fixed), []).append(p)
    chunks = {}
    for _, pts in sorted(groups.items()):
        for start in range(0, len(pts), size):
            part = pts[start:start + size]
            chunks[chunk_id(part)] = part
    return chunks
