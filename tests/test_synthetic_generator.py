"""The synthetic generator: physics, truths, scatter shaping, determinism (issue 2, item 4 "synthetic").

Reference computations (least-squares VP, Winter CoM, stance detection) are
written here independently of the generator.
"""

from __future__ import annotations

import hashlib
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from vprun.synthetic import (
    SCALES,
    SyntheticSettings,
    draw_subjects,
    generate_dataset,
    generate_trial,
    trial_list,
)
from vprun.synthetic.dynamics import (
    G,
    StanceSpec,
    scatter_basis,
    shape_scatter,
    simulate_stance,
    stance_force,
)
from vprun.synthetic.stick_figure import WINTER_MARKER_WEIGHTS, zero_com_jitter
from vprun.virtual_point import vp_least_squares

SMALL = SyntheticSettings(scale="small")
CONDS = ("V0", "V10", "C0", "C10")


def ls_vp_reference(points: np.ndarray, fx: np.ndarray, fz: np.ndarray) -> np.ndarray:
    """Least-squares point of lines (point c_j, direction (fx, fz)): solves min sum |P_j (p - c_j)|^2."""
    d = np.vstack([fx, fz]) / np.hypot(fx, fz)
    a = np.zeros((2, 2))
    b = np.zeros(2)
    for j in range(d.shape[1]):
        proj = np.eye(2) - np.outer(d[:, j], d[:, j])
        a += proj
        b += proj @ points[:, j]
    return np.linalg.solve(a, b)


def stance_reference(fz: np.ndarray, threshold: float = 20.0) -> tuple[int, int]:
    """Longest run of fz > threshold, written as a plain loop."""
    best, start, run = (0, -1), None, 0
    for i, v in enumerate(fz):
        if v > threshold:
            start = i if run == 0 else start
            run += 1
            if run > best[1] - best[0] + 1:
                best = (start, i)
        else:
            run = 0
    return best


@pytest.fixture(scope="module")
def trials():
    subjects = draw_subjects(SMALL)
    return {
        (k, c): generate_trial(s, c, 1, settings=SMALL, subject_index=k)
        for k, s in enumerate(subjects)
        for c in CONDS
    }


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("synthetic_small")
    summary = generate_dataset(root, settings=SMALL)
    return root, summary


def _stance_indices(tr, p):
    return stance_reference(tr.grf[p, 2])


def test_scales_and_files(dataset):
    root, summary = dataset
    n_sub, counts = SCALES["small"]
    trials = pd.read_csv(root / "trials.csv")
    assert len(trials) == n_sub * sum(counts.values()) == summary["n_trials"]
    assert trials.groupby("condition").size().to_dict() == {c: n * n_sub for c, n in counts.items()}
    assert all((root / f).is_file() for f in trials["file"])
    assert list(pd.read_csv(root / "subjects.csv").columns) == [
        "subject",
        "mass_kg",
        "height_m",
        "leg_length_m",
    ]
    paper_subjects, paper_counts = SCALES["paper"]
    assert (paper_subjects, paper_counts) == (10, {"V0": 15, "V10": 15, "C0": 12, "C10": 8})
    assert len(trial_list(SyntheticSettings(scale="paper"))) == 500


