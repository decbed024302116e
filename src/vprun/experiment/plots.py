"""Experiment figures (paper figures 3-5): GRF vectors with the VP, VPz and R^2 by condition, mean GRFs."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.colors import LinearSegmentedColormap

from vprun.constants import GRAVITY_M_PER_S2
from vprun.experiment.stance_analysis import AnalysisSettings, fit_window
from vprun.plotting import CONDITION_COLOURS, plt

if TYPE_CHECKING:  # annotations only: the VP-by-condition figure reads a table, no NetCDF
    import pandas as pd
    import xarray as xr

__all__ = [
    "representative_trial",
    "plot_grf_vectors",
    "plot_vp_by_condition",
    "plot_mean_grf",
    "CONDITION_COLOURS",
]


def representative_trial(stances: pd.DataFrame, /, *, condition: str, step: int = 0) -> pd.Series:
    """The stance whose 90 % line spread around its VP is nearest the 50th percentile of all subjects' stances."""
    sel = stances[
        (stances["condition"] == condition)
        & (stances["step"] == step)
        & np.isfinite(stances["vp_spread_90_m"].astype(float))
    ]
    if sel.empty:
        raise ValueError(f"no stance with a VP for condition {condition}, step {step}")
    median = float(np.median(sel["vp_spread_90_m"]))
    order = (sel["vp_spread_90_m"] - median).abs().sort_values(kind="stable")
    return sel.loc[order.index[0]]


def _no_trials(ax, text: str) -> None:
    """Mark an empty panel: the dataset has no trial for it."""
    ax.text(
        0.5,
        0.5,
        text,
        transform=ax.transAxes,
        ha="center",
        va="center",
        fontsize=10,
        color="0.3",
        bbox={"boxstyle": "round", "fc": "0.95", "ec": "0.6"},
    )


