"""Lab profiles (issue 10, item 5): marker mapping, lab axes, condition names, file-name pattern.

See docs/data-contract.md ("Landmarks and lab profiles").
"""

from __future__ import annotations

from pathlib import Path

import ezc3d
import numpy as np
import pytest

from vprun.constants import CONDITIONS, LANDMARK_LABELS
from vprun.io.c3d import TrialFileError, read_trial, write_trial
from vprun.io.lab import (
    CONTRACT_PROFILE,
    LabProfile,
    LabProfileError,
    available_profiles,
    lab_profile_for,
    lab_profiles_dir,
    load_lab_profile,
)
from vprun.settings import LabSettings
from vprun.synthetic import SyntheticSettings, draw_subjects, generate_trial

REAL = Path(__file__).parent / "data" / "real"


@pytest.fixture(scope="module")
def contract_file(tmp_path_factory):
    cfg = SyntheticSettings(
        scale="small", plate_noise_n=0.0, plate_moment_noise_nm=0.0, marker_noise_m=0.0
    )
    tr = generate_trial(draw_subjects(cfg)[0], "V10", 1, settings=cfg, subject_index=0)
    path = tmp_path_factory.mktemp("lab") / "S01_V10_1.c3d"
    write_trial(
        path,
        markers_m=tr.markers,
        plate_signals=tr.plate_signals,
        plates=tr.plates,
        condition="V10",
    )
    return path


def test_shipped_profiles_load_and_the_contract_file_equals_the_builtin_profile():
    assert {"contract", "plug-in-gait"} <= set(available_profiles())
    contract = load_lab_profile("contract")
    assert dict(contract.landmarks) == dict(CONTRACT_PROFILE.landmarks)
    assert (contract.forward_axis, contract.up_axis) == ("+x", "+z")
    assert dict(contract.conditions) == {c: c for c in CONDITIONS}
    np.testing.assert_array_equal(contract.rotation(), np.eye(3))
    pig = load_lab_profile("plug-in-gait")
    assert set(pig.landmarks) == set(LANDMARK_LABELS)
    assert pig.landmarks["L5"] == (("LPSI", "RPSI"), ("SACR",))
    assert pig.landmarks["R_LMAL"] == (("RANK",),)


def test_unknown_and_malformed_profiles_are_clear_errors(tmp_path):
    with pytest.raises(
        LabProfileError, match=r"unknown lab profile 'vicon'; available: .*contract.*plug-in-gait"
    ):
        load_lab_profile("vicon")
    bad = tmp_path / "bad.yaml"
    text = (lab_profiles_dir() / "contract.yaml").read_text()
    cases = {
        "axes:\n  forward: +x\n  up: +x\n": r"must be different axes",
        "axes:\n  forward: +w\n  up: +z\n": r"axes.forward must be one of",
        "conditions:\n  level: V5\n": r"unknown contract conditions \{'level': 'V5'\}",
        "file_pattern: '(?P<subject>S\\d+).c3d'\n": r"named groups subject, condition and trial",
        "colour: red\n": r"unknown key\(s\) \['colour'\]",
    }
    for patch, match in cases.items():
        key = patch.split(":")[0]
        lines = [ln for ln in text.splitlines(keepends=True)]
        # drop the file's own block for that key, then append the patch
        out, skip = [], False
        for ln in lines:
            if ln.startswith(f"{key}:"):
                skip = True
                continue
            if skip and (ln.startswith(" ") or not ln.strip()):
                continue
            skip = False
            out.append(ln)
        bad.write_text("".join(out) + patch)
        with pytest.raises(LabProfileError, match=match):
            load_lab_profile(bad)
    with pytest.raises(
        LabProfileError,
        match=r"landmarks must be exactly the twelve contract landmarks; missing "
        r"\['C7'\]",
    ):
        LabProfile(name="x", landmarks={m: ((m,),) for m in LANDMARK_LABELS if m != "C7"})
    with pytest.raises(LabProfileError, match=r"lab.plates must be 'auto' or two different"):
        CONTRACT_PROFILE.with_plates([1, 1])


def test_profile_from_config_takes_plates_and_tolerance():
    lab = lab_profile_for(
        LabSettings.from_config(
            {"profile": "plug-in-gait", "plates": [2, 1], "plate_level_tolerance_m": 0.002}
        )
    )
    assert (
        lab.name == "plug-in-gait" and lab.plates == (2, 1) and lab.plate_level_tolerance_m == 0.002
    )
    default = lab_profile_for(LabSettings.from_config(None))
    assert (
        default.name == "contract"
        and default.plates == "auto"
        and default.plate_level_tolerance_m == 0.005
    )