@pytest.mark.parametrize("cond", CONDS)
def test_newton_m_a_equals_grf_plus_m_g(trials, cond):
    for (k, c), tr in trials.items():
        if c != cond:
            continue
        mass = draw_subjects(SMALL)[k].mass_kg
        v = tr.com_velocity_analog
        dt = 1e-3
        acc = (v[:, 2:] - v[:, :-2]) / (2 * dt)
        force = tr.grf.sum(axis=0)[:, 1:-1]
        expected = force / mass - np.array([0.0, 0.0, G])[:, None]
        # Only where the plates see everything: from touch-down on plate 1 to take-off on plate 2
        # (before and after, the feet are on unmeasured ground).
        i0 = _stance_indices(tr, 0)[0] + 2
        i1 = _stance_indices(tr, 1)[1] - 2
        # Central differences at 1 kHz are accurate outside the ~8 ms impact transients (elsewhere
        # their error is below ~0.1 m/s^2, largest at the kink of the force at take-off).
        smooth = np.ones(acc.shape[1], dtype=bool)
        for p in (0, 1):
            j = _stance_indices(tr, p)[0]
            smooth[j - 3 : j + 15] = False
        err = np.abs(acc - expected)[:, i0:i1][:, smooth[i0:i1]]
        assert err.max() < 0.15, err.max()  # accelerations reach ~30 m/s^2
        # Integral form: velocity change over both contacts and the flight between them.
        f_int = np.trapezoid(tr.grf.sum(axis=0)[:, i0 : i1 + 1], dx=dt, axis=1) / mass
        dv = v[:, i1] - v[:, i0] - (f_int - np.array([0.0, 0.0, G]) * (i1 - i0) * dt)
        assert np.abs(dv).max() < 2e-3
        # Position is the integral of velocity.
        x = tr.com_analog
        np.testing.assert_allclose(
            (x[[0, 2], 2:] - x[[0, 2], :-2]) / (2 * dt), v[[0, 2], 1:-1], atol=2e-3
        )


def test_markers_winter_com_equals_simulated_com_and_trunk_leans_forward(trials):
    idx = {
        m: k
        for k, m in enumerate(
            (
                "R_TOE5",
                "L_TOE5",
                "R_LMAL",
                "L_LMAL",
                "R_LFE",
                "L_LFE",
                "R_GTR",
                "L_GTR",
                "R_ACR",
                "L_ACR",
                "L5",
                "C7",
            )
        )
    }
    for tr in trials.values():
        m = tr.markers
        seg = lambda p, d, mass, c: mass * (p + c * (d - p))  # noqa: E731
        com = sum(
            seg(m[idx[f"{s}_LMAL"]], m[idx[f"{s}_TOE5"]], 0.0145, 0.5)
            + seg(m[idx[f"{s}_LFE"]], m[idx[f"{s}_LMAL"]], 0.0465, 0.433)
            + seg(m[idx[f"{s}_GTR"]], m[idx[f"{s}_LFE"]], 0.1, 0.433)
            for s in "RL"
        )
        hip = (m[idx["R_GTR"]] + m[idx["L_GTR"]]) / 2
        sho = (m[idx["R_ACR"]] + m[idx["L_ACR"]]) / 2
        com = com + seg(hip, sho, 0.678, 0.626)
        assert np.abs(com - tr.com).max() < 1e-9
        l5, c7 = m[idx["L5"]], m[idx["C7"]]
        gamma = np.degrees(np.arctan2(l5[0] - c7[0], c7[2] - l5[2]))
        assert (gamma < 0).all() and (gamma > -25).all() and np.ptp(gamma) < 8
        # a plausible figure: hips above knees above ankles, shoulders above hips
        assert (sho[2] > hip[2] + 0.3).all() and (hip[2] > m[idx["R_LFE"]][2]).all()
        thigh = np.linalg.norm(m[idx["R_GTR"]] - m[idx["R_LFE"]], axis=0)
        assert np.ptp(thigh) < 2e-3  # rigid segments up to the final sub-mm translation


def test_marker_jitter_leaves_the_winter_com_unchanged():
    rng = np.random.default_rng(1)
    jitter = zero_com_jitter(rng.normal(0.0, 1e-3, (12, 3, 50)))
    assert np.abs(np.tensordot(WINTER_MARKER_WEIGHTS, jitter, axes=(0, 0))).max() < 1e-15
    assert jitter.std() > 5e-4
    assert WINTER_MARKER_WEIGHTS.sum() == pytest.approx(1.0)


