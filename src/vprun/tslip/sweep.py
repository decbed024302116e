"""Grid of the general sweep and its chunks (pure Python: imported by the Snakefile at parse time).

A chunk holds the drop heights of one (VP radius, VP angle, speed, k_vp) line, at most
``chunk_size`` of them, and is named by a hash of the grid points it holds -- not by list
positions -- so adding a value to ``r_vp_m``, ``theta_vp_deg``, ``speed_m_per_s`` or ``k_vp`` adds
new chunks and leaves the existing ones (and their files) untouched; adding a drop height
changes the lines it extends.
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
    """Split the grid into chunks of ``chunk_size`` points keyed by :func:`chunk_id`.

    Each chunk is (a piece of) one line of drop heights at fixed ``(r_vp, theta_vp, speed,
    k_vp)``, so all its points share one base gait; adding a value to any list but ``dz_m``
    only creates new chunks, existing chunk ids stay the same.
    """
    size = int(sweep["chunk_size"])
    groups: dict[tuple[float, ...], list[tuple[float, ...]]] = {}
    for p in sweep_points(sweep):
        groups.setdefault((p[1], p[2], p[3]), []).append(p)
    chunks = {}
    for _, pts in sorted(groups.items()):
        # chunk per (r_vp, theta_vp, speed, k_vp) line of drops, then by size
        lines: dict[float, list] = {}
        for p in pts:
            lines.setdefault(p[4], []).append(p)
        for _, line in sorted(lines.items()):
            for start in range(0, len(line), size):
                part = line[start:start + size]
                chunks[chunk_id(part)] = part
    return chunks


