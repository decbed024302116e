"""Shared figure helpers: a headless backend, one colour-blind-safe palette, the synthetic-data mark,
and reproducible PNG/PDF files.

The palette is Okabe & Ito's (2008) eight colours, which stay distinct under the common colour-vision
deficiencies. Every figure of vprun takes its colours from here, by role:

* experimental conditions (:data:`CONDITION_COLOURS`): V0 blue, V10 vermillion, C10 reddish purple, C0 grey;
* simulated steps (:data:`STEP_COLOURS`): step -1 bluish green, step 0 black, step 1 orange, later grey
  (distinct from every condition colour, so experiment and model never share a colour);
* drop heights (:func:`drop_colour`) and other series (:data:`SERIES`) in a fixed order.
"""

from __future__ import annotations

import os
from collections.abc import Iterable

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.layout_engine import PlaceHolderLayoutEngine  # noqa: E402
from matplotlib.transforms import Bbox  # noqa: E402

from vprun.outputs import atomic_path  # noqa: E402

__all__ = [
    "plt",
    "save_figure",
    "tight_bbox",
    "PALETTE",
    "CONDITION_COLOURS",
    "STEP_COLOURS",
    "SERIES",
    "GREY",
    "drop_colour",
    "step_style",
    "mark_synthetic",
    "experiment_label",
    "apply_style",
]

PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky_blue": "#56B4E9",
    "bluish_green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish_purple": "#CC79A7",
}
GREY = "#8c8c8c"
CONDITION_COLOURS = {
    "V0": PALETTE["blue"],
    "V10": PALETTE["vermillion"],
    "C10": PALETTE["reddish_purple"],
    "C0": GREY,
}
STEP_COLOURS = {-1: PALETTE["bluish_green"], 0: PALETTE["black"], 1: PALETTE["orange"]}
SERIES = [
    PALETTE[k]
    for k in (
        "blue",
        "orange",
        "bluish_green",
        "vermillion",
        "reddish_purple",
        "sky_blue",
        "black",
        "yellow",
    )
]
_DROP_ORDER = (-0.10, -0.20, -0.30, -0.40)


def drop_colour(dz_m: float) -> str:
    """Colour of a drop height (m): -10, -20, -30, -40 cm in the series order, others after them."""
    for k, d in enumerate(_DROP_ORDER):
        if abs(float(dz_m) - d) < 1e-9:
            return SERIES[k]
    return SERIES[(4 + int(round(abs(float(dz_m)) * 100))) % len(SERIES)]


def step_style(step: int) -> tuple[str, str, float]:
    """(colour, line style, line width) of a simulated step: -1, 0, 1 bold, later steps thin grey."""
    s = int(step)
    if s in STEP_COLOURS:
        return STEP_COLOURS[s], "--" if s == 1 else "-", 1.6
    return GREY, "-", 0.7


def apply_style() -> None:
    """Font sizes and line widths that stay readable at report width (about 1000 px)."""
    plt.rcParams.update(
        {
            "font.size": 9,
            "axes.titlesize": 9,
            "axes.labelsize": 9,
            "xtick.labelsize": 8,
            "ytick.labelsize": 8,
            "legend.fontsize": 8,
            "legend.framealpha": 0.85,
            "axes.grid": False,
            "figure.dpi": 100,
            "axes.prop_cycle": matplotlib.cycler(color=SERIES),
        }
    )


apply_style()


def experiment_label(data_source: str | None) -> str:
    """'synthetic experiment' when the experiment data are synthetic, else 'experiment'."""
    return "synthetic experiment" if data_source == "synthetic" else "experiment"


def mark_synthetic(fig, data_source: str | None) -> None:
    """A visible "synthetic data" mark in the bottom-right corner when the data source is synthetic."""
    if data_source != "synthetic":
        return
    fig.text(
        0.995,
        0.003,
        "synthetic data",
        ha="right",
        va="bottom",
        fontsize=9,
        color=PALETTE["vermillion"],
        fontweight="bold",
        bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": PALETTE["vermillion"]},
        zorder=100,
    )


# Metadata that would differ between builds (creation time, library build
# strings) is pinned, so a clean rebuild gives byte-identical figures.
_PNG_META = {"Software": None}
_PDF_META = {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None}


def tight_bbox(fig, *, dpi: int = 150) -> Bbox:
    """The figure's tight bounding box (inches) with ``savefig.pad_inches``, measured at ``dpi``.

    What ``savefig(bbox_inches="tight")`` crops to, measured once on an Agg renderer at ``dpi``
    (the PNG's): "tight" would lay the figure out and measure it again for every file saved.
    """
    old_dpi = fig.dpi
    fig.dpi = dpi
    try:
        fig.draw_without_rendering()
        bbox = fig.get_tightbbox(fig.canvas.get_renderer())
    finally:
        fig.dpi = old_dpi
    return bbox.padded(matplotlib.rcParams["savefig.pad_inches"])


def save_figure(fig, paths: Iterable[str | os.PathLike[str]], *, dpi: int = 150) -> None:
    """Save ``fig`` to each path (format from the suffix), atomically, then close it.

    Every file is cropped to the same tight bounding box (:func:`tight_bbox`, measured once). The
    PNG is the one ``bbox_inches="tight"`` gives; a PDF's page may differ from it by under a point
    (text extents measured by Agg instead of the PDF backend). A figure laid out by
    ``fig.tight_layout()`` keeps no layout engine for ``savefig`` to run again.
    """
    plt.rcParams["svg.hashsalt"] = "vprun"
    if isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine):
        # left behind by fig.tight_layout(): it lays nothing out, but makes savefig draw once more
        fig.set_layout_engine(None)
    bbox = tight_bbox(fig, dpi=dpi)
    for path in paths:
        suffix = os.fspath(path).rsplit(".", 1)[-1].lower()
        meta = _PDF_META if suffix == "pdf" else _PNG_META if suffix == "png" else None
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=suffix, dpi=dpi, metadata=meta, bbox_inches=bbox)
    plt.close(fig)
