"""Generate synthetic running trials and the contract dataset folder with its truths.

One trial covers four contacts: step -2 (off the plates, unmeasured ground),
step -1 on plate 1, step 0 on plate 2, step +1 (off the plates). The CoM is
integrated through all of them (stance: :mod:`vprun.synthetic.dynamics`;
flight: ballistic), so it is never ballistic across the unmeasured contacts.
The file holds the end of step -2, both plate contacts and the start of step +1.

Every truth is defined exactly as docs/data-contract.md §6 defines the measured
quantity, evaluated on the noise-free analog samples (see config/README.md,
"Synthetic dataset and ground truth").
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from vprun.io.c3d import ANALOG_RATE_HZ, POINT_RATE_HZ, contract_plates, write_trial
from vprun.synthetic.dop853 import compile_kernels
from vprun.synthetic.recording import PLATE_ORIGIN_M, plate_loads, trial_markers
from vprun.synthetic.spec import (
    CONDITIONS,
    SubjectTruth,
    SyntheticSettings,
    draw_subjects,
    trial_list,
)
from vprun.synthetic.steps import PlateFitError, shift_onto_plates, simulate_steps
from vprun.synthetic.truths import (
    DROP_FRACTION,
    STANCE_THRESHOLD_N,
    TRUTH_COLUMNS,
    longest_run_above,
    r_squared_lines,
    trial_truths,
)
from vprun.workers import iter_in_order

__all__ = [
    "STANCE_THRESHOLD_N",
    "DROP_FRACTION",
    "SyntheticTrial",
    "generate_dataset",
    "generate_trial",
    "longest_run_above",
    "r_squared_lines",
]


@dataclass(frozen=True)
class SyntheticTrial:
    """One generated trial, in SI units, lab frame.

    Attributes
    ----------
    subject, condition, trial, file : identification (file relative to the dataset folder).
    markers : (12, 3, n_frames) m, as written (with jitter).
    com : (3, n_frames) m, simulated CoM at the point frames (= Winter CoM of ``markers``).
    com_analog : (3, n_analog) m, simulated CoM at the analog samples.
    com_velocity_analog : (3, n_analog) m/s.
    grf : (2, 3, n_analog) N, noise-free GRF on the subject per plate.
    foot_cop : (2, 3, n_analog) m, point of application at the foot (NaN off contact).
    plate_cop : (2, 3, n_analog) m, noise-free CoP the plate reports (on its surface; NaN off contact).
    free_moment : (2, n_analog) N·m, noise-free free moment (lab z).
    plate_signals : (2, 6, n_analog) recorded channels (N, N·m, plate frame, with noise), in the convention
        ``settings.grf_convention``: the reaction on the subject (real exports) or the load on the plate.
    plate_surface_z : (2,) m.
    truth : list of dict, one per step (-1, 0), the ground-truth row.
    """

    subject: str
    condition: str
    trial: int
    file: str
    markers: np.ndarray = field(repr=False)
    com: np.ndarray = field(repr=False)
    com_analog: np.ndarray = field(repr=False)
    com_velocity_analog: np.ndarray = field(repr=False)
    grf: np.ndarray = field(repr=False)
    foot_cop: np.ndarray = field(repr=False)
    plate_cop: np.ndarray = field(repr=False)
    free_moment: np.ndarray = field(repr=False)
    plate_signals: np.ndarray = field(repr=False)
    plate_surface_z: np.ndarray = field(repr=False)
    plates: tuple = field(repr=False)
    truth: list = field(repr=False)


def generate_trial(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    file: str = "",
) -> SyntheticTrial:
    """Simulate one trial of ``subject`` in ``condition`` (deterministic from the seed).

    A runner adjusts the step to hit the plates: if the simulated step does not
    put both contacts on their plates, the trial is re-simulated with the
    same draws and a lower (step too long) or higher (too short) vertical
    take-off velocity, i.e. a shorter or longer flight.
    """
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {CONDITIONS}, got {condition!r}")
    adjust = 0.0
    for _ in range(8):
        try:
            return _generate_trial(
                subject,
                condition,
                trial,
                settings=settings,
                subject_index=subject_index,
                file=file,
                vz_adjust=adjust,
            )
        except PlateFitError as exc:
            adjust += -0.06 if exc.too_long else 0.06
            last = exc
    raise ValueError(str(last))


def _generate_trial(
    subject: SubjectTruth,
    condition: str,
    trial: int,
    *,
    settings: SyntheticSettings,
    subject_index: int,
    file: str,
    vz_adjust: float,
) -> SyntheticTrial:
    """One attempt at a trial: simulate the steps, fit them onto the plates, record plates and markers, truths."""
    rng = np.random.default_rng(
        np.random.SeedSequence(
            [settings.seed, 2, subject_index, CONDITIONS.index(condition), int(trial)]
        )
    )
    steps = simulate_steps(
        subject,
        condition,
        trial,
        settings=settings,
        subject_index=subject_index,
        vz_adjust=vz_adjust,
        rng=rng,
    )
    specs, t_w0 = steps.specs, steps.t_w0

    # --- window, analog and point grids
    t_w1 = specs[1].t_td + rng.uniform(0.02, 0.05)
    n_frames = int(math.ceil((t_w1 - t_w0) * POINT_RATE_HZ))
    n_analog = 4 * n_frames
    ta = t_w0 + np.arange(n_analog) / ANALOG_RATE_HZ
    tp = t_w0 + np.arange(n_frames) / POINT_RATE_HZ

    shift = shift_onto_plates(specs, rng, label=f"{subject.subject} {condition} trial {trial}")
    state_a = steps.traj(ta)
    com_analog = np.vstack([state_a[0] + shift, np.full(n_analog, steps.y0), state_a[1]])
    vel_analog = np.vstack([state_a[2], np.zeros(n_analog), state_a[3]])
    com_frames = steps.traj(tp)
    com = np.vstack([com_frames[0] + shift, np.full(n_frames, steps.y0), com_frames[1]])

    plates = contract_plates(-0.1 if condition != "V0" else 0.0, origin_m=PLATE_ORIGIN_M)
    surface_z = np.array([p.centre_m[2] for p in plates])
    loads = plate_loads(specs, ta, state_a, shift, plates, surface_z, settings=settings, rng=rng)
    markers = trial_markers(steps, subject, com, tp, shift, settings=settings, rng=rng)
    truth = trial_truths(
        subject, condition, trial, steps, loads, ta, com_analog, vel_analog, surface_z
    )
    return SyntheticTrial(
        subject=subject.subject,
        condition=condition,
        trial=int(trial),
        file=file,
        markers=markers,
        com=com,
        com_analog=com_analog,
        com_velocity_analog=vel_analog,
        grf=loads.grf,
        foot_cop=loads.foot_cop,
        plate_cop=loads.plate_cop,
        free_moment=loads.free_moment,
        plate_signals=loads.recorded,
        plate_surface_z=surface_z,
        plates=plates,
        truth=truth,
    )


def _write_trial_file(job, /, *, subjects, settings: SyntheticSettings, out: Path) -> list:
    """Generate one trial, write its C3D file and return its truth rows (one per step)."""
    k, cond, trial, file = job
    tr = generate_trial(subjects[k], cond, trial, settings=settings, subject_index=k, file=file)
    write_trial(
        out / file,
        markers_m=tr.markers,
        plate_signals=tr.plate_signals,
        plates=tr.plates,
        condition=cond,
    )
    return tr.truth


def generate_dataset(
    out_dir: str | os.PathLike[str], /, *, settings: SyntheticSettings, workers: int = 1
) -> dict:
    """Write the synthetic contract dataset folder.

    Writes ``subjects.csv``, ``trials.csv``, one C3D per trial in a subfolder
    per subject, ``ground_truth.csv`` (one row per trial and step) and
    ``ground_truth_subjects.csv`` (per subject, condition and step: medians
    over trials, the subject-level model VP and the R^2 of the noise-free
    lines).

    Parameters
    ----------
    workers : int
        Processes that generate and write the trials (forked; 1: this process). Every trial
        depends only on the seed and its own identifiers, and the tables are assembled in the
        order of the trial list, so the folder has the same bytes for any number of workers.

    Returns
    -------
    dict
        Summary numbers (counts, R^2 range of the noise-free 90 % lines, the
        largest LS-VP residual of the shaped scatter).
    """
    from vprun.logs import progress
    from vprun.outputs import write_csv

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    trials = trial_list(settings)
    # C3D files of an earlier dataset (other scale) would linger in the folder and its manifest.
    keep = {out / f for *_, f in trials}
    for old in out.rglob("*.c3d"):
        if old not in keep:
            old.unlink()
    subjects = draw_subjects(settings)
    by_id = {s.subject: (k, s) for k, s in enumerate(subjects)}
    subj_df = pd.DataFrame(
        [
            {
                "subject": s.subject,
                "mass_kg": s.mass_kg,
                "height_m": s.height_m,
                "leg_length_m": s.leg_length_m,
            }
            for s in subjects
        ]
    )
    jobs = [(by_id[sid][0], cond, trial, file) for sid, cond, trial, file in trials]
    one = functools.partial(_write_trial_file, subjects=subjects, settings=settings, out=out)
    rows, lines = [], {}
    if workers > 1 and len(jobs) > 1:
        # compile (or load) the stance integrator once, here, before the workers fork
        compile_kernels()
    truths = iter_in_order(lambda k: one(jobs[k]), len(jobs), workers=workers)
    for (sid, cond, _, _), truth in zip(
        trials, progress(truths, "synthetic trials", total=len(jobs)), strict=True
    ):
        for row in truth:
            lines.setdefault((sid, cond, row["step"]), []).append(row.pop("_lines"))
            rows.append(row)
    truth = pd.DataFrame(rows)[TRUTH_COLUMNS]
    subj_rows = []
    for (sid, cond, step), grp in truth.groupby(["subject", "condition", "step"], sort=False):
        _, subj = by_id[sid]
        rec = {"subject": sid, "condition": cond, "step": step, "n_trials": len(grp)}
        for col in TRUTH_COLUMNS[4:-1]:
            rec[col] = float(grp[col].median())
        rec["vp_x_subject_m"] = subj.vp_x_m[(cond, step)]
        rec["vp_z_subject_m"] = subj.vp_z_m[(cond, step)]
        for name in ("90", "100"):
            ln = lines[(sid, cond, step)]
            rec[f"r2_lines_{name}"] = r_squared_lines(
                [x[name][1] for x in ln], [x[name][2] for x in ln]
            )
        subj_rows.append(rec)
    subj_truth = pd.DataFrame(subj_rows)
    write_csv(subj_df, out / "subjects.csv")
    write_csv(
        pd.DataFrame(trials, columns=["subject", "condition", "trial", "file"]), out / "trials.csv"
    )
    write_csv(truth, out / "ground_truth.csv")
    write_csv(subj_truth, out / "ground_truth_subjects.csv")
    vp_cond = subj_truth[subj_truth.condition != "C0"]
    return {
        "n_subjects": len(subjects),
        "n_trials": len(trials),
        "r2_lines_90_min": float(vp_cond["r2_lines_90"].min()),
        "r2_lines_90_max": float(vp_cond["r2_lines_90"].max()),
        "r2_lines_100_min": float(vp_cond["r2_lines_100"].min()),
        "r2_lines_100_max": float(vp_cond["r2_lines_100"].max()),
        "max_vp_lines_error_m": float(
            np.hypot(truth.vp_x_lines_m - truth.vp_x_m, truth.vp_z_lines_m - truth.vp_z_m).max()
        ),
    }
