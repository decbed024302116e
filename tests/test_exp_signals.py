"""Zero-lag filtering, gap filling, stance detection and plate-channel checks."""

from __future__ import annotations

import numpy as np
import pytest

from vprun.experiment.errors import TrialUnusableError
from vprun.experiment.signals import fill_gaps, low_pass, true_runs
from vprun.experiment.stance import check_live_channel, check_plate_channels, stance_phase

FS = 1000.0


def test_low_pass_has_no_phase_lag_and_removes_high_frequencies():
    t = np.arange(2000) / FS
    slow = np.sin(2 * np.pi * 3 * t)
    fast = 0.5 * np.sin(2 * np.pi * 200 * t)
    out = low_pass(slow + fast, sampling_rate_hz=FS, cutoff_hz=20, order=4)
    core = slice(200, 1800)
    np.testing.assert_allclose(out[core], slow[core], atol=2e-3)
    # zero lag: peak of the cross-correlation at lag 0
    xc = np.correlate(out[core] - out[core].mean(), slow[core], mode="full")
    assert np.argmax(xc) == len(slow[core]) - 1


def test_low_pass_checks_arguments_and_keeps_input():
    x = np.ones(100)
    with pytest.raises(ValueError, match="Nyquist"):
        low_pass(x, sampling_rate_hz=FS, cutoff_hz=600, order=4)
    with pytest.raises(ValueError, match="finite"):
        low_pass(np.r_[x, np.nan], sampling_rate_hz=FS, cutoff_hz=10, order=4)
    with pytest.raises(ValueError, match="order"):
        low_pass(x, sampling_rate_hz=FS, cutoff_hz=10, order=0)
    y = x.copy()
    low_pass(y, sampling_rate_hz=FS, cutoff_hz=10, order=2)
    assert np.array_equal(x, y)


def test_nan_runs():
    assert true_runs([False, True, True, False, True]) == [(1, 3), (4, 5)]
    assert true_runs([False, False]) == []


def test_short_gap_is_filled_close_to_the_true_curve():
    t = np.arange(100) / 250.0
    truth = np.vstack([np.sin(2 * np.pi * t), np.cos(2 * np.pi * t)])[None]  # (1, 2, 100)
    x = truth.copy()
    x[0, :, 40:48] = np.nan
    res = fill_gaps(x, max_gap=8, names=["M"])
    assert res.n_filled == 16 and res.longest_gap == 8
    np.testing.assert_allclose(res.data, truth, atol=2e-4)
    assert np.isnan(x[0, 0, 40])  # input untouched


def test_gap_at_the_edge_is_filled_by_extrapolation_within_the_limit():
    x = np.linspace(0, 1, 50)[None, None, :].copy()
    x[..., :3] = np.nan
    res = fill_gaps(x, max_gap=3)
    np.testing.assert_allclose(res.data[0, 0, :3], np.linspace(0, 1, 50)[:3], atol=1e-9)


def test_long_gap_makes_the_trial_unusable_naming_the_marker():
    x = np.zeros((2, 3, 60))
    x[1, 2, 10:22] = np.nan
    with pytest.raises(
        TrialUnusableError, match=r"marker gap too long: C7 missing for 12 frames from frame 10"
    ):
        fill_gaps(x, max_gap=10, names=["L5", "C7"])


def test_zero_max_gap_rejects_any_gap():
    x = np.zeros((1, 1, 20))
    x[0, 0, 5] = np.nan
    with pytest.raises(TrialUnusableError, match="max_gap_frames = 0"):
        fill_gaps(x, max_gap=0)


def _contact(n=1000, runs=((200, 380),), peak=1500.0):
    f = np.zeros(n)
    for a, b in runs:
        s = np.linspace(0, 1, b - a)
        f[a:b] = peak * np.sin(np.pi * s) + 30.0
    return f


def test_stance_is_the_run_above_threshold():
    f = _contact()
    st = stance_phase(f, threshold_n=20, sampling_rate_hz=FS, min_contact_s=0.03)
    assert (st.start, st.stop, st.n_samples) == (200, 379, 180)


def test_noise_spikes_shorter_than_a_contact_are_ignored():
    f = _contact()
    f[50:53] = 100.0
    st = stance_phase(f, threshold_n=20, sampling_rate_hz=FS, min_contact_s=0.03)
    assert st.start == 200


def test_no_contact_and_two_contacts_are_exclusions():
    with pytest.raises(TrialUnusableError, match="no contact on plate 2"):
        stance_phase(
            np.zeros(500), threshold_n=20, sampling_rate_hz=FS, min_contact_s=0.03, plate=2
        )
    two = _contact(runs=((100, 280), (500, 680)))
    with pytest.raises(TrialUnusableError, match="2 separate contacts on plate 1"):
        stance_phase(two, threshold_n=20, sampling_rate_hz=FS, min_contact_s=0.03, plate=1)


def test_plate_channel_checks():
    rng = np.random.default_rng(0)
    grf = np.vstack(
        [rng.normal(0, 2, 1000), rng.normal(0, 2, 1000), _contact() + rng.normal(0, 2, 1000)]
    )
    check_plate_channels(grf, saturation_run=5, plate=1)  # fine: no exception
    dead = grf.copy()
    dead[2] = 0.0
    with pytest.raises(TrialUnusableError, match="plate 1 Fz is constant"):
        check_plate_channels(dead, saturation_run=5, plate=1)
    clipped = grf.copy()
    clipped[2] = np.minimum(clipped[2], 1200.0)
    with pytest.raises(TrialUnusableError, match="plate 2 Fz saturated"):
        check_plate_channels(clipped, saturation_run=5, plate=2)
    for k, name in enumerate(("Fx", "Fy", "Fz")):
        bad = grf.copy()
        bad[k, 10] = np.nan
        with pytest.raises(TrialUnusableError, match=f"{name} has non-finite"):
            check_plate_channels(bad, saturation_run=5)


def test_live_channel_check_is_one_for_both_sign_conventions():
    # a dead channel stuck at -7 N (load on the plate) and at +7 N (reaction) read the same
    for value in (-7.0, 7.0):
        with pytest.raises(
            TrialUnusableError, match=r"plate 2 Fz is constant \(7 N\): dead channel"
        ):
            check_live_channel(np.full(50, value), name="Fz", plate=2)
    check_live_channel(np.array([0.0, 0.0, 0.1]), name="Fz", plate=2)  # one change: live
    check_live_channel(
        np.array([0.0, np.nan, 0.0]), name="Fz", plate=2
    )  # non-finite: not this check
    check_live_channel(np.array([]), name="Fz", plate=2)
