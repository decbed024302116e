"""Figures of the studies: k_vp scan, sweep, Floquet multipliers, stability maps, the claim."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from vprun.plotting import SERIES, drop_colour, plt
from vprun.settings import ClaimsSettings, StepdownSettings
from vprun.studies.claims import claims_verdict, pareto_front

__all__ = ["FIGURES", "make_figure", "STATUS_COLOURS"]

_GRAY, _RED, _DARK = "#9a9a9a", "#c0392b", "#444444"
#: one colour per recovery status
STATUS_COLOURS = {
    "recovered": "#1b9e77",
    "not_settled": "#e6ab02",
    "fell": "#d95f02",
    "solver_failure": "#7570b3",
    "base_gait_failed": "#666666",
    "not_simulated": "#ffffff",
}


def _kvp_scan(data, *, stepdown, claims):
    kvp = data["kvp_scan"]
    fixed = {
        k: kvp[k].values[0] for k in ("speed_reference", "k_xdot_at_10cm", "k_xdot0_ratio_at_10cm")
    }
    a = kvp.attrs
    for k in fixed:  # show the leg-gain setting of the chosen default
        key = f"chosen_{k}"
        if key in a and a[key] in list(kvp[k].values):
            fixed[k] = a[key]
    sub = kvp.sel(fixed)
    measures = list(sub["trunk_measure"].values)
    # panels in a grid of at most two columns, so that the figure stays readable at report width
    ncols = min(2, len(measures))
    nrows = -(-len(measures) // ncols)
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(5.2 * ncols, 3.6 * nrows), squeeze=False, sharey=True
    )
    n_steps = int(stepdown.n_steps)
    k = sub["k_vp"].values
    for ax, m in zip(axes.flat, measures, strict=False):
        for dz in sub["dz_m"].values:
            e = sub.sel(trunk_measure=m, dz_m=dz)
            rec = e["recovered_at_step"].values.astype(float)
            st = e["recovery_status"].values
            c = drop_colour(float(dz))
            ok = st == "recovered"
            ax.plot(k[ok], rec[ok], "o-", color=c, label=f"{dz * 100:+.0f} cm")
            fell = st == "fell"
            ax.plot(k[fell], e["fall_step"].values[fell], "x", color=c, ms=7)
            uns = st == "not_settled"
            ax.plot(k[uns], np.full(uns.sum(), n_steps), "^", color=c, mfc="none")
        ax.axhline(float(a["within_steps"]), color=_GRAY, ls=":", lw=1)
        ax.set_title(f"trunk measure: {m.replace('_', ' ')}", fontsize=9)
        ax.set_xlabel("VP gain k_vp (1)")
    for ax in axes.flat[len(measures) :]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("step (o recovered, x fell, ^ not settled)")
    handles = [
        plt.Line2D(
            [], [], color=drop_colour(float(dz)), marker="o", label=f"drop {dz * 100:+.0f} cm"
        )
        for dz in sub["dz_m"].values
    ]
    handles.append(plt.Line2D([], [], color=_GRAY, ls=":", label=f"{int(a['within_steps'])} steps"))
    axes.flat[0].legend(handles=handles, fontsize=7, loc="upper right")
    leg = (
        f"speed reference {fixed['speed_reference']}, k_xdot at -10 cm {float(fixed['k_xdot_at_10cm']):g} "
        f"s m-1, k_xdot0 ratio {float(fixed['k_xdot0_ratio_at_10cm']):g}"
    )
    fig.suptitle(
        f"VP-gain scan ({leg})\nchosen default: {a['chosen_name']}, largest recoverable drop "
        f"{float(a['chosen_max_drop_m']):.2f} m",
        fontsize=9,
    )
    return fig


def _sweep(data, *, stepdown, claims):
    sweep = data["sweep"]
    rec, status = sweep["recovered_at_step"], sweep["recovery_status"]
    other = [d for d in rec.dims if d not in ("dz_m", "k_vp")]
    # other axes are held at their middle value (the base value for the default grids: r_VP 0.3 m,
    # VP-angle offset 0 deg)
    held_at = {d: rec.sizes[d] // 2 for d in other}
    rec2 = rec.isel(held_at) if other else rec
    st2 = status.isel(held_at) if other else status
    fig, ax = plt.subplots(figsize=(6, 4))
    for j, kv in enumerate(rec2["k_vp"].values):
        r = rec2.sel(k_vp=kv).values.astype(float)
        s = st2.sel(k_vp=kv).values
        dz = rec2["dz_m"].values * 100
        c = SERIES[j % len(SERIES)]
        ok = s == "recovered"
        ax.plot(dz[ok], r[ok], "o-", color=c, label=f"k_vp {kv:g}")
        bad = s != "recovered"
        ax.plot(dz[bad], np.zeros(bad.sum()), "x", color=_RED, ms=9)
    ax.set_xlabel("step-down height (cm)")
    ax.set_ylabel("recovery step")
    held = ", ".join(
        f"{d.replace('_', ' ')} {rec2[d].item():g}"
        if not isinstance(rec2[d].item(), str)
        else f"{d.replace('_', ' ')} {rec2[d].item()}"
        for d in other
        if rec.sizes[d] > 1
    )
    ax.set_title(
        "Parameter sweep: recovery step over the drop (not recovered: red x)"
        + (f"\nheld at {held}" if held else ""),
        fontsize=9,
    )
    ax.legend(fontsize=6)
    return fig


def _floquet(data, *, stepdown, claims):
    fl = data["floquet"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6))
    t = np.linspace(0, 2 * np.pi, 400)
    for ax, loop in zip(axes, ("open", "closed"), strict=True):
        e = fl.sel(loop=loop)
        re, im = e["multiplier_real"].values, e["multiplier_imag"].values
        ok = np.isfinite(re)
        ax.plot(np.cos(t), np.sin(t), color=_GRAY, lw=1)
        ax.axhline(0, color=_GRAY, lw=0.5)
        ax.axvline(0, color=_GRAY, lw=0.5)
        ax.plot(re[ok], im[ok], "o", color=_RED if loop == "open" else "#1b9e77", ms=7)
        for r, i, a in zip(re[ok], im[ok], e["multiplier_abs"].values[ok], strict=True):
            ax.annotate(f"{a:.3f}", (r, i), textcoords="offset points", xytext=(5, 5), fontsize=7)
        ax.set_aspect("equal")
        ax.set_xlim(-1.3, 1.3)
        ax.set_ylim(-1.3, 1.3)
        ax.set_xlabel("Re")
        ax.set_ylabel("Im")
        title = (
            "open loop (controllers frozen)"
            if loop == "open"
            else f"closed loop (k_vp {fl.attrs['controller_k_vp']:g}, "
            f"{fl.attrs['controller_trunk_measure']}, k_xdot {fl.attrs['controller_k_xdot']:g}, "
            f"k_xdot0 {fl.attrs['controller_k_xdot0']:g}, {fl.attrs['controller_speed_reference']})"
        )
        ax.set_title(title, fontsize=8)
    return fig


def _stability_map(data, *, stepdown, claims):
    sm = data["stability_map"]
    names = sm.attrs["maps"].split(",")
    fig, axes = plt.subplots(1, len(names), figsize=(5.2 * len(names), 4.4), squeeze=False)
    codes = list(STATUS_COLOURS)
    cmap = plt.matplotlib.colors.ListedColormap([STATUS_COLOURS[c] for c in codes])
    for ax, name in zip(axes[0], names, strict=True):
        st = sm[f"{name}_status"]
        y, x = st.dims
        code = np.vectorize(lambda s: codes.index(s) if s in codes else 0)(st.values)
        xv, yv = sm[x].values, sm[y].values
        ax.pcolormesh(xv, yv, code, cmap=cmap, vmin=-0.5, vmax=len(codes) - 0.5, shading="nearest")
        rec = sm[f"{name}_recovery_step"].values.astype(float)
        rec[rec < 0] = np.nan
        if np.isfinite(rec).sum() > 3 and len(xv) > 1 and len(yv) > 1:
            levels = [lv for lv in (5, 10, 15, 20, 30, 50) if np.nanmin(rec) < lv < np.nanmax(rec)]
            if levels:
                cs = ax.contour(xv, yv, rec, levels=levels, colors="k", linewidths=0.7)
                ax.clabel(cs, fontsize=6, fmt="%d")
        ax.set_xlabel(
            f"{sm[x].attrs.get('long_name', x)} ({sm[x].attrs.get('units', '')})", fontsize=8
        )
        ax.set_ylabel(
            f"{sm[y].attrs.get('long_name', y)} ({sm[y].attrs.get('units', '')})", fontsize=8
        )
        extra = f" at dz = {sm.attrs['kvp_kxdot_dz_m']:+.2f} m" if name == "kvp_kxdot" else ""
        ax.set_title(f"{name}{extra}: status, recovery step (contours)", fontsize=8)
    handles = [plt.matplotlib.patches.Patch(color=STATUS_COLOURS[c], label=c) for c in codes[:-1]]
    axes[0, -1].legend(handles=handles, fontsize=6, loc="lower right")
    return fig


def _claims(data, *, stepdown, claims):
    table: pd.DataFrame = data["claims"]
    fit_max = float(claims.max_step1_residual)
    within = int(claims.within_steps)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    verdict = claims_verdict(table, claims)
    fig.suptitle(
        f"{verdict['n_settings']} settings: {verdict['n_fit']} fit the step-1 numbers "
        f"(residual <= {fit_max:g}), {verdict['n_recover_all_four']} recover all four "
        f"drops within {within} steps, {verdict['n_both']} both",
        fontsize=9,
    )
    ax = axes[0]
    t = table.drop_duplicates(subset=["max_drop_m", "worst_recovery_step", "step1_residual"])
    rec = t["worst_recovery_step"].where(t["worst_recovery_step"] >= 0, np.nan)
    allf = t["recovers_all_four"]
    ax.scatter(
        t["step1_residual"][~allf],
        rec[~allf].fillna(105),
        c=_GRAY,
        s=14,
        label=f"does not recover all four within {within} steps (not recovered at top)",
    )
    ax.scatter(
        t["step1_residual"][allf],
        rec[allf],
        c="#1b9e77",
        s=22,
        label=f"recovers all four within {within} steps",
    )
    front = pareto_front(table)
    if len(front):
        ax.step(
            front["step1_residual"],
            front["worst_recovery_step"],
            where="post",
            color=_DARK,
            lw=1,
            label="trade-off (Pareto front)",
        )
    ax.axvline(fit_max, color=_RED, ls=":", lw=1, label=f"fit: residual <= {fit_max:g}")
    ax.axhline(within, color=_RED, ls="--", lw=1)
    ax.set_xlabel("step-1 residual at -10 cm (largest relative error)")
    ax.set_ylabel("slowest recovery step of the four drops")
    ax.legend(fontsize=6)
    ax = axes[1]
    ax.scatter(t["step1_residual"], t["max_drop_m"], c=np.where(allf, "#1b9e77", _GRAY), s=16)
    ax.axvline(fit_max, color=_RED, ls=":", lw=1)
    ax.axhline(0.40, color=_RED, ls="--", lw=1, label="the paper's deepest drop, 0.40 m")
    ax.legend(fontsize=6)
    ax.set_xlabel("step-1 residual at -10 cm")
    ax.set_ylabel("largest recoverable drop (m)")
    return fig


FIGURES = {
    "sim_kvp_scan": _kvp_scan,
    "sim_sweep": _sweep,
    "sim_floquet": _floquet,
    "sim_stability_map": _stability_map,
    "sim_claims": _claims,
}


def make_figure(
    name: str,
    *,
    stepdown_settings: StepdownSettings | None = None,
    claims_settings: ClaimsSettings | None = None,
    **data: xr.Dataset | pd.DataFrame,
):
    """Figure ``name`` (a key of :data:`FIGURES`) from the files it plots (keyword = input key).

    ``sim_kvp_scan`` needs ``stepdown_settings`` (its steps per gait), ``sim_claims``
    ``claims_settings``.
    """
    if name not in FIGURES:
        raise ValueError(f"unknown study figure {name!r}; known: {sorted(FIGURES)}")
    fig = FIGURES[name](data, stepdown=stepdown_settings, claims=claims_settings)
    fig.tight_layout()
    return fig
