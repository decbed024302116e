"""Contract C3D files: the writer, ezc3d's force-plate extraction and the reader (docs/data-contract.md §2-§5).

Trials come from the synthetic generator (noise-free, so that what is read
back can be compared with the generator's arrays); error cases are made by
editing such a file with ezc3d.
"""

from __future__ import annotations

import re

import ezc3d
import numpy as np
import pytest

from vprun.io.c3d import MARKER_LABELS, TrialFileError, read_trial, write_trial
from vprun.synthetic import SyntheticSettings, draw_subjects, generate_trial

# Contract §4 table, written out here independently of the code under test.
WINTER = [  # (proximal, distal, mass fraction, CoM fraction from proximal)
    (("R_LMAL",), ("R_TOE5",), 0.0145, 0.5),
    (("L_LMAL",), ("L_TOE5",), 0.0145, 0.5),
    (("R_LFE",), ("R_LMAL",), 0.0465, 0.433),
    (("L_LFE",), ("L_LMAL",), 0.0465, 0.433),
    (("R_GTR",), ("R_LFE",), 0.1, 0.433),
    (("L_GTR",), ("L_LFE",), 0.1, 0.433),
    (("R_GTR", "L_GTR"), ("R_ACR", "L_ACR"), 0.678, 0.626),
]


def winter_com(markers: np.ndarray, labels) -> np.ndarray:
    """CoM (3, n) of markers (n_marker, 3, n) by the contract's segment table."""
    idx = {m: k for k, m in enumerate(labels)}
    com = 0.0
    for prox, dist, mass, frac in WINTER:
        p = np.mean([markers[idx[n]] for n in prox], axis=0)
        d = np.mean([markers[idx[n]] for n in dist], axis=0)
        com = com + mass * (p + frac * (d - p))
    return com


NOISE_FREE = SyntheticSettings(
    scale="small", plate_noise_n=0.0, plate_moment_noise_nm=0.0, marker_noise_m=0.0
)


@pytest.fixture(scope="module")
def trials(tmp_path_factory):
    """One noise-free trial per condition, written with :func:`write_trial`."""
    root = tmp_path_factory.mktemp("c3d")
    subject = draw_subjects(NOISE_FREE)[0]
    out = {}
    for cond in ("V0", "V10", "C0", "C10"):
        tr = generate_trial(subject, cond, 1, settings=NOISE_FREE, subject_index=0)
        path = root / f"{cond}.c3d"
        write_trial(
            path,
            markers_m=tr.markers,
            plate_signals=tr.plate_signals,
            plates=tr.plates,
            condition=cond,
        )
        out[cond] = (tr, path)
    return out


def _edit(src, dst, edit):
    c = ezc3d.c3d(str(src))
    edit(c)
    c.write(str(dst))
    return dst


def test_layout_units_and_attributes(trials):
    tr, path = trials["V10"]
    ds = read_trial(path)
    assert list(ds["marker"].values) == list(MARKER_LABELS)
    assert list(ds["axis"].values) == ["x", "y", "z"] and list(ds["plate"].values) == [1, 2]
    assert ds["markers"].dims == ("marker", "axis", "time")
    assert (
        ds["grf"].dims
        == ds["cop"].dims
        == ds["free_moment"].dims
        == ("plate", "axis", "analog_time")
    )
    assert ds.sizes["analog_time"] == 4 * ds.sizes["time"]
    np.testing.assert_allclose(ds["time"].values, np.arange(ds.sizes["time"]) / 250.0)
    np.testing.assert_allclose(
        ds["analog_time"].values, np.arange(ds.sizes["analog_time"]) / 1000.0
    )
    assert ds.attrs["condition"] == "V10" and ds.attrs["source_file"] == str(path)
    assert (ds.attrs["point_rate_hz"], ds.attrs["analog_rate_hz"]) == (250.0, 1000.0)
    assert (ds.attrs["marker_units"], ds.attrs["force_units"], ds.attrs["moment_units"]) == (
        "mm",
        "N",
        "Nmm",
    )
    for var, unit in (
        ("markers", "m"),
        ("grf", "N"),
        ("cop", "m"),
        ("free_moment", "N m"),
        ("plate_surface_z", "m"),
    ):
        assert ds[var].attrs["units"] == unit


