"""Real C3D exports from other labs: each is read right or refused clearly (issue 10, items 2, 3 and 9).

The files are in tests/data/real/ (small ones, with licences and provenance) or, for the larger ones, in
the shared collection /work/shared/real-c3d/; a test whose file is in neither place is skipped. The
expected per-plate facts (sign of ezc3d's vertical force at its largest magnitude and that value) are the
ones measured independently with ezc3d 1.7.2 and listed in the collection's README; the expected
refusals are the reasons a user must see. See docs/data-contract.md.
"""

from __future__ import annotations

import struct
from pathlib import Path

import ezc3d
import numpy as np
import pytest

from vprun.io.c3d import TrialFileError, open_c3d, plate_loads, read_trial
from vprun.io.lab import LabProfile, load_lab_profile

HERE = Path(__file__).parent / "data" / "real"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "real-c3d"  # ../shared beside the project


def real(name: str) -> Path:
    """Path of a real file: tests/data/real/ first, then the shared collection; skip if neither has it."""
    for root in (HERE, SHARED):
        if (root / name).is_file():
            return root / name
    pytest.skip(f"{name} is not in tests/data/real/ and the shared collection {SHARED} is absent")


CONTRACT = load_lab_profile("contract")
PIG = load_lab_profile("plug-in-gait")
MISSING_ALL_BUT_C7 = (
    r"marker label\(s\) missing or misspelt: R_TOE5, L_TOE5, R_LMAL, L_LMAL, R_LFE, L_LFE, "
    r"R_GTR, L_GTR, R_ACR, L_ACR, L5;"
)
MISSING_ALL = (
    r"marker label\(s\) missing or misspelt: R_TOE5, L_TOE5, R_LMAL, L_LMAL, R_LFE, L_LFE, R_GTR, "
    r"L_GTR, R_ACR, L_ACR, L5, C7;"
)

# file, profile, expected outcome: None = read, else a regex the TrialFileError message must contain.
OUTCOMES = [
    ("btk_PiG_Motion-FlatFoot-Full.c3d", "contract", MISSING_ALL_BUT_C7),
    ("btk_PiG_Motion-FlatFoot-Full.c3d", "plug-in-gait", None),
    ("btk_others_Empty.c3d", "contract", r"truncated C3D file \(0 bytes, no complete header\)"),
    ("btk_others_FunctionalWalk.c3d", "contract", MISSING_ALL_BUT_C7),
    (
        "btk_others_FunctionalWalk.c3d",
        "plug-in-gait",
        r"force channel units \['V'\] not supported \(plate 1; ",
    ),
    ("btk_others_Gait.c3d", "contract", MISSING_ALL_BUT_C7),
    (
        "btk_others_Gait.c3d",
        "plug-in-gait",
        r"missing or misspelt: R_GTR, L_GTR, L5; lab profile 'plug-in-gait' "
        r"looks for R_GTR \(needs RightHipCenter or PELO or RASI\+RPSI\)",
    ),
    ("c3dorg_sample01_Eb015pi.c3d", "contract", MISSING_ALL),
    ("c3dorg_sample10_TYPE-2.C3D", "contract", MISSING_ALL),
    ("c3dorg_sample10_TYPE-4.C3D", "contract", MISSING_ALL),
    ("c3dorg_sample10_type-2a.c3d", "contract", MISSING_ALL),
    ("c3dorg_sample10_type-2a.c3d", "plug-in-gait", r"missing or misspelt: R_GTR, L_GTR, L5, C7;"),
    ("c3dorg_sample10_type-4a.c3d", "contract", MISSING_ALL),
    ("c3dorg_sample15_FP1.C3D", "contract", MISSING_ALL),
    (
        "c3dorg_sample18_bad_parameter_section.c3d",
        "contract",
        r"corrupt C3D parameter section \(bad record at byte "
        r"5259\)",
    ),
    ("c3dorg_sample28_type1.C3D", "contract", MISSING_ALL),
    ("gaitalytics_treadmill_events.c3d", "contract", MISSING_ALL_BUT_C7),
    (
        "gaitalytics_treadmill_events.c3d",
        "plug-in-gait",
        r"missing or misspelt: R_ACR, L_ACR; .*R_ACR \(needs "
        r"RSHO\)",
    ),
    ("pyc3dsample_testsample.c3d", "contract", MISSING_ALL_BUT_C7),
    (
        "pyc3dsample_testsample.c3d",
        "plug-in-gait",
        r"only 1 force plate\(s\) in the file; two are needed",
    ),
    ("pyc3dsample_testsample2.c3d", "contract", MISSING_ALL_BUT_C7),
    (
        "pyc3dsample_testsample2.c3d",
        "plug-in-gait",
        r"only 1 force plate\(s\) in the file; two are needed",
    ),
    ("relabelled/btk_PiG_Motion-FlatFoot-Full.c3d", "contract", None),
    (
        "relabelled/btk_others_FunctionalWalk.c3d",
        "contract",
        r"force channel units \['V'\] not supported",
    ),
    ("relabelled/c3dorg_sample10_type-2a.c3d", "contract", None),
    ("relabelled/gaitalytics_treadmill_events.c3d", "contract", None),
    (
        "relabelled/pyc3dsample_testsample.c3d",
        "contract",
        r"only 1 force plate\(s\) in the file; two are needed",
    ),
]

