"""Force plates from the raw analog channels (vprun.io.c3d_plates) against ezc3d's extraction.

ezc3d 1.7.2's force-platform module is the reference: on every real file (tests/data/real/ and, when
present, the shared collection ../shared/real-c3d/), on synthetic contract trials, and on files of
every TYPE 1-4 written here with ezc3d's writer, the force, moment, CoP and free moment computed by
:func:`vprun.io.c3d_plates.extract_platforms` agree with ezc3d's to 1e-9 in the norm of
:func:`_rel_error`. The baseline option (FORCE_PLATFORM:ZERO) is checked on a file with known offsets.
"""

from __future__ import annotations

from pathlib import Path

import ezc3d
import numpy as np
import pytest
from ezc3d import ezc3d as swig

from vprun.io.c3d import open_c3d, plate_loads, read_trial, write_trial
from vprun.io.c3d_plates import extract_platforms, zero_frames
from vprun.synthetic import SyntheticSettings, draw_subjects, generate_trial

HERE = Path(__file__).parent / "data" / "real"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "real-c3d"  # ../shared beside the project
TOL = 1e-9
KEYS = ("force", "moment", "center_of_pressure", "Tz")

# Every real file ezc3d extracts plates from (btk_others_Empty and the bad parameter section are
# unreadable; tests/test_c3d_real.py covers their refusal).
REAL_FILES = [
    "btk_PiG_Motion-FlatFoot-Full.c3d",
    "btk_others_FunctionalWalk.c3d",
    "btk_others_Gait.c3d",
    "c3dorg_sample01_Eb015pi.c3d",
    "c3dorg_sample10_TYPE-2.C3D",
    "c3dorg_sample10_TYPE-4.C3D",
    "c3dorg_sample10_type-2a.c3d",
    "c3dorg_sample10_type-4a.c3d",
    "c3dorg_sample15_FP1.C3D",
    "c3dorg_sample28_type1.C3D",
    "gaitalytics_treadmill_events.c3d",
    "pyc3dsample_testsample.c3d",
    "pyc3dsample_testsample2.c3d",
    "relabelled/btk_PiG_Motion-FlatFoot-Full.c3d",
    "relabelled/btk_others_FunctionalWalk.c3d",
    "relabelled/c3dorg_sample10_type-2a.c3d",
    "relabelled/gaitalytics_treadmill_events.c3d",
    "relabelled/pyc3dsample_testsample.c3d",
]
# FORCE_PLATFORM:TYPE of the plates of each real file (from the files' parameters, read with ezc3d).
REAL_TYPES = {
    "btk_others_Gait.c3d": 4,
    "c3dorg_sample10_TYPE-4.C3D": 4,
    "c3dorg_sample10_type-4a.c3d": 4,
    "c3dorg_sample15_FP1.C3D": 3,
    "c3dorg_sample28_type1.C3D": 1,
}


def real(name: str) -> Path:
    """Path of a real file: tests/data/real/ first, then the shared collection; skip if neither has it."""
    for root in (HERE, SHARED):
        if (root / name).is_file():
            return root / name
    pytest.skip(f"{name} is not in tests/data/real/ and the shared collection {SHARED} is absent")


def _rel_error(ref: dict, new: dict) -> dict[str, float]:
    """Largest error of each quantity, relative to the plate's scale plus the reference value.

    Norm: max over samples and axes of ``|new - ref| / (S + |ref|)``, where S is the force scale
    (the largest ``|force|`` of the plate, 1 if it carries none) for ``force``, S times the plate's
    half-diagonal L (position unit) for ``moment`` and ``Tz``, and L for ``center_of_pressure``;
    the ``|ref|`` term keeps the bound relative where the CoP (moment / Fz) grows without limit
    as Fz goes to zero. Samples that are not finite in the reference must be the same non-finite
    value in ``new`` (NaN where NaN, the same infinity where infinite).
    """
    force = np.asarray(ref["force"], dtype=float)
    f_scale = float(np.nanmax(np.abs(force))) if force.size and np.nanmax(np.abs(force)) else 1.0
    corners = np.asarray(ref["corners"], dtype=float)
    half_diag = float(np.linalg.norm(corners - corners.mean(axis=1, keepdims=True), axis=0).max())
    scale = {
        "force": f_scale,
        "moment": f_scale * half_diag,
        "Tz": f_scale * half_diag,
        "center_of_pressure": half_diag,
    }
    out = {}
    for key in KEYS:
        r = np.asarray(ref[key], dtype=float)
        n = np.asarray(new[key], dtype=float)
        assert r.shape == n.shape, (key, r.shape, n.shape)
        fin = np.isfinite(r)
        np.testing.assert_array_equal(n[~fin], r[~fin], err_msg=key)
        out[key] = (
            float((np.abs(n[fin] - r[fin]) / (scale[key] + np.abs(r[fin]))).max())
            if fin.any()
            else 0.0
        )
    return out


def _compare_with_ezc3d(path: Path) -> list[int]:
    """Check every plate of a file against ezc3d; returns the plate TYPEs."""
    ref = ezc3d.c3d(str(path), extract_forceplat_data=True)["data"]["platform"]
    new = extract_platforms(ezc3d.c3d(str(path)))
    assert len(new) == len(ref)
    for k, (r, n) in enumerate(zip(ref, new, strict=True)):
        errors = _rel_error(r, n)
        assert max(errors.values()) <= TOL, (path.name, k + 1, errors)
        np.testing.assert_array_equal(n["corners"], r["corners"])
        np.testing.assert_array_equal(n["origin"], r["origin"])
        assert (n["unit_force"], n["unit_moment"], n["unit_position"]) == (
            r["unit_force"],
            r["unit_moment"],
            r["unit_position"],
        )
    return [n["type"] for n in new]


@pytest.mark.parametrize("name", REAL_FILES)
def test_real_file_plates_match_ezc3d(name):
    types = _compare_with_ezc3d(real(name))
    assert types and set(types) == {REAL_TYPES.get(name.split("/")[-1], 2)}


@pytest.fixture(scope="module")
def synthetic_trials(tmp_path_factory):
    """One synthetic contract trial (with its plate and marker noise) per condition."""
    root = tmp_path_factory.mktemp("plates")
    settings = SyntheticSettings(scale="small")
    subject = draw_subjects(settings)[0]
    paths = []
    for cond in ("V0", "V10", "C0", "C10"):
        tr = generate_trial(subject, cond, 1, settings=settings, subject_index=0)
        path = root / f"{cond}.c3d"
        write_trial(
            path,
            markers_m=tr.markers,
            plate_signals=tr.plate_signals,
            plates=tr.plates,
            condition=cond,
        )
        paths.append(path)
    return paths


def test_synthetic_plates_match_ezc3d_and_read_trial_paths_agree(synthetic_trials):
    for path in synthetic_trials:
        assert _compare_with_ezc3d(path) == [2, 2]
        fast = read_trial(path)
        ref = read_trial(path, plate_extraction="ezc3d")
        for var in ("grf", "cop", "free_moment"):
            a, b = fast[var].values, ref[var].values
            np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
            scale = np.nanmax(np.abs(b))
            assert np.nanmax(np.abs(a - b)) <= TOL * scale, var
        assert list(fast["grf_sign"].values) == list(ref["grf_sign"].values)


# --- files of each TYPE written with ezc3d's writer

CORNERS_MM = np.array(  # a 500 x 400 mm plate rotated by 30 degrees about z, surface at z = 12 mm
    [[216.5, 125.0, 12.0], [-216.5, -125.0, 12.0], [-116.5, -298.2, 12.0], [316.5, -48.2, 12.0]]
).T


def _int_param(c, group, name, values):
    arr = np.asarray(values)
    param = swig.Parameter(name, "")
    param.set(swig.VecInt([int(v) for v in arr.ravel(order="F")]), [int(s) for s in arr.shape])
    c["parameters"].add_parameter(group, param)


def _write_plate_file(
    path: Path, kind: int, channels: np.ndarray, *, origin, cal=None, zero=(0, 0), poly=None
) -> Path:
    """A C3D file with one plate of the given TYPE whose analog channels are ``channels`` (n_ch, n)."""
    n_ch, n = channels.shape
    per_frame = 4
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = np.array([250.0])
    c["parameters"]["POINT"]["LABELS"]["value"] = ["M1"]
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    c["data"]["points"] = np.ones((4, 1, n // per_frame))
    c["parameters"]["ANALOG"]["RATE"]["value"] = np.array([250.0 * per_frame])
    c["parameters"]["ANALOG"]["LABELS"]["value"] = [f"C{k + 1}" for k in range(n_ch)]
    c["parameters"]["ANALOG"]["UNITS"]["value"] = ["N"] * n_ch
    c.add_parameter("ANALOG", "SCALE", np.ones(n_ch))
    c.add_parameter("ANALOG", "GEN_SCALE", np.array([1.0]))
    c["data"]["analogs"] = channels[None].astype(float)
    _int_param(c, "FORCE_PLATFORM", "USED", [1])
    _int_param(c, "FORCE_PLATFORM", "TYPE", [kind])
    _int_param(c, "FORCE_PLATFORM", "ZERO", list(zero))
    _int_param(c, "FORCE_PLATFORM", "CHANNEL", np.arange(1, n_ch + 1)[:, None])
    c.add_parameter("FORCE_PLATFORM", "CORNERS", CORNERS_MM[:, :, None])
    c.add_parameter("FORCE_PLATFORM", "ORIGIN", np.asarray(origin, dtype=float)[:, None])
    # ezc3d needs a CAL_MATRIX for TYPE 1, 3 and 4 (it ignores the values except for TYPE 4)
    c.add_parameter("FORCE_PLATFORM", "CAL_MATRIX", (np.eye(6) if cal is None else cal)[:, :, None])
    if poly is not None:
        c.add_parameter("FORCE_PLATFORM", "FPCOPPOLY", np.asarray(poly, dtype=float))
    c.write(str(path))
    return path


def _stance(n: int, n_ch: int, rng) -> np.ndarray:
    """Channels of a stance-like load: a half-sine vertical force with noise, unloaded at both ends."""
    t = np.linspace(0.0, 1.0, n)
    shape = np.where((t > 0.2) & (t < 0.8), np.sin(np.pi * (t - 0.2) / 0.6), 0.0)
    return shape * rng.uniform(-1.0, 1.0, (n_ch, 1)) * 400.0 + rng.normal(0.0, 2.0, (n_ch, n))


@pytest.mark.parametrize("kind", [1, 2, 3, 4])
def test_constructed_plate_of_each_type_matches_ezc3d(tmp_path, kind):
    rng = np.random.default_rng(kind)
    n = 400
    n_ch = 8 if kind == 3 else 6
    ch = _stance(n, n_ch, rng)
    if kind in (2, 4):
        ch[2] = -np.abs(ch[2]) * 3 - 1.0  # a z-down plate: Fz of the load negative
        ch[3:] *= 50.0  # moments in N·mm
    if kind == 1:
        ch[2] = -np.abs(ch[2]) * 3 - 1.0
        ch[3], ch[4] = rng.uniform(-200, 200, n), rng.uniform(-150, 150, n)  # CoP (mm)
    if kind == 3:
        ch[4:] = -np.abs(ch[4:]) - 0.5
    cal = None
    if kind == 4:
        cal = np.eye(6) + rng.normal(0.0, 0.02, (6, 6))
    origin = (120.0, 80.0, -40.0) if kind == 3 else (1.5, -0.8, -38.0)
    # TYPE 3: with the Kistler CoP correction polynomial FPCOPPOLY (about 1 mm at 100 mm)
    poly = rng.normal(0.0, 1e-6, 12) if kind == 3 else None
    path = _write_plate_file(
        tmp_path / f"type{kind}.c3d", kind, ch, origin=origin, cal=cal, poly=poly
    )
    assert _compare_with_ezc3d(path) == [kind]


def test_positive_origin_z_is_negated_as_ezc3d_does(tmp_path):
    rng = np.random.default_rng(7)
    ch = _stance(400, 6, rng)
    ch[2] = -np.abs(ch[2]) * 3 - 1.0
    path = _write_plate_file(tmp_path / "up.c3d", 2, ch, origin=(1.0, 2.0, 40.0))
    _compare_with_ezc3d(path)
    (pl,) = extract_platforms(ezc3d.c3d(str(path)))
    np.testing.assert_array_equal(pl["origin"], [-1.0, -2.0, -40.0])


# --- FORCE_PLATFORM:ZERO baseline


def test_zero_frames_follow_the_spec():
    assert zero_frames((0, 0), 100) is None  # both zero: no correction
    assert zero_frames((1, 0), 100) is None  # an empty range (what Nexus and the writer store)
    assert zero_frames((0, 10), 100) == (0, 10)  # 0 read as frame 1
    assert zero_frames((1, 10), 100) == (0, 10)
    assert zero_frames((5, 500), 100) == (4, 100)  # cut to the frames held
    assert zero_frames((200, 300), 100) is None


def test_baseline_removes_known_channel_offsets(tmp_path):
    rng = np.random.default_rng(3)
    n = 400  # 100 frames of 4 analog samples; ZERO frames 1..10 are the first 40 samples
    load = _stance(n, 6, rng)
    load[:, :80] = 0.0  # unloaded for the first 20 frames
    load[2] = -np.abs(load[2]) * 3
    load = (
        np.round(load * 64.0) / 64.0
    )  # exact in the file's float32 storage, with and without offsets
    offsets = np.array([3.0, -2.0, 25.0, 400.0, -300.0, 50.0])
    path = _write_plate_file(
        tmp_path / "offset.c3d", 2, load + offsets[:, None], origin=(0.0, 0.0, -40.0), zero=(1, 10)
    )
    clean = _write_plate_file(tmp_path / "clean.c3d", 2, load, origin=(0.0, 0.0, -40.0))
    (with_bl,) = extract_platforms(ezc3d.c3d(str(path)), baseline=True)
    (without,) = extract_platforms(ezc3d.c3d(str(path)))
    (ref,) = extract_platforms(ezc3d.c3d(str(clean)))
    np.testing.assert_allclose(with_bl["baseline"], offsets, rtol=0, atol=1e-9)
    assert without["baseline"] is None
    errors = _rel_error(ref, with_bl)
    assert max(errors.values()) <= TOL, errors
    assert np.abs(without["force"][2] - ref["force"][2]).min() > 20.0  # not removed when off


def test_baseline_on_real_files_is_the_mean_over_the_zero_frames():
    path = real("c3dorg_sample10_type-2a.c3d")
    c = ezc3d.c3d(str(path))
    fp = c["parameters"]["FORCE_PLATFORM"]
    first, last = (int(v) for v in fp["ZERO"]["value"][:2])
    per_frame = c["data"]["analogs"].shape[2] // c["data"]["points"].shape[2]
    channels = np.asarray(fp["CHANNEL"]["value"]) - 1
    plates = extract_platforms(c, baseline=True)
    for k, pl in enumerate(plates):
        raw = c["data"]["analogs"][0, channels[:, k], (first - 1) * per_frame : last * per_frame]
        np.testing.assert_allclose(pl["baseline"], raw.mean(axis=1), rtol=1e-12, atol=0)
    # the option reaches plate_loads and read_trial; it is off by default (the reference result)
    c2, _ = open_c3d(path, ezc3d_platforms=True)
    off = plate_loads(c2, path)
    on = plate_loads(c2, path, baseline=True)
    ez = c2["data"]["platform"]
    for pl_off, pl_on, r in zip(off, on, ez, strict=True):
        np.testing.assert_allclose(pl_off.grf[2], np.asarray(r["force"])[2], rtol=1e-12, atol=0)
        assert np.abs(pl_on.grf[2] - pl_off.grf[2]).max() > 1.0
    with pytest.raises(ValueError, match="baseline"):
        plate_loads(c2, path, extraction="ezc3d", baseline=True)
    with pytest.raises(ValueError, match="plate_extraction"):
        read_trial(path, plate_extraction="nope")