@pytest.mark.parametrize(
    ("forward", "up"), [("+y", "+z"), ("-x", "+z"), ("+x", "+y"), ("+z", "+y")]
)
def test_lab_axes_are_rotated_into_the_contract_frame(contract_file, tmp_path, forward, up):
    """A copy of a contract file with the lab's axes (e.g. BTS: Y up) reads back as the original."""
    lab = LabProfile(
        name="rotated", landmarks=CONTRACT_PROFILE.landmarks, forward_axis=forward, up_axis=up
    )
    rot = lab.rotation()  # contract = rot @ file
    assert np.isclose(np.linalg.det(rot), 1.0)
    to_file = rot.T
    c = ezc3d.c3d(str(contract_file))
    pts = c["data"]["points"]
    pts[:3] = np.einsum("ij,jmt->imt", to_file, pts[:3])
    c["data"]["points"] = pts
    corners = np.asarray(c["parameters"]["FORCE_PLATFORM"]["CORNERS"]["value"], dtype=float)
    c.add_parameter("FORCE_PLATFORM", "CORNERS", np.einsum("ij,jcp->icp", to_file, corners))
    out = tmp_path / "rotated.c3d"
    c.write(str(out))  # the plate channels are in plate coordinates: unchanged
    ref = read_trial(contract_file)
    ds = read_trial(out, lab=lab)
    np.testing.assert_allclose(ds["markers"].values, ref["markers"].values, atol=1e-6)
    np.testing.assert_allclose(
        ds["plate_surface_z"].values, ref["plate_surface_z"].values, atol=1e-9
    )
    np.testing.assert_allclose(ds["grf"].values, ref["grf"].values, atol=1e-3)
    ok = np.isfinite(ref["cop"].values)
    np.testing.assert_allclose(ds["cop"].values[ok], ref["cop"].values[ok], atol=1e-6)
    if (
        up != "+z"
    ):  # read as if Z were up, the plates stand on edge: a clear error, not a wrong number
        with pytest.raises(
            TrialFileError,
            match=r"rotated\.c3d: plate 1 CORNERS are not level: heights differ by "
            r"(600|900)\.00 mm",
        ):
            read_trial(out)


def test_condition_names_and_file_pattern_of_a_profile(contract_file, tmp_path):
    yaml_text = (lab_profiles_dir() / "contract.yaml").read_text()
    yaml_text = yaml_text.replace(
        "conditions:\n  V0: V0\n  V10: V10\n  C0: C0\n  C10: C10\n",
        "conditions:\n  level: V0\n  drop: V10\n  camo-level: C0\n  camo-drop: C10\n",
    )
    yaml_text = yaml_text.replace(
        "file_pattern: '(?P<subject>S\\d+)_(?P<condition>V0|V10|C0|C10)_(?P<trial>\\d+)\\.c3d'",
        "file_pattern: '(?P<subject>P\\d+)-(?P<condition>[a-z-]+)-(?P<trial>\\d+)\\.c3d'",
    )
    assert "level: V0" in yaml_text and "P\\d+" in yaml_text
    prof_path = tmp_path / "mylab.yaml"
    prof_path.write_text(yaml_text.replace("name: contract", "name: mylab"))
    lab = load_lab_profile(prof_path)
    assert lab.name == "mylab"
    assert lab.parse_file_name("data/P07-camo-drop-3.c3d") == {
        "subject": "P07",
        "condition": "C10",
        "trial": "3",
    }
    assert lab.parse_file_name("S01_V0_1.c3d") is None
    assert CONTRACT_PROFILE.parse_file_name("S01_V0_1.c3d") is None  # the builtin has no pattern
    assert load_lab_profile("contract").parse_file_name("S01_V10_2.c3d") == {
        "subject": "S01",
        "condition": "V10",
        "trial": "2",
    }
    c = ezc3d.c3d(str(contract_file))
    c.add_parameter("TRIAL_INFO", "CONDITION", ["drop"])
    renamed = tmp_path / "P07-drop-1.c3d"
    c.write(str(renamed))
    ds = read_trial(renamed, lab=lab)
    assert (ds.attrs["condition"], ds.attrs["condition_in_file"], ds.attrs["lab_profile"]) == (
        "V10",
        "drop",
        "mylab",
    )
    assert (
        read_trial(renamed).attrs["condition"] == "drop"
    )  # the contract profile does not know the lab name


def _points(path: Path) -> tuple[list[str], np.ndarray]:
    c = ezc3d.c3d(str(path))
    return [str(s).strip() for s in c["parameters"]["POINT"]["LABELS"]["value"]], np.asarray(
        c["data"]["points"]
    )


