"""The experiment rules in the workflow (small synthetic config): outputs exist, Table 1 is traceable.

Runs ``snakemake -c2`` on the experiment targets in a temporary copy of the
project; the data stage (synthetic generator, trial sheet) runs first as
their dependency.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from conftest import copy_project, run_snakemake
from helpers.agreed_columns import EXCLUDED_TRIALS_COLUMNS, TABLE1_COLUMNS, VP_PER_SUBJECT_COLUMNS

SMALL = "tests/configs/small.yaml"
TARGETS = [
    "results/tables/table1_vp_statistics.csv",
    "results/exp/stats_vp_ttest_vs_zero.csv",
    "results/exp/trial_counts.csv",
    "results/figures/exp_grf_vectors.png",
    "results/figures/exp_vp_by_condition.pdf",
    "results/figures/exp_grf_mean.png",
]

pytestmark = pytest.mark.integration


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    work = copy_project(tmp_path_factory.mktemp("exp_wf") / "proj")
    run_snakemake(
        work, "-c2", "--configfile", "config/config.yaml", SMALL, "--", *TARGETS, timeout=1200
    )
    return work


def test_outputs_exist_with_the_agreed_columns(built):
    for t in TARGETS:
        assert (built / t).stat().st_size > 0, t
    vp = pd.read_csv(built / "results/exp/vp_per_subject.csv")
    assert list(vp.columns) == VP_PER_SUBJECT_COLUMNS
    ex = pd.read_csv(built / "results/exp/excluded_trials.csv")
    assert list(ex.columns) == EXCLUDED_TRIALS_COLUMNS
    t1 = pd.read_csv(built / "results/tables/table1_vp_statistics.csv")
    assert list(t1.columns) == TABLE1_COLUMNS
    for ext in ("md", "tex"):
        assert (built / f"results/tables/table1_vp_statistics.{ext}").stat().st_size > 500
    nc = sorted((built / "results/exp/preprocessed").glob("*.nc"))
    assert len(nc) == vp["subject"].nunique()


# variable -> (table, column, dataset, factor to paper units); written here, independently of vprun.stats
SOURCES = {
    "vp_x_100": ("vp", "vp_x_m", 100, 100.0),
    "vp_x_90": ("vp", "vp_x_m", 90, 100.0),
    "vp_z_100": ("vp", "vp_z_m", 100, 100.0),
    "vp_z_90": ("vp", "vp_z_m", 90, 100.0),
    "r2_100": ("vp", "r2", 100, 100.0),
    "r2_90": ("vp", "r2", 90, 100.0),
    "impulse_brake_x": ("gait", "impulse_brake_x_norm", None, 1.0),
    "impulse_brake_z": ("gait", "impulse_brake_z_norm", None, 1.0),
    "impulse_prop_x": ("gait", "impulse_prop_x_norm", None, 1.0),
    "impulse_prop_z": ("gait", "impulse_prop_z_norm", None, 1.0),
    "velocity": ("gait", "speed_m_per_s", None, 1.0),
    "stance_time": ("gait", "stance_time_s", None, 1.0),
    "duty_factor": ("gait", "duty_factor", None, 100.0),
}


def test_table1_means_and_sds_recomputed_from_the_per_subject_csvs(built):
    tables = {
        "vp": pd.read_csv(built / "results/exp/vp_per_subject.csv"),
        "gait": pd.read_csv(built / "results/exp/gait_per_subject.csv"),
    }
    t1 = pd.read_csv(
        built / "results/tables/table1_vp_statistics.csv", keep_default_na=False, na_values=[""]
    )
    assert set(t1["variable"]) == set(SOURCES)
    assert set(t1["condition"]) == {"V0", "V10", "C10"}
    for row in t1.itertuples():
        table, col, dataset, factor = SOURCES[row.variable]
        src = tables[table]
        sel = src[(src["condition"] == row.condition) & (src["step"] == row.step)]
        if dataset is not None:
            sel = sel[sel["dataset"] == dataset]
        vals = sel[col].dropna().to_numpy() * factor
        assert row.n == vals.size
        assert row.mean == pytest.approx(vals.mean(), rel=1e-8, abs=1e-10)
        assert row.sd == pytest.approx(vals.std(ddof=1), rel=1e-8, abs=1e-10)
    anova = pd.read_csv(built / "results/exp/stats_rm_anova.csv")
    m = t1.merge(anova, on=["variable", "step"], suffixes=("", "_anova"))
    assert np.allclose(m["F"], m["F_anova"], equal_nan=True)


def test_every_listed_trial_is_counted(built):
    counts = pd.read_csv(built / "results/exp/trial_counts.csv")
    sheet = pd.read_csv(built / "results/data/trial_sheet.csv")
    assert counts["n_listed"].sum() == len(sheet)
    assert (counts["n_listed"] == counts["n_used"] + counts["n_excluded"]).all()


def test_changing_a_preprocessing_key_reruns_only_the_experiment(built):
    cfg = built / "bump.yaml"
    cfg.write_text("preprocess:\n  marker_cutoff_hz: 10.0\n")
    proc = run_snakemake(
        built,
        "-n",
        "-c2",
        "--configfile",
        "config/config.yaml",
        SMALL,
        str(cfg),
        "--",
        *TARGETS,
        timeout=600,
    )
    jobs = proc.stdout.split("Job stats:", 1)[1]
    assert "exp_preprocess" in jobs and "exp_table1" in jobs
    assert "generate_synthetic" not in jobs and "base_gait" not in jobs