def test_plates_heights_block_and_contacts_on_the_plates(trials):
    for (_, cond), tr in trials.items():
        assert tr.plate_surface_z.tolist() == [0.0, 0.0 if cond == "V0" else -0.1]
        foot_z = np.nanmax(tr.foot_cop[1][2])
        assert foot_z == pytest.approx(-0.1 if cond in ("V10", "C10") else 0.0)
        for p, (cx, half) in enumerate(((0.0, 0.45), (1.8, 0.45))):
            i0, i1 = _stance_indices(tr, p)
            x = tr.plate_cop[p][0, i0 : i1 + 1]
            assert (np.abs(x - cx) < half).all()
            assert (np.abs(tr.plate_cop[p][1, i0 : i1 + 1]) < 0.3).all()
        # the CoM is not ballistic outside the plate contacts (unmeasured ground before and after)
        v = tr.com_velocity_analog[2]
        i_first = _stance_indices(tr, 0)[0]
        assert np.abs(np.diff(v[: max(i_first - 5, 2)]) / 1e-3 + G).max() > 5.0


def test_ls_vp_of_the_noise_free_90_percent_lines_is_the_model_vp(trials):
    errors = []
    for tr in trials.values():
        for p, row in enumerate(tr.truth):
            i0, i1 = _stance_indices(tr, p)
            assert (row["touchdown_s"], row["takeoff_s"]) == pytest.approx((i0 / 1000, i1 / 1000))
            t = np.arange(i0, i1 + 1)
            sel = t[t >= i0 + 0.1 * (i1 - i0)]
            c = tr.plate_cop[p][[0, 2]][:, sel] - tr.com_analog[[0, 2]][:, sel]
            vp = ls_vp_reference(c, tr.grf[p, 0, sel], tr.grf[p, 2, sel])
            errors.append(np.hypot(*(vp - [row["vp_x_m"], row["vp_z_m"]])))
            np.testing.assert_allclose(vp, [row["vp_x_lines_m"], row["vp_z_lines_m"]], atol=1e-9)
            # one sample more or less at the start of the 90 % window does not move it
            vp_shift = ls_vp_reference(c[:, 2:], tr.grf[p, 0, sel[2:]], tr.grf[p, 2, sel[2:]])
            assert np.hypot(*(vp_shift - vp)) < 2e-4
            # the scatter is real: the lines do not all pass through the VP
            theta = np.arctan2(tr.grf[p, 0, sel], tr.grf[p, 2, sel])
            theta_vp = np.arctan2(vp[0] - c[0], vp[1] - c[1])
            assert np.sqrt(np.mean((theta - theta_vp) ** 2)) > 0.015
    assert max(errors) < 1e-3
    assert np.median(errors) < 1e-4


def test_shape_scatter_removes_the_least_squares_bias():
    rng = np.random.default_rng(7)
    n = 150
    s = np.linspace(0.12, 1.0, n)
    vp = np.array([-0.03, -0.33])
    c = np.vstack([0.35 - 0.7 * s, -1.0 + 0.05 * np.sin(np.pi * s)])
    theta_line = np.arctan2(vp[0] - c[0], vp[1] - c[1])
    coeffs = rng.normal(0.0, 0.1, 7)
    theta_biased = theta_line + coeffs @ scatter_basis(s, 7)
    biased = vp_least_squares(c.T, np.column_stack([np.sin(theta_biased), np.cos(theta_biased)]))
    assert np.hypot(*(biased - vp)) > 1e-3  # the trap: raw scatter moves the LS point
    shaped = shape_scatter(coeffs, points=c, theta_line=theta_line, s=s, vp=vp)
    delta = shaped @ scatter_basis(s, 7)
    got = ls_vp_reference(c, np.sin(theta_line + delta), np.cos(theta_line + delta))
    assert np.hypot(*(got - vp)) < 1e-12
    assert 0.5 < np.linalg.norm(shaped) / np.linalg.norm(coeffs) < 1.5


