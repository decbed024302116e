"""Plausibility checks of one trial (issue 10, item 4) and containment of trial errors (issue 13, item 6).

Each test injects one fault, into a factory dataset (tests/exp_factory.py), into a C3D file of the
synthetic generator edited with ezc3d, or takes a real recording of another lab
(/work/shared/real-c3d/relabelled/, skipped when absent), and checks the message of the exclusion.
"""

from __future__ import annotations

import re
from pathlib import Path

import ezc3d
import numpy as np
import pandas as pd
import pytest
import xarray as xr
from exp_factory import make_trial, write_c3d

from vprun.experiment import open_preprocessed
from vprun.experiment.aggregate import (
    AllTrialsExcludedError,
    check_usable_trials,
    exclusion_summary,
)
from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.plausibility import PlausibilitySettings, min_filter_frames
from vprun.experiment.stance_analysis import AnalysisSettings
from vprun.experiment.subject import analyse_subject, preprocess_subject
from vprun.experiment.trial import PreprocessSettings, preprocess_trial
from vprun.io.c3d import read_trial, write_trial
from vprun.outputs import write_netcdf
from vprun.synthetic import SyntheticSettings, draw_subjects, generate_trial

SETTINGS = PreprocessSettings()
VP = (-0.03, -0.30)
REAL = (
    Path(__file__).resolve().parents[2] / "shared" / "real-c3d" / "relabelled"
)  # ../shared beside the project


def _expect(ds, match, *, settings=SETTINGS, **kw):
    with pytest.raises(TrialUnusableError, match=match) as info:
        preprocess_trial(ds, settings=settings, mass_kg=75.0, **kw)
    return info.value


def _rows(paths, conditions=None, height_m=1.8):
    conditions = conditions or ["V0"] * len(paths)
    return pd.DataFrame(
        [
            {
                "subject": "S01",
                "condition": c,
                "trial": k + 1,
                "path": str(p),
                "mass_kg": 75.0,
                "height_m": height_m,
                "leg_length_m": 0.9,
                "file_exists": True,
            }
            for k, (p, c) in enumerate(zip(paths, conditions, strict=True))
        ]
    )


# --- synthetic C3D files (generator, with plate noise), edited with ezc3d -------------------------

SYN = SyntheticSettings(scale="small")


@pytest.fixture(scope="module")
def synthetic_files(tmp_path_factory):
    """Two trials of synthetic subject S01 (V0, V10), written as the generator writes them."""
    root = tmp_path_factory.mktemp("syn")
    subject = draw_subjects(SYN)[0]
    out = {}
    for cond in ("V0", "V10"):
        tr = generate_trial(subject, cond, 1, settings=SYN, subject_index=0)
        path = root / f"{cond}.c3d"
        write_trial(
            path,
            markers_m=tr.markers,
            plate_signals=tr.plate_signals,
            plates=tr.plates,
            condition=cond,
        )
        out[cond] = (tr, path, subject)
    return out


def _edit(src, dst, edit):
    c = ezc3d.c3d(str(src))
    edit(c)
    c.write(str(dst))
    return dst


def _set_analog(label, fn):
    def edit(c):
        labels = [s.strip() for s in c["parameters"]["ANALOG"]["LABELS"]["value"]]
        an = c["data"]["analogs"]
        k = labels.index(label)
        an[0, k, :] = fn(an[0, k, :])
        c["data"]["analogs"] = an

    return edit


def test_synthetic_files_pass_every_check(synthetic_files):
    for cond, (_, path, subject) in synthetic_files.items():
        tr = preprocess_trial(
            read_trial(path),
            settings=SETTINGS,
            mass_kg=subject.mass_kg,
            height_m=subject.height_m,
            condition=cond,
        )
        assert tr.grf_sign == (1, 1) and not tr.mirrored and tr.notes == ()
        assert 0.7 < tr.c7_height_ratio < 0.85


@pytest.mark.parametrize("channel", ["Fx1", "Fy1", "Fz1", "Mx1", "My2", "Mz1"])
def test_a_dead_channel_on_any_of_the_six_plate_channels(synthetic_files, tmp_path, channel):
    _, src, subject = synthetic_files["V0"]
    path = _edit(src, tmp_path / "dead.c3d", _set_analog(channel, lambda x: 0.0 * x))
    name, plate = channel[:2], channel[2]
    exc = _expect(
        read_trial(path),
        rf"plate {plate} {name} (is constant .*: dead channel|is a dead channel)",
        height_m=subject.height_m,
        condition="V0",
    )
    assert exc.check == "dead_channel"