@pytest.mark.parametrize("cond", ["V0", "V10", "C0", "C10"])
def test_markers_reproduce_the_generator_com_to_a_micrometre(trials, cond):
    tr, path = trials[cond]
    ds = read_trial(path)
    com = winter_com(ds["markers"].values, list(ds["marker"].values))
    assert np.max(np.abs(com - tr.com)) < 1e-6


@pytest.mark.parametrize("cond", ["V0", "V10", "C0", "C10"])
def test_grf_cop_free_moment_and_plate_heights_match_the_generator(trials, cond):
    tr, path = trials[cond]
    ds = read_trial(path)
    z2 = 0.0 if cond == "V0" else -0.1
    np.testing.assert_allclose(ds["plate_surface_z"].values, [0.0, z2], atol=1e-9)
    np.testing.assert_allclose(ds["grf"].values, tr.grf, atol=2e-3)  # float32 storage
    loaded = tr.grf[:, 2, :] > 100.0
    for k in range(2):
        sel = loaded[k]
        np.testing.assert_allclose(ds["cop"].values[k][:, sel], tr.plate_cop[k][:, sel], atol=2e-5)
        np.testing.assert_allclose(
            ds["cop"].values[k][2, sel], ds["plate_surface_z"].values[k], atol=1e-9
        )
        # ezc3d's Tz is the free moment of the load on the plate: minus the one on the foot.
        np.testing.assert_allclose(
            ds["free_moment"].values[k][2, sel], -tr.free_moment[k][sel], atol=2e-3
        )
    # GRF on the subject: vertical force positive in stance (ezc3d's `force` is the load on the plate).
    assert ds["grf"].sel(plate=1, axis="z").max() > 1000.0


def test_c0_block_reports_the_cop_on_the_lowered_plate_along_the_line_of_action(trials):
    tr, path = trials["C0"]
    ds = read_trial(path)
    sel = tr.grf[1, 2, :] > 100.0
    foot = tr.foot_cop[1][:, sel]
    assert np.allclose(foot[2], 0.0)  # the foot stands on the block, level with the runway
    cop = ds["cop"].values[1][:, sel]
    assert np.allclose(cop[2], -0.1)
    f = tr.grf[1][:, sel]
    # reported CoP = foot CoP moved along the force down to the plate surface
    np.testing.assert_allclose(cop[0], foot[0] - 0.1 * f[0] / f[2], atol=2e-5)
    assert np.max(np.abs(cop[0] - foot[0])) > 0.01


def test_force_plate_parameters_are_int_and_ezc3d_extracts_them(trials):
    _, path = trials["V10"]
    c = ezc3d.c3d(str(path), extract_forceplat_data=True)
    fp = c["parameters"]["FORCE_PLATFORM"]
    for name in ("USED", "TYPE", "CHANNEL", "ZERO"):
        assert fp[name]["type"] == 2, name  # ezc3d INT
    np.testing.assert_array_equal(fp["CHANNEL"]["value"], np.arange(1, 13).reshape(2, 6).T)
    assert c["parameters"]["TRIAL_INFO"]["CONDITION"]["value"] == ["V10"]
    assert fp["ORIGIN"]["value"][2].max() < 0
    assert np.nanmin(c["data"]["platform"][1]["center_of_pressure"][2]) == pytest.approx(-100.0)
    # the synthetic writer stores the reaction on the subject, as real exports do (contract §5):
    # ezc3d's lab-frame Fz is positive in stance, the raw Fz channel of the z-down plate negative
    assert np.nanmax(c["data"]["platform"][0]["force"][2]) > 1000.0
    assert np.nanmin(c["data"]["analogs"][0, 2]) < -1000.0