def test_integrator_uses_the_same_force_law_as_stance_force():
    spec = StanceSpec(
        t_td=0.1,
        duration=0.17,
        amplitude_n=3500.0,
        skew=0.15,
        cop_x_td=0.3,
        cop_travel=0.12,
        cop_y=0.0,
        cop_z=0.0,
        vp_x=-0.03,
        vp_z=-0.3,
        impact_n=600.0,
        impact_s=0.01,
        impact_angle=-0.6,
        impact_swing=0.9,
        scatter=(0.05, -0.03, 0.02),
        mass_kg=75.0,
    )
    sol = simulate_stance([0.0, 1.0, 5.0, -0.8], stance=spec)
    t = np.linspace(spec.t_td, spec.t_to, 8001)
    y = sol(t)
    fx, fz = stance_force(t, y[0], y[1], stance=spec)
    acc = np.gradient(y[2:], t, axis=1)
    np.testing.assert_allclose(acc[0, 5:-5], fx[5:-5] / 75.0, atol=0.02)
    np.testing.assert_allclose(acc[1, 5:-5], fz[5:-5] / 75.0 - G, atol=0.02)


def test_truths_follow_the_contract_definitions(trials):
    subjects = draw_subjects(SMALL)
    for (k, _), tr in trials.items():
        s = subjects[k]
        (a0, a1), (b0, b1) = _stance_indices(tr, 0), _stance_indices(tr, 1)
        m1, m0 = tr.truth
        assert m0["stance_time_s"] == pytest.approx((b1 - b0) / 1000)
        both = np.r_[np.arange(a0, a1 + 1), np.arange(b0, b1 + 1)]
        assert m0["speed_m_per_s"] == pytest.approx(tr.com_velocity_analog[0, both].mean())
        assert m0["duty_factor"] == pytest.approx(m0["stance_time_s"] / (2 * (b0 - a0) / 1000))
        assert m0["com_height_td_m"] == pytest.approx(tr.com_analog[2, b0] - tr.plate_surface_z[1])
        norm = s.mass_kg * G * np.sqrt(s.leg_length_m / G)
        total = np.trapezoid(tr.grf[1][[0, 2], b0 : b1 + 1], dx=1e-3, axis=1) / norm
        assert m0["impulse_brake_x_norm"] + m0["impulse_prop_x_norm"] == pytest.approx(
            total[0], abs=1e-9
        )
        assert m0["impulse_brake_z_norm"] + m0["impulse_prop_z_norm"] == pytest.approx(
            total[1], abs=1e-9
        )
        assert m0["impulse_brake_x_norm"] < 0 < m0["impulse_prop_x_norm"]
        assert np.isnan(m1["duty_factor"]) and np.isnan(m1["com_height_td_m"])


def test_subject_truths_sit_around_table_1(dataset):
    root, summary = dataset
    gs = pd.read_csv(root / "ground_truth_subjects.csv")
    mean = gs.groupby(["condition", "step"])[
        ["vp_x_subject_m", "vp_z_subject_m", "speed_m_per_s", "stance_time_s", "peak_fz_bw"]
    ].mean()
    assert mean.loc[("V0", 0), "vp_z_subject_m"] == pytest.approx(-0.35, abs=0.06)
    assert mean.loc[("V0", -1), "vp_z_subject_m"] == pytest.approx(-0.31, abs=0.06)
    assert (mean["vp_x_subject_m"] < 0.0).all()  # behind the CoM
    assert mean.loc[("V10", -1), "vp_x_subject_m"] < mean.loc[("V0", -1), "vp_x_subject_m"]
    assert ((mean["speed_m_per_s"] > 4.0) & (mean["speed_m_per_s"] < 6.0)).all()
    assert ((mean["stance_time_s"] > 0.13) & (mean["stance_time_s"] < 0.2)).all()
    assert mean.loc[("C10", 0), "stance_time_s"] < mean.loc[("V0", 0), "stance_time_s"]
    assert ((mean["peak_fz_bw"] > 2.4) & (mean["peak_fz_bw"] < 4.5)).all()
    # the trial medians of the model VP are close to the subject's VP
    assert np.abs(gs["vp_x_m"] - gs["vp_x_subject_m"]).max() < 0.012
    assert np.abs(gs["vp_z_m"] - gs["vp_z_subject_m"]).max() < 0.012


