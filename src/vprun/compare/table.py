"""The numbers of the discussion "Experiments vs. model", experiment and model side by side.

``results/tables/exp_vs_model.{csv,md}``. Definitions (both sides alike):

* curve quantities are read off the curves the figures show: for the experiment the mean across
  subjects of the per-subject mean curves (:mod:`vprun.compare.curves`), for the model the curve
  of the simulated step; CoM height maximum and minimum in stance (m); forward speed at
  touch-down (first sample) and its drop in stance, touch-down minus the minimum in stance
  (m/s, and % of the touch-down value); trunk excursion = max - min in stance (deg); peak
  vertical GRF and peak magnitude of the horizontal GRF (BW); kinetic-energy drop = touch-down
  minus minimum in stance, % of the touch-down value (CoM translation, |v|^2 / 2);
* impulses are normalised by BW sqrt(l/g) (l: leg length, subjects.csv / model l0): net vertical
  impulse = the integral of the vertical GRF over stance; braking (its magnitude) and
  propulsion horizontal impulses. Experiment: per trial from ``results/exp/stances.csv`` (sum of
  the braking and propulsion vertical impulses for the net vertical one), median over the
  subject's trials, then mean across subjects (as Table 1); model: the per-step quantities of
  the step-down dataset (exact momentum changes).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
import xarray as xr

from vprun.compare.curves import EXPERIMENT_STEP, model_curves, select_dz
from vprun.compare.paper import PAPER_VALUES
from vprun.constants import DROP_CONDITIONS, VP_CONDITIONS

__all__ = [
    "PAIRS",
    "QUANTITIES",
    "TABLE_COLUMNS",
    "curve_metrics",
    "experiment_impulses",
    "model_impulses",
    "comparison_table",
    "render_markdown",
]

#: (experimental condition, simulated step) rows: level running, then the perturbed step
#: (V0 with step -1; V10 and C10, the drop conditions, with steps 0 and 1)
PAIRS: tuple[tuple[str, int], ...] = (
    *((c, -1) for c in VP_CONDITIONS if c not in DROP_CONDITIONS),
    *((c, s) for c in DROP_CONDITIONS for s in (0, 1)),
)

#: quantity -> (unit, description, decimals in the Markdown table)
QUANTITIES: dict[str, tuple[str, str, int]] = {
    "com_height_max_m": ("m", "CoM height, maximum in stance", 3),
    "com_height_min_m": ("m", "CoM height, minimum in stance", 3),
    "speed_td_m_per_s": ("m/s", "forward CoM speed at touch-down", 2),
    "speed_drop_m_per_s": ("m/s", "forward-speed drop in stance (touch-down - minimum)", 3),
    "speed_drop_pct": ("%", "forward-speed drop in stance, % of touch-down", 1),
    "trunk_excursion_deg": ("deg", "trunk angular excursion in stance (max - min)", 1),
    "peak_grf_z_bw": ("BW", "peak vertical GRF", 2),
    "peak_grf_x_bw": ("BW", "peak magnitude of the horizontal GRF", 2),
    "impulse_z_norm": ("BW sqrt(l/g)", "net vertical impulse (normalised)", 3),
    "impulse_brake_x_norm": (
        "BW sqrt(l/g)",
        "horizontal braking impulse, magnitude (normalised)",
        3,
    ),
    "impulse_prop_x_norm": ("BW sqrt(l/g)", "horizontal propulsion impulse (normalised)", 3),
    "kinetic_energy_drop_pct": ("%", "CoM kinetic-energy drop in stance, % of touch-down", 1),
}
_IMPULSES = ("impulse_z_norm", "impulse_brake_x_norm", "impulse_prop_x_norm")

TABLE_COLUMNS = [
    "quantity",
    "description",
    "unit",
    "experiment_condition",
    "experiment_n_subjects",
    "experiment_value",
    "model_step",
    "model_dz_m",
    "model_value",
    "paper_experiment",
    "paper_model",
    "paper_source",
    "model_terrain",
]

#: ``model_terrain`` of the rows: the paper's step-down (the ground stays low), or the
#: experiment's pothole (down at step 0, back up after it; ``results/sim/pothole.nc``)
MODEL_TERRAINS = ("step_down", "pothole")


def _drop(values: np.ndarray) -> tuple[float, float]:
    """(first - minimum, (first - minimum) / first * 100) of a stance curve; NaN if undefined."""
    v = np.asarray(values, dtype=float)
    if v.size == 0 or not np.isfinite(v[0]) or not np.isfinite(v).any():
        return math.nan, math.nan
    d = float(v[0] - np.nanmin(v))
    return d, (100.0 * d / float(v[0]) if v[0] != 0 else math.nan)


def _range(values: np.ndarray) -> tuple[float, float]:
    v = np.asarray(values, dtype=float)
    if not np.isfinite(v).any():
        return math.nan, math.nan
    return float(np.nanmax(v)), float(np.nanmin(v))


def curve_metrics(
    *,
    com_height_m: np.ndarray,
    com_vx_m_per_s: np.ndarray,
    trunk_angle_deg: np.ndarray,
    kinetic_energy_j_per_kg: np.ndarray,
    grf_x_bw: np.ndarray,
    grf_z_bw: np.ndarray,
) -> dict[str, float]:
    """The curve quantities of :data:`QUANTITIES` from one set of stance curves.

    All curves are sampled over normalised stance, the first sample at touch-down; NaN samples
    are ignored (a curve that is NaN at touch-down gives NaN drops).

    Returns
    -------
    dict
        ``com_height_max_m, com_height_min_m`` (m), ``speed_td_m_per_s, speed_drop_m_per_s``
        (m/s), ``speed_drop_pct`` (%), ``trunk_excursion_deg`` (deg), ``peak_grf_z_bw,
        peak_grf_x_bw`` (BW, the latter of |GRF_x|), ``kinetic_energy_drop_pct`` (%).
    """
    hmax, hmin = _range(com_height_m)
    vx = np.asarray(com_vx_m_per_s, dtype=float)
    dv, dv_pct = _drop(vx)
    tmax, tmin = _range(trunk_angle_deg)
    _, dke_pct = _drop(kinetic_energy_j_per_kg)
    gz_max, _ = _range(grf_z_bw)
    gx_max, _ = _range(np.abs(np.asarray(grf_x_bw, dtype=float)))
    return {
        "com_height_max_m": hmax,
        "com_height_min_m": hmin,
        "speed_td_m_per_s": float(vx[0]) if vx.size else math.nan,
        "speed_drop_m_per_s": dv,
        "speed_drop_pct": dv_pct,
        "trunk_excursion_deg": tmax - tmin,
        "peak_grf_z_bw": gz_max,
        "peak_grf_x_bw": gx_max,
        "kinetic_energy_drop_pct": dke_pct,
    }


_METRIC_ARGS = (
    "com_height_m",
    "com_vx_m_per_s",
    "trunk_angle_deg",
    "kinetic_energy_j_per_kg",
    "grf_x_bw",
    "grf_z_bw",
)


def experiment_impulses(
    stances: pd.DataFrame, /, *, conditions: Sequence[str], step: int = EXPERIMENT_STEP
) -> pd.DataFrame:
    """Normalised impulses per condition: per-subject median over trials, then mean over subjects.

    Parameters
    ----------
    stances : pandas.DataFrame
        ``results/exp/stances.csv``: one row per trial and step with ``subject, condition, step,
        impulse_brake_x_norm`` (signed, < 0), ``impulse_brake_z_norm, impulse_prop_x_norm,
        impulse_prop_z_norm``.
    conditions : sequence of str
    step : int

    Returns
    -------
    pandas.DataFrame
        Index ``condition``; columns ``impulse_z_norm`` (braking + propulsion vertical),
        ``impulse_brake_x_norm`` (magnitude), ``impulse_prop_x_norm`` and ``n_subjects`` (subjects
        with a finite value of every impulse); NaN where no subject has one.
    """
    need = [
        "subject",
        "condition",
        "step",
        "impulse_brake_x_norm",
        "impulse_brake_z_norm",
        "impulse_prop_x_norm",
        "impulse_prop_z_norm",
    ]
    missing = [c for c in need if c not in stances.columns]
    if missing:
        raise ValueError(f"the stance table lacks the columns {', '.join(missing)}")
    s = stances[
        (stances["step"].astype(int) == int(step)) & stances["condition"].isin(list(conditions))
    ]
    per_trial = pd.DataFrame(
        {
            "subject": s["subject"].astype(str),
            "condition": s["condition"].astype(str),
            "impulse_z_norm": s["impulse_brake_z_norm"].astype(float)
            + s["impulse_prop_z_norm"].astype(float),
            "impulse_brake_x_norm": s["impulse_brake_x_norm"].astype(float).abs(),
            "impulse_prop_x_norm": s["impulse_prop_x_norm"].astype(float),
        }
    ).dropna()
    per_subject = per_trial.groupby(["condition", "subject"])[list(_IMPULSES)].median()
    out = per_subject.groupby(level="condition").mean()
    out["n_subjects"] = per_subject.groupby(level="condition").size()
    out = out.reindex(list(conditions))
    out["n_subjects"] = out["n_subjects"].fillna(0).astype(int)
    return out


def model_impulses(stepdown: xr.Dataset, /, *, dz: float, steps: Sequence[int]) -> pd.DataFrame:
    """Normalised impulses of the simulated steps (index ``step``; braking as a magnitude)."""
    run = select_dz(stepdown, dz=dz)
    for v in _IMPULSES:
        if v not in run.variables:
            raise ValueError(f"the step-down dataset lacks {v}")
    d = run.sel(step=list(steps))
    return pd.DataFrame(
        {
            "impulse_z_norm": d["impulse_z_norm"].values.astype(float),
            "impulse_brake_x_norm": np.abs(d["impulse_brake_x_norm"].values.astype(float)),
            "impulse_prop_x_norm": d["impulse_prop_x_norm"].values.astype(float),
        },
        index=pd.Index([int(s) for s in steps], name="step"),
    )


def _curves_at(curves: xr.Dataset, prefix: str, suffix: str, **sel) -> dict[str, np.ndarray]:
    return {k: curves[f"{prefix}{k}{suffix}"].sel(**sel).values for k in _METRIC_ARGS}


def comparison_table(
    curves: xr.Dataset,
    stances: pd.DataFrame,
    stepdown: xr.Dataset,
    /,
    *,
    dz: float,
    pairs: Sequence[tuple[str, int]] = PAIRS,
    paper: Mapping[str, Mapping[str, Mapping[str | int, float] | str]] = PAPER_VALUES,
    pothole: xr.Dataset | None = None,
) -> pd.DataFrame:
    """Tidy comparison table: one row per quantity and (condition, step) pair.

    Parameters
    ----------
    curves : xarray.Dataset
        :func:`vprun.compare.curves.comparison_curves` output (``results/compare/curves.nc``).
    stances : pandas.DataFrame
        ``results/exp/stances.csv`` (impulses per trial).
    stepdown : xarray.Dataset
        Step-down dataset containing the drop ``dz`` (per-step impulses).
    dz : float
        Step-down height of the model rows (m).
    pairs : sequence of (condition, step)
    paper : mapping
        Reference values (:data:`vprun.compare.paper.PAPER_VALUES`).
    pothole : xarray.Dataset, optional
        The simulated pothole (``results/sim/pothole.nc``, a single-run dataset of depth
        ``dz``): its steps are added as rows with ``model_terrain = "pothole"`` beside the same
        experiment values (the experiment's lowered plate is a pothole: the runner steps back
        up after it); the paper's model values are left empty for these rows.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`TABLE_COLUMNS`, values in the units of the ``unit`` column.
    """
    if not pairs:
        raise ValueError("pairs must not be empty")
    conditions = list(dict.fromkeys(c for c, _ in pairs))
    steps = list(dict.fromkeys(s for _, s in pairs))
    for c in conditions:
        if c not in curves["condition"].values:
            raise ValueError(f"condition {c} is not in the curves dataset")
    for s in steps:
        if s not in curves["step"].values:
            raise ValueError(f"step {s} is not in the curves dataset")
    exp_metrics = {
        c: curve_metrics(**_curves_at(curves, "exp_", "_mean", condition=c)) for c in conditions
    }
    mod_metrics = {s: curve_metrics(**_curves_at(curves, "model_", "", step=s)) for s in steps}
    exp_imp = experiment_impulses(
        stances,
        conditions=conditions,
        step=int(curves.attrs.get("experiment_step", EXPERIMENT_STEP)),
    )
    mod_imp = model_impulses(stepdown, dz=dz, steps=steps)
    n_curve = {c: int(curves["exp_n_subjects"].sel(condition=c)) for c in conditions}
    models = {"step_down": (mod_metrics, mod_imp)}
    if pothole is not None:
        hole = model_curves(pothole, dz=dz, steps=steps)
        models["pothole"] = (
            {
                s: curve_metrics(**{k: hole[k].sel(step=s).values for k in _METRIC_ARGS})
                for s in steps
            },
            model_impulses(pothole, dz=dz, steps=steps),
        )
    rows = []
    for q, (unit, desc, _) in QUANTITIES.items():
        ref = paper.get(q, {"experiment": {}, "model": {}, "source": ""})
        for terrain, (metrics, imp) in models.items():
            for c, s in pairs:
                if q in _IMPULSES:
                    ev, n = float(exp_imp.loc[c, q]), int(exp_imp.loc[c, "n_subjects"])
                    mv = float(imp.loc[s, q])
                else:
                    ev, n, mv = exp_metrics[c][q], n_curve[c], metrics[s][q]
                paper_model = ref["model"].get(s, math.nan) if terrain == "step_down" else math.nan
                rows.append(
                    [
                        q,
                        desc,
                        unit,
                        c,
                        n,
                        ev,
                        int(s),
                        float(dz),
                        mv,
                        ref["experiment"].get(c, math.nan),
                        paper_model,
                        ref["source"],
                        terrain,
                    ]
                )
    return pd.DataFrame(rows, columns=TABLE_COLUMNS)


def _fmt(value: float, decimals: int) -> str:
    return "–" if not np.isfinite(value) else f"{value:.{decimals}f}"


def _fmt_paper(value: float) -> str:
    return "–" if not np.isfinite(value) else f"{value:g}"


def render_markdown(table: pd.DataFrame, /) -> str:
    """The comparison table as Markdown: one block of rows per quantity, paper values in brackets."""
    missing = [c for c in TABLE_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"the table lacks the columns {', '.join(missing)}")
    head = ["Quantity", "Unit", "Experiment", "value (paper)", "Model step", "value (paper)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    sources = []
    for q, group in table.groupby("quantity", sort=False):
        dec = QUANTITIES.get(q, ("", "", 3))[2]
        sources.append((group["description"].iloc[0], group["paper_source"].iloc[0]))
        for k, r in enumerate(group.itertuples(index=False)):
            label = f"{r.description} [{len(sources)}]" if k == 0 else ""
            lines.append(
                "| "
                + " | ".join(
                    [
                        label,
                        r.unit if k == 0 else "",
                        f"{r.experiment_condition} (n = {r.experiment_n_subjects})",
                        f"{_fmt(r.experiment_value, dec)} ({_fmt_paper(r.paper_experiment)})",
                        f"{r.model_step:d}"
                        + (
                            " (pothole)"
                            if getattr(r, "model_terrain", "step_down") == "pothole"
                            else ""
                        ),
                        f"{_fmt(r.model_value, dec)} ({_fmt_paper(r.paper_model)})",
                    ]
                )
                + " |"
            )
    dz = float(table["model_dz_m"].iloc[0]) if len(table) else math.nan
    lines += [
        "",
        f"Experiment: step 0 of each condition, mean across the n subjects (curve "
        f"quantities from the mean curve of the per-subject mean curves; impulses: "
        f"per-subject median over trials, then mean). Model: steps -1, 0, 1 of the "
        f"{dz * 100:+.0f} cm step-down, and (pothole) of the simulated pothole of the same depth "
        f"(back up after it, as the experiment's lowered plate) where present. Values in brackets: the paper's discussion "
        f"(section 4.3; – where it gives none).",
        "",
    ]
    lines += [f'[{i}] {desc}: "{src}"' for i, (desc, src) in enumerate(sources, start=1)]
    return "\n".join(lines) + "\n"
