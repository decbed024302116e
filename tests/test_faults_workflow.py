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
    ("S01/S01_V0_01.c3d", lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 2]), "truncated"),
    ("S01/S01_V0_02.c3d", lambda p: p.write_bytes(b"this is not a C3D file" * 100), "not a C3D file"),
    ("S01/S01_V10_01.c3d", lambda p: p.unlink(), "does not exist"),
    ("S01/S01_V10_02.c3d", lambda p: _edit_c3d(p, lambda c: _rename_marker(c, "C7", "C8")), "misspelt"),
    ("S02/S02_V0_01.c3d", lambda p: _edit_c3d(p, lambda c: _marker_gap(c, "L_GTR", slice(40, 80))),
     "marker gap too long"),
    ("S02/S02_V0_02.c3d", lambda p: _edit_c3d(p, lambda c: _analog(c, "Fz2", lambda x: 0.0 * x)),
     "plate 2"),
    ("S02/S02_V10_01.c3d", lambda p: _edit_c3d(p, lambda c: _analog(c, "Fx1", lambda x: np.clip(x, -50.0, 50.0))),
     "saturated"),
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