def test_r2_of_the_90_percent_lines_in_the_target_range_and_the_impact_lowers_the_100_percent(
    dataset,
):
    root, summary = dataset
    gs = pd.read_csv(root / "ground_truth_subjects.csv")
    gs = gs[gs["condition"] != "C0"]
    assert 0.85 <= gs["r2_lines_90"].mean() <= 0.92
    assert gs["r2_lines_90"].between(0.78, 0.96).all()
    assert (gs["r2_lines_100"] < gs["r2_lines_90"]).mean() > 0.8
    # documented direction of the impact: the 100 % VP lies lower than the 90 % VP
    assert (gs["vp_z_lines_100_m"] < gs["vp_z_lines_m"] - 0.01).all()
    assert summary["max_vp_lines_error_m"] < 1e-3


def _sha(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_same_seed_gives_identical_bytes_with_one_or_two_workers_and_another_seed_does_not(
    dataset, tmp_path
):
    root, _ = dataset  # one process
    few = SyntheticSettings(scale="small")
    again = tmp_path / "again"
    generate_dataset(again, settings=few, workers=2)  # a second run, two forked workers
    files = sorted(p.relative_to(root) for p in root.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file())
    assert len(files) == 4 + len(trial_list(few))
    for name in files:
        assert _sha(again / name) == _sha(root / name), name
    other = generate_trial(
        draw_subjects(SyntheticSettings(scale="small", seed=1))[0],
        "V0",
        1,
        settings=SyntheticSettings(scale="small", seed=1),
        subject_index=0,
    )
    ref = generate_trial(draw_subjects(few)[0], "V0", 1, settings=few, subject_index=0)
    assert not np.array_equal(other.markers, ref.markers)


def test_settings_are_checked():
    with pytest.raises(ValueError, match="scale"):
        SyntheticSettings(scale="huge")
    with pytest.raises(ValueError, match="unknown synthetic settings: colour"):
        SyntheticSettings.from_config({"seed": 1, "scale": "small", "colour": "red"})
    with pytest.raises(ValueError, match="r2_90_target"):
        SyntheticSettings(r2_90_target=1.5)


def test_end_of_net_braking_is_well_defined(trials):
    """The scatter is notched around the Fx zero crossing: one clear minimum of the cumulative Fx impulse."""
    for tr in trials.values():
        for p in (0, 1):
            i0, i1 = _stance_indices(tr, p)
            fx = tr.grf[p, 0, i0 : i1 + 1]
            cum = np.concatenate([[0.0], np.cumsum((fx[1:] + fx[:-1]) / 2e3)])
            k = int(np.argmin(cum))
            assert 0.25 < k / cum.size < 0.75
            local = [
                j
                for j in range(1, cum.size - 1)
                if cum[j] <= cum[j - 1] and cum[j] <= cum[j + 1] and j != k
            ]
            for j in local:
                # a margin far above what plate noise can change (~0.1 %)
                assert cum[j] - cum[k] > 0.1 * abs(cum[k]), (tr.subject, tr.condition, p, j, k)
            # near the crossing Fx changes sign exactly once
            near = fx[max(k - 15, 0) : k + 15]
            assert np.count_nonzero(np.diff(np.sign(near)) != 0) == 1


# --- the compiled stance integration and its reference (pure-Python RHS, solve_ivp DOP853)

SCATTERED = StanceSpec(
    t_td=0.1,
    duration=0.17,
    amplitude_n=3500.0,
    skew=0.15,
    cop_x_td=0.3,
    cop_travel=0.12,
    cop_y=0.0,
    cop_z=0.0,
    vp_x=-0.03,
    vp_z=-0.3,
    impact_n=600.0,
    impact_s=0.01,
    impact_angle=-0.6,
    impact_swing=0.9,
    scatter=(0.05, -0.03, 0.02, 0.01, -0.04),
    mass_kg=75.0,
    scatter_notch=0.45,
)


def _bits(a) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(a, dtype=float)).view(np.int64)


@pytest.mark.parametrize("scatter", [SCATTERED.scatter, ()])
def test_compiled_stance_rhs_gives_the_bits_of_the_python_reference(scatter):
    from vprun.synthetic.dynamics import _SQUARE, _stance_parameters, _stance_rhs, stance_rhs_python

    spec = replace(SCATTERED, scatter=scatter)
    reference = stance_rhs_python(spec)
    args = (*_stance_parameters(spec), _SQUARE)
    rng = np.random.default_rng(7)
    # most times inside the impact transient, where Python's x ** 2 (C pow) and x * x differ in
    # the last bit for about one x in a thousand (a compiled x * x fails here)
    t = np.r_[
        spec.t_td + rng.uniform(0.0, spec.impact_s, 8000),
        rng.uniform(spec.t_td - 0.01, spec.t_to + 0.01, 2000),
    ]
    y = np.column_stack(
        [
            rng.normal(0.3, 0.2, t.size),
            rng.normal(1.0, 0.05, t.size),
            rng.normal(5.0, 0.1, t.size),
            rng.normal(0.0, 1.0, t.size),
        ]
    )
    got = np.array([_stance_rhs(float(ti), yi, *args) for ti, yi in zip(t, y, strict=True)])
    want = np.array([reference(float(ti), yi) for ti, yi in zip(t, y, strict=True)])
    assert np.array_equal(_bits(got), _bits(want)), int((_bits(got) != _bits(want)).sum())


def _within_step_tolerance(fast, ref, *, rtol=1e-9, atol=1e-11):
    """|fast - ref| <= atol + rtol |ref| per state component (what the integrator holds per step)."""
    return np.all(np.abs(fast - ref) <= atol + rtol * np.abs(ref))


@pytest.mark.parametrize("scatter", [SCATTERED.scatter, ()])
def test_compiled_stance_integration_agrees_with_solve_ivp_dop853(scatter):
    """The compiled DOP853 takes scipy's steps: the same nodes, the same states to rounding.

    The two differ only in how the stage sums are rounded (scipy sums with BLAS); such
    differences change the step sizes by rounding too, and a 1-ulp change of the initial state
    moves the reference itself by about 1e-9 m/s. So the nodes must agree to 1e-9 s (a wrong
    coefficient of the error estimate or of the step control moves them by far more) and the
    states, at the nodes and between them (the continuous extension), within the per-step
    tolerance atol + rtol |y|.
    """
    spec = replace(SCATTERED, scatter=scatter)
    state = [0.0, 1.0, 5.0, -0.8]
    fast = simulate_stance(state, stance=spec)
    ref = simulate_stance(state, stance=spec, compiled=False)
    assert fast.ts.shape == ref.ts.shape
    np.testing.assert_allclose(fast.ts, ref.ts, rtol=0, atol=1e-9)
    rng = np.random.default_rng(3)
    for t in (
        np.linspace(spec.t_td, spec.t_to, 2001),  # sorted, several times per step
        rng.uniform(spec.t_td, spec.t_to, 500),  # unsorted
        np.r_[ref.ts[::7], ref.ts[-1]],  # on the step boundaries
    ):
        assert _within_step_tolerance(fast(t), ref(t))
    for t in (spec.t_td, 0.5 * (spec.t_td + spec.t_to), spec.t_to):
        assert fast(t).shape == (4,)
        assert _within_step_tolerance(fast(t), ref(t))
    assert np.array_equal(fast(spec.t_td), np.asarray(state, dtype=float))


@pytest.mark.parametrize("scatter", [SCATTERED.scatter, ()])
def test_stance_integration_is_as_accurate_as_the_lsoda_it_replaced(scatter):
    """Against a 1e-13 reference, DOP853 at rtol 1e-9, atol 1e-11 is no less accurate than
    scipy's LSODA at the same tolerances (the generator's integrator before): its worst error
    over the stance, in units of the tolerance atol + rtol max|y| of each component, is no
    larger. (The segments between the non-smooth points of the force keep kinks out of the
    steps; without them DOP853's worst velocity error was ten times LSODA's.)"""
    from scipy.integrate import solve_ivp

    from vprun.synthetic.dynamics import stance_rhs_python

    spec = replace(SCATTERED, scatter=scatter)
    state = np.array([0.0, 1.0, 5.0, -0.8])
    t = np.linspace(spec.t_td, spec.t_to, 2001)
    exact = simulate_stance(state, stance=spec, rtol=1e-13, atol=1e-15, compiled=False)(t)
    lsoda = solve_ivp(
        stance_rhs_python(spec),
        (spec.t_td, spec.t_to),
        state,
        method="LSODA",
        rtol=1e-9,
        atol=1e-11,
        dense_output=True,
    ).sol(t)
    fast = simulate_stance(state, stance=spec)(t)
    scale = 1e-11 + 1e-9 * np.abs(exact).max(axis=1)

    def worst(y):
        return float((np.abs(y - exact).max(axis=1) / scale).max())

    assert worst(fast) <= worst(lsoda), (worst(fast), worst(lsoda))