# Per plate: ezc3d's lab-frame vertical force at its largest magnitude (N), from the collection's README.
LAB_FZ_AT_PEAK = {
    "btk_PiG_Motion-FlatFoot-Full.c3d": [482.5, 500.8],
    "btk_others_FunctionalWalk.c3d": [695.5, 695.1, 691.7],
    "btk_others_Gait.c3d": [798.7, 855.4],
    "c3dorg_sample01_Eb015pi.c3d": [838.6, 836.3],
    "c3dorg_sample10_TYPE-2.C3D": [397.9],
    "c3dorg_sample10_TYPE-4.C3D": [390.5],
    "c3dorg_sample10_type-2a.c3d": [521.6, 582.8],
    "c3dorg_sample10_type-4a.c3d": [520.7, 583.2],
    "c3dorg_sample15_FP1.C3D": [-284.5],
    "gaitalytics_treadmill_events.c3d": [603.7, 594.4],
    "pyc3dsample_testsample.c3d": [0.0],
    "pyc3dsample_testsample2.c3d": [0.0],
}
PLATE_TYPES = {
    "btk_others_Gait.c3d": 4,
    "c3dorg_sample10_TYPE-4.C3D": 4,
    "c3dorg_sample10_type-4a.c3d": 4,
    "c3dorg_sample15_FP1.C3D": 3,
}
# A plate whose vertical force is mostly negative needs the flip; a never-loaded one has no sign.
EXPECTED_SIGN = {
    name: [0 if v == 0 else int(np.sign(v)) for v in fz] for name, fz in LAB_FZ_AT_PEAK.items()
}
# FunctionalWalk labels its calibrated N and N·mm plate channels "V": a profile that says so.
WORKSTATION = LabProfile(
    name="workstation", landmarks=CONTRACT.landmarks, plate_units={"force": "N", "moment": "N.mm"}
)
# The touch-down samples (over 50 N) of measured data whose CoP ezc3d puts outside the plate by more than
# 2 cm: (file, plate) -> their number. All lie in the first 10 samples of the contact and below 160 N.
COP_OUTSIDE_AT_TOUCHDOWN = {
    ("c3dorg_sample10_type-2a.c3d", 1): 7,
    ("c3dorg_sample10_type-4a.c3d", 1): 7,
    ("btk_others_Gait.c3d", 2): 1,
}


def _outside(pl, margin=0.02):
    """Indices of loaded (> 50 N) samples whose CoP lies outside the plate outline by more than margin."""
    lo, hi = pl.corners[:2].min(axis=1), pl.corners[:2].max(axis=1)
    loaded = np.flatnonzero(pl.grf[2] > 50.0)
    xy = pl.cop[:2, loaded]
    bad = np.any(
        (xy < lo[:, None] - margin) | (xy > hi[:, None] + margin) | ~np.isfinite(xy), axis=0
    )
    return loaded, loaded[bad]