def test_moments_in_newton_metres_labelled_newton_millimetres(synthetic_files, tmp_path):
    _, src, subject = synthetic_files["V0"]
    plate = 2
    path = src
    for name in ("Mx", "My", "Mz"):
        path = _edit(path, tmp_path / "nm.c3d", _set_analog(f"{name}{plate}", lambda x: x / 1000.0))
    exc = _expect(
        read_trial(path),
        rf"the GRF lines of plate {plate} all pass within 0.0\d\d mm of one point fixed "
        r"in the lab, 0.04\d m below its surface \(the transducer\): its moments carry almost nothing "
        r".*moments in the wrong unit \(N m labelled N mm\?\)",
        height_m=subject.height_m,
        condition="V0",
    )
    assert exc.check == "grf_pivot_min_spread_m"


def test_plate_corners_rotated_relative_to_the_data(synthetic_files, tmp_path):
    tr, src, subject = synthetic_files["V0"]
    offset = [abs(np.nanmean(tr.foot_cop[k, 0]) - tr.plates[k].centre_m[0]) for k in range(2)]
    plate = int(np.argmax(offset)) + 1

    def rotate(c):  # the corner order turned by two places: the plate frame rotated by 180 degrees
        corners = np.array(c["parameters"]["FORCE_PLATFORM"]["CORNERS"]["value"], dtype=float)
        corners[:, :, plate - 1] = corners[:, [2, 3, 0, 1], plate - 1]
        c["parameters"]["FORCE_PLATFORM"]["CORNERS"]["value"] = corners

    path = _edit(src, tmp_path / "rot.c3d", rotate)
    _expect(
        read_trial(path),
        rf"plate {plate}.*plate CORNERS rotated relative to the data",
        height_m=subject.height_m,
        condition="V0",
    )


def test_loaded_cop_outside_the_plate():
    ds = make_trial(vp=VP)
    corners = np.zeros((2, 3, 4))
    for k, cx in enumerate((0.0, 1.8)):
        corners[k, 0] = cx + np.array([0.45, -0.45, -0.45, 0.45])
        corners[k, 1] = np.array([-0.30, -0.30, 0.30, 0.30])
    ds["plate_corners"] = (("plate", "axis", "corner"), corners)
    preprocess_trial(ds, settings=SETTINGS, mass_kg=75.0)  # inside: fine
    ds["plate_corners"].values[0, 0] -= 0.5  # the plate outline half a metre behind the CoP
    exc = _expect(
        ds,
        r"CoP outside plate 1: 100% of the loaded samples \(more than preprocess.plausibility."
        r"cop_outside_max_fraction = 0.05\) lie more than 0.02 m outside",
    )
    assert exc.check == "cop_outside_margin_m"


# --- markers -----------------------------------------------------------------------------------------


def test_markers_whose_units_do_not_match_their_size(tmp_path):
    ds = make_trial(vp=VP)
    # the factory's lowest foot marker (TOE5) is 0.02 m above the level plates
    expected = (float(np.median(ds["markers"].sel(marker="C7", axis="z"))) - 0.02) / 1.8
    ratio = preprocess_trial(ds, settings=SETTINGS, mass_kg=75.0, height_m=1.8).c7_height_ratio
    assert ratio == pytest.approx(expected, rel=1e-3) and 0.6 < ratio < 1.0
    small = ds.copy(deep=True)
    small["markers"] = small["markers"] * 1e-3  # metres stored under POINT:UNITS "mm"
    exc = _expect(
        small,
        r"marker scale implausible: C7 stands 0.001\d* m above the feet, 0.000\d* x the "
        r"subject's height 1.8 m \(allowed 0.6-1\)",
        height_m=1.8,
    )
    assert exc.check == "c7_height_ratio"
    # through a C3D file: millimetres labelled as metres are 1000 times too large
    path = write_c3d(make_trial(vp=VP), tmp_path / "units.c3d")

    def metres(
        c,
    ):  # a consistent metre file (plates in m and N m), but the marker values left in mm
        c["parameters"]["POINT"]["UNITS"]["value"] = ["m"]
        fp = c["parameters"]["FORCE_PLATFORM"]
        fp["CORNERS"]["value"] = np.array(fp["CORNERS"]["value"]) / 1000.0
        fp["ORIGIN"]["value"] = np.array(fp["ORIGIN"]["value"]) / 1000.0
        units = [str(u).strip() for u in c["parameters"]["ANALOG"]["UNITS"]["value"]]
        c["parameters"]["ANALOG"]["UNITS"]["value"] = ["Nm" if u == "Nmm" else u for u in units]
        an = c["data"]["analogs"]
        for k, u in enumerate(units):
            if u == "Nmm":
                an[0, k, :] /= 1000.0
        c["data"]["analogs"] = an

    path = _edit(path, tmp_path / "units_m.c3d", metres)
    _, excluded = preprocess_subject(_rows([path]), settings=SETTINGS)
    assert len(excluded) == 1
    assert (
        "marker scale implausible" in excluded["reason"].iloc[0]
        and "POINT:UNITS 'm'" in excluded["reason"].iloc[0]
    )


def test_a_runner_in_minus_x_is_mirrored_and_recorded(tmp_path):
    ds = make_trial(vp=VP)
    forward = preprocess_trial(ds, settings=SETTINGS, mass_kg=75.0)
    back = ds.copy(deep=True)
    for var in ("markers", "grf", "cop"):  # the same trial seen from the other end of the runway
        back[var].loc[{"axis": "x"}] = -ds[var].sel(axis="x")
        back[var].loc[{"axis": "y"}] = -ds[var].sel(axis="y")
    tr = preprocess_trial(back, settings=SETTINGS, mass_kg=75.0)
    assert tr.mirrored and not forward.mirrored
    assert "runner in -X" in tr.notes[0]
    for a, b in zip(tr.steps, forward.steps, strict=True):
        np.testing.assert_allclose(a.cop_rel_x_m, b.cop_rel_x_m, atol=1e-9)
        np.testing.assert_allclose(a.grf_x_n, b.grf_x_n, atol=1e-6)
        np.testing.assert_allclose(a.com_vx_m_per_s, b.com_vx_m_per_s, atol=1e-9)
        assert a.stance_leg == b.stance_leg
    # recorded in the NetCDF and in the per-trial columns of the stance table
    ds_subject, _ = preprocess_subject(
        _rows(["back.c3d", "fwd.c3d"]),
        settings=SETTINGS,
        reader=lambda p, **kw: back if p == "back.c3d" else ds,
    )
    write_netcdf(ds_subject, tmp_path / "S01.nc")
    stored = open_preprocessed(tmp_path / "S01.nc")
    assert stored["mirrored"].sel(condition="V0").values.tolist() == [1, 0]
    assert stored.attrs["mirrored_trials"] == 1
    stances, _, _ = analyse_subject(stored, settings=AnalysisSettings())
    assert stances.groupby("trial")["mirrored"].first().to_dict() == {1: 1, 2: 0}


def test_slow_treadmill_like_trial_is_not_running():
    ds = make_trial(vp=VP, speed=0.4)
    exc = _expect(
        ds,
        r"not a running trial over the plates: mean horizontal CoM speed 0.40 m/s is below "
        r"preprocess.plausibility.min_running_speed_m_per_s = 2 m/s",
    )
    assert exc.check == "min_running_speed_m_per_s"


# --- plates against the condition ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("condition", "plate2_z", "ok"),
    [
        ("V0", 0.0, True),
        ("V0", -0.10, False),
        ("V10", -0.10, True),
        ("V10", 0.0, False),
        ("C10", -0.10, True),
        ("C10", 0.0, False),
        ("C0", -0.10, True),
        ("C0", 0.0, False),
    ],
)
def test_plate2_surface_against_the_condition(condition, plate2_z, ok):
    ds = make_trial(vp=VP, plate_z=(0.0, plate2_z), condition=condition)
    if ok:
        preprocess_trial(ds, settings=SETTINGS, mass_kg=75.0, condition=condition)
        return
    kind = "level" if condition == "V0" else "lowered by 0.1 m"
    exc = _expect(
        ds,
        rf"plate 2 surface at {re.escape(f'{plate2_z:+.3f}')} m relative to plate 1, but condition {condition} "
        rf"has it {kind}",
        condition=condition,
    )
    assert exc.check == "surface_height_tolerance_m"


# --- filtering limits --------------------------------------------------------------------------------


def _resampled(ds, point_step, analog_step):
    out = ds.isel(time=slice(None, None, point_step), analog_time=slice(None, None, analog_step))
    out.attrs = dict(
        ds.attrs,
        point_rate_hz=ds.attrs["point_rate_hz"] / point_step,
        analog_rate_hz=ds.attrs["analog_rate_hz"] / analog_step,
    )
    return out


def test_cutoff_above_nyquist_is_lowered_and_recorded_or_excludes(tmp_path):
    ds = _resampled(make_trial(vp=VP), 2, 2)  # 125 Hz / 500 Hz
    settings = PreprocessSettings(marker_cutoff_hz=70.0)  # above 62.5 Hz; force 300 Hz above 250 Hz
    tr = preprocess_trial(ds, settings=settings, mass_kg=75.0)
    assert tr.marker_cutoff_hz == pytest.approx(50.0) and tr.force_cutoff_hz == pytest.approx(200.0)
    assert tr.notes == (
        "marker cut-off lowered from 70 Hz to 50 Hz (0.8 x Nyquist of 125 Hz)",
        "force cut-off lowered from 300 Hz to 200 Hz (0.8 x Nyquist of 500 Hz)",
    )
    strict = PreprocessSettings(plausibility=PlausibilitySettings(cutoff_above_nyquist="exclude"))
    exc = _expect(
        ds,
        r"force cut-off 300 Hz is at or above the Nyquist frequency 250 Hz of this file \(500 Hz; "
        r"preprocess.plausibility.cutoff_above_nyquist = exclude\)",
        settings=strict,
    )
    assert exc.check == "cutoff_above_nyquist"
    # through the subject's job: never a ValueError, the change is in the NetCDF
    out, excluded = preprocess_subject(
        _rows(["slow.c3d"]), settings=PreprocessSettings(), reader=lambda p, **kw: ds
    )
    assert excluded.empty and out["force_cutoff_hz"].sel(condition="V0").values.tolist() == [200.0]
    assert (
        out.attrs["cutoff_changes"]
        == "force cut-off lowered from 300 Hz to 200 Hz (0.8 x Nyquist of 500 Hz)"
    )
    _, excluded = preprocess_subject(
        _rows(["slow.c3d"]), settings=strict, reader=lambda p, **kw: ds
    )
    assert "at or above the Nyquist frequency" in excluded["reason"].iloc[0]


@pytest.mark.parametrize("n_frames", [1, 2, 5, 10])
def test_trials_too_short_to_filter_are_exclusions(n_frames):
    ds = make_trial(vp=VP).isel(time=slice(0, n_frames), analog_time=slice(0, 4 * n_frames))
    assert min_filter_frames(4) > 10
    _expect(
        ds,
        rf"trial too short to filter: {n_frames} point frame\(s\); the order-4 zero-lag filter needs "
        rf"at least {min_filter_frames(4)}",
    )
    _, excluded = preprocess_subject(
        _rows(["short.c3d"]), settings=SETTINGS, reader=lambda p, **kw: ds
    )
    assert excluded["reason"].iloc[0].startswith("trial too short to filter")


# --- gait patterns -----------------------------------------------------------------------------------


def test_double_support_and_long_contacts_are_walking():
    exc = _expect(
        make_trial(vp=VP, stance=((0.20, 0.60), (0.55, 0.72))),
        r"double support: plates 1 and 2 are loaded together for 0.05 s .*: a walking trial",
    )
    assert exc.check == "walking_or_treadmill"
    _expect(
        make_trial(vp=VP, stance=((0.05, 0.55), (0.62, 0.80))),
        r"contact of 0.50 s on plate 1 is longer than preprocess.plausibility.max_stance_s = 0.45 s",
    )


def test_many_contacts_on_one_plate_are_a_treadmill():
    ds = make_trial(vp=VP)
    fz = ds["grf"].sel(plate=1, axis="z").values
    steps = sum(np.roll(fz, k) for k in (0, 250, 500))
    ds["grf"].loc[{"plate": 1, "axis": "z"}] = steps
    _expect(
        ds,
        r"3 separate contacts on plate 1 \(durations 0.18, 0.18, 0.18 s\): a treadmill or overground "
        "walking trial",
    )


@pytest.mark.skipif(
    not REAL.is_dir(), reason="real recordings in /work/shared/real-c3d not available"
)
@pytest.mark.parametrize(
    ("name", "phrase"),
    [
        (
            "btk_PiG_Motion-FlatFoot-Full.c3d",
            "contact of 0.59 s on plate 1 is longer than preprocess.plausibility."
            "max_stance_s = 0.45 s for running: a walking trial?",
        ),
        ("c3dorg_sample10_type-2a.c3d", "contact of 0.50 s on plate 1 is longer than"),
        (
            "gaitalytics_treadmill_events.c3d",
            "11 separate contacts on plate 1 (durations 0.23, 0.74, 1.11, 1.06, 0.71, "
            "0.70, ... s): a treadmill or overground walking trial",
        ),
    ],
)
def test_real_walking_and_treadmill_recordings_say_what_was_seen(name, phrase):
    _, excluded = preprocess_subject(_rows([REAL / name], height_m=1.75), settings=SETTINGS)
    assert len(excluded) == 1
    assert phrase in excluded["reason"].iloc[0], excluded["reason"].iloc[0]


@pytest.mark.skipif(
    not REAL.is_dir(), reason="real recordings in /work/shared/real-c3d not available"
)
def test_real_three_plate_walk_read_with_declared_plate_units_is_walking():
    """Vicon Workstation labels its calibrated plate channels "V"; a lab profile declares N and N mm."""
    from functools import partial

    from vprun.io.lab import LabProfile, load_lab_profile

    lab = LabProfile(
        name="workstation",
        landmarks=load_lab_profile("contract").landmarks,
        plate_units={"force": "N", "moment": "N.mm"},
    )
    _, excluded = preprocess_subject(
        _rows([REAL / "btk_others_FunctionalWalk.c3d"], height_m=1.75),
        settings=SETTINGS,
        reader=partial(read_trial, lab=lab),
    )
    assert excluded["reason"].tolist() == [
        "contact of 0.65 s on plate 1 is longer than preprocess.plausibility."
        "max_stance_s = 0.45 s for running: a walking trial?"
    ]


# --- GRF sign ----------------------------------------------------------------------------------------


def test_both_conventions_give_the_same_trial_and_the_sign_is_recorded(tmp_path):
    ds = make_trial(vp=VP, noise_n=1.0, seed=3)
    action = write_c3d(ds, tmp_path / "action.c3d", convention="action")
    reaction = write_c3d(ds, tmp_path / "reaction.c3d", convention="reaction")
    raw = ezc3d.c3d(str(reaction))["data"]["analogs"][0, 2]
    assert (
        raw.min() < -1000.0 and raw.max() < 10.0
    )  # the raw Fz of the z-down plate is negative in stance
    a = preprocess_trial(read_trial(action), settings=SETTINGS, mass_kg=75.0)
    r = preprocess_trial(read_trial(reaction), settings=SETTINGS, mass_kg=75.0)
    assert a.grf_sign == (-1, -1) and r.grf_sign == (1, 1)
    for sa, sr in zip(a.steps, r.steps, strict=True):
        np.testing.assert_array_equal(sa.grf_z_n, sr.grf_z_n)
        np.testing.assert_array_equal(sa.cop_rel_x_m, sr.cop_rel_x_m)
        assert sa.grf_z_n.max() > 1000.0
    out, _ = preprocess_subject(_rows([action, reaction]), settings=SETTINGS)
    write_netcdf(out, tmp_path / "S01.nc")
    with xr.open_dataset(tmp_path / "S01.nc") as back:
        assert back["grf_sign"].sel(condition="V0").values.tolist() == [[-1, -1], [1, 1]]
        assert (
            back.attrs["grf_sign_applied"] == "+1 on 2 plate contact(s), -1 on 2 plate contact(s)"
        )
        stances, _, _ = analyse_subject(back.load(), settings=AnalysisSettings())
    assert stances.groupby("trial")[
        ["grf_sign_plate1", "grf_sign_plate2"]
    ].first().values.tolist() == [[-1, -1], [1, 1]]


def test_forced_sign_contradicted_by_the_data_and_an_unloaded_plate(tmp_path):
    reaction = write_c3d(make_trial(vp=VP), tmp_path / "reaction.c3d", convention="reaction")
    forced = PreprocessSettings(grf_sign="action")
    _, excluded = preprocess_subject(_rows([reaction]), settings=forced)
    assert (
        "with preprocess.grf_sign = action the vertical GRF on the subject is negative"
        in excluded["reason"].iloc[0]
    )
    assert preprocess_subject(_rows([reaction]), settings=PreprocessSettings(grf_sign="reaction"))[
        1
    ].empty
    ds = make_trial(vp=VP)
    ds["grf"].loc[{"plate": 2}] = np.random.default_rng(1).normal(
        0, 2, ds["grf"].sel(plate=2).shape
    )
    exc = _expect(
        ds,
        r"no contact on plate 2: plate 2 carries no load \(\|Fz\| never above 20 N\): its GRF sign "
        "cannot be decided",
    )
    assert exc.check == "grf_sign"


# --- containment -------------------------------------------------------------------------------------