def test_a_stance_longer_than_the_room_for_its_steps_is_integrated_again_with_more(monkeypatch):
    import vprun.synthetic.dop853 as dop853

    want = simulate_stance([0.0, 1.0, 5.0, -0.8], stance=SCATTERED)
    monkeypatch.setattr(dop853, "_FIRST_CAPACITY", 2)
    got = simulate_stance([0.0, 1.0, 5.0, -0.8], stance=SCATTERED)
    assert want.ts.size > 8  # room doubled at least twice
    assert np.array_equal(got.ts, want.ts) and got.n_rhs == want.n_rhs
    t = np.linspace(SCATTERED.t_td, SCATTERED.t_to, 101)
    assert np.array_equal(got(t), want(t))


def test_stance_nodes_cut_at_the_kinks_of_the_force():
    from vprun.synthetic.dynamics import SCATTER_NOTCH, SCATTER_TAPER, stance_nodes

    s = SCATTERED
    fractions = sorted(
        [*SCATTER_TAPER, *(s.scatter_notch + d * sign for d in SCATTER_NOTCH for sign in (-1, 1))]
    )
    want = [s.t_td, s.t_td + s.impact_s, *(s.t_td + f * s.duration for f in fractions), s.t_to]
    np.testing.assert_allclose(stance_nodes(s), sorted(want), rtol=0, atol=1e-15)
    # without scatter only the end of the impact transient is a kink
    np.testing.assert_allclose(
        stance_nodes(replace(s, scatter=())), [s.t_td, s.t_td + s.impact_s, s.t_to]
    )


def test_a_trial_from_the_compiled_path_is_the_reference_trial(monkeypatch):
    """A whole trial (shaping iterations, plate fit, recording) through the reference path."""
    import functools

    import vprun.synthetic.steps as steps

    subject = draw_subjects(SMALL)[1]
    fast = generate_trial(subject, "C10", 2, settings=SMALL, subject_index=1)
    monkeypatch.setattr(
        steps, "simulate_stance", functools.partial(simulate_stance, compiled=False)
    )
    ref = generate_trial(subject, "C10", 2, settings=SMALL, subject_index=1)
    # CoM to 1e-9 m, its velocity to 1e-8 m/s (tolerance of the integration, see above); forces
    # depend on the CoM through the line to the VP: well within a micronewton
    np.testing.assert_allclose(fast.com_analog, ref.com_analog, rtol=0, atol=1e-9)
    np.testing.assert_allclose(fast.com_velocity_analog, ref.com_velocity_analog, rtol=0, atol=1e-8)
    np.testing.assert_allclose(fast.grf, ref.grf, rtol=0, atol=1e-6)
    np.testing.assert_allclose(fast.markers, ref.markers, rtol=0, atol=1e-9)
    pd.testing.assert_frame_equal(
        pd.DataFrame(fast.truth).drop(columns="_lines"),
        pd.DataFrame(ref.truth).drop(columns="_lines"),
        check_exact=False,
        rtol=1e-6,
        atol=1e-9,
    )


def test_the_workflow_reads_the_synthetic_settings_without_the_generator():
    import subprocess
    import sys

    code = (
        "import sys; from vprun.synthetic.spec import trial_list; import vprun.synthetic; "
        "print(sorted(m for m in ('vprun.synthetic.generate', 'numba', 'scipy.integrate') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout
