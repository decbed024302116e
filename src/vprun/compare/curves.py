"""Stance curves of the experiment and of the model in common variables (paper section 4.3).

The comparison variables (:data:`CURVE_VARIABLES`) are defined the same way on both sides:

* CoM height above the ground of the step: the plate surface in the experiment (step 0 stands on
  the lowered plate in V10 and C10), the ground at ``dz`` in the model (steps 0 and later);
* horizontal CoM velocity;
* trunk angle from the vertical in degrees, counter-clockwise positive, i.e. forward lean
  negative (the experiment's gamma = atan2(L5x - C7x, C7z - L5z) and the model's theta agree);
* CoM kinetic energy per body mass, |v_CoM|^2 / 2 (J/kg): translation only, as the experiment
  measures it (the model's stored ``kinetic_energy_j`` also holds the trunk rotation, so the
  model side is computed from its CoM velocities);
* CoM potential energy per body mass, g h with h the CoM height above (J/kg): each side's
  stored ``m g h`` divided by its mass;
* GRF in body weights.

Experiment aggregation (the paper's footnote to figure 11): per subject the mean (or median)
over that subject's trials of a condition, then mean, standard deviation (ddof 1) and standard
error (s.d. / sqrt(N), N = subjects with data) across subjects.

Why this size (about 420 lines): one job, the same comparison variables on both sides. The
definitions above and :data:`CURVE_VARIABLES` are the contract between the experiment half
(:func:`experiment_trial_curves`, :func:`subject_curves`, :func:`across_subjects`) and the model
half (:func:`model_curves`); split apart, the two halves could drift from one definition.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from vprun.constants import VP_CONDITIONS

__all__ = [
    "CONDITIONS",
    "MODEL_STEPS",
    "EXPERIMENT_STEP",
    "CURVE_VARIABLES",
    "STATISTICS",
    "experiment_trial_curves",
    "subject_curves",
    "across_subjects",
    "model_curves",
    "select_dz",
    "comparison_curves",
]

#: experimental conditions compared with the model (paper figure 11)
CONDITIONS: tuple[str, ...] = VP_CONDITIONS
#: simulated steps compared (step -1 is the unperturbed gait, 0 the drop, 1 the next one)
MODEL_STEPS: tuple[int, ...] = (-1, 0, 1)
#: the experimental step compared (plate 2: the perturbed contact in V10 and C10)
EXPERIMENT_STEP = 0
#: ways to reduce one subject's trials to one curve
STATISTICS = ("mean", "median")

#: comparison variable -> (units, long_name)
CURVE_VARIABLES: dict[str, tuple[str, str]] = {
    "com_height_m": ("m", "CoM height above the ground of the step"),
    "com_vx_m_per_s": ("m s-1", "horizontal CoM velocity"),
    "trunk_angle_deg": (
        "degree",
        "trunk angle from the vertical (ccw positive, forward lean negative)",
    ),
    "kinetic_energy_j_per_kg": ("J kg-1", "CoM kinetic energy per body mass, |v|^2 / 2"),
    "potential_energy_j_per_kg": ("J kg-1", "CoM potential energy per body mass, g h"),
    "grf_x_bw": ("1", "horizontal GRF on the runner in body weights"),
    "grf_z_bw": ("1", "vertical GRF on the runner in body weights"),
}

_EXP_REQUIRED = (
    "trial_present",
    "mass_kg",
    "norm_com_height_m",
    "norm_com_vx_m_per_s",
    "norm_trunk_angle_rad",
    "norm_kinetic_energy_j",
    "norm_potential_energy_j",
    "norm_grf_x_bw",
    "norm_grf_z_bw",
)
_MODEL_REQUIRED = (
    "com_z_m",
    "com_xdot_m_per_s",
    "com_zdot_m_per_s",
    "trunk_angle_deg",
    "potential_energy_j",
    "grf_x_bw",
    "grf_z_bw",
    "step_status",
)


def _check_variables(ds: xr.Dataset, names: Sequence[str], what: str) -> None:
    missing = [n for n in names if n not in ds.variables]
    if missing:
        raise ValueError(f"{what} lacks the variables {', '.join(missing)}")


def _attach(data: dict[str, np.ndarray], dims: tuple[str, ...], coords) -> xr.Dataset:
    return xr.Dataset(
        {
            k: (dims, v, {"units": CURVE_VARIABLES[k][0], "long_name": CURVE_VARIABLES[k][1]})
            for k, v in data.items()
        },
        coords=coords,
    )


def experiment_trial_curves(ds: xr.Dataset, /, *, step: int = EXPERIMENT_STEP) -> xr.Dataset:
    """Comparison variables of every trial of one subject at one step.

    Parameters
    ----------
    ds : xarray.Dataset
        A preprocessed subject (``results/exp/preprocessed/{subject}.nc``): dims ``condition``,
        ``trial``, ``step``, ``phase`` (percent of stance); ``norm_*`` stance-normalised series
        in SI units, ``mass_kg`` and ``trial_present`` per (condition, trial).
    step : int
        -1 (plate 1) or 0 (plate 2).

    Returns
    -------
    xarray.Dataset
        Dims ``(condition, trial, phase)``, the variables of :data:`CURVE_VARIABLES` (NaN in
        padding slots), and ``trial_present`` per (condition, trial).
    """
    _check_variables(ds, _EXP_REQUIRED, "the preprocessed subject dataset")
    if step not in ds["step"].values:
        raise ValueError(
            f"step {step} is not in the subject dataset (steps {list(ds['step'].values)})"
        )
    d = ds.sel(step=step)
    present = d["trial_present"].values.astype(bool)
    mass = d["mass_kg"].values.astype(float)
    if np.any(~(mass[present] > 0)):
        raise ValueError("mass_kg must be positive for every trial")
    m = np.where(present, mass, np.nan)[:, :, None]
    data = {
        "com_height_m": d["norm_com_height_m"].values.astype(float),
        "com_vx_m_per_s": d["norm_com_vx_m_per_s"].values.astype(float),
        "trunk_angle_deg": np.degrees(d["norm_trunk_angle_rad"].values.astype(float)),
        "kinetic_energy_j_per_kg": d["norm_kinetic_energy_j"].values.astype(float) / m,
        "potential_energy_j_per_kg": d["norm_potential_energy_j"].values.astype(float) / m,
        "grf_x_bw": d["norm_grf_x_bw"].values.astype(float),
        "grf_z_bw": d["norm_grf_z_bw"].values.astype(float),
    }
    data = {k: np.where(present[:, :, None], v, np.nan) for k, v in data.items()}
    out = _attach(
        data,
        ("condition", "trial", "phase"),
        {
            "condition": d["condition"].values,
            "trial": d["trial"].values,
            "phase": d["phase"].values,
        },
    )
    out["phase"].attrs.update(units="percent", long_name="percent of stance")
    out["trial_present"] = d["trial_present"]
    return out


def _finite_stat(values: np.ndarray, /, *, statistic: str) -> np.ndarray:
    """Mean or median over axis 0 of the finite entries (NaN where there is none), no warnings."""
    finite = np.isfinite(values)
    count = finite.sum(axis=0)
    if statistic == "mean":
        total = np.where(finite, values, 0.0).sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(count > 0, total / np.maximum(count, 1), np.nan)
    # median: NaN sorts last; pick the middle of the finite part
    srt = np.sort(np.where(finite, values, np.inf), axis=0)
    lo = np.take_along_axis(srt, np.maximum((count - 1) // 2, 0)[None], axis=0)[0]
    hi = np.take_along_axis(srt, np.maximum(count // 2, 0)[None], axis=0)[0]
    return np.where(count > 0, 0.5 * (lo + hi), np.nan)


def subject_curves(
    ds: xr.Dataset,
    /,
    *,
    conditions: Sequence[str] = CONDITIONS,
    step: int = EXPERIMENT_STEP,
    statistic: str = "mean",
) -> xr.Dataset:
    """One curve per condition for one subject: the mean (or median) over its trials.

    Parameters
    ----------
    ds : xarray.Dataset
        A preprocessed subject (see :func:`experiment_trial_curves`).
    conditions : sequence of str
        Conditions to reduce; a condition without trials gets NaN curves and ``n_trials`` 0.
    step : int
        Experimental step (-1 or 0).
    statistic : {"mean", "median"}
        Pointwise reduction over the trials (finite values only).

    Returns
    -------
    xarray.Dataset
        Dims ``(condition, phase)`` with the variables of :data:`CURVE_VARIABLES`, plus
        ``n_trials`` per condition.
    """
    if statistic not in STATISTICS:
        raise ValueError(f"statistic must be one of {STATISTICS}, got {statistic!r}")
    if not conditions:
        raise ValueError("conditions must not be empty")
    trials = experiment_trial_curves(ds, step=step)
    index = trials.indexes["condition"]
    present = trials["trial_present"].values.astype(bool)
    n_phase = trials.sizes["phase"]
    data = {k: np.full((len(conditions), n_phase), np.nan) for k in CURVE_VARIABLES}
    n_trials = np.zeros(len(conditions), dtype=np.int64)
    for i, c in enumerate(conditions):
        if c not in index:
            continue
        sel = present[index.get_loc(c)]
        n_trials[i] = int(sel.sum())
        if n_trials[i]:
            for k in CURVE_VARIABLES:
                rows = trials[k].values[index.get_loc(c)][sel]
                data[k][i] = _finite_stat(rows, statistic=statistic)
    out = _attach(
        data, ("condition", "phase"), {"condition": list(conditions), "phase": trials["phase"]}
    )
    out["n_trials"] = ("condition", n_trials, {"units": "1", "long_name": "trials of the subject"})
    return out


def across_subjects(per_subject: Sequence[xr.Dataset], /) -> xr.Dataset:
    """Mean, standard deviation and standard error across subjects of per-subject curves.

    Parameters
    ----------
    per_subject : sequence of xarray.Dataset
        Outputs of :func:`subject_curves` with the same conditions and phase grid.

    Returns
    -------
    xarray.Dataset
        Dims ``(condition, phase)``: ``<variable>_mean``, ``<variable>_sd`` (ddof 1, NaN for
        fewer than two subjects) and ``<variable>_se`` (= s.d. / sqrt(N)) for every variable of
        :data:`CURVE_VARIABLES`; ``n_subjects`` per condition (subjects with at least one trial).
        Subjects without trials of a condition do not enter it.
    """
    if not per_subject:
        raise ValueError("no subject curves given")
    first = per_subject[0]
    for d in per_subject[1:]:
        if list(d["condition"].values) != list(first["condition"].values):
            raise ValueError("subject curves have different conditions")
        if not np.array_equal(d["phase"].values, first["phase"].values):
            raise ValueError("subject curves have different phase grids")
    has = np.array([d["n_trials"].values > 0 for d in per_subject])  # (subject, condition)
    n_sub = has.sum(axis=0)
    out = xr.Dataset(coords={"condition": first["condition"].values, "phase": first["phase"]})
    for k, (units, long_name) in CURVE_VARIABLES.items():
        stack = np.array([d[k].values for d in per_subject])  # (subject, condition, phase)
        stack = np.where(has[:, :, None], stack, np.nan)
        finite = np.isfinite(stack)
        n = finite.sum(axis=0)
        mean = _finite_stat(stack, statistic="mean")
        dev2 = np.where(finite, (stack - np.where(np.isfinite(mean), mean, 0.0)) ** 2, 0.0).sum(
            axis=0
        )
        with np.errstate(invalid="ignore", divide="ignore"):
            sd = np.where(n >= 2, np.sqrt(dev2 / np.maximum(n - 1, 1)), np.nan)
            se = np.where(n >= 2, sd / np.sqrt(np.maximum(n, 1)), np.nan)
        dims = ("condition", "phase")
        out[f"{k}_mean"] = (
            dims,
            mean,
            {"units": units, "long_name": f"{long_name}: mean across subjects"},
        )
        out[f"{k}_sd"] = (
            dims,
            sd,
            {"units": units, "long_name": f"{long_name}: s.d. across subjects (ddof 1)"},
        )
        out[f"{k}_se"] = (
            dims,
            se,
            {"units": units, "long_name": f"{long_name}: standard error (s.d. / sqrt(N))"},
        )
    out["n_subjects"] = (
        "condition",
        n_sub.astype(np.int64),
        {"units": "1", "long_name": "subjects with trials of the condition"},
    )
    return out


def select_dz(stepdown: xr.Dataset, /, *, dz: float) -> xr.Dataset:
    """The step-down run of height ``dz`` (m) from a combined (``dz_m`` dim) or single-drop dataset."""
    if not (isinstance(dz, int | float) and math.isfinite(dz) and dz < 0):
        raise ValueError(f"dz must be a negative number of metres, got {dz!r}")
    if "dz_m" in stepdown.dims:
        avail = np.asarray(stepdown["dz_m"].values, dtype=float)
        hit = np.flatnonzero(np.isclose(avail, dz, rtol=0.0, atol=1e-9))
        if hit.size == 0:
            raise ValueError(f"dz = {dz} m is not among the simulated drops {avail.tolist()}")
        return stepdown.isel(dz_m=int(hit[0]))
    if "dz_m" not in stepdown.variables:
        raise ValueError("the step-down dataset has neither a dz_m dimension nor a dz_m variable")
    have = float(stepdown["dz_m"])
    if not math.isclose(have, dz, rel_tol=0.0, abs_tol=1e-9):
        raise ValueError(f"the step-down dataset is for dz = {have} m, not {dz} m")
    return stepdown


def model_curves(
    stepdown: xr.Dataset, /, *, dz: float, steps: Sequence[int] = MODEL_STEPS
) -> xr.Dataset:
    """Comparison variables of the simulated steps ``steps`` of the drop ``dz``.

    Parameters
    ----------
    stepdown : xarray.Dataset
        ``results/sim/stepdown.nc`` (dim ``dz``) or one ``results/sim/stepdown/dz_*.nc``: per
        step and normalised stance ``sample`` (0-1) the CoM state relative to the step's ground,
        trunk angle, GRF and potential energy; the model parameters (JSON) in
        ``attrs["model_parameters"]``.
    dz : float
        Step-down height (m, negative).
    steps : sequence of int
        Simulated steps.

    Returns
    -------
    xarray.Dataset
        Dims ``(step, model_phase)`` (``model_phase`` in percent of stance) with the variables of
        :data:`CURVE_VARIABLES` and ``step_status``; NaN curves for a step that did not finish.
    """
    _check_variables(stepdown, _MODEL_REQUIRED, "the step-down dataset")
    run = select_dz(stepdown, dz=dz)
    missing = [s for s in steps if s not in run["step"].values]
    if missing:
        raise ValueError(f"steps {missing} are not in the step-down dataset")
    try:
        mass = float(json.loads(run.attrs["model_parameters"])["mass_kg"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(
            "the step-down dataset has no model_parameters attribute with mass_kg"
        ) from exc
    d = run.sel(step=list(steps))
    xd = d["com_xdot_m_per_s"].values.astype(float)
    zd = d["com_zdot_m_per_s"].values.astype(float)
    data = {
        "com_height_m": d["com_z_m"].values.astype(float),
        "com_vx_m_per_s": xd,
        "trunk_angle_deg": d["trunk_angle_deg"].values.astype(float),
        "kinetic_energy_j_per_kg": 0.5 * (xd * xd + zd * zd),
        "potential_energy_j_per_kg": d["potential_energy_j"].values.astype(float) / mass,
        "grf_x_bw": d["grf_x_bw"].values.astype(float),
        "grf_z_bw": d["grf_z_bw"].values.astype(float),
    }
    phase = 100.0 * np.asarray(d["sample"].values, dtype=float)
    out = _attach(
        data,
        ("step", "model_phase"),
        {"step": np.asarray(steps, dtype=np.int64), "model_phase": phase},
    )
    out["step"].attrs.update(units="1", long_name="simulated step (0: the step-down)")
    out["model_phase"].attrs.update(units="percent", long_name="percent of stance (model)")
    out["step_status"] = (
        "step",
        d["step_status"].values.astype(str),
        {"long_name": "status of the simulated step"},
    )
    return out


def comparison_curves(
    subjects: Sequence[xr.Dataset],
    stepdown: xr.Dataset,
    /,
    *,
    dz: float,
    conditions: Sequence[str] = CONDITIONS,
    experiment_step: int = EXPERIMENT_STEP,
    model_steps: Sequence[int] = MODEL_STEPS,
    statistic: str = "mean",
) -> xr.Dataset:
    """Experiment bands and model curves in one dataset (``results/compare/curves.nc``).

    Experiment variables are named ``exp_<variable>_{mean,sd,se}`` with dims
    ``(condition, phase)``, model variables ``model_<variable>`` with dims
    ``(step, model_phase)``; see :func:`across_subjects` and :func:`model_curves`.
    Subjects without any trial are skipped.
    """
    used = [d for d in subjects if int(d["trial_present"].sum()) > 0]
    if not used:
        raise ValueError("no subject has any usable trial")
    per_subject = [
        subject_curves(d, conditions=conditions, step=experiment_step, statistic=statistic)
        for d in used
    ]
    exp = across_subjects(per_subject)
    model = model_curves(stepdown, dz=dz, steps=model_steps)
    out = xr.Dataset(coords={**exp.coords, **model.coords})
    for name, var in exp.data_vars.items():
        out[f"exp_{name}"] = var
    for name, var in model.data_vars.items():
        out[f"model_{name}"] = var
    out.attrs.update(
        title="Experiment vs. model: stance curves",
        experiment_step=int(experiment_step),
        experiment_within_subject=statistic,
        experiment_across_subjects="mean, s.d. (ddof 1), s.e. = s.d./sqrt(N) over subjects",
        model_dz_m=float(dz),
        n_subjects_used=len(used),
    )
    return out