def plot_grf_vectors(
    examples: Sequence[tuple[str, xr.Dataset | None, int | None, pd.Series | None]],
    /,
    *,
    settings: AnalysisSettings,
    every: int = 4,
    scale_m_per_bw: float = 0.35,
):
    """GRF vectors from the CoP in the CoM frame and the 90 % VP, one panel per example.

    Parameters
    ----------
    examples : sequence of (condition, subject dataset, trial number, stance row)
        A condition without a usable trial has ``None`` for the other three: its panel says "no trials".
    settings : AnalysisSettings
        ``drop_fraction`` marks the dashed first part of stance.
    every : int
        Plot every n-th analog sample.
    scale_m_per_bw : float
        Arrow length per body weight (m).
    """
    # the NetCDF layout module (and xarray) only for this figure
    from vprun.experiment.subject import trial_steps

    fig, axes = plt.subplots(
        1, len(examples), figsize=(4.2 * len(examples), 5.0), sharey=True, squeeze=False
    )
    for ax, (cond, ds, trial, row) in zip(axes[0], examples, strict=True):
        if ds is None:
            ax.set_title(f"{cond}, step 0")
            _no_trials(ax, f"no trials with a VP\nfor {cond}")
            ax.set_xlabel("x relative to CoM [cm]")
            continue
        steps = trial_steps(ds, condition=cond, trial=int(trial))
        st = next(s for s in steps if s.step == int(row["step"]))
        weight = float(ds["mass_kg"].sel(condition=cond, trial=int(trial))) * GRAVITY_M_PER_S2
        keep = fit_window(st, dropped=settings.drop_fraction)
        # black at touch-down to the condition colour at take-off, as in the paper
        cmap = LinearSegmentedColormap.from_list(
            cond, ["black", CONDITION_COLOURS.get(cond, "tab:blue")]
        )
        colours = cmap(np.linspace(0.0, 1.0, st.time_s.size))
        for k in range(0, st.time_s.size, every):
            x0, z0 = st.cop_rel_x_m[k] * 100, st.cop_rel_z_m[k] * 100
            dx = st.grf_x_n[k] / weight * scale_m_per_bw * 100
            dz = st.grf_z_n[k] / weight * scale_m_per_bw * 100
            ax.plot(
                [x0, x0 + dx], [z0, z0 + dz], color=colours[k], lw=0.8, ls="-" if keep[k] else "--"
            )
        ax.plot(
            row["vp_x_90_m"] * 100,
            row["vp_z_90_m"] * 100,
            "o",
            ms=8,
            mfc="none",
            mec="k",
            mew=2,
            label="VP (90 % fit window)",
        )
        ax.plot(0, 0, "+", color="k", ms=10, label="CoM")
        ax.set_title(f"{cond}, step {int(row['step'])}: {row['subject']} trial {int(row['trial'])}")
        ax.set_xlabel("x relative to CoM [cm]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("z relative to CoM [cm]")
    if axes[0][0].get_legend_handles_labels()[0]:
        axes[0][0].legend(loc="lower left", fontsize=8)
    for k, ax in enumerate(axes[0]):
        centre = ax.get_title()
        ax.set_title("")
        ax.set_title(f"{'abcdefgh'[k]}) {centre}", fontsize=9, loc="left")
    fig.suptitle(
        "Paper figure 3: GRF vectors from the CoP, CoM frame\n(black at touch-down to the condition colour at "
        "take-off; first 10 % of stance dashed)",
        fontsize=9,
    )
    fig.tight_layout()
    return fig


def plot_vp_by_condition(vp: pd.DataFrame, /, *, conditions: Sequence[str], step: int = 0):
    """VPz (a) and R^2 (b) by condition: one dot per subject, mean ± s.d.; circle 100 %, diamond 90 %."""
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 4.0))
    for ax, col, scale, label in (
        (axes[0], "vp_z_m", 100.0, "VPz [cm]"),
        (axes[1], "r2", 100.0, "R² [%]"),
    ):
        for k, cond in enumerate(conditions):
            for d, marker, alpha, off in ((100, "o", 0.35, -0.12), (90, "D", 1.0, 0.12)):
                sel = vp[
                    (vp["condition"] == cond)
                    & (vp["step"] == step)
                    & (vp["dataset"].astype(int) == d)
                ]
                v = sel[col].astype(float).to_numpy() * scale
                v = v[np.isfinite(v)]
                colour = CONDITION_COLOURS.get(cond, "k")
                ax.plot(
                    np.full(v.size, k + off) + np.linspace(-0.04, 0.04, max(v.size, 1))[: v.size],
                    v,
                    marker,
                    color=colour,
                    alpha=alpha * 0.6,
                    ms=4,
                    ls="none",
                )
                if not v.size and d == 90:
                    ax.text(
                        k,
                        0.5,
                        "no trials",
                        transform=ax.get_xaxis_transform(),
                        ha="center",
                        va="center",
                        rotation=90,
                        fontsize=9,
                        color="0.3",
                    )
                if v.size:
                    ax.errorbar(
                        k + off + 0.08 * np.sign(off),
                        v.mean(),
                        yerr=v.std(ddof=1) if v.size > 1 else 0,
                        fmt=marker,
                        color=colour,
                        alpha=alpha,
                        ms=7,
                        capsize=3,
                        label=f"{d} % fit window" if k == 0 else None,
                    )
        ax.set_xticks(range(len(conditions)), conditions)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, axis="y")
    axes[0].set_title("a) VPz, step 0")
    axes[1].set_title("b) R², step 0")
    if axes[1].get_legend_handles_labels()[0]:
        axes[1].legend(fontsize=8, loc="lower left")
    fig.suptitle(
        "Paper figure 4: VPz (a) and R² (b) of step 0 by condition, mean ± s.d. across subjects",
        fontsize=9,
    )
    fig.tight_layout()
    return fig


def plot_mean_grf(
    curves: dict[str, np.ndarray], phase: np.ndarray, /, *, conditions: Sequence[str] = ()
):
    """Mean ± standard error (across subjects) of vertical (solid) and horizontal (dashed) GRF in BW.

    Parameters
    ----------
    curves : dict
        condition -> array (n_subject, 2, n_phase) of per-subject mean GRF [x, z] in BW.
    phase : ndarray (n_phase,)
        Percent of stance.
    conditions : sequence of str
        Conditions the figure should show; those without curves are named as "no trials".
    """
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    missing = [c for c in conditions if c not in curves]
    if missing:
        ax.text(
            0.98,
            0.02,
            f"no trials: {', '.join(missing)}",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize=9,
            color="0.3",
        )
    for cond, arr in curves.items():
        colour = CONDITION_COLOURS.get(cond, "k")
        n = arr.shape[0]
        for comp, ls, name in ((1, "-", "vertical"), (0, "--", "horizontal")):
            m = arr[:, comp].mean(axis=0)
            se = arr[:, comp].std(axis=0, ddof=1) / np.sqrt(n) if n > 1 else np.zeros_like(m)
            ax.plot(phase, m, ls, color=colour, label=f"{cond} {name} (N = {n})")
            ax.fill_between(phase, m - se, m + se, color=colour, alpha=0.25, lw=0)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("stance [%]")
    ax.set_ylabel("GRF [BW]")
    ax.set_title("Paper figure 5: GRF of step 0, mean ± s.e. across subjects", fontsize=9)
    if curves:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig
