"""Per-subject stages: preprocessing of all trials into one dataset, and the per-stance analysis.

``preprocess_subject`` turns the trial-sheet rows of one subject into an
``xarray.Dataset`` with ``condition`` and ``trial`` dimensions (written to
``results/exp/preprocessed/{subject}.nc``) plus a table of excluded trials.
``analyse_subject`` (in :mod:`vprun.experiment.subject_analysis`, importable from here) reads
that dataset back and returns the trial-level per-stance table, the per-condition VP/R^2 table
and per-condition medians.

Why this size (about 510 lines): the layout of ``preprocessed/{subject}.nc`` -- the tables of
its variables with units and long names (``_STEP_VARS``, ``_NORMALISED_META``, ``_RAW_META``),
the writer (:func:`pack_subject`, some 140 lines) and the readers (:func:`open_preprocessed`,
:func:`trial_steps`) -- stays in one module, so that what is written and what is read back
cannot drift apart.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import numpy as np
import pandas as pd
import xarray as xr

from vprun import constants
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.trial import (
    STEPS,
    PreprocessSettings,
    StepSeries,
    TrialSeries,
    preprocess_trial,
    reader_kwargs,
)

__all__ = [
    "EXCLUSION_COLUMNS",
    "VP_COLUMNS",
    "GAIT_VARIABLES",
    "NO_VP_CONDITIONS",
    "VP_CONDITIONS",
    "preprocess_subject",
    "pack_subject",
    "trial_steps",
    "dataset_values",
    "open_preprocessed",
    "present_trials",
]

log = logging.getLogger("vprun")

EXCLUSION_COLUMNS = ["subject", "condition", "trial", "file", "reason"]
VP_COLUMNS = ["subject", "condition", "step", "dataset", "vp_x_m", "vp_z_m", "r2", "n_trials"]
#: C0: plate 2 sits under a block, its CoP is not the foot's: no VP (paper, docs/data-contract.md §5).
NO_VP_CONDITIONS = ("C0",)
VP_CONDITIONS = constants.VP_CONDITIONS
CONDITION_ORDER = constants.CONDITIONS
GAIT_VARIABLES = (
    "impulse_brake_x_norm",
    "impulse_brake_z_norm",
    "impulse_prop_x_norm",
    "impulse_prop_z_norm",
    "stance_time_s",
    "speed_m_per_s",
    "duty_factor",
    "com_height_td_m",
    "stance_leg_length_m",
)

_NORMALISED_META = {
    "com_height_m": ("m", "CoM height above the plate surface over normalised stance"),
    "com_vx_m_per_s": ("m s-1", "horizontal CoM velocity over normalised stance"),
    "com_vz_m_per_s": ("m s-1", "vertical CoM velocity over normalised stance"),
    "trunk_angle_rad": ("rad", "trunk angle gamma (L5->C7 from vertical, forward lean negative)"),
    "grf_x_bw": ("1", "horizontal GRF on the subject in body weights"),
    "grf_z_bw": ("1", "vertical GRF on the subject in body weights"),
    "kinetic_energy_j": ("J", "CoM kinetic energy 0.5 m |v|^2"),
    "potential_energy_j": ("J", "CoM potential energy m g (height above the plate surface)"),
}
_RAW_META = {
    "time_s": ("s", "analog sample time of the stance sample"),
    "grf_x_n": ("N", "filtered horizontal GRF on the subject"),
    "grf_z_n": ("N", "filtered vertical GRF on the subject"),
    "grf_unfiltered_x_n": ("N", "unfiltered horizontal GRF on the subject (impulses)"),
    "grf_unfiltered_z_n": ("N", "unfiltered vertical GRF on the subject (impulses)"),
    "cop_rel_x_m": ("m", "CoP minus CoM, x (gravity-aligned CoM frame)"),
    "cop_rel_z_m": ("m", "CoP minus CoM, z (gravity-aligned CoM frame)"),
    "com_vx_m_per_s": ("m s-1", "horizontal CoM velocity at the stance sample"),
    "com_vz_m_per_s": ("m s-1", "vertical CoM velocity at the stance sample"),
}


#: Per (condition, trial, step) variables: name -> (dtype, padding fill, attributes).
_STEP_VARS: dict[str, tuple[type, object, dict]] = {
    "n_samples": (
        np.int32,
        0,
        {"units": "1", "long_name": "analog samples in stance (0 for padding)"},
    ),
    "plate_surface_z_m": (float, np.nan, {"units": "m", "long_name": "plate surface height"}),
    "stance_leg_length_m": (
        float,
        np.nan,
        {"units": "m", "long_name": "mean LMAL-GTR distance of the stance leg"},
    ),
    "stance_leg": (object, "", {"long_name": "side of the stance leg (R/L; empty for padding)"}),
    "grf_sign": (
        np.int8,
        0,
        {
            "units": "1",
            "long_name": "sign applied to the lab-frame force of the step's plate as the file "
            "stores it: +1 reaction on the subject, -1 load on the plate (preprocess.grf_sign); "
            "0 for padding",
        },
    ),
}
#: Per (condition, trial) variables: name -> (dtype, padding fill, attributes).
_TRIAL_VARS: dict[str, tuple[type, object, dict]] = {
    "source_file": (object, "", {"long_name": "C3D file (empty for padding)"}),
    "mass_kg": (float, np.nan, {"units": "kg", "long_name": "body mass (subjects.csv)"}),
    "leg_length_m": (
        float,
        np.nan,
        {"units": "m", "long_name": "static leg length (subjects.csv)"},
    ),
    "gap_samples_filled": (
        np.int32,
        0,
        {"units": "1", "long_name": "marker coordinate samples filled by interpolation"},
    ),
    "mirrored": (
        np.int8,
        0,
        {
            "units": "1",
            "long_name": "1 if the runner went in -X and the trial was turned 180 degrees "
            "about the vertical axis into the contract frame",
        },
    ),
    "marker_cutoff_hz": (
        float,
        np.nan,
        {"units": "Hz", "long_name": "marker low-pass cut-off applied"},
    ),
    "force_cutoff_hz": (
        float,
        np.nan,
        {"units": "Hz", "long_name": "force and CoP low-pass cut-off applied"},
    ),
    "c7_height_ratio": (
        float,
        np.nan,
        {"units": "1", "long_name": "median C7 height above the feet / subject height"},
    ),
    "preprocess_notes": (
        object,
        "",
        {"long_name": "corrections made while preprocessing the trial"},
    ),
}


def _trial_values(meta: dict, tr: TrialSeries) -> dict:
    """The :data:`_TRIAL_VARS` of one trial, from its sheet record and its series."""
    return {
        "source_file": str(meta["file"]),
        "mass_kg": meta["mass_kg"],
        "leg_length_m": meta["leg_length_m"],
        "gap_samples_filled": tr.n_gap_samples_filled,
        "mirrored": tr.mirrored,
        "marker_cutoff_hz": tr.marker_cutoff_hz,
        "force_cutoff_hz": tr.force_cutoff_hz,
        "c7_height_ratio": tr.c7_height_ratio,
        "preprocess_notes": "; ".join(tr.notes),
    }


def _step_values(st: StepSeries, *, grf_sign: int) -> dict:
    """The :data:`_STEP_VARS` of one stance."""
    return {
        "n_samples": st.time_s.size,
        "plate_surface_z_m": st.plate_surface_z_m,
        "stance_leg_length_m": st.stance_leg_length_m,
        "stance_leg": st.stance_leg,
        "grf_sign": grf_sign,
    }


def _stored(values: np.ndarray) -> np.ndarray:
    """Strings as fixed-width text for NetCDF; other arrays as they are."""
    return values.astype(str) if values.dtype == object else values


def _read_error_types() -> tuple[type[BaseException], ...]:
    try:
        from vprun.io.c3d import TrialFileError
    except ImportError:  # pragma: no cover - reader not installed
        return (TrialUnusableError,)
    return (TrialFileError, TrialUnusableError)


def preprocess_subject(
    rows: pd.DataFrame,
    /,
    *,
    settings: PreprocessSettings,
    reader: Callable[[str], xr.Dataset] | None = None,
):
    """Read and preprocess every listed trial of one subject.

    Parameters
    ----------
    rows : pandas.DataFrame
        Trial-sheet rows of one subject (``subject, condition, trial, path,
        mass_kg, leg_length_m, file_exists``).
    settings : PreprocessSettings
    reader : callable, optional
        ``path -> xarray.Dataset``; default :func:`vprun.io.c3d.read_trial`.

    Returns
    -------
    dataset : xarray.Dataset
        See :func:`pack_subject`.
    excluded : pandas.DataFrame
        ``subject, condition, trial, file, reason`` of every unusable trial. Any exception
        while one trial is read or preprocessed ends here (containment, issue 13): a
        :class:`TrialUnusableError` or the reader's ``TrialFileError`` with its reason, anything
        else as "unexpected <ErrorType> while processing <file>: <message>" (the traceback goes
        to the log). It never stops the subject's job.
    """
    needed = {"subject", "condition", "trial", "path", "mass_kg", "leg_length_m"}
    missing = needed - set(rows.columns)
    if missing:
        raise ValueError(f"trial sheet lacks columns: {', '.join(sorted(missing))}")
    subjects = rows["subject"].unique()
    if len(subjects) != 1:
        raise ValueError(f"rows must belong to one subject, got {list(subjects)}")
    from vprun.logs import progress

    if reader is None:
        from vprun.io.c3d import read_trial as reader
    errors = _read_error_types()
    read_kw = reader_kwargs(reader, settings)
    kept: list[tuple[dict, TrialSeries]] = []
    excluded = []
    for row in progress(
        rows.sort_values(["condition", "trial"], key=_condition_key).to_dict("records"),
        f"trials of subject {subjects[0]}",
    ):
        meta = {k: row[k] for k in ("subject", "condition", "trial")} | {"file": row["path"]}
        if "file_exists" in row and not _truthy(row["file_exists"]):
            excluded.append(meta | {"reason": "file listed in trials.csv does not exist"})
            continue
        height = float(row["height_m"]) if "height_m" in row and pd.notna(row["height_m"]) else None
        try:
            ds = reader(row["path"], **read_kw)
            file_condition = ds.attrs.get("condition")
            if file_condition not in (None, "", row["condition"]):
                raise TrialUnusableError(
                    f"condition in the file ({file_condition}) differs from trials.csv ({row['condition']})"
                )
            series = preprocess_trial(
                ds,
                settings=settings,
                mass_kg=float(row["mass_kg"]),
                height_m=height,
                condition=str(row["condition"]),
            )
        except errors as exc:
            excluded.append(meta | {"reason": getattr(exc, "reason", None) or str(exc)})
            continue
        except Exception as exc:  # noqa: BLE001 - containment: one trial never stops the subject's job
            log.exception("unexpected error while processing %s", row["path"])
            excluded.append(
                meta
                | {
                    "reason": f"unexpected {type(exc).__name__} while processing "
                    f"{row['path']}: {exc}"
                }
            )
            continue
        for note in series.notes:
            log.info("%s %s trial %s: %s", meta["subject"], meta["condition"], meta["trial"], note)
        kept.append(
            (
                meta
                | {"mass_kg": float(row["mass_kg"]), "leg_length_m": float(row["leg_length_m"])},
                series,
            )
        )
    return pack_subject(kept, subject=str(subjects[0]), settings=settings), pd.DataFrame(
        excluded, columns=EXCLUSION_COLUMNS
    )


def _truthy(value) -> bool:
    if isinstance(value, str):
        return value.strip().lower() in ("true", "1", "yes")
    return bool(value)


def _condition_key(col: pd.Series) -> pd.Series:
    if col.name == "condition":
        return col.map({c: k for k, c in enumerate(CONDITION_ORDER)}).fillna(len(CONDITION_ORDER))
    return col


def pack_subject(kept, /, *, subject: str, settings: PreprocessSettings) -> xr.Dataset:
    """Pack preprocessed trials into one dataset with dimensions condition, trial, step, phase, sample.

    ``condition`` (the four contract conditions in table order, then any other condition of the
    trials) and ``trial`` (the trial numbers of ``trials.csv``, the union over conditions) are
    dimension coordinates, so that ``xarray.open_dataset(path).sel(condition="V10", trial=2,
    step=0)`` selects one stance with plain xarray. A (condition, trial) slot without a
    preprocessed trial is padding: ``trial_present`` is 0 there, floats are NaN, integers 0 and
    strings empty; ``n_trials`` counts the trials of each condition.

    Parameters
    ----------
    kept : sequence of (dict, TrialSeries)
        Per trial its sheet record (``condition``, ``trial``, ``file``, ``mass_kg``,
        ``leg_length_m``) and its preprocessed series.
    subject : str
    settings : PreprocessSettings
        ``n_normalised`` sets the ``phase`` grid.

    Raises
    ------
    ValueError
        If two trials share a condition and a trial number.
    """
    found = {str(m["condition"]) for m, _ in kept}
    conditions = [*CONDITION_ORDER, *sorted(found - set(CONDITION_ORDER))]
    trials = sorted({int(m["trial"]) for m, _ in kept})
    slots: dict[tuple[str, int], tuple[int, int]] = {}
    for m, _ in kept:
        key = (str(m["condition"]), int(m["trial"]))
        if key in slots:
            raise ValueError(f"subject {subject}: two trials are {key[0]} trial {key[1]}")
        slots[key] = (conditions.index(key[0]), trials.index(key[1]))
    n_cond, n_trial = len(conditions), len(trials)
    n_phase = settings.n_normalised
    n_sample = max([s.time_s.size for _, tr in kept for s in tr.steps], default=1)
    steps = list(STEPS.values())
    per_trial = (n_cond, n_trial)
    per_step = (n_cond, n_trial, len(steps))

    norm = {k: np.full((*per_step, n_phase), np.nan) for k in _NORMALISED_META}
    raw = {k: np.full((*per_step, n_sample), np.nan) for k in _RAW_META}
    by_trial = {k: np.full(per_trial, fill, dtype=dt) for k, (dt, fill, _) in _TRIAL_VARS.items()}
    by_step = {k: np.full(per_step, fill, dtype=dt) for k, (dt, fill, _) in _STEP_VARS.items()}
    present = np.zeros(per_trial, dtype=np.int8)
    for m, tr in kept:
        i, t = slots[(str(m["condition"]), int(m["trial"]))]
        present[i, t] = 1
        for k, value in _trial_values(m, tr).items():
            by_trial[k][i, t] = value
        signs = np.asarray(tr.grf_sign, dtype=np.int8).reshape(len(steps))
        for j, st in enumerate(tr.steps):
            n = st.time_s.size
            for k, value in _step_values(st, grf_sign=signs[j]).items():
                by_step[k][i, t, j] = value
            for k in _RAW_META:
                raw[k][i, t, j, :n] = getattr(st, k)
            for k in _NORMALISED_META:
                norm[k][i, t, j] = st.normalised[k]
    dims_trial = ("condition", "trial")
    dims_step = (*dims_trial, "step")
    data = {
        f"norm_{k}": ((*dims_step, "phase"), norm[k], {"units": u, "long_name": ln})
        for k, (u, ln) in _NORMALISED_META.items()
    }
    data |= {
        f"raw_{k}": ((*dims_step, "sample"), raw[k], {"units": u, "long_name": ln})
        for k, (u, ln) in _RAW_META.items()
    }
    data |= {
        "trial_present": (
            dims_trial,
            present,
            {
                "units": "1",
                "long_name": "whether a preprocessed trial fills the (condition, trial) slot",
                "flag_values": np.array([0, 1], dtype=np.int8),
                "flag_meanings": "padding preprocessed_trial",
            },
        ),
        "n_trials": (
            ("condition",),
            present.sum(axis=1).astype(np.int32),
            {"units": "1", "long_name": "preprocessed trials of the condition"},
        ),
    }
    data |= {k: (dims_step, _stored(by_step[k]), attrs) for k, (_, _, attrs) in _STEP_VARS.items()}
    data |= {
        k: (dims_trial, _stored(by_trial[k]), attrs) for k, (_, _, attrs) in _TRIAL_VARS.items()
    }
    coords = {
        "condition": (
            "condition",
            np.array(conditions, dtype=str),
            {"long_name": "ground condition"},
        ),
        "trial": (
            "trial",
            np.array(trials, dtype=np.int32),
            {"units": "1", "long_name": "trial number within the condition (trials.csv)"},
        ),
        "step": (
            "step",
            np.array(steps, dtype=np.int32),
            {"units": "1", "long_name": "step (-1 plate 1, 0 plate 2)"},
        ),
        "phase": (
            "phase",
            np.linspace(0.0, 100.0, n_phase),
            {"units": "percent", "long_name": "percent of stance"},
        ),
        "sample": (
            "sample",
            np.arange(n_sample, dtype=np.int32),
            {"units": "1", "long_name": "stance sample index"},
        ),
    }
    signs = np.array([tr.grf_sign for _, tr in kept], dtype=int).reshape(-1)
    attrs = {
        "subject": subject,
        "title": f"preprocessed trials of {subject}",
        "grf_sign_mode": settings.grf_sign,
        "grf_sign_applied": (
            "none (no trials)"
            if signs.size == 0
            else ", ".join(
                f"{v:+d} on {int(np.sum(signs == v))} plate contact(s)"
                for v in (1, -1)
                if np.any(signs == v)
            )
        ),
        "grf_sign_convention": "+1: the file stores the reaction on the subject (ezc3d lab-frame Fz > 0 in stance); "
        "-1: the load on the plate; see variable grf_sign and docs/data-contract.md",
        "mirrored_trials": int(sum(tr.mirrored for _, tr in kept)),
        "cutoff_changes": "; ".join(
            sorted({n for _, tr in kept for n in tr.notes if "cut-off" in n})
        )
        or "none",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def present_trials(ds: xr.Dataset, /) -> list[tuple[str, int]]:
    """``(condition, trial number)`` of every preprocessed trial of a subject dataset.

    In the order of the ``condition`` coordinate, then by trial number; padding slots
    (``trial_present`` 0) are left out.
    """
    present = ds["trial_present"].values.astype(bool)
    conditions = [str(c) for c in ds["condition"].values]
    trials = [int(t) for t in ds["trial"].values]
    return [(c, trials[t]) for i, c in enumerate(conditions) for t in np.flatnonzero(present[i])]


def trial_slot(ds: xr.Dataset, condition: str, trial: int) -> tuple[int, int]:
    """Positions of ``(condition, trial)`` along the two dimensions; ValueError for padding."""
    try:
        i = ds.indexes["condition"].get_loc(condition)
        t = ds.indexes["trial"].get_loc(int(trial))
    except KeyError:
        raise ValueError(f"the subject dataset has no {condition} trial {trial}") from None
    if not ds["trial_present"].values[i, t]:
        raise ValueError(f"the subject dataset has no {condition} trial {trial}")
    return int(i), int(t)


def open_preprocessed(path, /) -> xr.Dataset:
    """Load a ``results/exp/preprocessed/{subject}.nc`` file into memory.

    The file needs nothing beyond :func:`xarray.open_dataset`: ``condition``, ``trial`` and
    ``step`` are dimension coordinates, e.g.
    ``xr.open_dataset("results/exp/preprocessed/S01.nc").sel(condition="V10", step=0)``;
    this is a thin alias that opens, loads and closes the file.
    """
    with xr.open_dataset(path) as ds:
        return ds.load()


def dataset_values(ds: xr.Dataset, /) -> dict[str, np.ndarray]:
    """Every variable and coordinate of a subject dataset as a numpy array, by name.

    One look-up per variable: ``ds[name]`` builds a new ``DataArray`` each time (about 0.1 ms),
    which the per-trial readers below would otherwise pay some 50 times per trial.
    """
    return {str(name): var.values for name, var in ds.variables.items()}


def trial_steps(
    ds: xr.Dataset,
    /,
    *,
    condition: str,
    trial: int,
    values: dict[str, np.ndarray] | None = None,
) -> list[StepSeries]:
    """Rebuild the two :class:`StepSeries` of one trial (by condition and trial number).

    ``values``: :func:`dataset_values` of ``ds``, when the caller reads many trials of it.
    """
    i, t = trial_slot(ds, condition, trial)
    v = dataset_values(ds) if values is None else values
    out = []
    for j, step in enumerate(v["step"]):
        n = int(v["n_samples"][i, t, j])
        kw = {k: v[f"raw_{k}"][i, t, j, :n] for k in _RAW_META}
        out.append(
            StepSeries(
                step=int(step),
                plate_surface_z_m=float(v["plate_surface_z_m"][i, t, j]),
                stance_leg=str(v["stance_leg"][i, t, j]),
                stance_leg_length_m=float(v["stance_leg_length_m"][i, t, j]),
                normalised={k: v[f"norm_{k}"][i, t, j] for k in _NORMALISED_META},
                **kw,
            )
        )
    return out


# The analysis of the dataset lives in vprun.experiment.subject_analysis (which reads it back with
# the functions above); it is served from here when asked for, so that neither module imports
# the other while it is being imported.
_ANALYSIS = ("analyse_subject", "TRIAL_RECORD_COLUMNS")
__all__ += list(_ANALYSIS)


def __getattr__(name: str):
    if name in _ANALYSIS:
        from vprun.experiment import subject_analysis

        return getattr(subject_analysis, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
