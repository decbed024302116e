"""The figshare adapter: layout detection, its clear failure, and the drama2020 conversion.

C3D files are written in the test with ezc3d (a few frames, the 12 contract
markers, 12 analog channels, two plates), so the conversion can be checked
value by value against what the test wrote.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import ezc3d
import numpy as np
import pandas as pd
import pytest

from vprun.io.adapters import (
    ADAPTERS,
    AdapterError,
    LayoutNotRecognisedError,
    ZipLimits,
    adapt_download,
    get_adapter,
    layout_error,
)
from vprun.io.adapters.drama2020 import CONTRACT_MARKERS, parse_trial_name
from vprun.outputs import write_csv

SUBJECTS = "subject,mass_kg,height_m,leg_length_m\nS01,70.5,1.78,0.92\nS02,64.0,1.70,0.88\n"


def make_c3d(
    path: Path, *, seed: int, labels=CONTRACT_MARKERS, condition: str | None = None
) -> dict:
    """Write a small C3D; return the arrays written."""
    rng = np.random.default_rng(seed)
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [250]
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    c["parameters"]["POINT"]["LABELS"]["value"] = list(labels)
    points = np.ones((4, len(labels), 5))
    points[:3] = rng.uniform(-1000, 1000, (3, len(labels), 5))
    c["data"]["points"] = points
    channels = [f"{q}{k}" for k in (1, 2) for q in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")]
    c["parameters"]["ANALOG"]["RATE"]["value"] = [1000]
    c["parameters"]["ANALOG"]["LABELS"]["value"] = channels
    analogs = rng.normal(0, 100, (1, len(channels), 20))
    c["data"]["analogs"] = analogs
    c.add_parameter("FORCE_PLATFORM", "USED", [2])
    if condition is not None:
        c.add_parameter("TRIAL_INFO", "CONDITION", [condition])
    c.write(str(path))
    back = ezc3d.c3d(str(path))  # what the file holds after ezc3d's float32 storage
    return {"points": back["data"]["points"], "analogs": back["data"]["analogs"]}


def make_download(raw: Path, files: dict[str, bytes | Path]) -> Path:
    """A download folder (files/ + MANIFEST.csv) as download_figshare leaves it."""
    (raw / "files").mkdir(parents=True)
    rows = []
    for name, content in files.items():
        target = raw / "files" / name
        if isinstance(content, Path):
            target.write_bytes(content.read_bytes())
        else:
            target.write_bytes(content)
        rows.append(
            {"name": name, "size": target.stat().st_size, "md5": "0" * 32, "source_url": "x"}
        )
    write_csv(pd.DataFrame(rows), raw / "MANIFEST.csv")
    return raw


def test_registry_holds_drama2020_and_unknown_names_fail():
    assert "drama2020" in ADAPTERS
    assert get_adapter("drama2020").name == "drama2020"
    with pytest.raises(ValueError, match="unknown adapter 'other'; registered adapters: drama2020"):
        get_adapter("other")


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("S01_V0_01.c3d", ("S01", "V0", 1)),
        ("data/S10_C10_8.C3D", ("S10", "C10", 8)),
        ("S03_V10_015.c3d", ("S03", "V10", 15)),
        ("S01_V5_01.c3d", None),
        ("S1_V0_01.c3d", None),
        ("S01_V0_00.c3d", None),
        ("S01_static.c3d", None),
    ],
)
def test_trial_names(name, expected):
    assert parse_trial_name(name) == expected


def test_detect_accepts_the_expected_layout():
    adapter = get_adapter("drama2020")
    files = ["data.zip/S01_V0_01.c3d", "data.zip/S01_C10_02.c3d", "subjects.csv", "README.txt"]
    assert adapter.problems(files) == []
    assert adapter.detect(files) is True


@pytest.mark.parametrize(
    ("files", "problem"),
    [
        (["subjects.csv", "notes.pdf"], "no trial C3D file named S<nn>_<condition>_<trial>.c3d"),
        (["S01_V0_01.c3d"], "no subjects.csv"),
        (
            ["S01_V0_01.c3d", "subjects.csv", "S01_static.c3d"],
            "C3D files not named S<nn>_<condition>_<trial>.c3d: S01_static.c3d",
        ),
        (["S01_V0_01.c3d", "subjects.csv", "forces.mat"], "files of no expected kind: forces.mat"),
        (
            ["a/S01_V0_01.c3d", "b/S01_V0_01.c3d", "subjects.csv"],
            "trials present more than once: S01_V0_1",
        ),
        (
            ["S01_V0_01.c3d", "a/subjects.csv", "b/subjects.csv"],
            "several subjects.csv: a/subjects.csv, b/subjects.csv",
        ),
    ],
)
def test_detect_rejects_other_layouts_with_the_reason(files, problem):
    adapter = get_adapter("drama2020")
    assert adapter.detect(files) is False
    assert problem in adapter.problems(files)


def test_unrecognised_layout_message_lists_found_and_expected(tmp_path):
    raw = make_download(tmp_path / "raw", {"Data_S1.mat": b"MATLAB", "Readme.pdf": b"%PDF"})
    out = tmp_path / "results" / "dataset"
    with pytest.raises(LayoutNotRecognisedError) as err:
        adapt_download(raw, out)
    msg = str(err.value)
    assert msg.startswith(
        "figshare layout not recognised: found 2 files (1 .mat, 1 .pdf): Data_S1.mat, Readme.pdf; "
    )
    assert (
        "adapter 'drama2020' expected one C3D file per trial named S<nn>_<condition>_<trial>.c3d"
        in msg
    )
    assert (
        "not matching: no trial C3D file named S<nn>_<condition>_<trial>.c3d; no subjects.csv; files of no expected kind: Data_S1.mat"
        in msg
    )
    assert not out.exists()
    assert list((tmp_path / "results").iterdir()) == []  # no scratch folder left


def test_layout_error_shortens_long_listings():
    files = [f"f{i:03d}.mat" for i in range(30)]
    msg = str(layout_error(get_adapter("drama2020"), files))
    assert "found 30 files (30 .mat): f000.mat, f001.mat" in msg
    assert "… (18 more)" in msg


def test_conversion_of_plain_and_zipped_trials(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    written = {
        "S01_V0_01.c3d": make_c3d(src / "S01_V0_01.c3d", seed=1),
        "S01_C10_2.c3d": make_c3d(src / "S01_C10_2.c3d", seed=2, condition="C10"),
        "S02_V10_01.c3d": make_c3d(src / "S02_V10_01.c3d", seed=3),
    }
    archive = tmp_path / "trials.zip"
    with zipfile.ZipFile(archive, "w") as zf:
        zf.write(src / "S01_C10_2.c3d", "S01/S01_C10_2.c3d")
        zf.write(src / "S02_V10_01.c3d", "S02/S02_V10_01.c3d")
        zf.writestr("__MACOSX/._S02_V10_01.c3d", b"resource fork")
    raw = make_download(
        tmp_path / "raw",
        {
            "S01_V0_01.c3d": src / "S01_V0_01.c3d",
            "trials.zip": archive,
            "subjects.csv": SUBJECTS.encode(),
            "README.txt": b"about the data",
        },
    )
    out = tmp_path / "results" / "dataset"
    out.mkdir(parents=True)
    (out / "ground_truth.csv").write_text("stale synthetic truth\n")
    (tmp_path / "results" / ".dataset.killed123" / "build").mkdir(
        parents=True
    )  # debris of a killed run
    seen = adapt_download(raw, out)
    assert seen == [
        "README.txt",
        "S01_V0_01.c3d",
        "subjects.csv",
        "trials.zip/S01/S01_C10_2.c3d",
        "trials.zip/S02/S02_V10_01.c3d",
    ]
    assert (out / "trials.csv").read_text() == (
        "subject,condition,trial,file\n"
        "S01,V0,1,c3d/S01_V0_01.c3d\n"
        "S01,C10,2,c3d/S01_C10_02.c3d\n"
        "S02,V10,1,c3d/S02_V10_01.c3d\n"
    )
    assert (out / "subjects.csv").read_text() == (
        "subject,mass_kg,height_m,leg_length_m\nS01,70.5,1.78,0.92\nS02,64,1.7,0.88\n"
    )
    assert sorted(p.name for p in out.iterdir()) == [
        "c3d",
        "subjects.csv",
        "trials.csv",
    ]  # stale file gone
    for original, converted, condition in [
        ("S01_V0_01.c3d", "S01_V0_01.c3d", "V0"),
        ("S01_C10_2.c3d", "S01_C10_02.c3d", "C10"),
        ("S02_V10_01.c3d", "S02_V10_01.c3d", "V10"),
    ]:
        c = ezc3d.c3d(str(out / "c3d" / converted))
        assert list(c["parameters"]["TRIAL_INFO"]["CONDITION"]["value"]) == [condition]
        assert list(c["parameters"]["POINT"]["LABELS"]["value"]) == list(CONTRACT_MARKERS)
        np.testing.assert_array_equal(c["data"]["points"], written[original]["points"])
        np.testing.assert_array_equal(c["data"]["analogs"], written[original]["analogs"])
    # nothing outside the dataset folder: no debris, and no production records of the temporary
    # build folder (the workflow's adapt_figshare job records the files once they are in place)
    assert sorted(p.name for p in (tmp_path / "results").iterdir()) == ["dataset"]


@pytest.fixture()
def previous_dataset(tmp_path):
    out = tmp_path / "results" / "dataset"
    out.mkdir(parents=True)
    (out / "trials.csv").write_text("previous\n")
    return out


def _assert_untouched(out: Path):
    assert (out / "trials.csv").read_text() == "previous\n"
    assert sorted(p.name for p in out.parent.iterdir()) == ["dataset"]


def test_missing_marker_labels_name_the_file_and_keep_the_old_dataset(tmp_path, previous_dataset):
    labels = [m for m in CONTRACT_MARKERS if m not in ("L5", "C7")] + ["T10", "STRN"]
    make_c3d(tmp_path / "t.c3d", seed=4, labels=labels)
    raw = make_download(
        tmp_path / "raw", {"S01_V0_01.c3d": tmp_path / "t.c3d", "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(
        AdapterError,
        match=r"^S01_V0_01\.c3d: marker labels L5, C7 are missing \(the file has R_TOE5, ",
    ):
        adapt_download(raw, previous_dataset)
    _assert_untouched(previous_dataset)


def test_contradicting_condition_is_an_error(tmp_path, previous_dataset):
    make_c3d(tmp_path / "t.c3d", seed=5, condition="C0")
    raw = make_download(
        tmp_path / "raw", {"S01_V0_01.c3d": tmp_path / "t.c3d", "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(
        AdapterError,
        match="S01_V0_01.c3d: TRIAL_INFO:CONDITION is 'C0' but the file name says 'V0'",
    ):
        adapt_download(raw, previous_dataset)
    _assert_untouched(previous_dataset)


def test_trial_of_an_unknown_subject_is_an_error(tmp_path, previous_dataset):
    make_c3d(tmp_path / "t.c3d", seed=6)
    raw = make_download(
        tmp_path / "raw", {"S07_V0_01.c3d": tmp_path / "t.c3d", "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(AdapterError, match="S07_V0_01.c3d: subject S07 is not in subjects.csv"):
        adapt_download(raw, previous_dataset)
    _assert_untouched(previous_dataset)


def test_unreadable_c3d_is_an_error(tmp_path, previous_dataset):
    raw = make_download(
        tmp_path / "raw",
        {"S01_V0_01.c3d": b"not a c3d file" * 20, "subjects.csv": SUBJECTS.encode()},
    )
    with pytest.raises(AdapterError, match=r"S01_V0_01.c3d: not a readable C3D file"):
        adapt_download(raw, previous_dataset)
    _assert_untouched(previous_dataset)


@pytest.mark.parametrize(
    ("table", "message"),
    [
        (
            "subject,mass_kg,height_m\nS01,70,1.8\n",
            "subjects.csv: columns leg_length_m are missing",
        ),
        (
            "subject,mass_kg,height_m,leg_length_m\nS01,-70,1.8,0.9\n",
            "column mass_kg must hold positive numbers",
        ),
        (
            "subject,mass_kg,height_m,leg_length_m\nS01,70,1.8,0.9\nS01,71,1.8,0.9\n",
            "subject ids must be present and unique",
        ),
    ],
)
def test_bad_subject_table_is_an_error(tmp_path, previous_dataset, table, message):
    make_c3d(tmp_path / "t.c3d", seed=7)
    raw = make_download(
        tmp_path / "raw", {"S01_V0_01.c3d": tmp_path / "t.c3d", "subjects.csv": table.encode()}
    )
    with pytest.raises(AdapterError, match=message):
        adapt_download(raw, previous_dataset)
    _assert_untouched(previous_dataset)


def test_corrupt_zip_is_an_error(tmp_path):
    raw = make_download(tmp_path / "raw", {"data.zip": b"PK\x03\x04 broken"})
    with pytest.raises(
        AdapterError, match=r"downloaded archive .*data\.zip is not a valid zip file"
    ):
        adapt_download(raw, tmp_path / "results" / "dataset")


# --- archives and names, downloaded from a fake figshare on 127.0.0.1 (issue 13, item 4) ---


def served_download(fake, raw: Path, files: dict[str, bytes]) -> Path:
    """Serve ``files`` from the fake figshare and download them as the workflow does."""
    from vprun.io.figshare import download_figshare

    for i, (name, data) in enumerate(files.items(), start=1):
        fake.add(900 + i, name, data)
    download_figshare(fake.settings(backoff_s=0), raw)
    return raw


def patch_zip(data: bytes, *, flag_bits: int | None = None, method: int | None = None) -> bytes:
    """Set the general-purpose flags and/or the compression method of every member.

    Both the local headers (``PK\\x03\\x04``: flags at +6, method at +8) and the central
    directory (``PK\\x01\\x02``: flags at +8, method at +10) are changed, as another
    zip tool would have written them.
    """
    out = bytearray(data)
    for signature, flag_at, method_at in ((b"PK\x03\x04", 6, 8), (b"PK\x01\x02", 8, 10)):
        start = 0
        while (pos := out.find(signature, start)) >= 0:
            if flag_bits is not None:
                flags = int.from_bytes(out[pos + flag_at : pos + flag_at + 2], "little") | flag_bits
                out[pos + flag_at : pos + flag_at + 2] = flags.to_bytes(2, "little")
            if method is not None:
                out[pos + method_at : pos + method_at + 2] = method.to_bytes(2, "little")
            start = pos + 4
    return bytes(out)


def zip_bytes(members: dict[str, bytes], *, method=zipfile.ZIP_DEFLATED) -> bytes:
    import io

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=method) as zf:
        for name, data in members.items():
            zf.writestr(name, data)
    return buffer.getvalue()


def test_a_305_KB_zip_that_unpacks_to_300_MB_is_refused_before_extraction(fake, tmp_path):
    import io

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=9) as zf:
        with zf.open("S01_V0_01.c3d", "w", force_zip64=True) as member:
            block = bytes(1 << 20)
            for _ in range(300):
                member.write(block)
    bomb = buffer.getvalue()
    assert len(bomb) < 400_000  # about 305 KB on the wire
    raw = served_download(
        fake, tmp_path / "raw", {"trials.zip": bomb, "subjects.csv": SUBJECTS.encode()}
    )
    out = tmp_path / "results" / "dataset"
    with pytest.raises(AdapterError) as err:
        adapt_download(raw, out)
    msg = str(err.value)
    assert msg.startswith("downloaded archive 'trials.zip', member 'S01_V0_01.c3d' unpacks ")
    assert "into 314572800 (ratio" in msg
    assert "more than data.figshare.max_compression_ratio = 200" in msg
    assert "nothing was extracted" in msg
    assert not out.exists()
    assert [p.name for p in (tmp_path / "results").iterdir()] == []  # scratch folder gone


def test_a_member_above_max_member_bytes_is_refused(fake, tmp_path):
    rng = np.random.default_rng(0)
    archive = zip_bytes({"S01_V0_01.c3d": rng.bytes(5000)}, method=zipfile.ZIP_STORED)
    raw = served_download(
        fake, tmp_path / "raw", {"trials.zip": archive, "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(AdapterError) as err:
        adapt_download(raw, tmp_path / "dataset", limits=ZipLimits(max_member_bytes=4096))
    assert str(err.value) == (
        "downloaded archive 'trials.zip', member 'S01_V0_01.c3d' unpacks to 5000 bytes, more than "
        "data.figshare.max_member_bytes = 4096; nothing was extracted"
    )


def test_small_well_compressed_members_are_not_refused_by_the_ratio(fake, tmp_path):
    make_c3d(tmp_path / "t.c3d", seed=11)
    archive = zip_bytes(
        {"S01_V0_01.c3d": (tmp_path / "t.c3d").read_bytes(), "README.txt": b"a" * 500_000}
    )  # README: ratio about 1000, but only 0.5 MB
    raw = served_download(
        fake, tmp_path / "raw", {"trials.zip": archive, "subjects.csv": SUBJECTS.encode()}
    )
    seen = adapt_download(raw, tmp_path / "dataset")
    assert "trials.zip/README.txt" in seen
    assert (tmp_path / "dataset" / "trials.csv").read_text().splitlines()[
        1
    ] == "S01,V0,1,c3d/S01_V0_01.c3d"


@pytest.mark.parametrize(
    ("patch", "expected"),
    [
        ({"flag_bits": 0x1}, "is encrypted (password-protected); vprun cannot read it"),
        (
            {"method": 9},
            "uses compression method 9 (Deflate64), which Python's zipfile cannot read",
        ),
        ({"method": 99}, "is encrypted (password-protected)"),
        ({"method": 93}, "uses compression method 93 (Zstandard)"),
    ],
    ids=["zipcrypto", "deflate64", "aes", "zstd"],
)
def test_encrypted_and_unsupported_members_name_the_archive_and_the_member(
    fake, tmp_path, patch, expected
):
    archive = patch_zip(zip_bytes({"S01/S01_V0_01.c3d": b"c3d bytes" * 100}), **patch)
    raw = served_download(
        fake, tmp_path / "raw", {"trials.zip": archive, "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(AdapterError) as err:
        adapt_download(raw, tmp_path / "dataset")
    assert type(err.value) is AdapterError  # not a bare RuntimeError / NotImplementedError
    assert str(err.value).startswith("downloaded archive 'trials.zip', member 'S01/S01_V0_01.c3d' ")
    assert expected in str(err.value)
    assert not (tmp_path / "dataset").exists()


@pytest.mark.parametrize(
    ("member", "reason"),
    [
        ("S01_V0_01.c3d\n", "U+000A"),
        ("S01/S01_V0_01\r.c3d", "U+000D"),
        ("S01\t/S01_V0_01.c3d", "U+0009"),
        ("S01/S01_V0_\u202e10.c3d", "U+202E RIGHT-TO-LEFT OVERRIDE"),
        (
            "S01/" + "x" * 300 + ".c3d",
            "is 304 bytes long (UTF-8); the file system allows at most 255",
        ),
    ],
    ids=["LF", "CR", "TAB", "RLO", "304-chars"],
)
def test_member_names_with_control_characters_or_too_long_are_refused(
    fake, tmp_path, member, reason
):
    make_c3d(tmp_path / "t.c3d", seed=12)
    archive = zip_bytes({member: (tmp_path / "t.c3d").read_bytes()})
    raw = served_download(
        fake, tmp_path / "raw", {"trials.zip": archive, "subjects.csv": SUBJECTS.encode()}
    )
    with pytest.raises(AdapterError) as err:
        adapt_download(raw, tmp_path / "dataset")
    msg = str(err.value)
    assert msg.startswith(f"downloaded archive 'trials.zip', member {member!r}: file name ")
    assert reason in msg
    assert not (tmp_path / "dataset").exists()  # "S01_V0_01.c3d\n" never became a trial


def test_a_trailing_newline_is_not_a_trial_name():
    assert parse_trial_name("S01_V0_01.c3d\n") is None
    assert parse_trial_name("S01_V0_01.c3d") == ("S01", "V0", 1)