def test_any_error_in_one_trial_is_an_exclusion_naming_file_and_type():
    good = make_trial(vp=VP)

    def reader(path, **kw):
        if path == "broken.c3d":
            raise ZeroDivisionError("division by zero")
        if path == "odd.c3d":
            return good.drop_vars("cop")  # a dataset the trial code cannot use
        return good

    out, excluded = preprocess_subject(
        _rows(["broken.c3d", "odd.c3d", "good.c3d"]), settings=SETTINGS, reader=reader
    )
    assert out["n_trials"].sel(condition="V0") == 1
    reasons = excluded.set_index("file")["reason"]
    assert (
        reasons["broken.c3d"]
        == "unexpected ZeroDivisionError while processing broken.c3d: division by zero"
    )
    assert reasons["odd.c3d"].startswith(
        "unexpected ValueError while processing odd.c3d: trial dataset lacks"
    )


def test_every_trial_excluded_fails_loudly_with_the_reasons():
    counts = pd.DataFrame(
        {
            "subject": ["S01", "S01"],
            "condition": ["V0", "V10"],
            "n_listed": [2, 1],
            "n_used": [0, 0],
            "n_excluded": [2, 1],
        }
    )
    excluded = pd.DataFrame(
        {
            "reason": [
                "/d/S01_V0_01.c3d: truncated C3D file (10 bytes, the header promises 512)",
                "/d/S01_V0_02.c3d: truncated C3D file (12 bytes, the header promises 512)",
                "no contact on plate 2: plate 2 carries no load",
            ]
        }
    )
    with pytest.raises(AllTrialsExcludedError) as info:
        check_usable_trials(counts, excluded)
    msg = str(info.value)
    assert "every trial of the dataset was excluded (3 listed, 0 used, 3 excluded)" in msg
    assert "2 x <file>: truncated C3D file (# bytes, the header promises #)" in msg
    assert "1 x no contact on plate #: plate # carries no load" in msg
    counts.loc[0, "n_used"] = 1
    summary = check_usable_trials(counts, excluded)
    assert summary[["reason", "n_trials"]].values.tolist() == [
        ["<file>: truncated C3D file (# bytes, the header promises #)", 2],
        ["no contact on plate #: plate # carries no load", 1],
    ]
    assert exclusion_summary(excluded.iloc[:0]).empty


def test_conditions_and_steps_are_selectable_with_plain_xarray(tmp_path):
    # V0 trial 1, V10 trials 2 and 3: V10 has no trial 1 and V0 none of 2 and 3 (padding)
    rows = _rows(["a", "b", "c"], conditions=["V0", "V10", "V10"])
    sets = {
        "a": make_trial(vp=VP),
        "b": make_trial(vp=VP, plate_z=(0.0, -0.1)),
        "c": make_trial(vp=VP, plate_z=(0.0, -0.1)),
    }
    out, _ = preprocess_subject(rows, settings=SETTINGS, reader=lambda p, **kw: sets[p])
    write_netcdf(out, tmp_path / "S01.nc")
    with xr.open_dataset(tmp_path / "S01.nc") as ds:
        v10 = ds.sel(condition="V10", step=0)
        assert v10.sizes["trial"] == 3 and v10["trial"].values.tolist() == [1, 2, 3]
        assert v10["trial_present"].values.tolist() == [0, 1, 1]
        z = v10["plate_surface_z_m"].values
        assert np.isnan(z[0]) and z[1:].tolist() == [-0.1, -0.1]
        one = ds.sel(condition="V0", trial=1, step=-1)
        assert str(one["source_file"].values) == "a" and float(one["plate_surface_z_m"]) == 0.0
        assert ds["n_trials"].sel(condition=["V0", "V10", "C0", "C10"]).values.tolist() == [
            1,
            2,
            0,
            0,
        ]
        assert str(ds.sel(condition="V10", trial=3)["source_file"].values) == "c"
        # no coordinate carries a fill value (CF), and padding strings are empty
        assert all("_FillValue" not in ds[c].encoding for c in ds.coords)
        assert str(ds.sel(condition="C0", trial=1)["source_file"].values) == ""
    # the analysis reads the same file back, padding left out
    stances, _, _ = analyse_subject(
        open_preprocessed(tmp_path / "S01.nc"), settings=AnalysisSettings()
    )
    assert stances[["condition", "trial"]].drop_duplicates().values.tolist() == [
        ["V0", 1],
        ["V10", 2],
        ["V10", 3],
    ]
