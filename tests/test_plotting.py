"""save_figure: one tight bounding box for all files, the PNG that bbox_inches="tight" gives."""

import re

import numpy as np
import pytest

from vprun.plotting import plt, save_figure


def _figure():
    """Two panels with math text, a suptitle and a legend outside the axes, laid out tightly."""
    fig, axes = plt.subplots(1, 2, figsize=(6.0, 3.0))
    t = np.linspace(0.0, 1.0, 50)
    for k, ax in enumerate(axes):
        ax.plot(t, np.sin(2 * np.pi * (k + 1) * t), label=f"$x_{k}$")
        ax.set_xlabel("stance [%]")
        ax.set_ylabel(r"$\dot{z}$ [m/s]")
        ax.set_title(f"a$_{k}$) panel")
    axes[1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("a title wider than the panels below it, to widen the tight box", fontsize=10)
    fig.tight_layout()
    return fig


def _media_box(path):
    box = re.search(rb"/MediaBox \[ *([0-9. ]+?) *\]", path.read_bytes()).group(1)
    return [float(v) for v in box.split()]


def test_png_is_the_one_savefig_tight_gives(tmp_path):
    save_figure(_figure(), [tmp_path / "ours.png", tmp_path / "ours.pdf"])
    ref = _figure()
    ref.savefig(tmp_path / "ref.png", dpi=150, bbox_inches="tight", metadata={"Software": None})
    plt.close(ref)
    assert (tmp_path / "ours.png").read_bytes() == (tmp_path / "ref.png").read_bytes()


def test_pdf_page_within_a_point_of_savefig_tight(tmp_path):
    save_figure(_figure(), [tmp_path / "ours.pdf"])
    ref = _figure()
    ref.savefig(tmp_path / "ref.pdf", bbox_inches="tight", metadata={"CreationDate": None})
    plt.close(ref)
    ours, theirs = _media_box(tmp_path / "ours.pdf"), _media_box(tmp_path / "ref.pdf")
    assert ours == pytest.approx(theirs, abs=1.0)  # points (1/72 in)


def test_saving_twice_gives_the_same_bytes(tmp_path):
    for name in ("a", "b"):
        save_figure(_figure(), [tmp_path / f"{name}.png", tmp_path / f"{name}.pdf"])
    for ext in ("png", "pdf"):
        assert (tmp_path / f"a.{ext}").read_bytes() == (tmp_path / f"b.{ext}").read_bytes()


def test_every_figure_is_closed(tmp_path):
    before = len(plt.get_fignums())
    save_figure(_figure(), [tmp_path / "c.png"])
    assert len(plt.get_fignums()) == before
