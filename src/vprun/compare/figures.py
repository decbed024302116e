"""Experiment vs. model figures (paper figures 9-11, A5, A6 and A7) from the curves dataset.

Experiment on the left (step 0 of V0, V10, C10: mean across subjects, shaded ± s.e. or ± s.d.),
model on the right (steps -1, 0, 1 of the chosen drop). Level running (V0, step -1) in the upper
panel of each pair, the perturbed step (V10 and C10, steps 0 and 1) in the lower one. Colours from
:mod:`vprun.plotting`: conditions blue / vermillion / reddish purple, model steps -1 bluish green,
0 black, 1 orange dashed, so that no experiment curve shares a colour with a model curve. On synthetic
data the experiment panels say "synthetic experiment" and the figure carries a "synthetic data" mark.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from vprun.constants import DROP_CONDITIONS, VP_CONDITIONS
from vprun.plotting import CONDITION_COLOURS, experiment_label, mark_synthetic, plt, step_style

__all__ = ["FIGURES", "make_figure", "EXP_COLOURS", "MODEL_STYLES"]

EXP_COLOURS = {c: CONDITION_COLOURS[c] for c in VP_CONDITIONS}
#: step -> (colour, line style): as the simulation figures (bluish green -1, black 0, orange dashed 1)
MODEL_STYLES = {s: step_style(s)[:2] for s in (-1, 0, 1)}
_PERTURBED_CONDITIONS = tuple(c for c in VP_CONDITIONS if c in DROP_CONDITIONS)
_LEVEL_CONDITIONS = tuple(c for c in VP_CONDITIONS if c not in DROP_CONDITIONS)
_LEVEL_STEPS, _PERTURBED_STEPS = (-1,), (0, 1)

_LABELS = {
    "com_height_m": "CoM height [m]",
    "com_vx_m_per_s": "horizontal CoM velocity [m/s]",
    "trunk_angle_deg": "trunk angle [deg]",
    "kinetic_energy_j_per_kg": "CoM kinetic energy [J/kg]",
    "potential_energy_j_per_kg": "CoM potential energy [J/kg]",
    "grf_x_bw": "horizontal GRF [BW]",
    "grf_z_bw": "vertical GRF [BW]",
}


def _present(values, wanted: Sequence) -> list:
    have = {v.item() if hasattr(v, "item") else v for v in values}
    return [w for w in wanted if w in have]


def _exp_panel(ax, curves: xr.Dataset, var: str, conditions: Sequence[str], spread: str | None):
    x = curves["phase"].values
    for c in _present(curves["condition"].values, conditions):
        mean = curves[f"exp_{var}_mean"].sel(condition=c).values
        if not np.isfinite(mean).any():
            continue
        n = int(curves["exp_n_subjects"].sel(condition=c))
        col = EXP_COLOURS.get(c, "k")
        ax.plot(x, mean, color=col, lw=1.6, label=f"{c} (n = {n})")
        if spread is not None:
            band = curves[f"exp_{var}_{spread}"].sel(condition=c).values
            ax.fill_between(x, mean - band, mean + band, color=col, alpha=0.25, lw=0)


def _model_panel(ax, curves: xr.Dataset, var: str, steps: Sequence[int], *, prefix: str = "model "):
    x = curves["model_phase"].values
    for s in _present(curves["step"].values, steps):
        y = curves[f"model_{var}"].sel(step=s).values
        if not np.isfinite(y).any():
            continue
        col, ls = MODEL_STYLES.get(int(s), ("k", ":"))
        ax.plot(x, y, color=col, ls=ls, lw=1.4, label=f"{prefix}step {int(s)}")


def _finish(ax, label: str, title: str, *, xlabel: bool):
    ax.set_title(title, fontsize=9, loc="left")
    ax.set_ylabel(label, fontsize=8)
    if xlabel:
        ax.set_xlabel("stance [%]")
    ax.set_xlim(0.0, 100.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def _dz_cm(curves: xr.Dataset) -> float:
    return 100.0 * float(curves.attrs.get("model_dz_m", np.nan))


def _side_by_side(
    curves: xr.Dataset,
    variables: Sequence[str],
    tags: Sequence[str],
    *,
    spread: str | None,
    height_per_row: float = 2.1,
    exp: str = "experiment",
    title: str,
):
    """Rows: (level, perturbed) per variable; columns: experiment, model; shared y per variable.

    ``title`` is the figure's suptitle; the layout is made once, with it.
    """
    n_rows = 2 * len(variables)
    fig, axes = plt.subplots(
        n_rows, 2, figsize=(9.0, height_per_row * n_rows), squeeze=False, sharex=True
    )
    dz = _dz_cm(curves)
    spread_txt = {"se": "mean ± s.e.", "sd": "mean ± s.d.", None: "mean"}[spread]
    for k, (var, tag) in enumerate(zip(variables, tags, strict=True)):
        rows = (2 * k, 2 * k + 1)
        groups = (
            (_LEVEL_CONDITIONS, _LEVEL_STEPS, "level"),
            (_PERTURBED_CONDITIONS, _PERTURBED_STEPS, "perturbed step"),
        )
        for j, (row, (conds, steps, what)) in enumerate(zip(rows, groups, strict=True)):
            ax_e, ax_m = axes[row]
            _exp_panel(ax_e, curves, var, conds, spread)
            _model_panel(ax_m, curves, var, steps)
            n = 2 * j + 1
            _finish(
                ax_e,
                _LABELS[var],
                f"{tag}$_{n}$) {exp}, step 0, {what} ({spread_txt})",
                xlabel=row == n_rows - 1,
            )
            _finish(
                ax_m,
                _LABELS[var],
                f"{tag}$_{n + 1}$) model, dz = {dz:+.0f} cm, {what}",
                xlabel=row == n_rows - 1,
            )
        # one y range per variable, experiment and model alike
        group = [a for r in rows for a in axes[r]]
        lo = min(a.get_ylim()[0] for a in group)
        hi = max(a.get_ylim()[1] for a in group)
        for a in group:
            a.set_ylim(lo, hi)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def com_states(curves: xr.Dataset, *, spread: str = "se", exp: str = "experiment"):
    """CoM height (a), horizontal CoM velocity (b), trunk angle (c) (paper figure 9 / A5)."""
    return _side_by_side(
        curves,
        ["com_height_m", "com_vx_m_per_s", "trunk_angle_deg"],
        ["a", "b", "c"],
        spread=spread,
        exp=exp,
        title=f"Paper figure {'9' if spread == 'se' else 'A5'}: CoM height (a), horizontal CoM "
        f"velocity (b) and trunk angle (c), {exp} vs. model",
    )


def kinetic_energy(curves: xr.Dataset, *, spread: str = "se", exp: str = "experiment"):
    """CoM kinetic energy per body mass (paper figure 10)."""
    return _side_by_side(
        curves,
        ["kinetic_energy_j_per_kg"],
        ["a"],
        spread=spread,
        height_per_row=2.8,
        exp=exp,
        title=f"Paper figure 10: CoM kinetic energy, {exp} vs. model",
    )


def potential_energy(curves: xr.Dataset, *, spread: str = "se", exp: str = "experiment"):
    """CoM potential energy per body mass (paper figure 11)."""
    return _side_by_side(
        curves,
        ["potential_energy_j_per_kg"],
        ["a"],
        spread=spread,
        height_per_row=2.8,
        exp=exp,
        title=f"Paper figure 11: CoM potential energy, {exp} vs. model",
    )


def energy_sd(curves: xr.Dataset, *, exp: str = "experiment"):
    """Kinetic (row 0) and potential (row 1) energy, all conditions / steps, ± s.d. (figure A6)."""
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4), squeeze=False, sharex=True)
    dz = _dz_cm(curves)
    conds = _LEVEL_CONDITIONS + _PERTURBED_CONDITIONS
    steps = _LEVEL_STEPS + _PERTURBED_STEPS
    for i, var in enumerate(("kinetic_energy_j_per_kg", "potential_energy_j_per_kg")):
        ax_e, ax_m = axes[i]
        _exp_panel(ax_e, curves, var, conds, "sd")
        _model_panel(ax_m, curves, var, steps)
        _finish(ax_e, _LABELS[var], f"a$_{i}$) {exp}, step 0 (mean ± s.d.)", xlabel=i == 1)
        _finish(ax_m, _LABELS[var], f"b$_{i}$) model, dz = {dz:+.0f} cm", xlabel=i == 1)
        lo = min(a.get_ylim()[0] for a in axes[i])
        hi = max(a.get_ylim()[1] for a in axes[i])
        for a in axes[i]:
            a.set_ylim(lo, hi)
    fig.suptitle(
        f"Paper figure A6: CoM kinetic and potential energy, {exp} (± s.d.) vs. model", fontsize=10
    )
    fig.tight_layout()
    return fig


def grf(curves: xr.Dataset, *, exp: str = "experiment"):
    """Vertical (a) and horizontal (b) GRF, experiment means and model on top (figure A7).

    Row 0 level running (V0, step -1), row 1 the perturbed step (V10, C10, steps 0 and 1).
    """
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4), squeeze=False, sharex=True)
    dz = _dz_cm(curves)
    groups = (
        (_LEVEL_CONDITIONS, _LEVEL_STEPS, "level"),
        (_PERTURBED_CONDITIONS, _PERTURBED_STEPS, f"step-down {dz:+.0f} cm"),
    )
    for i, (conds, steps, what) in enumerate(groups):
        for j, (var, tag) in enumerate((("grf_z_bw", "a"), ("grf_x_bw", "b"))):
            ax = axes[i][j]
            _exp_panel(ax, curves, var, conds, None)
            _model_panel(ax, curves, var, steps)
            ax.axhline(0.0, color="k", lw=0.5)
            _finish(
                ax, _LABELS[var], f"{tag}$_{i}$) {what}: {exp} step 0 (mean), model", xlabel=i == 1
            )
    fig.suptitle(
        f"Paper figure A7: vertical (a) and horizontal (b) GRF, {exp} and model", fontsize=10
    )
    fig.tight_layout()
    return fig


#: figure name (results/figures/<name>.{png,pdf}) -> builder
FIGURES = {
    "compare_com_states_se": lambda c, exp: com_states(c, spread="se", exp=exp),
    "compare_kinetic_energy_se": lambda c, exp: kinetic_energy(c, spread="se", exp=exp),
    "compare_potential_energy_se": lambda c, exp: potential_energy(c, spread="se", exp=exp),
    "compare_grf": lambda c, exp: grf(c, exp=exp),
    "compare_com_states_sd": lambda c, exp: com_states(c, spread="sd", exp=exp),
    "compare_energy_sd": lambda c, exp: energy_sd(c, exp=exp),
}


def make_figure(name: str, curves: xr.Dataset, /, *, data_source: str | None = None):
    """Build the figure ``name`` (a key of :data:`FIGURES`) from the curves dataset.

    ``data_source`` (``data.source``): when ``synthetic`` the experiment panels say "synthetic
    experiment" and the figure carries a "synthetic data" mark. ``None`` reads the curves' global
    attribute ``source_data`` where it exists.
    """
    if name not in FIGURES:
        raise ValueError(f"unknown comparison figure {name!r}; known: {', '.join(FIGURES)}")
    if data_source is None:
        data_source = curves.attrs.get("source_data")
    fig = FIGURES[name](curves, experiment_label(data_source))
    mark_synthetic(fig, data_source)
    return fig