@pytest.mark.parametrize(
    ("name", "profile", "refusal"), OUTCOMES, ids=[f"{n}-{p}" for n, p, _ in OUTCOMES]
)
def test_each_real_file_is_read_or_refused_with_its_reason(name, profile, refusal):
    path = real(name)
    lab = load_lab_profile(profile)
    if refusal is not None:
        with pytest.raises(TrialFileError) as info:
            read_trial(path, lab=lab)
        msg = str(info.value)
        assert msg.startswith(f"{path}: "), "the message names the file"
        assert __import__("re").search(refusal, msg), msg
        return
    ds = read_trial(path, lab=lab)
    c = ezc3d.c3d(str(path), extract_forceplat_data=True)
    for k, file_plate in enumerate(ds["plate_index"].values):
        ez = np.asarray(c["data"]["platform"][int(file_plate) - 1]["force"], dtype=float)
        grf = ds["grf"].values[k]
        sign = int(ds["grf_sign"].values[k])
        assert sign == 1  # every read file here stores the reaction on the subject
        # equal in magnitude to ezc3d's force, to 1e-9 relative
        np.testing.assert_allclose(np.abs(grf), np.abs(ez), rtol=1e-9, atol=0)
        fz = grf[2]
        assert fz.max() > 300.0 and fz.max() > 10 * max(-fz.min(), 1.0), (
            "vertical GRF positive in stance"
        )
        cop = ds["cop"].values[k]
        free = ds["free_moment"].values[k]
        none = fz <= 10.0
        assert none.any() and np.isnan(cop[:, none]).all() and np.isnan(free[:, none]).all()
        assert np.isfinite(cop[:, fz > 10.0]).all() and np.nanmax(np.abs(cop)) < 10.0


@pytest.mark.parametrize("name", sorted(LAB_FZ_AT_PEAK))
def test_plate_signs_and_peaks_match_the_measured_facts(name):
    path = real(name)
    c, _ = open_c3d(path, ezc3d_platforms=True)
    lab = WORKSTATION if "FunctionalWalk" in name else CONTRACT
    loads = plate_loads(c, path, lab=lab)
    assert [pl.grf_sign for pl in loads] == EXPECTED_SIGN[name]
    assert [pl.type for pl in loads] == [PLATE_TYPES.get(name, 2)] * len(loads)
    for pl, raw, lab_fz in zip(loads, c["data"]["platform"], LAB_FZ_AT_PEAK[name], strict=True):
        ez_fz = np.asarray(raw["force"], dtype=float)[2]
        j = int(np.nanargmax(np.abs(ez_fz)))
        assert ez_fz[j] == pytest.approx(lab_fz, abs=0.05)  # the collection's measurement
        if pl.grf_sign == 0:
            assert "no load" in pl.sign_reason and np.isnan(pl.cop).all()
            continue
        # after the sign: positive, and the same magnitude as ezc3d's
        assert pl.peak_fz_n == pytest.approx(abs(lab_fz), abs=0.05)
        np.testing.assert_allclose(pl.grf[2], pl.grf_sign * ez_fz, rtol=1e-12, atol=0)
        loaded, outside = _outside(pl)
        expected_out = COP_OUTSIDE_AT_TOUCHDOWN.get((name, pl.index), 0)
        assert len(outside) == expected_out, (pl.index, outside)
        if expected_out:
            assert outside.max() < loaded[0] + 10 and pl.grf[2, outside].max() < 160.0


def test_peak_performance_file_stores_the_opposite_sign_and_is_flipped():
    path = real("c3dorg_sample15_FP1.C3D")
    c, _ = open_c3d(path)
    (auto,) = plate_loads(c, path, lab=CONTRACT)
    (action,) = plate_loads(c, path, lab=CONTRACT, grf_sign="action")
    (reaction,) = plate_loads(c, path, lab=CONTRACT, grf_sign="reaction")
    assert (auto.grf_sign, action.grf_sign, reaction.grf_sign) == (-1, -1, 1)
    assert "negative" in auto.sign_reason and "flipped" in auto.sign_reason
    np.testing.assert_array_equal(auto.grf, action.grf)
    np.testing.assert_array_equal(auto.grf, -reaction.grf)
    assert auto.peak_fz_n == pytest.approx(284.5, abs=0.05)
    # the CoP does not depend on the sign (point units "mete": metres)
    np.testing.assert_array_equal(np.isnan(auto.cop), np.isnan(action.cop))
    assert auto.cop_inside_fraction() == 1.0


