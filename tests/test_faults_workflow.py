"""Issue 6, item 1 through the whole workflow: a lab dataset (``data.source: local``)
with broken trials. Every broken trial ends as a row of
``results/exp/excluded_trials.csv`` with its reason, the rest of the dataset is
processed, and the tables say how many trials each number rests on.

The dataset is the small synthetic one of the session build, copied and
damaged; the build itself (with its simulation outputs) is copied so only the
experimental half reruns.
"""

from __future__ import annotations

import shutil

import ezc3d
import numpy as np
import pandas as pd
import pytest
from conftest import run_snakemake, small_configs, write_config

pytestmark = pytest.mark.integration


def _edit_c3d(path, edit):
    c = ezc3d.c3d(str(path))
    edit(c)
    c.write(str(path))


def _rename_marker(c, old, new):
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    labels[labels.index(old)] = new
    c["parameters"]["POINT"]["LABELS"]["value"] = labels


def _marker_gap(c, label, frames):
    labels = [s.strip() for s in c["parameters"]["POINT"]["LABELS"]["value"]]
    k = labels.index(label)
    pts = c["data"]["points"]
    pts[:3, k, frames] = np.nan
    c["data"]["points"] = pts
    c["data"]["meta_points"]["residuals"][0, k, frames] = -1.0


def _analog(c, channel, fn):
    labels = [s.strip() for s in c["parameters"]["ANALOG"]["LABELS"]["value"]]
    k = labels.index(channel)
    an = c["data"]["analogs"]
    an[0, k, :] = fn(an[0, k, :])
    c["data"]["analogs"] = an


#: (relative C3D path, how it is damaged, a phrase the exclusion reason must contain)
FAULTS = [
    (
        "S01/S01_V0_01.c3d",
        lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 2]),
        "truncated",
    ),
    (
        "S01/S01_V0_02.c3d",
        lambda p: p.write_bytes(b"this is not a C3D file" * 100),
        "not a C3D file",
    ),
    ("S01/S01_V10_01.c3d", lambda p: p.unlink(), "does not exist"),
    (
        "S01/S01_V10_02.c3d",
        lambda p: _edit_c3d(p, lambda c: _rename_marker(c, "C7", "C8")),
        "misspelt",
    ),
    (
        "S02/S02_V0_01.c3d",
        lambda p: _edit_c3d(p, lambda c: _marker_gap(c, "L_GTR", slice(40, 80))),
        "marker gap too long",
    ),
    (
        "S02/S02_V0_02.c3d",
        lambda p: _edit_c3d(p, lambda c: _analog(c, "Fz2", lambda x: 0.0 * x)),
        "plate 2",
    ),
    (
        "S02/S02_V10_01.c3d",
        lambda p: _edit_c3d(p, lambda c: _analog(c, "Fx1", lambda x: np.clip(x, -50.0, 50.0))),
        "saturated",
    ),
]


@pytest.fixture(scope="module")
def faulty_build(small_build, tmp_path_factory):
    root = tmp_path_factory.mktemp("faults")
    lab = root / "labdata"
    shutil.copytree(small_build / "results" / "dataset", lab)
    for rel, damage, _ in FAULTS:
        damage(lab / rel)
    # A short gap (within preprocess.max_gap_frames) is filled, not excluded.
    _edit_c3d(lab / "S03/S03_V0_01.c3d", lambda c: _marker_gap(c, "R_LFE", slice(50, 54)))
    work = root / "proj"
    shutil.copytree(small_build, work, symlinks=True)
    cfg = write_config(root / "local.yaml", {"data": {"source": "local", "local_path": str(lab)}})
    run_snakemake(work, "-c2", *small_configs(str(cfg)), timeout=1500)
    return work


