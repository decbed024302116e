"""Simulation figures (paper figures 6, 7, 8 and A2-A4, plus vprun's k_vp scan and sweep) from the result datasets.

Colours come from :mod:`vprun.plotting` (one colour-blind-safe palette): step -1 bluish green, step 0
black, step 1 orange dashed, later steps thin grey; GRF vectors orange where the trunk rotates forward
and bluish green where it rotates backward (the paper's yellow and teal).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from matplotlib.lines import Line2D

from vprun.constants import GRAVITY_M_PER_S2
from vprun.outputs import join_components
from vprun.plotting import GREY, PALETTE, STEP_COLOURS, plt, step_style
from vprun.settings import ModelSettings
from vprun.tslip.gait import APEX_STATE

__all__ = ["FIGURES", "make_figure"]

_TEAL, _YELLOW, _GRAY, _DARK, _RED, _BLUE = (
    PALETTE["bluish_green"],
    PALETTE["orange"],
    GREY,
    PALETTE["black"],
    PALETTE["vermillion"],
    STEP_COLOURS[-1],
)


def _step_legend(ax, *, steps_after: str = "steps 2 and later", **kw):
    """Legend of the step styles (step -1, 0, 1, later) on ``ax``."""
    handles = [
        Line2D(
            [],
            [],
            color=step_style(s)[0],
            ls=step_style(s)[1],
            lw=step_style(s)[2],
            label=f"step {s}" + (" (before the drop)" if s == -1 else " (drop)" if s == 0 else ""),
        )
        for s in (-1, 0, 1)
    ]
    handles.append(Line2D([], [], color=GREY, lw=0.8, label=steps_after))
    ax.legend(handles=handles, **({"fontsize": 7, "loc": "best"} | kw))


def _flight_path(state, t_end, n=30, g=GRAVITY_M_PER_S2):
    t = np.linspace(0.0, max(float(t_end), 0.0), n)
    return state[0] + state[3] * t, state[1] + state[4] * t - 0.5 * g * t * t


def _draw_body(ax, x, z, th, foot, r_hc, color):
    e = np.array([-math.sin(th), math.cos(th)])
    top = np.array([x, z]) + 0.35 * e
    hip = np.array([x, z]) - r_hc * e
    ax.plot([hip[0], top[0]], [hip[1], top[1]], color=color, lw=2.0)
    if foot is not None:
        ax.plot([hip[0], foot[0]], [hip[1], foot[1]], color=color, lw=0.8)
    ax.plot([x], [z], "o", color=color, ms=3)


def _trajectories(base, sd, kvp, sweep, *, model):
    dzs = list(sd["dz_m"].values)
    fig, axes = plt.subplots(
        len(dzs),
        3,
        figsize=(13, 2.6 * len(dzs)),
        gridspec_kw={"width_ratios": [3, 1.2, 1.2]},
        squeeze=False,
    )
    r_hc = float(model.hip_to_com_m)
    for row, dz in enumerate(dzs):
        d = sd.sel(dz_m=dz)
        ax, axg, axv = axes[row]
        for s in range(-1, 7):
            if s not in d["step"].values or str(d["step_status"].sel(step=s).values) != "ok":
                continue
            e = d.sel(step=s)
            apex, td, to = (
                join_components(e, f"{k}_state", APEX_STATE).values
                for k in ("apex", "touchdown", "takeoff")
            )
            nxt = (
                join_components(d, "apex_state", APEX_STATE).sel(step=s + 1).values
                if s + 1 in d["step"].values
                else None
            )
            col = step_style(s)[0]
            xs, zs = _flight_path(apex, (td[0] - apex[0]) / apex[3])
            ax.plot(xs, zs, color=col, lw=0.8)
            foot = (float(e["foot_x_m"]), float(e["foot_z_m"]))
            ax.plot(e["com_x_m"].values + foot[0], e["com_z_m"].values + foot[1], color=col, lw=1.2)
            if nxt is not None and np.all(np.isfinite(nxt)):
                xs, zs = _flight_path(to, (nxt[0] - to[0]) / to[3])
                ax.plot(xs, zs, color=col, lw=0.8)
            mid = len(e["sample"]) // 2
            _draw_body(ax, td[0], td[1], td[2], foot, r_hc, col)
            _draw_body(
                ax,
                e["com_x_m"].values[mid] + foot[0],
                e["com_z_m"].values[mid] + foot[1],
                math.radians(float(e["trunk_angle_deg"].values[mid])),
                foot,
                r_hc,
                col,
            )
            _draw_body(ax, to[0], to[1], to[2], foot, r_hc, col)
            ax.plot([foot[0] - 0.6, foot[0] + 0.9], [foot[1]] * 2, color="k", lw=0.6)
        ax.set_ylabel(f"Δz = {dz * 100:+.0f} cm\nCoM height z (m)")
        ax.set_title(
            f"a$_{row + 1}$) gait over the drop Δz = {dz * 100:+.0f} cm, steps -1 to 6 "
            "(body at touch-down, mid-stance, take-off)",
            fontsize=8,
            loc="left",
        )
        ax.set_aspect("equal", adjustable="datalim")
        # GRF vectors of steps 0 and 1 in the hip-centred frame, coloured by trunk rotation
        for s, ls in ((0, "-"), (1, "--")):
            if str(d["step_status"].sel(step=s).values) != "ok":
                continue
            e = d.sel(step=s)
            th = np.radians(e["trunk_angle_deg"].values)
            thd = np.gradient(th)
            hip_x = e["com_x_m"].values + r_hc * np.sin(th)
            hip_z = e["com_z_m"].values - r_hc * np.cos(th)
            fx, fz = e["grf_x_bw"].values, e["grf_z_bw"].values
            for i in range(0, len(fx), 4):
                c = _TEAL if thd[i] > 0 else _YELLOW
                x0, z0 = -hip_x[i], -hip_z[i]
                axg.plot([x0, x0 + 0.1 * fx[i]], [z0, z0 + 0.1 * fz[i]], color=c, lw=0.7, ls=ls)
        axg.set_title(f"b$_{row + 1}$) GRF vectors, hip frame", fontsize=8, loc="left")
        axg.set_xlabel("x relative to the hip (m)", fontsize=8)
        axg.set_ylabel("z relative to the hip (m)", fontsize=8)
        axg.set_aspect("equal", adjustable="datalim")
        # VP positions relative to the hip per step
        vx, vz = d["vp_hip_x_m"].values * 100, d["vp_hip_z_m"].values * 100
        steps = d["step"].values
        axv.plot(vx[steps > 1], vz[steps > 1], "x", color=_GRAY, ms=4, label="steps > 1")
        axv.plot(vx[steps == 0], vz[steps == 0], "o", mfc="none", color=_DARK, label="step 0")
        axv.plot(vx[steps == 1], vz[steps == 1], "x", color=_DARK, ms=7, label="step 1")
        axv.plot(vx[steps == -1], vz[steps == -1], "s", color=_BLUE, mfc="none", label="step -1")
        last = np.nonzero(np.isfinite(vx))[0]
        if last.size:
            axv.plot(vx[last[-1]], vz[last[-1]], "D", color=_RED, mfc="none", label="last step")
        axv.set_xlabel("VP x relative to the hip (cm)", fontsize=8)
        axv.set_ylabel("VP z relative to the hip (cm)", fontsize=8)
        axv.set_title(f"c$_{row + 1}$) VP per step", fontsize=8, loc="left")
        status = str(d["status"].values)
        if status != "ok":
            axv.set_title(
                f"c$_{row + 1}$) {status}: {d['status_reason'].values} at step {int(d['failed_step'])}",
                fontsize=7,
                color=_RED,
                loc="left",
            )
    axes[0, 2].legend(fontsize=6)
    _step_legend(axes[0, 0], loc="upper right", ncol=2)
    axes[0, 1].legend(
        handles=[
            Line2D([], [], color=_YELLOW, label="trunk rotates forward"),
            Line2D([], [], color=_TEAL, label="trunk rotates backward"),
            Line2D([], [], color=GREY, ls="-", label="step 0 (solid)"),
            Line2D([], [], color=GREY, ls="--", label="step 1 (dashed)"),
        ],
        fontsize=6,
        loc="lower center",
    )
    axes[-1, 0].set_xlabel("x (m)")
    fig.suptitle(
        "Paper figure 7: TSLIP gaits over step-downs, GRF vectors (0.1 m per BW) and VP positions",
        fontsize=10,
    )
    return fig


def _plot_steps(ax, d, name, steps, *, lw_first: float) -> None:
    """Draw ``name`` over normalised stance for each step of ``steps`` that has data.

    Step -1 blue, step 0 dark solid, step 1 dark dashed, later steps grey (thin); steps -1..1
    get line width ``lw_first``.
    """
    for s in steps:
        if s not in d["step"].values:
            continue
        y = d[name].sel(step=s).values
        if not np.any(np.isfinite(y)):
            continue
        c, ls, _lw = step_style(s)
        ax.plot(
            d["sample"].values * 100,
            y,
            color=c,
            ls=ls,
            lw=0.7 if s > 1 else lw_first,
            zorder=3 if s <= 1 else 2,
        )


def _per_step_panels(sd, names, ylabels, title_steps=range(-1, 16), titles=None):
    dzs = list(sd["dz_m"].values)
    fig, axes = plt.subplots(
        len(dzs), len(names), figsize=(3.8 * len(names), 2.3 * len(dzs)), squeeze=False, sharex=True
    )
    for row, dz in enumerate(dzs):
        d = sd.sel(dz_m=dz)
        for col, name in enumerate(names):
            ax = axes[row, col]
            _plot_steps(ax, d, name, title_steps, lw_first=1.5)
            ax.set_ylabel(f"{ylabels[col]}", fontsize=8)
            if titles:
                ax.set_title(
                    f"{titles[col]}$_{row + 1}$) Δz = {dz * 100:+.0f} cm", fontsize=8, loc="left"
                )
    for col in range(len(names)):
        axes[-1, col].set_xlabel("stance (%)")
    _step_legend(axes[0, 0], steps_after="steps 2 to 15")
    return fig, axes


def _energy(base, sd, kvp, sweep, *, model):
    fig, _ = _per_step_panels(
        sd,
        ["spring_energy_j", "damper_work_cum_j", "hip_work_cum_j"],
        ["leg spring energy (J)", "damper dissipation (J)", "hip work (J)"],
        titles=["a", "b", "c"],
    )
    fig.suptitle(
        "Paper figures 6 and A2: leg spring energy (a), damper dissipation (b) and hip work (c) "
        "over stance, per step",
        fontsize=10,
    )
    return fig


def _grf_impulses(base, sd, kvp, sweep, *, model):
    dzs = list(sd["dz_m"].values)
    fig, axes = plt.subplots(len(dzs), 4, figsize=(14, 2.4 * len(dzs)), squeeze=False)
    titles = ("horizontal GRF", "vertical GRF", "net horizontal impulse", "net vertical impulse")
    for row, dz in enumerate(dzs):
        d = sd.sel(dz_m=dz)
        for col, name in enumerate(("grf_x_bw", "grf_z_bw")):
            ax = axes[row, col]
            _plot_steps(ax, d, name, range(-1, 16), lw_first=1.4)
            ax.set_ylabel(("horizontal" if col == 0 else "vertical") + " GRF (BW)", fontsize=8)
        steps = d["step"].values
        for col, var in ((2, "impulse_net_x_norm"), (3, "impulse_z_norm")):
            ax = axes[row, col]
            y = d[var].values
            ax.plot(steps, y, "-", color=GREY, lw=0.7)
            for s_mark, (c, m) in {
                -1: (STEP_COLOURS[-1], "s"),
                0: (STEP_COLOURS[0], "o"),
                1: (STEP_COLOURS[1], "X"),
            }.items():
                k = np.nonzero(steps == s_mark)[0]
                if k.size:
                    ax.plot(
                        steps[k],
                        y[k],
                        m,
                        color=c,
                        ms=6,
                        mfc="none" if m != "X" else c,
                        label=f"step {s_mark}",
                    )
            later = steps > 1
            ax.plot(steps[later], y[later], "x", color=GREY, ms=4, label="later steps")
        axes[row, 2].axhline(0, color="k", lw=0.5)
        axes[row, 2].set_ylabel("net horizontal impulse\n(BW √(l0/g))", fontsize=8)
        axes[row, 3].set_ylabel("net vertical impulse\n(BW √(l0/g))", fontsize=8)
        for col in range(4):
            axes[row, col].set_title(
                f"{'abcd'[col]}$_{row + 1}$) {titles[col]}, Δz = {dz * 100:+.0f} cm",
                fontsize=8,
                loc="left",
            )
        for ax in axes[row, 2:]:
            ax.set_xlim(-1.5, 30)
        if str(d["status"].values) != "ok":
            fs = int(d["failed_step"])
            for ax in axes[row, 2:]:
                ax.axvline(fs, color=_RED, ls=":", lw=1)
                ax.text(
                    fs + 0.4,
                    0.95,
                    f"fall at step {fs}",
                    transform=ax.get_xaxis_transform(),
                    color=_RED,
                    fontsize=7,
                    va="top",
                )
    for col, lab in enumerate(("stance (%)", "stance (%)", "step", "step")):
        axes[-1, col].set_xlabel(lab)
    _step_legend(axes[0, 0], steps_after="steps 2 to 15")
    axes[0, 3].legend(fontsize=7, loc="upper right")
    fig.suptitle(
        "Paper figures 8, A3 and A4: GRF over stance and net impulses per step", fontsize=10
    )
    return fig


FIGURES = {
    "sim_trajectories": _trajectories,
    "sim_energy": _energy,
    "sim_grf_impulses": _grf_impulses,
}  # the studies' figures: vprun.studies.figures


def make_figure(
    name: str,
    *,
    model: ModelSettings,
    base: xr.Dataset | None = None,
    stepdown: xr.Dataset | None = None,
    kvp_scan: xr.Dataset | None = None,
    sweep: xr.Dataset | None = None,
):
    """Figure ``name`` (a key of :data:`FIGURES`) as a matplotlib figure.

    ``model`` gives the body's proportions; only the datasets the figure plots need to be
    given (the workflow passes exactly those).
    """
    if name not in FIGURES:
        raise ValueError(f"unknown simulation figure {name!r}; known: {sorted(FIGURES)}")
    fig = FIGURES[name](base, stepdown, kvp_scan, sweep, model=model)
    fig.tight_layout(rect=getattr(fig, "_vprun_layout_rect", (0.0, 0.0, 1.0, 1.0)))
    return fig
