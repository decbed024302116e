"""The per-stance analysis of one subject: :func:`analyse_subject` reads the preprocessed dataset
(:mod:`vprun.experiment.subject`) back and returns the trial-level per-stance table, the
per-condition VP/R^2 table and per-condition medians. Importable from
:mod:`vprun.experiment.subject` too.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd
import xarray as xr

from vprun.experiment.errors import DegenerateLinesError
from vprun.experiment.stance_analysis import (
    FIT_WINDOWS,
    AnalysisSettings,
    stance_quantities,
    stance_vp,
)
from vprun.experiment.subject import (
    CONDITION_ORDER,
    GAIT_VARIABLES,
    NO_VP_CONDITIONS,
    VP_COLUMNS,
    VP_CONDITIONS,
    dataset_values,
    present_trials,
    trial_slot,
    trial_steps,
)
from vprun.experiment.trial import (
    STEPS,
)
from vprun.experiment.virtual_point import r_squared
from vprun.workers import map_in_order

__all__ = ["analyse_subject", "analyse_files", "SubjectAnalysis", "TRIAL_RECORD_COLUMNS"]

log = logging.getLogger("vprun")


def analyse_subject(
    ds: xr.Dataset,
    /,
    *,
    settings: AnalysisSettings,
    excluded: list[dict] | None = None,
):
    """Per-stance and per-condition analysis of one subject's preprocessed dataset.

    Parameters
    ----------
    ds : xarray.Dataset
        A ``results/exp/preprocessed/{subject}.nc`` dataset (:func:`pack_subject`).
    settings : AnalysisSettings
    excluded : list of dict, optional
        Containment (issue 13): when given, an exception while one trial is analysed (either
        stance, either dataset) does not stop the analysis; the trial is left out of every
        table and a row ``subject, condition, trial, file, reason`` (``EXCLUSION_COLUMNS``) is
        appended here, the reason naming the file and the error type ("unexpected <ErrorType>
        while analysing <file>: <message>"; the traceback goes to the log). When None, the
        exception propagates.

    Returns
    -------
    stances : pandas.DataFrame
        One row per trial and step: timing, normalised impulses, speed,
        duty factor (step 0), CoM height at touch-down, VP of both fit windows
        (NaN for C0, with ``vp_status``), trial R^2 and line spread.
    vp : pandas.DataFrame
        ``VP_COLUMNS``: per condition (V0, V10, C10), step and dataset the
        median VP over trials and R^2 pooled over trials and instants.
    gait : pandas.DataFrame
        Per condition and step the median of each trial quantity in
        ``GAIT_VARIABLES`` and ``n_trials``.
    """
    subject = str(ds.attrs.get("subject", ""))
    values = dataset_values(ds)  # numpy arrays: one xarray look-up per variable, not per trial
    rows = []
    angles: dict[tuple, list] = {}
    for cond, trial in present_trials(ds):
        i, t = trial_slot(ds, cond, trial)
        meta = {
            "subject": subject,
            "condition": cond,
            "trial": trial,
            "file": str(values["source_file"][i, t]),
        }
        try:
            trial_rows, trial_angles = _analyse_trial(ds, values, (i, t), meta, settings)
        except Exception as exc:  # noqa: BLE001 - containment: one trial never stops the job
            if excluded is None:
                raise
            log.exception("unexpected error while analysing %s", meta["file"])
            excluded.append(
                meta
                | {
                    "reason": f"unexpected {type(exc).__name__} while analysing "
                    f"{meta['file']}: {exc}"
                }
            )
            continue
        rows += trial_rows
        for key, pair in trial_angles:
            angles.setdefault(key, []).append(pair)
    stances = pd.DataFrame(rows, columns=_stance_columns())
    vp = _vp_table(stances, angles, subject)
    gait = _gait_table(stances, subject)
    return stances, vp, gait


class SubjectAnalysis(NamedTuple):
    """What :func:`analyse_files` returns for one preprocessed file."""

    #: ``subject`` attribute of the dataset (the file's name without suffix when it has none)
    subject: str
    stances: pd.DataFrame
    vp: pd.DataFrame
    gait: pd.DataFrame
    #: trials whose analysis raised (``EXCLUSION_COLUMNS`` records), see :func:`analyse_subject`
    excluded: list[dict]


def analyse_files(
    paths: Sequence[str], /, *, settings: AnalysisSettings, workers: int = 1
) -> list[SubjectAnalysis]:
    """:func:`analyse_subject` of every ``results/exp/preprocessed/{subject}.nc`` file, with containment.

    The files are shared among ``workers`` forked processes; each file's analysis depends on
    that file only and the results come back in the order of ``paths``, so they are the same
    whatever the number of workers.
    """
    paths = [str(p) for p in paths]

    def one(k: int) -> SubjectAnalysis:
        with xr.open_dataset(paths[k]) as ds:
            ds = ds.load()
        excluded: list[dict] = []
        stances, vp, gait = analyse_subject(ds, settings=settings, excluded=excluded)
        name = str(ds.attrs.get("subject", "")) or Path(paths[k]).stem
        return SubjectAnalysis(name, stances, vp, gait, excluded)

    return map_in_order(one, len(paths), workers=workers)


def _analyse_trial(
    ds: xr.Dataset, values: dict, slot: tuple[int, int], meta: dict, settings: AnalysisSettings
):
    """The stance rows of the trial at ``slot`` (condition index, trial index) and its
    ((condition, step, fit window), angles) pairs; ``values`` is ``dataset_values(ds)``."""
    i, t = slot
    cond = meta["condition"]
    steps = trial_steps(ds, condition=cond, trial=meta["trial"], values=values)
    base = meta | _trial_record(values, i, t)
    mass = float(values["mass_kg"][i, t])
    leg = float(values["leg_length_m"][i, t])
    speed = float(np.mean(np.concatenate([s.com_vx_m_per_s for s in steps])))
    td = {s.step: s.touchdown_s for s in steps}
    rows, angles = [], []
    for st in steps:
        row = base | {"step": st.step} | stance_quantities(st, mass_kg=mass, leg_length_m=leg)
        row["speed_m_per_s"] = speed
        row["duty_factor"] = (
            (row["stance_time_s"] / (2.0 * (td[0] - td[-1]))) if st.step == 0 else np.nan
        )
        if cond in NO_VP_CONDITIONS:
            row["vp_status"] = (
                "not estimated: C0 plate-2 CoP is not the foot's (block under the sheet)"
            )
        else:
            row["vp_status"] = "ok"
            for window in FIT_WINDOWS:
                try:
                    vp, th_f, th_vp, spread, n_lines = stance_vp(
                        st, dropped=settings.dropped(window), instants=settings.r2_instants
                    )
                except DegenerateLinesError as exc:
                    row["vp_status"] = f"no VP for the {window} % fit window: {exc}"
                    continue
                row |= {
                    f"vp_x_{window}_m": vp[0],
                    f"vp_z_{window}_m": vp[1],
                    f"vp_spread_{window}_m": spread,
                    f"n_lines_{window}": n_lines,
                    f"r2_trial_{window}": r_squared(th_f, th_vp),
                }
                angles.append(((cond, st.step, window), (th_f, th_vp)))
        rows.append(row)
    return rows, angles


#: Per-trial record columns of the stance table: what preprocessing applied to the trial.
TRIAL_RECORD_COLUMNS = [
    "grf_sign_plate1",
    "grf_sign_plate2",
    "mirrored",
    "marker_cutoff_hz",
    "force_cutoff_hz",
]


def _trial_record(values: dict, i: int, t: int) -> dict:
    """The per-trial record (``TRIAL_RECORD_COLUMNS``) of the trial at slot ``(i, t)``; NaN where a
    dataset lacks it. ``values``: :func:`dataset_values` of the subject dataset."""
    rec = dict.fromkeys(TRIAL_RECORD_COLUMNS, np.nan)
    if "grf_sign" in values:
        for j, step in enumerate(values["step"]):
            plate = next(p for p, st in STEPS.items() if st == int(step))
            rec[f"grf_sign_plate{plate}"] = int(values["grf_sign"][i, t, j])
    for name in ("mirrored", "marker_cutoff_hz", "force_cutoff_hz"):
        if name in values:
            value = values[name][i, t]
            rec[name] = int(value) if name == "mirrored" else float(value)
    return rec


def _stance_columns() -> list[str]:
    cols = [
        "subject",
        "condition",
        "trial",
        "file",
        "step",
        "touchdown_s",
        "takeoff_s",
        "stance_time_s",
        "braking_end_s",
        "impulse_brake_x_norm",
        "impulse_brake_z_norm",
        "impulse_prop_x_norm",
        "impulse_prop_z_norm",
        "speed_m_per_s",
        "mean_vx_m_per_s",
        "duty_factor",
        "com_height_td_m",
        "stance_leg",
        "stance_leg_length_m",
        "n_samples",
        "vp_status",
        *TRIAL_RECORD_COLUMNS,
    ]
    for d in FIT_WINDOWS:
        cols += [f"vp_x_{d}_m", f"vp_z_{d}_m", f"r2_trial_{d}", f"vp_spread_{d}_m", f"n_lines_{d}"]
    return cols


def _vp_table(stances: pd.DataFrame, angles: dict, subject: str) -> pd.DataFrame:
    rows = []
    for cond in VP_CONDITIONS:
        for step in STEPS.values():
            for d in FIT_WINDOWS:
                sel = stances[(stances["condition"] == cond) & (stances["step"] == step)]
                sel = sel[np.isfinite(sel[f"vp_x_{d}_m"].astype(float))]
                pairs = angles.get((cond, step, d), [])
                r2 = (
                    r_squared(
                        np.concatenate([p[0] for p in pairs]), np.concatenate([p[1] for p in pairs])
                    )
                    if pairs
                    else np.nan
                )
                rows.append(
                    {
                        "subject": subject,
                        "condition": cond,
                        "step": step,
                        "dataset": d,
                        "vp_x_m": float(sel[f"vp_x_{d}_m"].median()) if len(sel) else np.nan,
                        "vp_z_m": float(sel[f"vp_z_{d}_m"].median()) if len(sel) else np.nan,
                        "r2": r2,
                        "n_trials": len(sel),
                    }
                )
    return pd.DataFrame(rows, columns=VP_COLUMNS)


def _gait_table(stances: pd.DataFrame, subject: str) -> pd.DataFrame:
    rows = []
    for cond in CONDITION_ORDER:
        for step in STEPS.values():
            sel = stances[(stances["condition"] == cond) & (stances["step"] == step)]
            row = {"subject": subject, "condition": cond, "step": step, "n_trials": len(sel)}
            for v in GAIT_VARIABLES:
                vals = sel[v].astype(float)
                row[v] = float(vals.median()) if vals.notna().any() else np.nan
            rows.append(row)
    return pd.DataFrame(rows, columns=["subject", "condition", "step", "n_trials", *GAIT_VARIABLES])