def _negated_plate_channels(src: Path, dst: Path) -> Path:
    """A copy of a file whose force-plate channels are negated: the other sign convention."""
    c = ezc3d.c3d(str(src))
    channels = np.asarray(c["parameters"]["FORCE_PLATFORM"]["CHANNEL"]["value"]).ravel() - 1
    analogs = c["data"]["analogs"]
    analogs[0, channels] *= -1.0
    c["data"]["analogs"] = analogs
    c.write(str(dst))
    return dst


def test_action_convention_copy_of_a_real_file_gives_the_same_grf(tmp_path):
    src = real("relabelled/c3dorg_sample10_type-2a.c3d")
    dst = _negated_plate_channels(src, tmp_path / "action.c3d")
    ez_src = ezc3d.c3d(str(src), extract_forceplat_data=True)["data"]["platform"]
    ez_dst = ezc3d.c3d(str(dst), extract_forceplat_data=True)["data"]["platform"]
    for a, b in zip(ez_src, ez_dst, strict=True):  # the copy really stores the opposite sign
        np.testing.assert_allclose(b["force"], -a["force"], rtol=1e-6, atol=1e-3)
    ref = read_trial(src)
    auto = read_trial(dst)
    action = read_trial(dst, grf_sign="action")
    reaction = read_trial(dst, grf_sign="reaction")
    assert list(ref["grf_sign"].values) == [1, 1] and list(auto["grf_sign"].values) == [-1, -1]
    assert list(action["grf_sign"].values) == [-1, -1] and list(reaction["grf_sign"].values) == [
        1,
        1,
    ]
    for ds in (auto, action):
        np.testing.assert_allclose(ds["grf"].values, ref["grf"].values, rtol=1e-6, atol=1e-3)
        assert ds["grf"].sel(axis="z").max() > 500.0
        both = np.isfinite(ref["cop"].values) & np.isfinite(ds["cop"].values)
        assert both.sum() > 0.9 * np.isfinite(ref["cop"].values).sum()
        np.testing.assert_allclose(ds["cop"].values[both], ref["cop"].values[both], atol=1e-6)
        np.testing.assert_allclose(
            ds["free_moment"].values[both], ref["free_moment"].values[both], atol=1e-4
        )
    assert (
        reaction["grf"].sel(axis="z").max() < 50.0
    )  # the wrong convention: no positive stance load
    assert auto.attrs["grf_sign_mode"] == "auto" and "flipped" in str(
        auto["grf_sign_reason"].values[0]
    )


def test_workstation_file_reads_with_declared_plate_units_and_picks_two_of_three_plates():
    path = real("relabelled/btk_others_FunctionalWalk.c3d")
    ds = read_trial(path, lab=WORKSTATION)
    c, _ = open_c3d(path)
    loads = plate_loads(c, path, lab=WORKSTATION)
    onsets = [int(np.flatnonzero(pl.grf[2] > 50.0)[0]) for pl in loads]
    first_two = [int(i) + 1 for i in np.argsort(onsets)[:2]]
    assert list(ds["plate_index"].values) == first_two
    assert (
        "3 plates in the file" in ds.attrs["reader_notes"]
        and "plate channel units taken from lab profile" in ds.attrs["reader_notes"]
    )
    c = ezc3d.c3d(str(path), extract_forceplat_data=True)
    for k, file_plate in enumerate(
        ds["plate_index"].values
    ):  # read right: positive, ezc3d's magnitude, on the plate
        ez = np.asarray(c["data"]["platform"][int(file_plate) - 1]["force"], dtype=float)
        np.testing.assert_allclose(np.abs(ds["grf"].values[k]), np.abs(ez), rtol=1e-9, atol=0)
        assert int(ds["grf_sign"].values[k]) == 1 and ds["grf"].values[k, 2].max() > 600.0
        loaded = ds["grf"].values[k, 2] > 50.0
        assert np.isfinite(ds["cop"].values[k][:, loaded]).all()
    assert [loads[int(i) - 1].cop_inside_fraction() for i in ds["plate_index"].values] == [1.0, 1.0]
    ds12 = read_trial(path, lab=WORKSTATION.with_plates([3, 1]))
    assert (
        list(ds12["plate_index"].values) == [3, 1]
        and ds12.attrs["plate_selection"] == "lab.plates = [3, 1]"
    )
    with pytest.raises(TrialFileError, match=r"lab.plates = \[1, 4\] but the file has 3 plates"):
        read_trial(path, lab=WORKSTATION.with_plates([1, 4]))


def test_parameter_names_with_spaces_are_accepted():
    path = real("btk_others_FunctionalWalk.c3d")
    data = path.read_bytes()
    assert b"Marker Diameter" in data  # the record the old pre-check refused
    c, _ = open_c3d(path)
    assert c["parameters"]["POINT"]["RATE"]["value"][0] == 120.0


def test_understated_parameter_block_count_is_not_trusted():
    path = real("c3dorg_sample15_FP1.C3D")  # Peak Performance: 3 blocks counted, 5 used
    data = path.read_bytes()
    start = (data[0] - 1) * 512
    n_blocks, data_block = data[start + 2], struct.unpack("<H", data[16:18])[0]
    assert data_block - data[0] > n_blocks  # the parameters run past the blocks the header counts
    c, _ = open_c3d(path)
    assert "FORCE_PLATFORM" in c["parameters"]


def test_bts_type1_file_without_analog_data_is_refused_clearly():
    path = real("c3dorg_sample28_type1.C3D")
    c, _ = open_c3d(path)
    with pytest.raises(
        TrialFileError,
        match=r"type1\.C3D: the force plates have no analog data \(ANALOG:USED = 0, "
        r"ANALOG:RATE = 0\)",
    ):
        plate_loads(c, path)


@pytest.mark.timeout(60)
def test_broken_parameter_section_is_refused_before_ezc3d():
    path = real("c3dorg_sample18_bad_parameter_section.c3d")
    with pytest.raises(TrialFileError, match=r"corrupt C3D parameter section"):
        open_c3d(path)


# Eb015pi: 48 labels for 26 points; a profile on its first 26 labels only gets the file past the marker
# check (the proxies are not anatomical), so that its plates (corners 1.5 and 1.7 mm off level) are read.
EB015PI = LabProfile(
    name="eb015pi",
    landmarks={
        "R_TOE5": (("RFT1",),),
        "L_TOE5": (("LFT1",),),
        "R_LMAL": (("RFT2", "RFT3"),),
        "L_LMAL": (("LFT2", "LFT3"),),
        "R_LFE": (("RSK1",),),
        "L_LFE": (("LSK1",),),
        "R_GTR": (("RTH1",),),
        "L_GTR": (("LTH1",),),
        "R_ACR": (("PV1",),),
        "L_ACR": (("PV2",),),
        "L5": (("PV3",),),
        "C7": (("pv4",),),
    },
)


def test_more_labels_than_points_are_ignored_with_a_note_and_unlevel_corners_averaged():
    path = real("c3dorg_sample01_Eb015pi.c3d")
    ds = read_trial(path, lab=EB015PI)
    notes = ds.attrs["reader_notes"]
    assert "POINT:LABELS has 48 entries for 26 points" in notes and "TR2, TR3, RA" in notes
    c = ezc3d.c3d(str(path), extract_forceplat_data=True)
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    pts = c["data"]["points"]
    mean = (pts[:3, labels.index("RFT2")] + pts[:3, labels.index("RFT3")]) / 2 / 1000.0
    np.testing.assert_allclose(ds["markers"].sel(marker="R_LMAL").values, mean, rtol=1e-12)
    assert sorted(ds["plate_index"].values.tolist()) == [1, 2]
    for k, file_plate in enumerate(ds["plate_index"].values):
        corners_z = np.asarray(c["data"]["platform"][int(file_plate) - 1]["corners"])[2] / 1000.0
        assert np.ptp(corners_z) > 0.001
        assert ds["plate_surface_z"].values[k] == pytest.approx(corners_z.mean(), abs=1e-12)
    assert "corners differ in height by 1.46 mm" in notes
    # a trunk landmark taken from a label beyond the point count is missing, not an IndexError
    beyond = LabProfile(name="beyond", landmarks={**EB015PI.landmarks, "C7": (("TR2",),)})
    with pytest.raises(
        TrialFileError,
        match=r"missing or misspelt: C7; lab profile 'beyond' looks for C7 "
        r"\(needs TR2\)",
    ):
        read_trial(path, lab=beyond)
    with pytest.raises(
        TrialFileError,
        match=r"plate 2 CORNERS are not level: heights differ by 1.74 mm .* more "
        r"than the 1 mm of lab.plate_level_tolerance_m",
    ):
        read_trial(path, lab=EB015PI.with_plates("auto", 0.001))


