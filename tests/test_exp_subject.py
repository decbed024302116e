"""Per-subject preprocessing (real C3D files through the reader), NetCDF round trip and analysis."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
from exp_factory import make_trial, write_c3d

from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.experiment.subject import (
    EXCLUSION_COLUMNS,
    VP_COLUMNS,
    analyse_subject,
    preprocess_subject,
)
from vprun.experiment.trial import PreprocessSettings
from vprun.outputs import write_netcdf

VP = {"V0": (-0.03, -0.30), "V10": (-0.06, -0.35), "C10": (-0.08, -0.25), "C0": (-0.03, -0.30)}
PLATE2 = {"V0": 0.0, "V10": -0.10, "C10": -0.10, "C0": -0.10}  # contract §5: C0 lowered too


@pytest.fixture(scope="module")
def subject_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("S01")
    rows = []
    for cond in ("V0", "V10", "C0", "C10"):
        for trial in (1, 2):
            ds = make_trial(
                vp=VP[cond],
                plate_z=(0.0, PLATE2[cond]),
                condition=cond,
                speed=4.8 + 0.05 * trial,
                noise_n=1.0,
                seed=trial,
            )
            path = write_c3d(ds, d / f"S01_{cond}_{trial}.c3d")
            rows.append(
                {
                    "subject": "S01",
                    "condition": cond,
                    "trial": trial,
                    "path": str(path),
                    "mass_kg": 75.0,
                    "height_m": 1.8,
                    "leg_length_m": 0.9,
                    "file_exists": True,
                }
            )
    # a listed file that does not exist, a corrupt file, a trial with a long marker gap
    rows.append(rows[0] | {"trial": 3, "path": str(d / "missing.c3d"), "file_exists": False})
    bad = d / "corrupt.c3d"
    bad.write_bytes(b"not a c3d file")
    rows.append(rows[0] | {"trial": 4, "path": str(bad)})
    gap = make_trial(vp=VP["V0"], condition="V0")
    gap["markers"].loc[{"marker": "L5"}][:, 30:60] = np.nan
    rows.append(rows[0] | {"trial": 5, "path": str(write_c3d(gap, d / "gap.c3d"))})
    # a misspelt marker label, and a file the sheet believes exists but is gone
    rows.append(
        rows[0]
        | {
            "trial": 6,
            "path": str(
                write_c3d(make_trial(condition="V0"), d / "label.c3d", rename={"C7": "C_7"})
            ),
        }
    )
    rows.append(rows[0] | {"trial": 7, "path": str(d / "vanished.c3d"), "file_exists": True})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def processed(subject_files, tmp_path_factory):
    ds, excluded = preprocess_subject(subject_files, settings=PreprocessSettings())
    path = tmp_path_factory.mktemp("nc") / "S01.nc"
    write_netcdf(ds, path)
    with xr.open_dataset(path) as back:
        back = back.load()
    return ds, back, excluded


def test_exclusions_are_recorded_with_reasons(processed):
    _, _, excluded = processed
    assert list(excluded.columns) == EXCLUSION_COLUMNS
    reasons = dict(zip(excluded["trial"], excluded["reason"], strict=True))
    assert set(reasons) == {3, 4, 5, 6, 7}
    assert "label.c3d" in reasons[6] and "C7" in reasons[6]
    assert "vanished.c3d" in reasons[7] and "not found" in reasons[7]
    assert "does not exist" in reasons[3]
    # the reader's own message (TrialFileError) names the file and the problem
    assert "corrupt.c3d" in reasons[4] and re.search("truncated|corrupt|cannot read", reasons[4])
    assert "marker gap too long: L5" in reasons[5]


def test_netcdf_has_trials_units_and_round_trips(processed):
    ds, back, _ = processed
    sizes = dict(back.sizes)
    assert sizes.pop("sample") > 0
    assert sizes == {"condition": 4, "trial": 2, "step": 2, "phase": 101}
    assert list(back["condition"].values) == ["V0", "V10", "C0", "C10"]
    assert list(back["trial"].values) == [1, 2] and back["n_trials"].values.tolist() == [2] * 4
    assert (back["trial_present"].values == 1).all()
    for name, var in back.data_vars.items():
        assert "long_name" in var.attrs, name
        if var.dtype.kind in "fiu":
            assert "units" in var.attrs, name
    np.testing.assert_array_equal(back["raw_grf_z_n"].values, ds["raw_grf_z_n"].values)
    assert back["plate_surface_z_m"].sel(step=0).values.tolist() == [
        [0.0, 0.0],
        [-0.1, -0.1],
        [-0.1, -0.1],
        [-0.1, -0.1],
    ]
    # the factory writes the load on the plate (action): the sign applied is -1 on every plate
    assert back["grf_sign"].dtype == np.int8 and (back["grf_sign"].values == -1).all()
    assert (
        back.attrs["grf_sign_mode"] == "auto"
        and back.attrs["grf_sign_applied"] == "-1 on 16 plate contact(s)"
    )
    assert (back["mirrored"].values == 0).all() and back.attrs["mirrored_trials"] == 0
    assert (back["force_cutoff_hz"].values == 300.0).all() and (
        back["marker_cutoff_hz"].values == 12.0
    ).all()


def test_analysis_recovers_the_vp_per_condition(processed):
    _, back, _ = processed
    stances, vp, gait = analyse_subject(back, settings=AnalysisSettings())
    assert list(vp.columns) == VP_COLUMNS
    assert len(stances) == 16
    c0 = stances[stances["condition"] == "C0"]
    assert c0["vp_x_90_m"].isna().all() and c0["vp_status"].str.startswith("not estimated").all()
    for cond in ("V0", "V10", "C10"):
        for step in (-1, 0):
            row = vp[(vp["condition"] == cond) & (vp["step"] == step) & (vp["dataset"] == 90)].iloc[
                0
            ]
            assert row["n_trials"] == 2
            assert row["vp_x_m"] == pytest.approx(VP[cond][0], abs=3e-3)
            assert row["vp_z_m"] == pytest.approx(VP[cond][1], abs=3e-3)
            assert row["r2"] > 0.99
    assert set(vp["condition"]) == {"V0", "V10", "C10"}
    s0 = stances[stances["step"] == 0]
    # duty factor = stance time / (2 (TD0 - TD-1)); contacts 0.20-0.38 s and 0.55-0.72 s
    np.testing.assert_allclose(s0["duty_factor"], 0.17 / 0.70, atol=0.01)
    g = gait[(gait["condition"] == "V0") & (gait["step"] == 0)].iloc[0]
    assert g["n_trials"] == 2 and g["speed_m_per_s"] == pytest.approx(4.875, abs=2e-3)


def test_subject_without_usable_trials_gives_an_empty_dataset(subject_files, tmp_path):
    rows = subject_files[subject_files["trial"] >= 3]
    ds, excluded = preprocess_subject(rows, settings=PreprocessSettings())
    assert ds.sizes["trial"] == 0 and len(excluded) == 5
    assert list(ds["condition"].values) == ["V0", "V10", "C0", "C10"]
    assert ds["n_trials"].values.tolist() == [0, 0, 0, 0]
    write_netcdf(ds, tmp_path / "empty.nc")
    with xr.open_dataset(tmp_path / "empty.nc") as back:
        stances, vp, gait = analyse_subject(back.load(), settings=AnalysisSettings())
    assert len(stances) == 0 and (vp["n_trials"] == 0).all() and vp["vp_x_m"].isna().all()


def test_trial_counts_account_for_every_listed_trial(subject_files, processed):
    from vprun.experiment.aggregate import trial_counts

    _, back, excluded = processed
    stances, _, _ = analyse_subject(back, settings=AnalysisSettings())
    counts = trial_counts(subject_files, stances, excluded).set_index("condition")
    assert counts.loc["V0", "n_listed"] == 7 and counts.loc["V0", "n_used"] == 2
    assert counts.loc["V0", "n_excluded"] == 5
    assert not counts.loc["C0", "vp_estimated"] and counts.loc["C10", "vp_estimated"]
    with pytest.raises(ValueError, match="neither used nor excluded"):
        trial_counts(subject_files, stances, excluded.iloc[:1])


def test_figures_render(processed, tmp_path):
    from vprun.experiment.aggregate import mean_grf_curves
    from vprun.experiment.plots import (
        plot_grf_vectors,
        plot_mean_grf,
        plot_vp_by_condition,
        representative_trial,
    )
    from vprun.plotting import save_figure

    _, back, _ = processed
    stances, vp, _ = analyse_subject(back, settings=AnalysisSettings())
    row = representative_trial(stances, condition="V0", step=0)
    spreads = stances[(stances.condition == "V0") & (stances.step == 0)]["vp_spread_90_m"]
    assert abs(row["vp_spread_90_m"] - spreads.median()) == (spreads - spreads.median()).abs().min()
    fig = plot_grf_vectors([("V0", back, int(row["trial"]), row)], settings=AnalysisSettings())
    save_figure(fig, [tmp_path / "v.png", tmp_path / "v.pdf"])
    save_figure(plot_vp_by_condition(vp, conditions=["V0", "V10", "C10"]), [tmp_path / "b.png"])
    curves, phase = mean_grf_curves([back], conditions=["V0", "V10", "C10"])
    assert curves["V0"].shape == (1, 2, 101)
    assert curves["V0"][0, 1].max() == pytest.approx(2.5, abs=0.1)  # factory peak 2.5 BW
    save_figure(plot_mean_grf(curves, phase), [tmp_path / "m.png"])
    assert all((tmp_path / n).stat().st_size > 1000 for n in ("v.png", "v.pdf", "b.png", "m.png"))


# --- containment of the per-stance analysis (issue 13) -------------------------------------------


def test_analysing_files_in_workers_gives_the_same_tables_as_one_by_one(processed, tmp_path):
    """analyse_files shares the subjects among forked workers: the tables, written as the job
    writes them, are byte-identical to the one-by-one analysis, in the order of the files."""
    from vprun.experiment.subject_analysis import analyse_files
    from vprun.outputs import write_csv

    _, back, _ = processed
    paths = []
    for k, subject in enumerate(("S03", "S01", "S02")):
        ds = back.copy(deep=True)
        ds.attrs["subject"] = subject
        # a different subject: its CoP shifted by k cm, so that a mix-up of subjects shows
        ds["raw_cop_rel_x_m"] = ds["raw_cop_rel_x_m"] + 0.01 * k
        paths.append(tmp_path / f"{subject}.nc")
        write_netcdf(ds, paths[-1])
    settings = AnalysisSettings()
    serial = analyse_files(paths, settings=settings, workers=1)
    parallel = analyse_files(paths, settings=settings, workers=2)
    assert [r.subject for r in serial] == [r.subject for r in parallel] == ["S03", "S01", "S02"]
    assert len({float(r.vp["vp_x_m"].iloc[0]) for r in serial}) == 3
    for one, two in zip(serial, parallel, strict=True):
        assert one.excluded == two.excluded == []
        for name in ("stances", "vp", "gait"):
            a, b = (
                tmp_path / f"a_{one.subject}_{name}.csv",
                tmp_path / f"b_{one.subject}_{name}.csv",
            )
            write_csv(getattr(one, name), a)
            write_csv(getattr(two, name), b)
            assert a.read_bytes() == b.read_bytes(), (one.subject, name)
    # the same as analyse_subject of each dataset itself
    with xr.open_dataset(paths[1]) as ds:
        stances, _, _ = analyse_subject(ds.load(), settings=settings)
    pd.testing.assert_frame_equal(stances, serial[1].stances, check_exact=True)


def _broken_copy(back: xr.Dataset, path) -> tuple[xr.Dataset, int]:
    """A preprocessed file in which one V10 trial's step-0 stance has no samples (n_samples 0).

    Returns the file as read back and the broken trial's number.
    """
    bad = back.copy(deep=True)
    v10 = bad.sel(condition="V10")
    trial = int(v10["trial"].values[np.flatnonzero(v10["trial_present"].values)[0]])
    slot = (
        list(bad["condition"].values).index("V10"),
        list(bad["trial"].values).index(trial),
        list(bad["step"].values).index(0),
    )
    bad["n_samples"].values[slot] = 0
    write_netcdf(bad, path)
    with xr.open_dataset(path) as stored:
        return stored.load(), trial


def test_a_trial_whose_analysis_fails_becomes_an_exclusion_row(processed, tmp_path):
    _, back, _ = processed
    bad, trial = _broken_copy(back, tmp_path / "S01.nc")
    broken_file = str(bad["source_file"].sel(condition="V10", trial=trial).values)
    # without a list to record into, the error propagates (nothing is dropped silently)
    with pytest.raises(IndexError):
        analyse_subject(bad, settings=AnalysisSettings())
    excluded: list[dict] = []
    stances, vp, gait = analyse_subject(bad, settings=AnalysisSettings(), excluded=excluded)
    assert len(excluded) == 1
    row = excluded[0]
    assert list(row) == EXCLUSION_COLUMNS
    assert (row["subject"], row["condition"], row["trial"], row["file"]) == (
        "S01",
        "V10",
        trial,
        broken_file,
    )
    assert row["reason"].startswith(f"unexpected IndexError while analysing {broken_file}: ")
    # the other trials are analysed as before; the broken one is in no table
    assert len(stances) == 2 * (int(back["trial_present"].sum()) - 1)
    assert broken_file not in set(stances["file"])
    v10 = vp[(vp["condition"] == "V10") & (vp["dataset"] == 90)]
    assert (v10["n_trials"] == 1).all()
    good, _, _ = analyse_subject(back, settings=AnalysisSettings())
    pd.testing.assert_frame_equal(
        stances.reset_index(drop=True),
        good[good["file"] != broken_file].reset_index(drop=True),
    )


def _run_virtual_point_job(results: Path, sheet_rows: pd.DataFrame, pre_excluded: pd.DataFrame):
    """Run workflow/scripts/exp_virtual_point.py on results/exp/preprocessed/S01.nc as its job would."""
    import runpy
    from types import SimpleNamespace

    from vprun.outputs import write_csv

    nc = results / "exp" / "preprocessed" / "S01.nc"
    excluded_csv = results / "exp" / "excluded" / "S01.csv"
    write_csv(pre_excluded, excluded_csv)
    sheet = results / "data" / "trial_sheet.csv"
    write_csv(sheet_rows, sheet)
    out = {
        "stances": "stances.csv",
        "vp": "vp_per_subject.csv",
        "gait": "gait_per_subject.csv",
        "excluded": "excluded_trials.csv",
        "counts": "trial_counts.csv",
    }
    snakemake = SimpleNamespace(
        input=SimpleNamespace(sheet=str(sheet), nc=[str(nc)], excluded=[str(excluded_csv)]),
        output=SimpleNamespace(
            subject_stances=[str(results / "exp/stances/S01.csv")],
            subject_vp=[str(results / "exp/vp/S01.csv")],
            subject_gait=[str(results / "exp/gait/S01.csv")],
            **{k: str(results / "exp" / v) for k, v in out.items()},
        ),
        params=SimpleNamespace(analysis={"drop_fraction": 0.1, "r2_instants": 100}),
        log=[str(results.parent / "logs" / "virtual_point.log")],
        threads=2,
    )
    script = Path(__file__).resolve().parents[1] / "workflow/scripts/exp_virtual_point.py"
    runpy.run_path(str(script), init_globals={"snakemake": snakemake}, run_name="__main__")


def test_the_virtual_point_job_records_an_analysis_failure_in_excluded_trials(
    subject_files, processed, tmp_path
):
    """The job on a crafted preprocessed file finishes, and results/exp/excluded_trials.csv holds the
    preprocessing exclusions and the analysis failure; the trial counts account for it."""
    _, back, pre_excluded = processed
    results = tmp_path / "results"
    nc = results / "exp" / "preprocessed" / "S01.nc"
    nc.parent.mkdir(parents=True)
    bad, trial = _broken_copy(back, nc)
    _run_virtual_point_job(results, subject_files, pre_excluded)
    table = pd.read_csv(results / "exp/excluded_trials.csv", dtype={"subject": str})
    assert list(table.columns) == EXCLUSION_COLUMNS
    assert len(table) == len(pre_excluded) + 1
    last = table.iloc[-1]
    assert last["file"] == str(bad["source_file"].sel(condition="V10", trial=trial).values)
    assert last["condition"] == "V10" and last["trial"] == trial
    assert "unexpected IndexError while analysing" in last["reason"]
    counts = pd.read_csv(results / "exp/trial_counts.csv").set_index("condition")
    assert counts.loc["V10", "n_listed"] == 2
    assert counts.loc["V10", "n_used"] == 1 and counts.loc["V10", "n_excluded"] == 1
    assert "unexpected error while analysing" in (tmp_path / "logs/virtual_point.log").read_text()


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_a_job_whose_analysis_fails_for_every_trial_fails_loudly(
    subject_files, processed, tmp_path
):
    from vprun.experiment.aggregate import AllTrialsExcludedError

    _, back, pre_excluded = processed
    results = tmp_path / "results"
    nc = results / "exp" / "preprocessed" / "S01.nc"
    nc.parent.mkdir(parents=True)
    bad = back.copy(deep=True)
    bad["n_samples"].values[:] = 0
    write_netcdf(bad, nc)
    with pytest.raises(AllTrialsExcludedError) as info:
        _run_virtual_point_job(results, subject_files, pre_excluded)
    n_listed, n_used = len(subject_files), int(back["trial_present"].sum())
    assert (
        f"every trial of the dataset was excluded ({n_listed} listed, 0 used, {n_listed} excluded)"
        in str(info.value)
    )
    assert f"{n_used} x unexpected IndexError while analysing <file>" in str(info.value)
    assert not (results / "exp/excluded_trials.csv").exists()
