"""Simulation of the general sweep's chunks and ``results/sim/sweep.nc`` (grid in :mod:`.sweep`)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd
import xarray as xr

from vprun.settings import ModelSettings, StepdownSettings
from vprun.studies.controller import run_gait
from vprun.studies.sweep import STRING_KEYS, SWEEP_KEYS, SweepSettings, sweep_points
from vprun.tslip.configure import solve_model_base_gait
from vprun.tslip.gait import BaseGait
from vprun.tslip.packing import STATUS_LONG_NAME
from vprun.tslip.quantities import step_quantities
from vprun.tslip.recovery import recovery_measure

__all__ = ["run_sweep_chunk", "combine_sweep"]

_AXIS_META = {
    "dz_m": ("m", "step-down height"),
    "r_vp_m": ("m", "VP radius"),
    "theta_vp_offset_deg": (
        "degree",
        "offset of the VP angle from step 0 on the -180 deg base gait",
    ),
    "speed_m_per_s": ("m s-1", "base speed"),
    "k_vp": ("1", "VP-angle gain (0: VP held fixed)"),
    "trunk_measure": (None, "reading of dtheta_C in the VP law"),
    "speed_reference": (None, "desired-speed update of the leg-angle law"),
    "k_xdot_at_10cm": ("s m-1", "leg-angle gain k_xdot at -10 cm"),
    "k_xdot0_ratio_at_10cm": ("1", "k_xdot0 / k_xdot at -10 cm"),
}


def run_sweep_chunk(
    points: Sequence[Sequence], model: ModelSettings, stepdown: StepdownSettings
) -> xr.Dataset:
    """Simulate the grid points of one chunk (``point`` dimension).

    Each point (values in the order of :data:`~vprun.studies.sweep.SWEEP_KEYS`) gives the
    whole controller; ``stepdown`` the steps per gait and the recovery tolerance.
    """
    n_steps = int(stepdown.n_steps)
    tol = float(stepdown.recovery_tol)
    keys = (
        "status",
        "reason",
        "recovery_status",
        "failed_step",
        "recovered_at_step",
        "peak_grf_z_bw_step0",
        "peak_grf_x_bw_step0",
        "impulse_z_norm_step0",
        "base_theta_l_td_deg",
        "base_duty_factor_pct",
        "final_apex_deviation",
        "convergence_rate",
    )
    rows = {k: [] for k in keys}
    cache: dict[tuple[float, float], BaseGait] = {}
    for p in points:
        pt = dict(zip(SWEEP_KEYS, p, strict=True))
        key = (float(pt["r_vp_m"]), float(pt["speed_m_per_s"]))
        if key not in cache:
            cache[key] = solve_model_base_gait(
                model, speed=key[1], r_vp=key[0], theta_vp_deg=-180.0
            )
        base = cache[key]
        if base.status != "ok":
            vals = (
                f"base_gait_{base.status}",
                base.reason or "none",
                "base_gait_failed",
                -1,
                -1,
            ) + (math.nan,) * 7
        else:
            setting = {
                k: pt[k]
                for k in (
                    "k_vp",
                    "trunk_measure",
                    "speed_reference",
                    "k_xdot_at_10cm",
                    "k_xdot0_ratio_at_10cm",
                )
            }
            run = run_gait(
                base,
                model,
                None,
                setting,
                float(pt["dz_m"]),
                n_steps=n_steps,
                n_samples=21,
                theta_vp_offset=math.radians(float(pt["theta_vp_offset_deg"])),
            )
            m = recovery_measure(
                run, base.apex, tol=tol, l0=base.params.leg_length_m, g=base.params.gravity_m_per_s2
            )
            s0 = step_quantities(run.steps[1], base.params) if len(run.steps) > 1 else {}
            b = step_quantities(base.step, base.params)
            vals = (
                run.status,
                run.reason or "none",
                m.status,
                -999 if run.failed_step is None else run.failed_step,
                m.recovery_step,
                s0.get("peak_grf_z_bw", math.nan),
                s0.get("peak_grf_x_bw", math.nan),
                s0.get("impulse_z_norm", math.nan),
                b["theta_l_td_deg"],
                b["duty_factor_pct"],
                m.final_deviation,
                m.convergence_rate,
            )
        for k, v in zip(keys, vals, strict=True):
            rows[k].append(v)
    ds = xr.Dataset(
        coords={
            "point": (
                "point",
                np.arange(len(points)),
                {"units": "1", "long_name": "grid point in the chunk"},
            )
        }
    )
    for i, k in enumerate(SWEEP_KEYS):
        units, ln = _AXIS_META[k]
        vals = [p[i] for p in points]
        attrs = {"long_name": ln} if units is None else {"units": units, "long_name": ln}
        ds[k] = ("point", np.array(vals, dtype=str if k in STRING_KEYS else float), attrs)
    ds["status"] = ("point", np.array(rows["status"], dtype=str), {"long_name": STATUS_LONG_NAME})
    ds["status_reason"] = (
        "point",
        np.array(rows["reason"], dtype=str),
        {"long_name": "reason of a fall or failure"},
    )
    ds["recovery_status"] = (
        "point",
        np.array(rows["recovery_status"], dtype=str),
        {"long_name": "recovery status: recovered, fell, not_settled, ..."},
    )
    ints = {
        "failed_step": "step of the fall (-999: none, -1: base gait)",
        "recovered_at_step": "recovery step (-1: never)",
    }
    for k, ln in ints.items():
        ds[k] = ("point", np.array(rows[k], dtype=np.int64), {"units": "1", "long_name": ln})
    floats = {
        "peak_grf_z_bw_step0": ("1", "peak vertical GRF at step 0 (BW)"),
        "peak_grf_x_bw_step0": ("1", "peak horizontal GRF at step 0 (BW)"),
        "impulse_z_norm_step0": ("1", "net vertical impulse at step 0 (normalised)"),
        "base_theta_l_td_deg": ("degree", "leg angle of the base gait"),
        "base_duty_factor_pct": ("percent", "duty factor of the base gait"),
        "final_apex_deviation": ("1", "apex deviation after the last step"),
        "convergence_rate": ("1", "geometric convergence rate of the apex deviation"),
    }
    for k, (u, ln) in floats.items():
        ds[k] = ("point", np.array(rows[k], dtype=float), {"units": u, "long_name": ln})
    return ds


def combine_sweep(chunks: Sequence[xr.Dataset], sweep: SweepSettings) -> xr.Dataset:
    """Grid the chunk results: one dimension per swept parameter."""
    df = pd.concat([c.to_dataframe().reset_index(drop=True) for c in chunks], ignore_index=True)
    want = set(sweep_points(sweep))
    keys = list(SWEEP_KEYS)
    df = df[[tuple(r) in want for r in df[keys].itertuples(index=False)]]
    df = df.drop_duplicates(subset=keys).set_index(keys).sort_index()
    ds = xr.Dataset.from_dataframe(df)
    ref = chunks[0]
    for k in SWEEP_KEYS:
        ds[k].attrs = dict(ref[k].attrs)
    for name in ds.data_vars:
        ds[name].attrs = dict(ref[name].attrs)
        if ds[name].dtype == object:
            ds[name] = ds[name].fillna("not_simulated").astype(str)
    ds.attrs["title"] = "TSLIP step-down sweep"
    return ds