def _raw_analogs(path: Path) -> tuple[np.ndarray, int]:
    """Analog samples as stored (channels, samples), decoded from the bytes independently of ezc3d."""
    data = path.read_bytes()
    processor = data[(data[0] - 1) * 512 + 3]

    def f32(b):  # DEC floats: 16-bit words swapped, exponent bias 2 more than IEEE
        if processor == 85:
            b = np.frombuffer(b, dtype="u1").reshape(-1, 4)[:, [2, 3, 0, 1]].tobytes()
            return np.frombuffer(b, "<f4") / 4.0
        return np.frombuffer(b, "<f4")

    n_points, n_analog_words, first, last = struct.unpack("<4H", data[2:10])
    scale = float(f32(data[12:16])[0])
    data_block, ratio = struct.unpack("<2H", data[16:20])
    n_frames = last - first + 1
    word = 4 if scale < 0 else 2
    frame = (4 * n_points + n_analog_words) * word
    blob = data[(data_block - 1) * 512 : (data_block - 1) * 512 + n_frames * frame]
    rows = (
        np.frombuffer(blob, dtype="u1").reshape(n_frames, frame)[:, 4 * n_points * word :].tobytes()
    )
    values = f32(rows) if word == 4 else np.frombuffer(rows, "<i2").astype(float)
    n_ch = n_analog_words // ratio
    return values.reshape(n_frames * ratio, n_ch).T.astype(float), processor


@pytest.mark.parametrize(
    "name",
    [
        "c3dorg_sample01_Eb015pi.c3d",
        "c3dorg_sample10_type-2a.c3d",
        "btk_others_FunctionalWalk.c3d",
        "btk_PiG_Motion-FlatFoot-Full.c3d",
        "c3dorg_sample15_FP1.C3D",
    ],
)
def test_analog_offset_and_gen_scale_follow_the_c3d_standard(name):
    """ezc3d's analog values (which the reader uses) = (stored - OFFSET) * SCALE * GEN_SCALE, with OFFSET
    read as unsigned for ANALOG:FORMAT UNSIGNED, as the C3D standard says."""
    path = real(name)
    raw, _ = _raw_analogs(path)
    c = ezc3d.c3d(str(path))
    an = c["parameters"]["ANALOG"]
    n = raw.shape[0]
    scale = np.asarray(an["SCALE"]["value"], dtype=float)[:n]
    offset = np.asarray(an["OFFSET"]["value"], dtype=float)[:n]
    if [str(s).strip().upper() for s in an.get("FORMAT", {}).get("value", [])] == ["UNSIGNED"]:
        offset = np.where(offset < 0, offset + 65536, offset)
    gen = float(an["GEN_SCALE"]["value"][0])
    standard = (raw - offset[:, None]) * scale[:, None] * gen
    ez = np.asarray(c["data"]["analogs"])[0]
    assert ez.shape == standard.shape
    np.testing.assert_allclose(ez, standard, rtol=1e-6, atol=1e-6 * np.abs(standard).max())
    if (
        name == "c3dorg_sample01_Eb015pi.c3d"
    ):  # the case that matters: integer data, OFFSET 2048, GEN_SCALE 0.5
        assert np.unique(offset).tolist() == [2048.0] and gen == 0.5
