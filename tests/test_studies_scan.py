"""Controller scan, largest recoverable drop, default choice, the claims table, maps and sweep."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import xarray as xr
import yaml
from conftest import ROOT

from vprun.outputs import write_netcdf
from vprun.settings import (
    ControllerScheduleSettings,
    ModelSettings,
    StudiesSettings,
    SweepSettings,
)
from vprun.studies.claims import (
    CLAIMS_COLUMNS,
    claims_verdict,
    pareto_front,
    recovery_claims_table,
    verdict_sentences,
)
from vprun.studies.controller import (
    evaluate_settings,
    largest_recoverable_drop,
    scan_settings,
    setting_name,
)
from vprun.studies.figures import make_figure
from vprun.studies.maps import MAPS, combine_maps, run_map_part
from vprun.studies.scan import combine_scan, pack_max_drop, pack_scan_part
from vprun.studies.sweep import chunk_points, sweep_points
from vprun.studies.sweep_run import combine_sweep, run_sweep_chunk
from vprun.tslip.configure import solve_model_base_gait

SIM = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["simulation"]
APPENDIX = {
    "k_vp": 0.125,
    "trunk_measure": "apex_angle_change",
    "speed_reference": "fixed",
    "k_xdot_at_10cm": 0.25,
    "k_xdot0_ratio_at_10cm": 0.5,
}
MODEL = ModelSettings.from_config(SIM)
STUDIES = StudiesSettings.from_config(SIM)


def _evaluate(base, sim, settings, dzs):
    studies = StudiesSettings.from_config(sim)
    return evaluate_settings(
        base,
        ModelSettings.from_config(sim),
        settings,
        dzs,
        stepdown=studies.stepdown,
        max_drop=studies.max_drop,
        claims=studies.claims,
    )


def _drop(base, setting):
    return largest_recoverable_drop(
        base,
        MODEL,
        setting,
        max_drop=STUDIES.max_drop,
        recovery_tol=STUDIES.stepdown.recovery_tol,
    )


def _chunks(sweep):
    return chunk_points(SweepSettings.from_config(sweep))


def _points(sweep):
    return sweep_points(SweepSettings.from_config(sweep))


@pytest.fixture(scope="module")
def base():
    bg = solve_model_base_gait(MODEL)
    assert bg.status == "ok"
    return bg


def _units(ds):
    for name, var in ds.data_vars.items():
        if var.dtype.kind in "fiu":
            assert "units" in var.attrs, name


def test_vp_held_fixed_without_k_xdot0_recovers_at_least_40cm(base):
    setting = {**APPENDIX, "k_vp": 0.0, "k_xdot0_ratio_at_10cm": 0.0, "k_xdot0_ratio_at_40cm": 0.0}
    drop, n = _drop(base, setting)
    assert drop >= 0.40
    assert n >= 1


def test_appendix_controller_cannot_recover_30cm(base):
    drop, n = _drop(base, APPENDIX)
    assert 0.19 <= drop < 0.30  # -20 cm recovers, -30 cm falls (trunk forward limit)
    assert n <= 8  # bisection to 1 cm between 0 and -0.60 m
    assert abs(drop * 100 - round(drop * 100)) < 1e-9  # whole centimetres


def test_scan_part_combine_choice_and_claims(base, tmp_path):
    sim = copy.deepcopy(SIM)
    sim["k_vp_scan"].update(
        k_vp=[0.0, 0.125],
        trunk_measures=["apex_angle_change"],
        speed_references=["fixed", "energy_equivalent"],
        k_xdot_at_10cm=[0.25],
        k_xdot0_ratio_at_10cm=[0.0, 0.5],
    )
    studies = StudiesSettings.from_config(sim)
    settings = scan_settings(studies.k_vp_scan)
    assert len(settings) == 2 * 2 * 2
    dzs = sim["stepdown"]["dz_m"]
    results = _evaluate(base, sim, settings, dzs)
    # settings whose speed reference cannot act (ratio 0) give the very same gaits
    same = [
        r for r in results if r.setting["k_xdot0_ratio_at_10cm"] == 0 and r.setting["k_vp"] == 0
    ]
    assert len({setting_name(r.setting) for r in same}) == 1
    assert len({r.max_drop_m for r in same}) == 1
    part = pack_scan_part(results, dzs, within_steps=20)
    scan = combine_scan(
        [part],
        within_steps=studies.k_vp_scan.within_steps,
        recovery_tol=studies.stepdown.recovery_tol,
    )
    assert scan["recovery_status"].dims == (
        "trunk_measure",
        "k_vp",
        "speed_reference",
        "k_xdot_at_10cm",
        "k_xdot0_ratio_at_10cm",
        "dz_m",
    )
    _units(scan)
    assert scan.attrs["chosen_k_vp"] == 0.0 and scan.attrs["chosen_k_xdot0_ratio_at_10cm"] == 0.0
    assert scan.attrs["chosen_max_drop_m"] >= 0.40
    runners = __import__("json").loads(scan.attrs["runner_up_settings"])
    assert runners and all(r["max_drop_m"] <= scan.attrs["chosen_max_drop_m"] for r in runners)
    assert (
        scan["max_drop_m"].sel(
            k_vp=0.125,
            k_xdot0_ratio_at_10cm=0.5,
            speed_reference="fixed",
            trunk_measure="apex_angle_change",
            k_xdot_at_10cm=0.25,
        )
        < 0.30
    )
    md = pack_max_drop(scan, studies.max_drop, recovery_tol=studies.stepdown.recovery_tol)
    assert md["max_drop_m"].attrs["units"] == "m" and "dz_m" not in md.dims
    write_netcdf(scan, tmp_path / "scan.nc")
    write_netcdf(md, tmp_path / "max_drop.nc")
    with xr.open_dataset(tmp_path / "scan.nc") as back:
        table = recovery_claims_table(back.load(), studies.claims)
    assert (
        list(table.columns)
        == CLAIMS_COLUMNS
        == [
            "setting",
            "k_vp",
            "trunk_measure",
            "k_xdot_at_10cm",
            "k_xdot0_ratio_at_10cm",
            "speed_reference",
            "max_drop_m",
            "recovers_all_four",
            "worst_recovery_step",
            "step1_residual",
        ]
    )
    assert table["setting"].is_unique
    appendix = table[table["setting"] == setting_name(APPENDIX)].iloc[0]
    # the appendix controller: the paper's step-1 numbers at -10 cm within 15 %, but -30 cm falls
    assert appendix["step1_residual"] < 0.15 and not appendix["recovers_all_four"]
    assert appendix["worst_recovery_step"] == -1
    verdict = claims_verdict(table, studies.claims)
    assert verdict["n_settings"] == len(table)
    front = pareto_front(table)
    assert (front["worst_recovery_step"] >= 0).all()
    assert str(verdict["n_settings"]) in verdict_sentences(verdict)
    # the study figures of these files, with the settings they show (the input key "claims"
    # and the settings keyword do not collide)
    scan_fig = make_figure("sim_kvp_scan", stepdown_settings=studies.stepdown, kvp_scan=scan)
    claims_fig = make_figure("sim_claims", claims_settings=studies.claims, claims=table)
    assert f"within {studies.claims.within_steps} steps" in claims_fig.texts[0].get_text()
    assert len(scan_fig.axes) >= 1


def test_stability_maps_have_one_panel_per_map(base):
    sim = copy.deepcopy(SIM)
    sim["stability_map"].update(
        dz_m=[-0.1, -0.4],
        r_vp_m=[0.3, 0.4],
        k_xdot0_share=[0.0, 0.5],
        k_vp=[0.0, 2.0],
        k_xdot=[0.25],
        n_steps=40,
        parts=2,
    )
    studies = StudiesSettings.from_config(sim)
    schedule = ControllerScheduleSettings.from_config(sim["controller"])
    parts = [
        run_map_part(MODEL, schedule, studies.stepdown, studies.stability_map, name, p, base=base)
        for name in MAPS
        for p in range(2)
    ]
    sm = combine_maps(parts, studies.stability_map, recovery_tol=studies.stepdown.recovery_tol)
    assert sm["drop_radius_status"].dims == ("dz_m", "r_vp_m")
    assert sm["drop_share_status"].dims == ("dz_m", "drop_share_k_xdot0_share")
    assert sm["kvp_kxdot_status"].dims == ("kvp_kxdot_k_vp", "kvp_kxdot_k_xdot")
    _units(sm)
    assert sm["drop_radius_status"].sel(dz_m=-0.1, r_vp_m=0.3).item() == "recovered"
    assert sm["kvp_kxdot_status"].sel(kvp_kxdot_k_vp=2.0).item() == "fell"
    assert sm.attrs["n_gaits"] == 2 * 2 + 2 * 2 + 2 * 1
    for v in ("recovery_step", "fall_step"):
        assert sm[f"drop_radius_{v}"].dtype.kind == "i"


def test_no_sweep_axis_fails_at_every_value_but_one():
    sim = copy.deepcopy(SIM)
    sweep = {
        "dz_m": [-0.1],
        "r_vp_m": [0.3],
        "theta_vp_offset_deg": [-1.0, 0.0, 1.0],
        "speed_m_per_s": [5.0],
        "k_vp": [0.0, 0.125],
        "trunk_measure": ["apex_angle_change"],
        "speed_reference": ["fixed", "energy_equivalent"],
        "k_xdot_at_10cm": [0.25],
        "k_xdot0_ratio_at_10cm": [0.0, 0.5],
        "chunk_size": 100,
    }
    sim["sweep"] = sweep
    sim["stepdown"]["n_steps"] = 60
    stepdown = StudiesSettings.from_config(sim).stepdown
    chunks = [run_sweep_chunk(p, MODEL, stepdown) for p in _chunks(sweep).values()]
    ds = combine_sweep(chunks, SweepSettings.from_config(sweep))
    assert ds["recovery_status"].sizes == {
        "dz_m": 1,
        "r_vp_m": 1,
        "theta_vp_offset_deg": 3,
        "speed_m_per_s": 1,
        "k_vp": 2,
        "trunk_measure": 1,
        "speed_reference": 2,
        "k_xdot_at_10cm": 1,
        "k_xdot0_ratio_at_10cm": 2,
    }
    st = ds["recovery_status"]
    # every point has a base gait to perturb and is simulated (before, a VP angle other than
    # -180 deg had no periodic gait and was "not_converged")
    assert set(np.unique(st.values.astype(str))) <= {"recovered", "fell", "not_settled"}
    for axis in ("k_vp", "speed_reference", "k_xdot0_ratio_at_10cm"):
        ok = (st == "recovered").any([d for d in st.dims if d != axis])
        assert int(ok.sum()) >= 2, axis
    # a sustained VP-angle offset breaks the conservation of J thetadot - r m xdot: the runner
    # drifts and falls, later the smaller the offset and the stronger the VP law
    fall = ds["failed_step"].where(st == "fell")
    assert (st.sel(theta_vp_offset_deg=0.0) == "recovered").any()
    assert np.unique(fall.values[np.isfinite(fall.values)]).size >= 3
    assert len(_points(sweep)) == 3 * 2 * 2 * 2


def test_chunk_ids_depend_on_points_not_list_positions():
    sweep = {
        "dz_m": [-0.1, -0.2],
        "r_vp_m": [0.3],
        "theta_vp_offset_deg": [0.0],
        "speed_m_per_s": [5.0],
        "k_vp": [0.1],
        "chunk_size": 10,
    }
    before = _chunks(sweep)
    grown = dict(sweep, k_vp=[0.05, 0.1], r_vp_m=[0.3, 0.2])  # new values, also in front
    after = _chunks(grown)
    assert set(before) <= set(after)  # existing chunks keep their identity
    new_points = set(_points(grown)) - set(_points(sweep))
    assert {p for k in set(after) - set(before) for p in after[k]} == new_points
    assert _chunks(dict(sweep, dz_m=[-0.2, -0.1])) == before
    assert sorted(p for pts in after.values() for p in pts) == _points(grown)
    # a string axis keeps the identity of the chunks of its other values
    more = _chunks(dict(sweep, speed_reference=["fixed", "previous_apex"]))
    assert set(before) <= set(more)


def test_chunk_axes_pack_short_lines_and_keep_other_axes_stable():
    grid = {
        "dz_m": [-0.1, -0.2],
        "r_vp_m": [0.2, 0.3],
        "theta_vp_offset_deg": [0.0, 2.0],
        "speed_m_per_s": [5.0],
        "k_vp": [0.05, 0.1, 0.2],
        "chunk_size": 200,
    }
    lines = _chunks(grid)  # default: one chunk per line of drop heights
    assert len(lines) == 2 * 2 * 3 and all(len(p) == 2 for p in lines.values())
    axes = ["dz_m", "k_vp", "theta_vp_offset_deg"]
    packed = _chunks(dict(grid, chunk_axes=axes))
    assert len(packed) == 2  # one chunk per VP radius, each with 2 x 3 x 2 points
    assert all({p[1] for p in pts} == {pts[0][1]} and len(pts) == 12 for pts in packed.values())
    assert sorted(p for pts in packed.values() for p in pts) == _points(grid)
    grown = _chunks(dict(grid, chunk_axes=axes, r_vp_m=[0.2, 0.3, 0.4]))
    assert set(packed) < set(grown) and len(grown) == 3
    small = _chunks(dict(grid, chunk_axes=axes, chunk_size=5))
    assert max(len(p) for p in small.values()) == 5 and len(small) == 2 * 3
    with pytest.raises(ValueError, match="chunk_axes"):
        _chunks(dict(grid, chunk_axes=["bogus"]))


def test_config_default_controller_is_the_scan_choice(base):
    settings = scan_settings(STUDIES.k_vp_scan)
    dzs = SIM["stepdown"]["dz_m"]
    parts = [
        pack_scan_part(
            _evaluate(base, SIM, [s for s in settings if s["trunk_measure"] == m], dzs),
            dzs,
            within_steps=20,
        )
        for m in SIM["k_vp_scan"]["trunk_measures"]
    ]
    scan = combine_scan(
        parts,
        within_steps=STUDIES.k_vp_scan.within_steps,
        recovery_tol=STUDIES.stepdown.recovery_tol,
    )
    c = SIM["controller"]
    default = {
        k: c[k]
        for k in (
            "k_vp",
            "trunk_measure",
            "speed_reference",
            "k_xdot_at_10cm",
            "k_xdot0_ratio_at_10cm",
        )
    }
    assert scan.attrs["chosen_name"] == setting_name(default)
    assert c["k_xdot_at_40cm"] == pytest.approx(0.8 * c["k_xdot_at_10cm"])
    assert c["k_xdot0_ratio_at_40cm"] == pytest.approx(0.6 * c["k_xdot0_ratio_at_10cm"])