@pytest.mark.parametrize("spelling", ["m", "mete", "meters"])  # "mete": the Peak Performance export
def test_markers_in_metres_are_accepted(trials, tmp_path, spelling):
    _, path = trials["V0"]

    def to_metres(c):
        # A consistent metre file: markers, plate geometry (CORNERS, ORIGIN are in POINT:UNITS) and N·m moments.
        c["parameters"]["POINT"]["UNITS"]["value"] = [spelling]
        c["data"]["points"][:3] /= 1000.0
        fp = c["parameters"]["FORCE_PLATFORM"]
        c.add_parameter("FORCE_PLATFORM", "CORNERS", np.asarray(fp["CORNERS"]["value"]) / 1000.0)
        c.add_parameter("FORCE_PLATFORM", "ORIGIN", np.asarray(fp["ORIGIN"]["value"]) / 1000.0)
        c["parameters"]["ANALOG"]["UNITS"]["value"] = (["N"] * 3 + ["Nm"] * 3) * 2
        analogs = c["data"]["analogs"]
        analogs[0, [3, 4, 5, 9, 10, 11]] /= 1000.0
        c["data"]["analogs"] = analogs

    ds_mm, ds_m = read_trial(path), read_trial(_edit(path, tmp_path / "m.c3d", to_metres))
    assert ds_m.attrs["marker_units"] == spelling and ds_m.attrs["moment_units"] == "Nm"
    np.testing.assert_allclose(ds_m["markers"].values, ds_mm["markers"].values, atol=1e-9)
    np.testing.assert_allclose(
        ds_m["plate_surface_z"].values, ds_mm["plate_surface_z"].values, atol=1e-9
    )
    np.testing.assert_allclose(ds_m["grf"].values, ds_mm["grf"].values, rtol=1e-6, atol=1e-3)
    loaded = ds_mm["grf"].values[:, 2] > 100.0
    np.testing.assert_allclose(
        ds_m["cop"].values[:, :, :][np.broadcast_to(loaded[:, None], ds_m["cop"].shape)],
        ds_mm["cop"].values[np.broadcast_to(loaded[:, None], ds_mm["cop"].shape)],
        atol=1e-6,
    )


def test_moments_in_a_length_unit_other_than_the_geometry_are_refused(trials, tmp_path):
    _, path = trials["V0"]

    def label_metres(
        c,
    ):  # markers relabelled to m, plate moments left in N·mm: ezc3d would mix the units
        c["parameters"]["POINT"]["UNITS"]["value"] = ["m"]
        c["data"]["points"][:3] /= 1000.0

    with pytest.raises(
        TrialFileError,
        match=r"mixm\.c3d: plate 1 moments are in 'Nmm' but the plate geometry is "
        r"in 'm'",
    ):
        read_trial(_edit(path, tmp_path / "mixm.c3d", label_metres))


def test_gaps_are_nan_and_max_gap_frames_refuses_long_ones(trials, tmp_path):
    _, path = trials["V0"]
    k = MARKER_LABELS.index("L5")

    def gap(c):
        res = c["data"]["meta_points"]["residuals"]
        res[0, k, 10:14] = -1.0
        c["data"]["meta_points"]["residuals"] = res
        c["data"]["points"][0, MARKER_LABELS.index("C7"), 20] = np.nan

    p = _edit(path, tmp_path / "gap.c3d", gap)
    ds = read_trial(p)
    m = ds["markers"].values
    assert np.isnan(m[k, :, 10:14]).all() and not np.isnan(m[k, :, 14]).any()
    assert np.isnan(m[MARKER_LABELS.index("C7"), :, 20]).all()
    assert (ds["marker_residual"].values[k, 10:14] < 0).all()
    assert read_trial(p, max_gap_frames=4)["markers"].shape == m.shape
    with pytest.raises(TrialFileError, match=r"gap.c3d.*L5.*gap of 4 frames"):
        read_trial(p, max_gap_frames=3)


def test_misspelt_marker_label_names_file_and_label(trials, tmp_path):
    _, path = trials["V0"]

    def misspell(c):
        labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
        labels[labels.index("R_GTR")] = "R_GTRR"
        c["parameters"]["POINT"]["LABELS"]["value"] = labels

    p = _edit(path, tmp_path / "label.c3d", misspell)
    with pytest.raises(
        TrialFileError, match=r"label\.c3d: marker label\(s\) missing or misspelt: R_GTR;"
    ):
        read_trial(p)


@pytest.mark.parametrize(
    ("group", "values", "match"),
    [
        ("POINT", ["cm"], r"POINT:UNITS 'cm' not supported"),
        ("ANALOG", (["N"] * 3 + ["kNm"] * 3) * 2, r"moment channel units \['kNm'\] not supported"),
        ("ANALOG", (["lbf"] * 3 + ["Nmm"] * 3) * 2, r"force channel units \['lbf'\] not supported"),
    ],
)
def test_unknown_units_are_an_error(trials, tmp_path, group, values, match):
    _, path = trials["V0"]

    def units(c):
        c["parameters"][group]["UNITS"]["value"] = values

    p = _edit(path, tmp_path / "units.c3d", units)
    with pytest.raises(TrialFileError, match=r"units\.c3d: " + match):
        read_trial(p)


def test_truncated_and_missing_files_name_the_file(trials, tmp_path):
    _, path = trials["V0"]
    data = path.read_bytes()
    cut = tmp_path / "truncated.c3d"
    for n in (len(data) // 2, len(data) - 1000, 300):  # (the last block holds padding)
        cut.write_bytes(data[:n])
        with pytest.raises(TrialFileError, match=r"truncated\.c3d: truncated C3D file"):
            read_trial(cut)
    junk = tmp_path / "junk.c3d"
    junk.write_bytes(b"not a c3d file" * 10)
    with pytest.raises(TrialFileError, match=r"junk\.c3d"):
        read_trial(junk)
    with pytest.raises(TrialFileError, match=r"nothere\.c3d: trial file not found"):
        read_trial(tmp_path / "nothere.c3d")
    assert issubclass(TrialFileError, ValueError)


def test_channel_stored_as_float_is_an_error(trials, tmp_path):
    _, path = trials["V0"]

    def as_float(c):
        c.add_parameter("FORCE_PLATFORM", "CHANNEL", np.arange(1.0, 13.0).reshape(2, 6).T)

    p = _edit(path, tmp_path / "float.c3d", as_float)
    with pytest.raises(TrialFileError, match=r"float\.c3d: .*CHANNEL"):
        read_trial(p)


def test_one_plate_is_an_error(trials, tmp_path):
    _, path = trials["V0"]

    def one_plate(c):
        c["parameters"]["FORCE_PLATFORM"]["USED"]["value"] = np.array([1])

    p = _edit(path, tmp_path / "one.c3d", one_plate)
    with pytest.raises(TrialFileError, match=r"one\.c3d: "):
        read_trial(p)


def _negate_plates(c):
    analogs = c["data"]["analogs"]
    analogs[0] *= -1.0  # every analog channel of a contract file is a plate channel
    c["data"]["analogs"] = analogs


@pytest.mark.parametrize("cond", ["V0", "V10"])
def test_both_sign_conventions_give_the_same_grf(trials, tmp_path, cond):
    tr, path = trials[cond]
    other = _edit(path, tmp_path / "other.c3d", _negate_plates)
    a, b = read_trial(path), read_trial(other)
    assert sorted([int(a["grf_sign"].values[0]), int(b["grf_sign"].values[0])]) == [-1, 1]
    assert a["grf_sign"].dtype == np.int8 and a["grf_sign"].dims == ("plate",)
    for ds in (a, b):
        np.testing.assert_allclose(ds["grf"].values, tr.grf, atol=2e-3)
        loaded = tr.grf[:, 2, :] > 100.0
        for k in range(2):
            np.testing.assert_allclose(
                ds["cop"].values[k][:, loaded[k]], tr.plate_cop[k][:, loaded[k]], atol=2e-5
            )
            np.testing.assert_allclose(
                ds["free_moment"].values[k][2, loaded[k]], -tr.free_moment[k][loaded[k]], atol=2e-3
            )
    # a fixed convention overrides the data: the wrong one gives a negative stance load
    sign_a = int(a["grf_sign"].values[0])
    wrong = "reaction" if sign_a == -1 else "action"
    assert read_trial(path, grf_sign=wrong)["grf"].sel(plate=1, axis="z").max() < 50.0
    assert (
        read_trial(path, grf_sign="action" if wrong == "reaction" else "reaction")["grf"]
        .sel(plate=1, axis="z")
        .max()
        > 1000.0
    )
    with pytest.raises(ValueError, match="grf_sign must be one of"):
        read_trial(path, grf_sign="up")


def test_a_plate_without_load_has_sign_zero_and_says_why(trials, tmp_path):
    _, path = trials["V0"]

    def unload_plate2(c):
        analogs = c["data"]["analogs"]
        analogs[0, 6:12] = 0.0
        c["data"]["analogs"] = analogs

    ds = read_trial(_edit(path, tmp_path / "unloaded.c3d", unload_plate2))
    assert ds["grf_sign"].values.tolist()[1] == 0 and ds["grf_sign"].values.tolist()[0] != 0
    assert "no load" in str(ds["grf_sign_reason"].values[1]) and "cannot be decided" in str(
        ds["grf_sign_reason"].values[1]
    )
    assert np.isnan(ds["cop"].values[1]).all() and np.isnan(ds["free_moment"].values[1]).all()
    # an unloaded plate keeps its place: plate 2 stays plate 2
    assert ds["plate_index"].values.tolist() == [1, 2]


def test_cop_and_free_moment_are_nan_without_load(trials):
    tr, path = trials["V10"]
    ds = read_trial(path)
    for k in range(2):
        none = ds["grf"].values[k, 2] <= 10.0
        assert none.sum() > 100
        assert (
            np.isnan(ds["cop"].values[k][:, none]).all()
            and np.isnan(ds["free_moment"].values[k][:, none]).all()
        )
        assert np.isfinite(ds["cop"].values[k][:, ~none]).all()


def test_parameter_names_with_spaces_and_an_understated_block_count_are_accepted(trials, tmp_path):
    _, path = trials["V0"]

    def spaced(c):
        c.add_parameter("POINT", "Marker Diameter", [14.0])
        c.add_parameter("SUBJECTS", "Used Names", ["S 01"])

    p = _edit(path, tmp_path / "spaced.c3d", spaced)
    assert b"Marker Diameter" in p.read_bytes()
    ref = read_trial(path)
    np.testing.assert_array_equal(read_trial(p)["grf"].values, ref["grf"].values)
    data = bytearray(path.read_bytes())
    start = (data[0] - 1) * 512
    assert data[start + 2] > 1
    data[start + 2] = 1  # the header now counts one parameter block, fewer than the section uses
    few = tmp_path / "few_blocks.c3d"
    few.write_bytes(bytes(data))
    np.testing.assert_array_equal(read_trial(few)["markers"].values, ref["markers"].values)


@pytest.mark.parametrize("delta", [-20, 20])
def test_header_frame_count_other_than_point_frames_is_not_truncation(trials, tmp_path, delta):
    _, path = trials["V0"]
    data = bytearray(path.read_bytes())
    first, last = (int(v) for v in np.frombuffer(bytes(data[6:10]), dtype="<u2"))
    data[8:10] = np.array([last + delta], dtype="<u2").tobytes()
    p = tmp_path / "frames.c3d"
    p.write_bytes(bytes(data))
    ds = read_trial(p)
    n = int(last - first + 1)
    assert ds.sizes["time"] == n
    assert (
        f"header frame count = {n + delta}, the file holds {n} frames" in ds.attrs["reader_notes"]
    )
    data = path.read_bytes()
    cut = tmp_path / "cut.c3d"
    cut.write_bytes(data[: len(data) - 8000])  # now the frames of POINT:FRAMES are not all there
    with pytest.raises(TrialFileError, match=r"cut\.c3d: truncated C3D file"):
        read_trial(cut)


def test_point_rate_inconsistent_with_header_or_analog_ratio_is_an_error(trials, tmp_path):
    _, path = trials["V0"]

    # ezc3d writes the header rate from POINT:RATE, so change the header afterwards
    p = _edit(path, tmp_path / "hdr_rate.c3d", lambda c: None)
    data = bytearray(p.read_bytes())
    data[20:24] = np.array([200.0], dtype="<f4").tobytes()
    p.write_bytes(bytes(data))
    with pytest.raises(
        TrialFileError,
        match=r"hdr_rate\.c3d: POINT:RATE = 250 Hz disagrees with the header's 200 Hz",
    ):
        read_trial(p)
    # ezc3d refuses to write an inconsistent ANALOG:RATE, so patch the parameter's bytes: the record
    # "RATE", its 2-byte offset, type 4 (float), no dimensions (a scalar), then the value 1000.0
    data = path.read_bytes()
    pattern = re.compile(
        rb"RATE..\x04\x00" + re.escape(np.array([1000.0], dtype="<f4").tobytes()), re.DOTALL
    )
    (match,) = list(pattern.finditer(data))
    patched = bytearray(data)
    patched[match.end() - 4 : match.end()] = np.array([1100.0], dtype="<f4").tobytes()
    (tmp_path / "ratio.c3d").write_bytes(bytes(patched))
    with pytest.raises(
        TrialFileError, match=r"ratio\.c3d: ANALOG:RATE / POINT:RATE = 1100 / 250 is not a whole"
    ):
        read_trial(tmp_path / "ratio.c3d")


@pytest.mark.parametrize(
    ("forces", "moments"), [("nt", "ntmm"), ("Newtons", "N.mm"), ("newton", "N*mm"), ("N", "Nmm")]
)
def test_force_and_moment_unit_spellings_of_real_files(trials, tmp_path, forces, moments):
    _, path = trials["V0"]

    def spell(c):
        c["parameters"]["ANALOG"]["UNITS"]["value"] = ([forces] * 3 + [moments] * 3) * 2

    ds = read_trial(_edit(path, tmp_path / "spelt.c3d", spell))
    assert (ds.attrs["force_units"], ds.attrs["moment_units"]) == (forces, moments)
    np.testing.assert_array_equal(ds["grf"].values, read_trial(path)["grf"].values)


def test_unknown_force_unit_lists_the_known_ones(trials, tmp_path):
    _, path = trials["V0"]

    def kn(c):
        c["parameters"]["ANALOG"]["UNITS"]["value"] = (["kN"] * 3 + ["Nmm"] * 3) * 2

    with pytest.raises(
        TrialFileError,
        match=r"force channel units \['kN'\] not supported \(plate 1; known: n, "
        r"newton, newtons, nt\)",
    ):
        read_trial(_edit(path, tmp_path / "kn.c3d", kn))


def test_reader_exceptions_are_only_trial_file_errors(trials, tmp_path, monkeypatch):
    """Anything unexpected while reading becomes a TrialFileError naming the file."""
    _, path = trials["V0"]
    import vprun.io.c3d as mod

    def boom(*a, **k):
        raise IndexError("list index out of range")

    monkeypatch.setattr(mod, "_marker_labels", boom)
    with pytest.raises(
        TrialFileError, match=r"V0\.c3d: cannot use C3D file: IndexError: list index out of range"
    ):
        read_trial(path)


def test_split_modules_keep_every_public_name_importable_from_c3d():
    """The reader is split into c3d_file/c3d_loads/c3d_write; ``from vprun.io.c3d import X`` still works."""
    import vprun.io.c3d as front
    from vprun.io import c3d_file, c3d_loads, c3d_write

    homes = {}
    for mod in (c3d_file, c3d_loads, c3d_write):
        for name in mod.__all__:
            assert name not in homes, f"{name} is defined in two modules"
            homes[name] = mod
            assert name in front.__all__, (
                f"{mod.__name__}.{name} is not re-exported by vprun.io.c3d"
            )
            assert getattr(front, name) is getattr(mod, name)
    assert {"read_trial", "MARKER_LABELS"} <= set(front.__all__) - set(homes)
    for name in front.__all__:
        assert hasattr(front, name), name