def test_every_fault_is_an_exclusion_with_its_reason(faulty_build):
    excluded = pd.read_csv(faulty_build / "results" / "exp" / "excluded_trials.csv")
    assert list(excluded.columns) == ["subject", "condition", "trial", "file", "reason"]
    for rel, _, phrase in FAULTS:
        rows = excluded[excluded["file"].astype(str).str.endswith(rel)]
        assert len(rows) == 1, f"{rel} not excluded exactly once: {excluded.to_dict('records')}"
        assert phrase in rows["reason"].iloc[0], (rel, rows["reason"].iloc[0])
    assert len(excluded) == len(FAULTS), excluded.to_dict("records")


def test_the_rest_of_the_dataset_is_processed_and_counted(faulty_build):
    counts = pd.read_csv(faulty_build / "results" / "exp" / "trial_counts.csv")
    sheet = pd.read_csv(faulty_build / "results" / "data" / "trial_sheet.csv")
    assert counts["n_listed"].sum() == len(sheet)
    assert counts["n_excluded"].sum() == len(FAULTS)
    assert (counts["n_used"] + counts["n_excluded"] == counts["n_listed"]).all()
    s01 = counts.set_index(["subject", "condition"])
    assert s01.loc[("S01", "V0"), "n_excluded"] == 2
    vp = pd.read_csv(faulty_build / "results" / "exp" / "vp_per_subject.csv")
    n_used = counts.set_index(["subject", "condition"])["n_used"]
    for _, row in vp.iterrows():
        assert row["n_trials"] == n_used[(row["subject"], row["condition"])]
    table1 = pd.read_csv(faulty_build / "results" / "tables" / "table1_vp_statistics.csv")
    assert np.isfinite(table1["mean"]).all()
    assert (faulty_build / "results" / "MANIFEST.sha256").is_file()


def test_simulation_half_was_not_rerun(small_build, faulty_build):
    for rel in ("results/sim/base_gait.nc", "results/sim/stepdown.nc"):
        assert (faulty_build / rel).stat().st_mtime == (small_build / rel).stat().st_mtime, rel


# --- issue 10 item 1 and issue 13 item 6 through the workflow ---------------------------------------------

#: The outputs of the experimental half (tables, statistics and figures).
EXPERIMENT_TARGETS = [
    "results/tables/table1_vp_statistics.csv",
    "results/tables/table1_vp_statistics.md",
    "results/exp/stats_rm_anova.csv",
    "results/exp/stats_vp_ttest_vs_zero.csv",
    "results/exp/trial_counts.csv",
    "results/figures/exp_grf_vectors.png",
    "results/figures/exp_vp_by_condition.png",
    "results/figures/exp_grf_mean.png",
]


def _local_copy(small_build, root, *, keep):
    """A local dataset made of the small synthetic one, keeping the trials.csv rows for which ``keep`` is true."""
    lab = root / "labdata"
    shutil.copytree(small_build / "results" / "dataset", lab)
    trials = pd.read_csv(lab / "trials.csv", dtype={"subject": str})
    kept = trials[trials.apply(keep, axis=1)]
    kept.to_csv(lab / "trials.csv", index=False)
    subjects = pd.read_csv(lab / "subjects.csv", dtype={"subject": str})
    subjects[subjects["subject"].isin(kept["subject"])].to_csv(lab / "subjects.csv", index=False)
    work = root / "proj"
    shutil.copytree(small_build, work, symlinks=True)
    cfg = write_config(root / "local.yaml", {"data": {"source": "local", "local_path": str(lab)}})
    return work, lab, cfg


