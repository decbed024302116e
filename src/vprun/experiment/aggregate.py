"""Joining the per-subject outputs into the dataset-wide tidy tables."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import xarray as xr

from vprun.experiment.subject import NO_VP_CONDITIONS

__all__ = ["concat_tables", "trial_counts", "mean_grf_curves"]


def concat_tables(frames: Sequence[pd.DataFrame], /, *, columns: Sequence[str] | None = None) -> pd.DataFrame:
    """Concatenate per-subject tables (skipping empty ones), keeping the column order."""
    nonempty = [f for f in frames if len(f)]
    cols = list(columns) if columns is not None else (list(frames[0].columns) if frames else [])
    if not nonempty:
        return pd.DataFrame(columns=cols)
    return pd.concat(nonempty, ignore_index=True)[cols]


def trial_counts(sheet: pd.DataFrame, stances: pd.DataFrame, excluded: pd.DataFrame, /) -> pd.DataFrame:
    """Per subject and condition: trials listed in trials.csv, used, excluded, and whether a VP is estimated.

    Raises
    ------
    ValueError
        If a listed trial is neither used nor excluded (nothing may be lost silently).
    """
    listed = sheet.groupby(["subject", "condition"]).size().rename("n_listed")
    used_trials = stances.drop_duplicates(["subject", "condition", "trial"])
    used = used_trials.groupby(["subject", "condition"]).size().rename("n_used")
    excl = excluded.groupby(["subject", "condition"]).size().rename("n_excluded")
    out = pd.concat([listed, used, excl], axis=1).fillna(0).astype(int).reset_index()
    lost = out[out["n_listed"] != out["n_used"] + out["n_excluded"]]
    if len(lost):
        raise ValueError("trials neither used nor excluded: " + lost.to_string(index=False))
    out["vp_estimated"] = ~out["condition"].isin(NO_VP_CONDITIONS)
    return out.sort_values(["subject", "condition"], kind="stable").reset_index(drop=True)


def mean_grf_curves(datasets: Sequence[xr.Dataset], /, *, conditions: Sequence[str], step: int = 0):
    """Per-subject mean normalised GRF [x, z] (BW) of one step per condition.

    Returns
    -------
    curves : dict condition -> ndarray (n_subject_with_data, 2, n_phase)
    phase : ndarray (n_phase,) percent of stance
    """
    phase = None
    curves: dict[str, list] = {c: [] for c in conditions}
    for ds in datasets:
        if ds.sizes.get("trial", 0) == 0:
            continue
        phase = ds["phase"].values
        for c in conditions:
            sel = ds["condition"].values == c
            if not sel.any():
                continue
            gx = ds["norm_grf_x_bw"].sel(step=step).values[sel].mean(axis=0)
            gz = ds["norm_grf_z_bw"].sel(step=step).values[sel].mean(axis=0)
            curves[c].append(np.vstack([gx, gz]))
    if phase is None:
        raise ValueError("no subject has any usable trial")
    return {c: np.array(v) for c, v in curves.items() if v}, phase

