"""The controller scan: ``results/sim/kvp_scan.nc``, ``results/sim/max_drop.nc`` and the default.

The scan evaluates every setting of ``simulation.k_vp_scan`` (trunk measure x k_vp x desired-speed
update x k_xdot x k_xdot0 share; :func:`vprun.studies.controller.scan_settings`) over the
step-down drops; one job per trunk measure (:func:`pack_scan_part`, dimension ``setting``),
gridded by :func:`combine_scan` (one dimension per setting key, then ``dz_m``).

Default choice (:func:`choose_default`), robust rather than a knife edge: the largest recoverable
drop first, then the slowest convergence rate over the scan's drops (a drop that does not
recover counts as rate 1), then the slowest recovery step, then the smaller |k_vp|. The chosen
setting and the next ones in this order are in the attrs of ``kvp_scan.nc``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from vprun.settings import MaxDropSettings
from vprun.studies.controller import (
    PAPER_STEP1,
    REPRESENTATIVE_MEASURES,
    SETTING_KEYS,
    SettingResult,
    setting_name,
)
from vprun.tslip.control import SPEED_REFERENCES
from vprun.tslip.packing import recovery_variables

__all__ = [
    "pack_scan_part",
    "combine_scan",
    "choose_default",
    "pack_max_drop",
    "N_RUNNERS_UP",
]

N_RUNNERS_UP = 3
_STEP1_UNITS = {
    "impulse_z_norm": "1",
    "impulse_brake_x_norm": "1",
    "impulse_prop_x_norm": "1",
    "trunk_excursion_deg": "degree",
    "speed_drop_pct": "percent",
}
_KEY_ATTRS = {
    "trunk_measure": {"long_name": "reading of dtheta_C in the VP law"},
    "k_vp": {"units": "1", "long_name": "VP-angle gain (0: VP angle held fixed)"},
    "speed_reference": {"long_name": "desired-speed update of the leg-angle law"},
    "k_xdot_at_10cm": {"units": "s m-1", "long_name": "leg-angle gain k_xdot at -10 cm"},
    "k_xdot0_ratio_at_10cm": {"units": "1", "long_name": "k_xdot0 / k_xdot at -10 cm"},
}


def pack_scan_part(
    results: Sequence[SettingResult], dzs: Sequence[float], *, within_steps: int
) -> xr.Dataset:
    """Evaluated settings along a ``setting`` dimension (and ``dz_m``)."""
    n, m = len(results), len(dzs)
    fields = (
        "status",
        "fall_reason",
        "fall_step",
        "recovery_step",
        "final_deviation",
        "max_deviation",
        "convergence_rate",
        "steps_to_1e_2",
        "steps_to_1e_4",
    )
    arr = {f: np.empty((n, m), dtype=object) for f in fields}
    for i, r in enumerate(results):
        for j, meas in enumerate(r.measures):
            for f in fields:
                arr[f][i, j] = getattr(meas, f)
    ds = xr.Dataset(
        coords={
            "setting": ("setting", np.arange(n), {"units": "1", "long_name": "setting"}),
            "dz_m": (
                "dz_m",
                [float(d) for d in dzs],
                {"units": "m", "long_name": "step-down height"},
            ),
        }
    )
    for k in SETTING_KEYS:
        vals = [r.setting[k] for r in results]
        ds[k] = (
            "setting",
            np.array(vals, dtype=str if isinstance(vals[0], str) else float),
            _KEY_ATTRS[k],
        )
    meas = {f: arr[f] for f in fields}
    ds.update(recovery_variables(meas, ("setting", "dz_m")))
    ds["recovered_at_step"] = (
        ("setting", "dz_m"),
        arr["recovery_step"].astype(np.int64),
        {
            "units": "1",
            "long_name": "first step from which the apex stays within recovery_tol (-1: never)",
        },
    )
    ds["max_drop_m"] = (
        "setting",
        [r.max_drop_m for r in results],
        {
            "units": "m",
            "long_name": "largest recoverable drop depth (bisection to simulation.max_drop.resolution_m)",
        },
    )
    for k, ref in PAPER_STEP1.items():
        ds[f"step1_{k}"] = (
            "setting",
            [r.step1[k] for r in results],
            {
                "units": _STEP1_UNITS[k],
                "long_name": f"{k} of step 1 at the claim's drop (paper: {ref})",
            },
        )
    ds["step1_residual"] = (
        "setting",
        [r.step1_residual for r in results],
        {
            "units": "1",
            "long_name": "largest relative error of the step-1 numbers against the paper's",
        },
    )
    ds["n_gaits"] = (
        "setting",
        np.array([r.n_gaits for r in results], dtype=np.int64),
        {"units": "1", "long_name": "gaits simulated for the setting"},
    )
    ds.attrs["within_steps"] = int(within_steps)
    return ds


def _sort_key(d: Mapping[str, Any]):
    rates = [
        1.0 if (s != "recovered" or not math.isfinite(r)) else r
        for s, r in zip(d["status"], d["rate"], strict=True)
    ]
    steps = [10**6 if s < 0 else s for s in d["rec"]]
    return (
        -round(d["max_drop_m"], 6),
        round(max(rates), 6),
        max(steps),
        abs(d["k_vp"]),
        d["name"],
        SPEED_REFERENCES.index(d["speed_reference"]),
        REPRESENTATIVE_MEASURES.index(d["trunk_measure"]),
    )


def choose_default(part: xr.Dataset) -> list[dict[str, Any]]:
    """Settings ordered by the robust criterion (best first), each as a dict with its numbers."""
    rows = []
    for i in range(part.sizes["setting"]):
        e = part.isel(setting=i)
        s = {
            k: (str(e[k].values) if e[k].dtype.kind in "US" else float(e[k])) for k in SETTING_KEYS
        }
        rows.append(
            {
                **s,
                "name": setting_name(s),
                "max_drop_m": float(e["max_drop_m"]),
                "status": [str(v) for v in e["recovery_status"].values],
                "rate": [float(v) for v in e["convergence_rate"].values],
                "rec": [int(v) for v in e["recovered_at_step"].values],
                "step1_residual": float(e["step1_residual"]),
            }
        )
    rows.sort(key=_sort_key)
    for r in rows:
        finite = [x for x, st in zip(r["rate"], r["status"], strict=True) if st == "recovered"]
        r["worst_convergence_rate"] = max(finite) if len(finite) == len(r["rate"]) else 1.0
    return rows


def _runners_up(order, public):
    """The next settings after the chosen one with other gaits (other names)."""
    seen, out = {order[0]["name"]}, []
    for r in order[1:]:
        if r["name"] not in seen:
            seen.add(r["name"])
            out.append({k: r[k] for k in public})
        if len(out) == N_RUNNERS_UP:
            break
    return out


def combine_scan(
    parts: Sequence[xr.Dataset], *, within_steps: int, recovery_tol: float
) -> xr.Dataset:
    """``results/sim/kvp_scan.nc``: the parts gridded over the setting keys, with the choice.

    ``within_steps`` (config ``simulation.k_vp_scan.within_steps``) counts the drops recovered
    in time; ``recovery_tol`` (``simulation.stepdown.recovery_tol``) is recorded.
    """
    flat = xr.concat(list(parts), dim="setting", combine_attrs="drop_conflicts")
    flat = flat.assign_coords(setting=np.arange(flat.sizes["setting"]))
    order = choose_default(flat)
    grid = flat.set_index(setting=list(SETTING_KEYS)).unstack("setting")
    for k in SETTING_KEYS:
        grid[k].attrs = dict(_KEY_ATTRS[k])
        vals = grid[k].values
        if vals.dtype.kind not in "US":
            grid = grid.assign_coords({k: vals.astype(float)})
        grid[k].attrs = dict(_KEY_ATTRS[k])
    grid = grid.transpose(*SETTING_KEYS, "dz_m")
    for v in grid.data_vars:
        grid[v].attrs = dict(flat[v].attrs)
        if grid[v].dtype == object:
            grid[v] = grid[v].fillna("not_simulated").astype(str)
    within = int(within_steps)
    rec = grid["recovered_at_step"]
    grid["n_recovered"] = (rec >= 0).sum("dz_m").astype(np.int64)
    grid["n_recovered"].attrs = {"units": "1", "long_name": "drops recovered"}
    grid["n_recovered_in_time"] = ((rec >= 0) & (rec <= within)).sum("dz_m").astype(np.int64)
    grid["n_recovered_in_time"].attrs = {
        "units": "1",
        "long_name": f"drops recovered within {within} steps",
    }
    best = order[0]
    public = ("name", *SETTING_KEYS, "max_drop_m", "worst_convergence_rate", "step1_residual")
    grid.attrs = {
        "title": "Controller scan over the step-down drops",
        "choice_criterion": (
            "largest recoverable drop, then the slowest convergence rate over "
            "the drops (1 if one does not recover), then the slowest recovery "
            "step, then the smaller |k_vp|"
        ),
        **{f"chosen_{k}": best[k] for k in public},
        "best_trunk_measure": best["trunk_measure"],
        "best_k_vp": best["k_vp"],
        "runner_up_settings": json.dumps(_runners_up(order, public)),
        "within_steps": within,
        "n_drops": int(grid.sizes["dz_m"]),
        "recovery_tol": float(recovery_tol),
        "n_settings": int(flat.sizes["setting"]),
        "n_gaits": int(flat["n_gaits"].sum()),
    }
    return grid


def pack_max_drop(
    scan: xr.Dataset, max_drop: MaxDropSettings, *, recovery_tol: float
) -> xr.Dataset:
    """``results/sim/max_drop.nc``: the largest recoverable drop of every scanned setting."""
    md = max_drop
    ds = scan[["max_drop_m", "n_gaits"]].copy()
    ds = ds.drop_vars([v for v in ("dz_m",) if v in ds.variables])
    ds.attrs = {
        "title": "Largest recoverable drop per controller setting",
        "method": (
            f"bisection on [{md.lowest_m}, 0] m to {md.resolution_m} m; "
            f"recovered = recovery status 'recovered' within {md.n_steps} steps"
        ),
        "lowest_m": float(md.lowest_m),
        "resolution_m": float(md.resolution_m),
        "n_steps": int(md.n_steps),
        "recovery_tol": float(recovery_tol),
        "chosen_name": scan.attrs["chosen_name"],
    }
    return ds
