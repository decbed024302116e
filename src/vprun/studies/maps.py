"""Stability maps: recovery status and recovery step over two parameters at a time.

``results/sim/stability_map.nc`` holds three maps (config ``simulation.stability_map``); each is
simulated with the default controller except for the mapped parameters, over
``simulation.stability_map.n_steps`` steps:

* ``drop_radius``: drop height ``dz_m`` x VP radius ``r_vp_m``; the base gait is solved anew
  for every radius (speed, VP angle -180 deg and trunk excursion of ``simulation.base_gait``);
* ``drop_share``: drop height ``dz_m`` x ``k_xdot0_share`` = k_xdot0 / k_xdot, set at every
  drop (both ratio keys);
* ``kvp_kxdot``: ``k_vp`` x ``k_xdot`` (the leg gain set at every drop, both gain keys) at the
  drop ``kvp_kxdot_dz_m``.

Variables ``<map>_status`` (recovery status), ``<map>_recovery_step`` (-1: never),
``<map>_fall_step`` and ``<map>_convergence_rate``. A map is computed in ``parts`` jobs; part
``p`` takes every ``parts``-th value of the map's first axis.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from vprun.settings import (
    ControllerScheduleSettings,
    ModelSettings,
    StabilityMapSettings,
    StepdownSettings,
)
from vprun.studies.controller import run_gait
from vprun.studies.settings import MAPS
from vprun.tslip.configure import solve_model_base_gait
from vprun.tslip.gait import BaseGait
from vprun.tslip.recovery import recovery_measure

__all__ = ["MAPS", "map_axes", "map_part_points", "run_map_part", "combine_maps"]

_AXIS_ATTRS = {
    "dz_m": {"units": "m", "long_name": "step-down height"},
    "r_vp_m": {"units": "m", "long_name": "VP radius below the CoM"},
    "k_xdot0_share": {"units": "1", "long_name": "k_xdot0 / k_xdot (at every drop)"},
    "k_vp": {"units": "1", "long_name": "VP-angle gain"},
    "k_xdot": {"units": "s m-1", "long_name": "leg-angle gain k_xdot (at every drop)"},
}


def map_axes(maps: StabilityMapSettings, name: str) -> tuple[list[float], list[float]]:
    """Sorted values of the two axes of map ``name``."""
    a, b = MAPS[name]
    return sorted(float(v) for v in getattr(maps, a)), sorted(float(v) for v in getattr(maps, b))


def map_part_points(maps: StabilityMapSettings, name: str, part: int) -> list[tuple[float, float]]:
    """Grid points of one part of a map."""
    first, second = map_axes(maps, name)
    n = int(maps.parts)
    return [(u, v) for u in first[part::n] for v in second]


def _setting(
    name: str, u: float, v: float, maps: StabilityMapSettings
) -> tuple[dict, float, float | None]:
    """(controller overrides, drop, VP radius) of a map point."""
    if name == "drop_radius":
        return {}, u, v
    if name == "drop_share":
        return {"k_xdot0_ratio_at_10cm": v, "k_xdot0_ratio_at_40cm": v}, u, None
    return {"k_vp": u, "k_xdot_at_10cm": v, "k_xdot_at_40cm": v}, float(maps.kvp_kxdot_dz_m), None


def run_map_part(
    model: ModelSettings,
    schedule: ControllerScheduleSettings,
    stepdown: StepdownSettings,
    maps: StabilityMapSettings,
    name: str,
    part: int,
    *,
    base: BaseGait | None = None,
    log=None,
) -> xr.Dataset:
    """Simulate one part of map ``name`` (dimension ``point``).

    The controller is ``schedule`` except for the mapped values; ``stepdown`` gives the
    recovery tolerance.
    """
    n_steps = int(maps.n_steps)
    tol = float(stepdown.recovery_tol)
    pts = map_part_points(maps, name, part)
    bases: dict[float | None, BaseGait] = {}
    out = {k: [] for k in ("status", "recovery_step", "fall_step", "convergence_rate")}
    for i, (u, v) in enumerate(pts):
        over, dz, r_vp = _setting(name, u, v, maps)
        if r_vp not in bases:
            bases[r_vp] = (
                base
                if (r_vp is None and base is not None)
                else solve_model_base_gait(model, r_vp=r_vp)
            )
        bg = bases[r_vp]
        run = run_gait(bg, model, schedule, over, dz, n_steps=n_steps)
        m = recovery_measure(
            run, bg.apex, tol=tol, l0=bg.params.leg_length_m, g=bg.params.gravity_m_per_s2
        )
        out["status"].append(m.status)
        out["recovery_step"].append(m.recovery_step)
        out["fall_step"].append(m.fall_step)
        out["convergence_rate"].append(m.convergence_rate)
        if log is not None and (i + 1) % 500 == 0:
            log.info("map %s part %d: %d of %d points", name, part, i + 1, len(pts))
    a, b = MAPS[name]
    arr = np.array(pts, dtype=float).reshape(-1, 2)
    ds = xr.Dataset(
        coords={"point": ("point", np.arange(len(pts)), {"units": "1", "long_name": "grid point"})}
    )
    ds[a] = ("point", arr[:, 0], _AXIS_ATTRS[a])
    ds[b] = ("point", arr[:, 1], _AXIS_ATTRS[b])
    ds["status"] = ("point", np.array(out["status"], dtype=str), {"long_name": "recovery status"})
    for k, ln in (
        ("recovery_step", "recovery step (-1: never)"),
        ("fall_step", "fall step (-999: none)"),
    ):
        ds[k] = ("point", np.array(out[k], dtype=np.int64), {"units": "1", "long_name": ln})
    ds["convergence_rate"] = (
        "point",
        np.array(out["convergence_rate"], dtype=float),
        {"units": "1", "long_name": "geometric convergence rate of the apex deviation"},
    )
    ds.attrs.update(map=name, part=int(part), n_gaits=len(pts))
    return ds


def combine_maps(
    parts: Sequence[xr.Dataset], maps: StabilityMapSettings, *, recovery_tol: float
) -> xr.Dataset:
    """``results/sim/stability_map.nc``: every map on its own pair of axes."""
    out = xr.Dataset()
    n_gaits = 0
    for name, (a, b) in MAPS.items():
        mine = [p for p in parts if p.attrs["map"] == name]
        flat = xr.concat(mine, dim="point") if len(mine) > 1 else mine[0]
        flat = flat.assign_coords(point=np.arange(flat.sizes["point"]))
        n_gaits += flat.sizes["point"]
        grid = flat.set_index(point=[a, b]).unstack("point")
        # the two maps over dz_m share that axis; the k_vp axis of a map is its own
        da, db = (a if a == "dz_m" else f"{name}_{a}"), f"{name}_{b}" if b != "r_vp_m" else b
        grid = grid.rename({a: da, b: db})
        first, second = map_axes(maps, name)
        grid = grid.reindex({da: first, db: second})
        for d, key in ((da, a), (db, b)):
            out.coords[d] = (d, grid[d].values.astype(float), _AXIS_ATTRS[key])
        for v in ("status", "recovery_step", "fall_step", "convergence_rate"):
            values = grid[v].values
            if v == "status":
                values = np.where(values == None, "not_simulated", values).astype(str)  # noqa: E711
            elif v in ("recovery_step", "fall_step"):  # grid points not simulated: -2
                values = np.where(np.isfinite(values), values, -2).astype(np.int64)
            out[f"{name}_{v}"] = ((da, db), values, dict(flat[v].attrs))
    out.attrs.update(
        title="Stability maps of the step-down recovery",
        maps=",".join(MAPS),
        kvp_kxdot_dz_m=float(maps.kvp_kxdot_dz_m),
        n_steps=int(maps.n_steps),
        n_gaits=int(n_gaits),
        recovery_tol=float(recovery_tol),
    )
    return out
