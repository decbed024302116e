"""Shared figure helpers: a headless backend and reproducible PNG/PDF files."""

from __future__ import annotations

import os
from collections.abc import Iterable

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from vprun.outputs import atomic_path  # noqa: E402

__all__ = ["plt", "save_figure"]

# Metadata that would differ between builds (creation time, library build
# strings) is pinned, so a clean rebuild gives byte-identical figures.
_PNG_META = {"Software": None}
_PDF_META = {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None}


def save_figure(fig, paths: Iterable[str | os.PathLike[str]], *, dpi: int = 150) -> None:
    """Save ``fig`` to each path (format from the suffix), atomically, then close it."""
    plt.rcParams["svg.hashsalt"] = "vprun"
    for path in paths:
        suffix = os.fspath(path).rsplit(".", 1)[-1].lower()
        meta = _PDF_META if suffix == "pdf" else _PNG_META if suffix == "png" else None
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=suffix, dpi=dpi, metadata=meta, bbox_inches="tight")
    plt.close(fig)