def test_plug_in_gait_profile_on_the_original_and_the_relabelled_file():
    original, relabelled = (
        REAL / "btk_PiG_Motion-FlatFoot-Full.c3d",
        REAL / "relabelled" / "btk_PiG_Motion-FlatFoot-Full.c3d",
    )
    pig = read_trial(original, lab=load_lab_profile("plug-in-gait"))
    rel = read_trial(relabelled)
    labels, pts = _points(original)
    mm = 1e-3
    # one-to-one landmarks are the same markers in both files
    for mark in ("R_TOE5", "L_TOE5", "R_LMAL", "L_LMAL", "R_LFE", "L_LFE", "R_ACR", "L_ACR", "C7"):
        np.testing.assert_allclose(
            pig["markers"].sel(marker=mark).values,
            rel["markers"].sel(marker=mark).values,
            rtol=0,
            atol=1e-12,
        )
    # the PiG proxies, recomputed here from the file's own markers
    np.testing.assert_allclose(
        pig["markers"].sel(marker="L5").values,
        (pts[:3, labels.index("LPSI")] + pts[:3, labels.index("RPSI")]) / 2 * mm,
        atol=1e-12,
    )
    for side in ("R", "L"):
        np.testing.assert_allclose(
            pig["markers"].sel(marker=f"{side}_GTR").values,
            pts[:3, labels.index("PELO")] * mm,
            atol=1e-12,
        )
    # the relabelled copy used RASI for R_GTR and T10 for L5: other points
    np.testing.assert_allclose(
        rel["markers"].sel(marker="R_GTR").values, pts[:3, labels.index("RASI")] * mm, atol=1e-12
    )
    assert (
        np.nanmean(
            np.abs(
                pig["markers"].sel(marker="R_GTR").values[2]
                - rel["markers"].sel(marker="R_GTR").values[2]
            )
        )
        > 0.05
    )
    # plates are the same
    np.testing.assert_array_equal(pig["grf"].values, rel["grf"].values)
    assert pig.attrs["software"].startswith("Vicon Nexus")
    # without PELO (a file with markers only), the ASIS/PSIS midpoint is used
    prof = load_lab_profile("plug-in-gait")
    labels_no_pelo = [s if s != "PELO" else "XXXX" for s in labels]
    found, missing = prof.resolve_landmarks(labels_no_pelo)
    assert not missing and found["R_GTR"] == (labels.index("RASI"), labels.index("RPSI"))
    with pytest.raises(
        TrialFileError,
        match=r"missing or misspelt: R_TOE5, L_TOE5, R_LMAL, L_LMAL, R_LFE, L_LFE, "
        r"R_ACR, L_ACR; lab profile 'plug-in-gait' looks for R_TOE5 \(needs RTOE\)",
    ):
        read_trial(relabelled, lab=prof)


def test_a_gap_in_any_marker_of_a_mean_landmark_is_a_gap(tmp_path):
    src = REAL / "btk_PiG_Motion-FlatFoot-Full.c3d"
    c = ezc3d.c3d(str(src))
    labels = [str(s).strip() for s in c["parameters"]["POINT"]["LABELS"]["value"]]
    pts = c["data"]["points"]
    pts[:3, labels.index("LPSI"), 100:104] = np.nan
    c["data"]["points"] = pts
    del c["data"]["meta_points"]
    out = tmp_path / "gap.c3d"
    c.write(str(out))
    ds = read_trial(out, lab=load_lab_profile("plug-in-gait"))
    l5 = ds["markers"].sel(marker="L5").values
    assert np.isnan(l5[:, 100:104]).all() and np.isfinite(l5[:, 104]).all()
    assert (ds["marker_residual"].sel(marker="L5").values[100:104] < 0).all()
    with pytest.raises(TrialFileError, match=r"gap\.c3d: marker L5 has a gap of 4 frames"):
        read_trial(out, lab=load_lab_profile("plug-in-gait"), max_gap_frames=3)


def test_reader_takes_a_profile_name_or_path():
    pig = REAL / "btk_PiG_Motion-FlatFoot-Full.c3d"
    by_name = read_trial(pig, lab="plug-in-gait")
    by_path = read_trial(pig, lab=lab_profiles_dir() / "plug-in-gait.yaml")
    np.testing.assert_array_equal(by_name["markers"].values, by_path["markers"].values)
    with pytest.raises(LabProfileError, match="unknown lab profile 'nope'"):
        read_trial(pig, lab="nope")
