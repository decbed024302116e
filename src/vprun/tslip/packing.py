"""Simulated gaits packed into labelled ``xarray.Dataset`` objects for the NetCDF files.

(This module was ``vprun.tslip.datasets``; "dataset" now means only the data folder of the
contract, docs/glossary.md.)

The base gait (``results/sim/base_gait.nc``) and the perturbed gaits (one per terrain step,
combined along ``dz_m`` into ``results/sim/stepdown.nc``). Every variable has ``units`` and
``long_name``; parameters are in ``attrs``. The settings helpers live in
:mod:`vprun.tslip.configure`, the tables in :mod:`vprun.tslip.tables` (both re-exported here);
the studies over the controller (k_vp scan, sweep, maps) in :mod:`vprun.studies`.

Why this size (about 430 lines): one job, the layout of the two simulation NetCDF files. The
packers give every variable its units and long name, and :func:`unpack_base_gait` and
:func:`combine_stepdown` must change with them, so they stay together; some 50 lines are the
imports and re-exports that keep the settings helpers and tables importable from here.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import xarray as xr
from xarray.core.indexes import PandasIndex

from vprun.outputs import join_components, split_components
from vprun.settings import ModelSettings, StepdownSettings
from vprun.tslip.configure import (
    drop_controller,
    fall_limits,
    solve_model_base_gait,
    solver_settings,
    tslip_params,
)
from vprun.tslip.control import TRUNK_MEASURES
from vprun.tslip.gait import APEX_STATE, BaseGait, step, trunk_excursion
from vprun.tslip.model import TSLIPParams
from vprun.tslip.quantities import (
    SERIES_VARIABLES,
    STEP_VARIABLES,
    gait_quantities,
    stance_series,
    step_quantities,
)
from vprun.tslip.recovery import recovery_measure
from vprun.tslip.stepdown import GaitRun
from vprun.tslip.tables import (
    PER_STEP_COLUMNS,
    RECOVERY_COLUMNS,
    stepdown_per_step_table,
    stepdown_recovery_table,
    table2,
    table2_latex,
)

__all__ = [
    "tslip_params",
    "solver_settings",
    "fall_limits",
    "drop_controller",
    "solve_model_base_gait",
    "pack_base_gait",
    "unpack_base_gait",
    "pack_stepdown",
    "dataset_of",
    "combine_stepdown",
    "recovery_variables",
    "table2",
    "stepdown_per_step_table",
    "stepdown_recovery_table",
    "STATUS_LONG_NAME",
    "PER_STEP_COLUMNS",
    "RECOVERY_COLUMNS",
    "TRUNK_MEASURES",
    "table2_latex",
]

STATUS_LONG_NAME = "gait status: ok, fall or solver_failure (reason in the *_reason variable)"
RECOVERY_STATUS_LONG_NAME = (
    "recovery status: recovered, fell, not_settled, solver_failure or base_gait_failed"
)
# One variable per state component (CF: one UDUNITS unit per variable), e.g. apex_state_theta.
_COMPONENT_UNITS = {
    "x": "m",
    "z": "m",
    "theta": "rad",
    "xdot": "m s-1",
    "zdot": "m s-1",
    "thetadot": "rad s-1",
}


def _attrs_json(obj) -> str:
    return json.dumps(obj, sort_keys=True, default=str)


def pack_base_gait(bg: BaseGait, model: ModelSettings) -> xr.Dataset:
    """Base gait: fixed point, controls, residual, Table 2 quantities, stance series."""
    n = int(model.n_normalised)
    prm = bg.params
    ds = xr.Dataset(
        coords={
            "component": ("component", list(APEX_STATE), {"long_name": "state component"}),
            "sample": (
                "sample",
                np.linspace(0.0, 1.0, n),
                {"units": "1", "long_name": "normalised stance time"},
            ),
        }
    )
    ds["apex_state"] = ("component", bg.apex, {"long_name": "fixed-point apex state"})
    ds["theta_l_td_deg"] = (
        (),
        math.degrees(bg.theta_l),
        {"units": "degree", "long_name": "leg angle at touch-down"},
    )
    ds["theta_vp_deg"] = (
        (),
        math.degrees(bg.theta_vp),
        {"units": "degree", "long_name": "VP angle"},
    )
    ds["r_vp_m"] = ((), bg.r_vp, {"units": "m", "long_name": "VP radius"})
    ds["speed_m_per_s"] = (
        (),
        float(bg.apex[3]),
        {"units": "m s-1", "long_name": "apex forward speed"},
    )
    ds["damping_n_s_per_m2"] = (
        (),
        prm.damping_n_s_per_m2,
        {"units": "N s m-2", "long_name": "bilinear damper coefficient c"},
    )
    ds["fixed_point_residual"] = (
        (),
        bg.residual,
        {"units": "1", "long_name": "max |P(apex) - apex| over z, theta, xdot, thetadot (SI)"},
    )
    ds["status"] = ((), bg.status, {"long_name": STATUS_LONG_NAME})
    ds["status_reason"] = ((), bg.reason or "none", {"long_name": "why the search failed"})
    ok = bg.step is not None and bg.step.ok
    q = step_quantities(bg.step, prm) if ok else dict.fromkeys(STEP_VARIABLES, math.nan)
    for name, (units, long_name) in STEP_VARIABLES.items():
        if name not in ds:
            ds[name] = ((), q[name], {"units": units, "long_name": long_name})
    series = stance_series(bg.step, prm) if ok else {}
    for name, (units, long_name) in SERIES_VARIABLES.items():
        ds[name] = (
            "sample",
            series.get(name, np.full(n, np.nan)),
            {"units": units, "long_name": long_name},
        )
    cons = prm.inertia_kgm2 * bg.apex[5] - bg.r_vp * prm.mass_kg * bg.apex[3]
    ds["conserved_momentum"] = (
        (),
        cons,
        {"units": "kg m2 s-1", "long_name": "J thetadot - r_vp m xdot (conserved for VP below)"},
    )
    ds = split_components(ds, "apex_state", units=_COMPONENT_UNITS)
    ds.attrs.update(
        title="TSLIP base gait (periodic apex-to-apex solution)",
        model_parameters=_attrs_json(prm.as_dict()),
        tuned=",".join(bg.tuned),
    )
    return ds


def unpack_base_gait(ds: xr.Dataset, model: ModelSettings) -> BaseGait:
    """Rebuild the :class:`BaseGait` from ``base_gait.nc`` (the step is re-simulated).

    A base gait stored as not converged keeps its status (the step-down runs then record
    ``base_gait_<status>`` instead of failing the workflow).
    """
    prm = TSLIPParams(**json.loads(ds.attrs["model_parameters"]))
    apex = np.asarray(join_components(ds, "apex_state", APEX_STATE).values, dtype=float)
    theta_l = math.radians(float(ds["theta_l_td_deg"]))
    theta_vp = math.radians(float(ds["theta_vp_deg"]))
    r_vp = float(ds["r_vp_m"])
    status = str(ds["status"].values)
    res = step(
        apex,
        params=prm,
        theta_l=theta_l,
        r_vp=r_vp,
        theta_vp=theta_vp,
        settings=solver_settings(model),
        limits=fall_limits(model),
        n_samples=int(model.n_normalised),
    )
    resid = float(np.max(np.abs((res.next_apex - apex)[[1, 2, 3, 5]])))
    if status == "ok" and not resid < 1e-9:
        status = "not_converged"
    reason = "" if status == "ok" else str(ds["status_reason"].values)
    return BaseGait(
        status,
        reason,
        apex,
        theta_l,
        r_vp,
        theta_vp,
        prm,
        resid,
        trunk_excursion(res) if res.ok else math.nan,
        tuple(ds.attrs["tuned"].split(",")),
        res,
    )


def apex_deviations(
    apex: np.ndarray, fixed_point: np.ndarray, *, z_ground: np.ndarray, l0: float, g: float
) -> np.ndarray:
    """:func:`vprun.tslip.stepdown.apex_deviation` of many apex states (rows) at once."""
    apex = np.atleast_2d(apex)
    d = np.stack(
        [
            (apex[:, 1] - z_ground - fixed_point[1]) / l0,
            (apex[:, 3] - fixed_point[3]) / math.sqrt(g * l0),
            apex[:, 2] - fixed_point[2],
            (apex[:, 5] - fixed_point[5]) / math.sqrt(g / l0),
        ]
    )
    return np.max(np.abs(d), axis=0)


def _run_arrays(run: GaitRun, base: BaseGait, *, n_steps: int, n_samples: int):
    """Per-step arrays (length n_steps + 1, steps -1 ... n_steps-1) of one gait run."""
    prm = base.params
    n_total = n_steps + 1
    n_run = len(run.steps)
    q, series = gait_quantities(run.steps, prm, n_rows=n_total, n_samples=n_samples)
    states = {k: np.full((n_total, 6), np.nan) for k in ("apex", "touchdown", "takeoff")}
    step_status = np.array(["not_run"] * n_total, dtype=object)
    step_reason = np.array(["none"] * n_total, dtype=object)
    deviation = np.full(n_total, np.nan)
    if n_run:
        for key in states:
            states[key][:n_run] = [getattr(res, key) for res in run.steps]
        step_status[:n_run] = [res.status for res in run.steps]
        step_reason[:n_run] = [res.reason or "none" for res in run.steps]
        deviation[:n_run] = apex_deviations(
            states["apex"][:n_run],
            base.apex,
            z_ground=np.array([res.z_ground for res in run.steps]),
            l0=prm.leg_length_m,
            g=prm.gravity_m_per_s2,
        )
    return q, states, step_status, step_reason, deviation, series


def pack_stepdown(
    run: GaitRun, base: BaseGait, model: ModelSettings, stepdown: StepdownSettings
) -> xr.Dataset:
    """One step-down gait: per-step quantities, states, stance series, status and recovery."""
    n_steps = int(stepdown.n_steps)
    n = int(model.n_normalised)
    q, states, st, reason, dev, series_rows = _run_arrays(run, base, n_steps=n_steps, n_samples=n)
    measure = recovery_measure(
        run,
        base.apex,
        tol=float(stepdown.recovery_tol),
        l0=base.params.leg_length_m,
        g=base.params.gravity_m_per_s2,
    )
    rec = None if measure.recovery_step < 0 else measure.recovery_step
    steps = np.arange(-1, n_steps)
    coords = {
        "step": ("step", steps, {"units": "1", "long_name": "step index (-1 unperturbed, 0 drop)"}),
        "sample": (
            "sample",
            np.linspace(0.0, 1.0, n),
            {"units": "1", "long_name": "normalised stance time"},
        ),
        "component": ("component", list(APEX_STATE), {"long_name": "state component"}),
    }
    v: dict[str, Any] = {}
    for name, (units, long_name) in STEP_VARIABLES.items():
        v[name] = ("step", q[name], {"units": units, "long_name": long_name})
    v["apex_deviation"] = (
        "step",
        dev,
        {
            "units": "1",
            "long_name": "dimensionless max-norm distance of the apex from the fixed point",
        },
    )
    v["step_status"] = ("step", st.astype(str), {"long_name": "status of each step"})
    v["step_reason"] = ("step", reason.astype(str), {"long_name": "reason of a failed step"})
    for name, (units, long_name) in SERIES_VARIABLES.items():
        v[name] = (("step", "sample"), series_rows[name], {"units": units, "long_name": long_name})
    v["status"] = ((), run.status, {"long_name": STATUS_LONG_NAME})
    v["status_reason"] = ((), run.reason or "none", {"long_name": "reason of a fall or failure"})
    v["failed_step"] = (
        (),
        np.int64(-999 if run.failed_step is None else run.failed_step),
        {"units": "1", "long_name": "step where the gait failed (-999: none)"},
    )
    v["recovered_at_step"] = (
        (),
        np.int64(-1 if rec is None else rec),
        {
            "units": "1",
            "long_name": "first step from which the apex stays within recovery_tol (-1: never)",
        },
    )
    v.update(recovery_variables(measure))
    v["dz_m"] = (
        (),
        run.dz,
        {"units": "m", "long_name": "terrain step height at step 0 (negative: down)"},
    )
    v["ground_z_m"] = (
        "step",
        np.array(
            [0.0] + [r.z_ground for r in run.steps[1:]] + [np.nan] * (n_steps + 1 - len(run.steps))
        )
        if run.steps
        else np.full(n_steps + 1, np.nan),
        {"units": "m", "long_name": "ground height of the step's contact"},
    )
    coords.pop("component")
    # one Dataset construction (each assign merges and copies the whole dataset again), in the
    # files' variable order: the data variables, the coordinates, then the states
    v.update(coords)
    # the states, one variable per component: the layout of outputs.split_components
    parts = {}
    for key, label in (
        ("apex", "apex state at the start of the step"),
        ("touchdown", "state at touch-down"),
        ("takeoff", "state at take-off"),
    ):
        for i, comp in enumerate(APEX_STATE):
            parts[f"{key}_state_{comp}"] = (
                "step",
                states[key][:, i].copy(),
                {"units": _COMPONENT_UNITS[comp], "long_name": f"{label}: {comp}"},
            )
    v.update(parts)
    ds = dataset_of(v)
    ds.attrs.update(
        title=f"TSLIP gait over a terrain step of {run.dz:+.2f} m ({run.terrain})",
        terrain=run.terrain,
        pothole_steps=int(run.pothole_steps),
        model_parameters=_attrs_json(base.params.as_dict()),
        controller=_attrs_json(run.controller.as_dict()),
    )
    return ds


def dataset_of(variables: dict[str, tuple]) -> xr.Dataset:
    """``xarray.Dataset(data_vars=variables)``, built directly.

    ``variables`` maps names to ``(dims, data, attrs)``; a variable named after its only
    dimension becomes that dimension's index coordinate, as the public constructor makes it.
    The public constructor's merge and alignment of the variables (each one copied and checked
    against the others) cost about 0.6 ms of its 0.8 ms for a step-down gait's 79 variables;
    here every variable is made once and the dataset is assembled by xarray's own
    ``Dataset._construct_direct``. The result is identical to the public constructor's
    (``tests/test_tslip_postprocessing.py`` checks it, with the order of variables and
    dimensions).
    """
    made: dict[str, xr.Variable] = {}
    indexes: dict[str, PandasIndex] = {}
    dims: dict[str, int] = {}
    for name, (var_dims, data, attrs) in variables.items():
        var = xr.Variable(var_dims, data, attrs)
        if var.dims == (name,):
            index = PandasIndex.from_variables({name: var}, options={})
            indexes[name] = index
            var = index.create_variables({name: var})[name]
        for dim, size in zip(var.dims, var.shape, strict=True):
            if dims.setdefault(dim, size) != size:
                raise ValueError(f"dimension {dim!r} has sizes {dims[dim]} and {size}")
        made[name] = var
    return xr.Dataset._construct_direct(made, set(indexes), dims, None, indexes)


def recovery_variables(measure, dims: tuple[str, ...] = ()) -> dict[str, Any]:
    """NetCDF variables of a :class:`vprun.tslip.recovery.RecoveryMeasure` (scalars, or arrays
    over ``dims`` when ``measure`` is a dict of arrays)."""
    m = measure.as_dict() if hasattr(measure, "as_dict") else measure

    def arr(key, dtype):
        return np.asarray(m[key], dtype=dtype)

    return {
        "recovery_status": (dims, arr("status", str), {"long_name": RECOVERY_STATUS_LONG_NAME}),
        "fall_reason": (
            dims,
            arr("fall_reason", str),
            {"long_name": "why the gait fell or failed (none: it did not)"},
        ),
        "fall_step": (
            dims,
            arr("fall_step", np.int64),
            {"units": "1", "long_name": "step of the fall (-999: none)"},
        ),
        "final_deviation": (
            dims,
            arr("final_deviation", float),
            {
                "units": "1",
                "long_name": "apex deviation from the fixed point at the last apex reached",
            },
        ),
        "max_deviation": (
            dims,
            arr("max_deviation", float),
            {"units": "1", "long_name": "largest apex deviation from the fixed point"},
        ),
        "convergence_rate": (
            dims,
            arr("convergence_rate", float),
            {
                "units": "1",
                "long_name": "rho of a geometric fit d_i ~ C rho^i of the apex deviation's decay",
            },
        ),
        "steps_to_1e_2": (
            dims,
            arr("steps_to_1e_2", np.int64),
            {
                "units": "1",
                "long_name": "first step after which the apex deviation stays below 1e-2 (-1: never)",
            },
        ),
        "steps_to_1e_4": (
            dims,
            arr("steps_to_1e_4", np.int64),
            {
                "units": "1",
                "long_name": "first step after which the apex deviation stays below 1e-4 (-1: never)",
            },
        ),
    }


def combine_stepdown(per_drop: Sequence[xr.Dataset]) -> xr.Dataset:
    """Stack the per-drop results along a ``dz_m`` dimension (sorted, closest to 0 first)."""
    parts = sorted(per_drop, key=lambda d: -float(d["dz_m"]))
    # strings as objects, so that concatenation never truncates them to the first part's width
    parts = [
        d.assign({v: d[v].astype(object) for v in d.data_vars if d[v].dtype.kind in "US"})
        for d in parts
    ]
    ctrl = [json.loads(d.attrs["controller"]) for d in parts]
    out = xr.concat(
        [d.drop_vars("dz_m").expand_dims(dz_m=[float(d["dz_m"])]) for d in parts],
        dim="dz_m",
        combine_attrs="drop_conflicts",
    )
    out["dz_m"].attrs.update(units="m", long_name="terrain step height at step 0 (negative: down)")
    for v in out.data_vars:
        if out[v].dtype == object:
            out[v] = out[v].astype(str)
    out.attrs["title"] = "TSLIP step-down gaits"
    out.attrs["controller_per_dz"] = _attrs_json(
        {f"{float(d['dz_m']):+.2f}": c for d, c in zip(parts, ctrl, strict=True)}
    )
    return out