def test_action_convention_gives_the_same_table1(small_build, tmp_path):
    """synthetic.grf_convention: action writes the load on the plate; preprocess.grf_sign auto gives the same Table 1."""
    work = tmp_path / "proj"
    shutil.copytree(small_build, work, symlinks=True)
    cfg = write_config(tmp_path / "action.yaml", {"synthetic": {"grf_convention": "action"}})
    run_snakemake(work, "-c2", *small_configs(str(cfg)), "--", *EXPERIMENT_TARGETS, timeout=1500)
    c = ezc3d.c3d(str(work / "results/dataset/S01/S01_V0_01.c3d"))
    assert (
        c["data"]["analogs"][0, 2].max() > 1000.0
    )  # raw Fz of the z-down plate positive: the load on the plate
    c = ezc3d.c3d(str(small_build / "results/dataset/S01/S01_V0_01.c3d"))
    assert (
        c["data"]["analogs"][0, 2].min() < -1000.0
    )  # the default: the reaction on the subject, as real exports
    for build, sign in ((small_build, 1), (work, -1)):
        stances = pd.read_csv(build / "results/exp/stances.csv")
        assert (stances[["grf_sign_plate1", "grf_sign_plate2"]] == sign).all().all()
    action = pd.read_csv(work / "results/tables/table1_vp_statistics.csv")
    reaction = pd.read_csv(small_build / "results/tables/table1_vp_statistics.csv")
    assert len(action) > 0 and np.isfinite(action["mean"]).all()
    pd.testing.assert_frame_equal(action, reaction)


def test_a_dataset_without_c10_trials_runs_through(small_build, tmp_path):
    work, _, cfg = _local_copy(small_build, tmp_path, keep=lambda r: r["condition"] != "C10")
    run_snakemake(work, "-c2", *small_configs(str(cfg)), "--", *EXPERIMENT_TARGETS, timeout=1500)
    table = pd.read_csv(work / "results/tables/table1_vp_statistics.csv")
    assert (table.loc[table["condition"] == "C10", "n"] == 0).all()
    assert (table.loc[table["condition"] != "C10", "n"] == 3).all()
    for name in ("grf_vectors", "vp_by_condition", "grf_mean"):
        assert (work / f"results/figures/exp_{name}.png").stat().st_size > 1000, name
    log = (work / "logs/exp/fig_grf_vectors.log").read_text()
    assert "no stance with a VP for condition C10, step 0" in log
    anova = pd.read_csv(work / "results/exp/stats_rm_anova.csv")
    assert (
        anova["status"]
        .str.startswith("not tested: 0 subject(s) with data in all of V0, V10, C10")
        .all()
    )


def test_a_single_subject_gives_not_enough_subjects(small_build, tmp_path):
    work, _, cfg = _local_copy(small_build, tmp_path, keep=lambda r: r["subject"] == "S01")
    run_snakemake(work, "-c2", *small_configs(str(cfg)), "--", *EXPERIMENT_TARGETS, timeout=1500)
    anova = pd.read_csv(work / "results/exp/stats_rm_anova.csv")
    assert (anova["status"] == "not tested: 1 subject(s) with data in all of V0, V10, C10").all()
    md = (work / "results/tables/table1_vp_statistics.md").read_text()
    assert (
        f"**Not enough subjects for the repeated-measures ANOVA** ({len(anova)} of {len(anova)} tests"
        in md
    )
    table = pd.read_csv(work / "results/tables/table1_vp_statistics.csv")
    assert (
        (table["n"] == 1).all()
        and table["p_value"].isna().all()
        and np.isfinite(table["mean"]).all()
    )


def test_a_run_that_excludes_every_trial_fails_loudly(small_build, tmp_path):
    work, lab, cfg = _local_copy(
        small_build, tmp_path, keep=lambda r: r["subject"] == "S01" and r["trial"] == 1
    )
    listed = pd.read_csv(lab / "trials.csv")
    for rel in listed["file"]:
        (lab / rel).write_bytes(b"this is not a C3D file" * 100)
    proc = run_snakemake(
        work, "-c2", *small_configs(str(cfg)), "--", *EXPERIMENT_TARGETS, timeout=1500, check=False
    )
    assert proc.returncode != 0
    log = (work / "logs/exp/virtual_point.log").read_text()
    n = len(listed)
    assert f"every trial of the dataset was excluded ({n} listed, 0 used, {n} excluded)" in log
    assert f"{n} x <file>: not a C3D file" in log
    assert not (
        work / "results/exp/trial_counts.csv"
    ).exists()  # the failed job leaves no table behind
