"""Downloader tests against a local server on 127.0.0.1 that mimics figshare.

The server (:class:`FakeFigshare`) answers the API v2 file listing
(``/v2/articles/{id}/files?page=N&page_size=M``) and the download service
(``/ndownloader/files/{id}``) and can be told, per path, to fail in a given way
a given number of times: HTTP errors, truncated bodies, wrong bytes, wrong JSON.
Waiting between attempts is patched to record the delays instead of sleeping.
"""

from __future__ import annotations

import errno
import json
import logging
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from helpers.fake_figshare import ARTICLE, TOKEN, FakeFigshare, md5, payload  # noqa: F401

from vprun.io import figshare
from vprun.io.figshare import (
    FigshareAPIError,
    FigshareDownloadError,
    FigshareHTTPError,
    FigshareRegistryError,
    FigshareSettings,
    download_figshare,
    list_article_files,
    read_registry,
)


@pytest.fixture()
def sleeps(monkeypatch):
    """Record the backoff delays instead of waiting."""
    delays: list[float] = []
    monkeypatch.setattr(figshare.common, "_sleep", delays.append)
    return delays


def files_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


# ---------------------------------------------------------------------------


def test_success_downloads_verifies_and_writes_manifest(fake, sleeps, tmp_path):
    table_text = b"subject,mass_kg\nS01,70\n"
    fake.add(101, "S01_V0_01.c3d", payload(1))
    fake.add(102, "subjects.csv", table_text)
    table = download_figshare(fake.settings(), tmp_path)
    files = tmp_path / "files"
    assert files_in(files) == ["S01_V0_01.c3d", "subjects.csv"]
    assert (files / "S01_V0_01.c3d").read_bytes() == payload(1)
    assert (files / "subjects.csv").read_bytes() == table_text
    assert not (tmp_path / ".partial").exists()
    text = (tmp_path / "MANIFEST.csv").read_text()
    assert text == (
        "name,size,md5,source_url\n"
        f"S01_V0_01.c3d,200000,{md5(payload(1))},{fake.base}/ndownloader/files/101\n"
        f"subjects.csv,23,{md5(table_text)},"
        f"{fake.base}/ndownloader/files/102\n"
    )
    assert list(table.columns) == ["name", "size", "md5", "source_url"]
    assert sleeps == []


def test_listing_follows_pagination_over_two_pages(fake, sleeps):
    for i in range(1, 6):
        fake.add(200 + i, f"file{i}.bin", payload(i, 10))
    files = list_article_files(
        ARTICLE,
        api_url=f"{fake.base}/v2",
        download_url=f"{fake.base}/ndownloader/files",
        page_size=3,
        retries=1,
        backoff_s=0,
        timeout_s=5,
    )
    assert [f.name for f in files] == [f"file{i}.bin" for i in range(1, 6)]
    assert [f.file_id for f in files] == [201, 202, 203, 204, 205]
    assert [f.md5 for f in files] == [md5(payload(i, 10)) for i in range(1, 6)]
    assert [f.size for f in files] == [10] * 5
    pages = [r for r in fake.requests if r.startswith("/v2/")]
    assert pages == [
        f"/v2/articles/{ARTICLE}/files?page=1&page_size=3",
        f"/v2/articles/{ARTICLE}/files?page=2&page_size=3",
    ]


def test_listing_stops_after_an_empty_page_when_the_last_page_is_full(fake, sleeps):
    for i in range(1, 5):
        fake.add(300 + i, f"f{i}.bin", b"x")
    files = list_article_files(
        ARTICLE,
        api_url=f"{fake.base}/v2",
        download_url=f"{fake.base}/ndownloader/files",
        page_size=2,
        retries=1,
        backoff_s=0,
        timeout_s=5,
    )
    assert [f.name for f in files] == ["f1.bin", "f2.bin", "f3.bin", "f4.bin"]
    assert fake.count(f"/v2/articles/{ARTICLE}/files") == 3  # pages 1, 2 full; page 3 empty


def test_md5_mismatch_leaves_no_file_under_its_final_name(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", {"corrupt": True})
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(), tmp_path)
    msg = str(err.value)
    assert "md5 mismatch for figshare file 'a.bin' (id 101)" in msg
    assert f"{fake.base}/ndownloader/files/101" in msg
    assert f"expected {md5(payload(1))}" in msg
    corrupted = bytes([payload(1)[0] ^ 0xFF]) + payload(1)[1:]
    assert f"got {md5(corrupted)}" in msg
    assert files_in(tmp_path / "files") == []
    assert not (tmp_path / ".partial").exists()
    assert not (tmp_path / "MANIFEST.csv").exists()
    assert fake.count("/ndownloader/files/101") == 1  # not retried
    assert sleeps == []


def test_truncated_transfer_is_retried_then_succeeds(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", {"truncate": 70_000}, {"short": 1000})
    download_figshare(fake.settings(retries=3, backoff_s=0.5), tmp_path)
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1)
    assert fake.count("/ndownloader/files/101") == 3
    assert sleeps == [0.5, 1.0]  # exponential backoff


def test_permanent_truncation_gives_a_clear_error_and_no_file(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", *[{"short": 5000}] * 4)
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(retries=4, backoff_s=0.25), tmp_path)
    msg = str(err.value)
    assert msg.startswith("downloading figshare file 'a.bin' (id 101): giving up after 4 attempts")
    assert f"{fake.base}/ndownloader/files/101" in msg
    assert "transfer ended after 5000 of 200000 bytes" in msg
    assert sleeps == [0.25, 0.5, 1.0]
    assert files_in(tmp_path / "files") == []
    assert not (tmp_path / ".partial").exists()
    assert not (tmp_path / "MANIFEST.csv").exists()


def test_content_length_longer_than_body_counts_as_truncated(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", *[{"truncate": 100_000}] * 2)
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(retries=2, backoff_s=0), tmp_path)
    assert "giving up after 2 attempts" in str(err.value)
    assert "ChunkedEncodingError" in str(err.value)
    assert files_in(tmp_path / "files") == []


@pytest.mark.parametrize("status", [404, 403])
def test_client_error_is_not_retried_and_names_file_and_url(fake, sleeps, tmp_path, status):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", {"status": status})
    with pytest.raises(FigshareHTTPError) as err:
        download_figshare(fake.settings(), tmp_path)
    msg = str(err.value)
    assert (
        f"cannot download figshare file 'a.bin' (id 101) from {fake.base}/ndownloader/files/101"
        in msg
    )
    assert f"HTTP {status}" in msg and "not retried" in msg
    assert fake.count("/ndownloader/files/101") == 1
    assert sleeps == []
    assert files_in(tmp_path / "files") == []


def test_server_error_then_success_retries(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", {"status": 500}, {"status": 503})
    fake.fail(f"/v2/articles/{ARTICLE}/files", {"status": 502})
    download_figshare(fake.settings(retries=3, backoff_s=0.5), tmp_path)
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1)
    assert fake.count("/ndownloader/files/101") == 3
    assert fake.count(f"/v2/articles/{ARTICLE}/files") == 2
    assert sleeps == [0.5, 0.5, 1.0]  # listing: one retry; file: two retries


def test_server_error_every_time_gives_up_with_a_clear_error(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", *[{"status": 500}] * 3)
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(retries=3, backoff_s=0), tmp_path)
    assert str(err.value).startswith(
        "downloading figshare file 'a.bin' (id 101): giving up after 3 attempts from "
        f"{fake.base}/ndownloader/files/101; last error: HTTP 500"
    )


def test_timeout_is_retried_then_succeeds(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", {"delay": 1.5})
    fake.fail(f"/v2/articles/{ARTICLE}/files", {"delay": 1.5})
    download_figshare(fake.settings(timeout_s=0.5, backoff_s=0.5), tmp_path)
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1)
    assert fake.count("/ndownloader/files/101") == 2
    assert fake.count(f"/v2/articles/{ARTICLE}/files") == 2
    assert sleeps == [0.5, 0.5]


def test_unreachable_server_is_retried_then_a_clear_error(sleeps):
    import socket

    with socket.socket() as probe:  # a port on which nobody listens
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(FigshareDownloadError) as err:
        list_article_files(
            ARTICLE,
            api_url=f"http://127.0.0.1:{port}/v2",
            download_url="http://127.0.0.1/x",
            retries=3,
            backoff_s=0.1,
            timeout_s=2,
        )
    assert str(err.value).startswith(
        f"listing figshare article {ARTICLE} (page 1): giving up after 3 attempts from "
        f"http://127.0.0.1:{port}/v2/articles/{ARTICLE}/files?page=1&page_size=100; last error: URLError"
    )
    assert "Connection refused" in str(err.value)
    assert sleeps == [0.1, 0.2]


def test_non_json_api_answer_is_a_clear_error(fake, sleeps, tmp_path):
    fake.fail(f"/v2/articles/{ARTICLE}/files", {"raw": b"<html>maintenance</html>"})
    with pytest.raises(FigshareAPIError) as err:
        download_figshare(fake.settings(), tmp_path)
    assert str(err.value) == (
        f"figshare API answer for {fake.base}/v2/articles/{ARTICLE}/files?page=1&page_size=100 "
        "has the wrong shape: expected a JSON list of file records, got non-JSON text starting "
        "b'<html>maintenance</html>'"
    )


def test_unknown_article_is_a_clear_error(fake, sleeps, tmp_path):
    with pytest.raises(FigshareHTTPError) as err:
        download_figshare(fake.settings(article_id=999), tmp_path)
    assert "figshare API answered HTTP 404" in str(err.value)
    assert f"{fake.base}/v2/articles/999/files?page=1&page_size=100" in str(err.value)
    assert sleeps == []


@pytest.mark.parametrize(
    ("answer", "expected"),
    [
        (
            {"files": []},
            "expected a JSON list of file records (id, name, size, computed_md5), got a dict with keys ['files']",
        ),
        (
            [{"id": 1, "name": "a.bin"}],
            "missing or invalid: size=None, computed_md5=None/supplied_md5=None",
        ),
        (
            ["a.bin"],
            "expected a JSON object with id (integer), name (string), size (integer) and computed_md5, got str",
        ),
        (
            [{"id": "x", "name": "a", "size": 1, "computed_md5": "0" * 32}],
            "missing or invalid: id='x'",
        ),
        (
            [{"id": 1, "name": "../a", "size": 1, "computed_md5": "0" * 32}],
            "is not a plain file name",
        ),
    ],
)
def test_wrong_shape_api_answer_names_what_was_expected(fake, sleeps, tmp_path, answer, expected):
    fake.fail(f"/v2/articles/{ARTICLE}/files", {"json": answer})
    with pytest.raises(FigshareAPIError) as err:
        download_figshare(fake.settings(), tmp_path)
    assert (
        f"figshare API answer for {fake.base}/v2/articles/{ARTICLE}/files?page=1&page_size=100"
        in str(err.value)
    )
    assert "wrong shape" in str(err.value) or "plain file name" in str(err.value)
    assert expected in str(err.value)
    assert not (tmp_path / "files").exists()


def test_article_without_files_is_a_clear_error(fake, sleeps, tmp_path):
    with pytest.raises(FigshareAPIError, match=f"figshare article {ARTICLE} lists no files"):
        download_figshare(fake.settings(), tmp_path)


class _FullDisk:
    """A file object that fails with ENOSPC once ``limit`` bytes are written."""

    def __init__(self, path, limit):
        self._fh = open(path, "wb")  # noqa: SIM115
        self.limit = limit
        self.written = 0

    def write(self, data):
        if self.written + len(data) > self.limit:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self.written += len(data)
        return self._fh.write(data)

    def flush(self):
        self._fh.flush()

    def close(self):
        self._fh.close()


def test_disk_full_is_a_clear_error_and_leaves_no_partial_file(fake, sleeps, tmp_path, monkeypatch):
    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2))
    monkeypatch.setattr(
        figshare.transfer, "_open_output", lambda path: _FullDisk(path, limit=100_000)
    )
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(), tmp_path)
    msg = str(err.value)
    assert "cannot write figshare file 'a.bin' (id 101)" in msg
    assert "ENOSPC: No space left on device" in msg
    assert "the disk is full: free space and rerun" in msg
    assert fake.count("/ndownloader/files/101") == 1  # no retry
    assert files_in(tmp_path / "files") == []
    assert not (tmp_path / ".partial").exists()
    assert not (tmp_path / "MANIFEST.csv").exists()
    # with space again, a rerun completes
    monkeypatch.setattr(figshare.transfer, "_open_output", lambda path: open(path, "wb"))  # noqa: SIM115
    download_figshare(fake.settings(), tmp_path)
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1)
    assert (tmp_path / "files" / "b.bin").read_bytes() == payload(2)


@pytest.fixture()
def tiny_tmpfs(tmp_path):
    """A real 128 KiB tmpfs (needs root and mount; skipped otherwise)."""
    mnt = tmp_path / "tiny"
    mnt.mkdir()
    proc = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=128k", "tmpfs", str(mnt)],
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {proc.stderr.strip()}")
    yield mnt
    subprocess.run(["umount", str(mnt)], check=True)


def test_disk_full_on_a_real_tiny_filesystem(fake, sleeps, tiny_tmpfs):
    fake.add(101, "small.bin", payload(1, 20_000))
    fake.add(102, "big.bin", payload(2, 400_000))  # larger than the 128 KiB file system
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(), tiny_tmpfs)
    assert "cannot write figshare file 'big.bin' (id 102)" in str(err.value)
    assert "ENOSPC" in str(err.value)
    # the verified file stays; the failed one is nowhere, staging is gone
    assert files_in(tiny_tmpfs / "files") == ["small.bin"]
    assert not (tiny_tmpfs / ".partial").exists()
    assert not (tiny_tmpfs / "MANIFEST.csv").exists()


def test_rerun_skips_verified_files_and_replaces_bad_ones(fake, sleeps, tmp_path, caplog):
    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2))
    fake.add(103, "c.bin", payload(3))
    download_figshare(fake.settings(), tmp_path)
    assert fake.count("/ndownloader/files/101") == 1
    # damage one file, and leave debris of a killed run in the staging folder
    (tmp_path / "files" / "b.bin").write_bytes(b"damaged")
    (tmp_path / ".partial").mkdir()
    (tmp_path / ".partial" / "tmpdebris").write_bytes(b"half a file")
    (tmp_path / "MANIFEST.csv").unlink()
    with caplog.at_level(logging.INFO, logger="vprun.io.figshare"):
        download_figshare(fake.settings(), tmp_path)
    assert fake.count("/ndownloader/files/101") == 1  # verified, skipped
    assert fake.count("/ndownloader/files/102") == 2  # md5 differed: fetched again
    assert fake.count("/ndownloader/files/103") == 1
    assert (tmp_path / "files" / "b.bin").read_bytes() == payload(2)
    assert not (tmp_path / ".partial").exists()
    assert "a.bin: already downloaded, md5 verified, skipped" in caplog.text
    assert "b.bin: present but md5 differs; removed, downloading again" in caplog.text
    assert pd.read_csv(tmp_path / "MANIFEST.csv")["name"].tolist() == ["a.bin", "b.bin", "c.bin"]


def test_rerun_after_a_failure_resumes_with_the_missing_files(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2))
    fake.fail("/ndownloader/files/102", {"status": 404})
    with pytest.raises(FigshareHTTPError):
        download_figshare(fake.settings(), tmp_path)
    assert files_in(tmp_path / "files") == ["a.bin"]
    assert not (tmp_path / "MANIFEST.csv").exists()
    download_figshare(fake.settings(), tmp_path)
    assert fake.count("/ndownloader/files/101") == 1
    assert fake.count("/ndownloader/files/102") == 2
    assert files_in(tmp_path / "files") == ["a.bin", "b.bin"]


def test_failed_rerun_removes_the_old_manifest_and_the_unverified_file(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2))
    download_figshare(fake.settings(), tmp_path)
    assert (tmp_path / "MANIFEST.csv").is_file()
    (tmp_path / "files" / "b.bin").write_bytes(b"damaged")
    fake.fail("/ndownloader/files/102", {"status": 404})
    with pytest.raises(FigshareHTTPError, match="cannot download figshare file 'b.bin'"):
        download_figshare(fake.settings(), tmp_path)
    assert not (tmp_path / "MANIFEST.csv").exists()  # a manifest only for a complete download
    assert files_in(tmp_path / "files") == ["a.bin"]


def test_killed_download_leaves_no_file_under_its_final_name_and_a_rerun_completes(
    fake, sleeps, tmp_path
):
    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2))
    fake.fail("/ndownloader/files/102", {"stall": 100_000})  # one 64 KiB chunk reaches the disk
    settings = fake.settings()
    script = (
        "import sys; from vprun.io.figshare import FigshareSettings, download_figshare; "
        f"download_figshare(FigshareSettings(**{settings.__dict__!r}), sys.argv[1])"
    )
    proc = subprocess.Popen([sys.executable, "-c", script, str(tmp_path)])
    try:
        deadline = time.monotonic() + 20
        staged: list[Path] = []
        while time.monotonic() < deadline and proc.poll() is None:
            staged = (
                [p for p in (tmp_path / ".partial").glob("*") if p.stat().st_size >= 65_536]
                if (tmp_path / ".partial").exists()
                else []
            )
            if staged and (tmp_path / "files" / "a.bin").exists():  # a.bin done, b.bin under way
                break
            time.sleep(0.02)
        assert staged, "the download never reached the stalled file"
        proc.kill()  # SIGKILL: no cleanup code runs
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert files_in(tmp_path / "files") == ["a.bin"]  # b.bin only as debris in .partial
    assert not (tmp_path / "MANIFEST.csv").exists()
    download_figshare(settings, tmp_path)
    assert (tmp_path / "files" / "b.bin").read_bytes() == payload(2)
    assert fake.count("/ndownloader/files/101") == 1
    assert not (tmp_path / ".partial").exists()


def test_progress_is_logged_per_file_and_in_percent(fake, sleeps, tmp_path, caplog):
    fake.add(101, "a.bin", payload(1))
    with caplog.at_level(logging.INFO, logger="vprun.io.figshare"):
        download_figshare(fake.settings(), tmp_path)
    lines = [r.getMessage() for r in caplog.records if r.name == "vprun.io.figshare"]
    assert "file 1 of 1: a.bin" in lines
    assert f"a.bin: downloading 200000 bytes from {fake.base}/ndownloader/files/101" in lines
    assert [line.strip() for line in lines if line.endswith("%")] == [
        f"a.bin: {p} %" for p in range(10, 101, 10)
    ]
    assert f"a.bin: downloaded, md5 {md5(payload(1))} verified" in lines


# --- private share link ----------------------------------------------------


def write_registry(path: Path, rows: list[str]) -> Path:
    path.write_text(
        "# figshare registry for tests\nid,name,md5,size\n" + "".join(r + "\n" for r in rows)
    )
    return path


def test_private_link_downloads_the_registry_files_with_the_token(fake, sleeps, tmp_path):
    fake.add(501, "S01_V0_01.c3d", payload(1))
    fake.add(502, "subjects.csv", payload(2, 50))
    fake.need_link = TOKEN
    registry = write_registry(
        tmp_path / "registry.csv",
        [
            f"501,S01_V0_01.c3d,{md5(payload(1))},200000",
            f"502,subjects.csv,{md5(payload(2, 50))},50",
        ],
    )
    out = tmp_path / "raw"
    table = download_figshare(
        fake.settings(article_id=None, private_link=TOKEN, registry=str(registry)), out
    )
    assert files_in(out / "files") == ["S01_V0_01.c3d", "subjects.csv"]
    assert table["source_url"].tolist() == [
        f"{fake.base}/ndownloader/files/501?private_link={TOKEN}",
        f"{fake.base}/ndownloader/files/502?private_link={TOKEN}",
    ]
    assert not any(r.startswith("/v2/") for r in fake.requests)  # no API listing


def test_private_link_with_a_wrong_token_is_a_clear_403(fake, sleeps, tmp_path):
    fake.add(501, "a.bin", payload(1))
    fake.need_link = TOKEN
    registry = write_registry(tmp_path / "registry.csv", [f"501,a.bin,{md5(payload(1))},200000"])
    with pytest.raises(FigshareHTTPError) as err:
        download_figshare(
            fake.settings(article_id=None, private_link="abcdef", registry=str(registry)),
            tmp_path / "raw",
        )
    assert "HTTP 403" in str(err.value)
    assert "private link token may be wrong or expired" in str(err.value)


def test_empty_registry_is_a_clear_error(tmp_path):
    registry = tmp_path / "figshare_registry.csv"
    registry.write_text("# fill me\nid,name,md5,size\n")
    with pytest.raises(FigshareRegistryError) as err:
        read_registry(
            registry, download_url="https://figshare.com/ndownloader/files", private_link=TOKEN
        )
    assert str(err.value).startswith(f"figshare registry {registry} lists no files: ")
    assert f"https://figshare.com/s/{TOKEN}" in str(err.value)


def test_shipped_registry_is_empty_and_says_so(root):
    shipped = root / "data" / "figshare_registry.csv"
    with pytest.raises(FigshareRegistryError, match="lists no files"):
        read_registry(
            shipped, download_url="https://figshare.com/ndownloader/files", private_link=TOKEN
        )
    assert "id,name,md5,size" in shipped.read_text().splitlines()


@pytest.mark.parametrize(
    ("rows", "expected"),
    [
        (["x,a.bin,0123456789abcdef0123456789abcdef,1"], "id and size must be integers"),
        (["1,a.bin,nothex,1"], "32-digit hex md5"),
        (["1,a.bin,0123456789abcdef0123456789abcdef"], "expected 4 fields"),
        (["1,sub/a.bin,0123456789abcdef0123456789abcdef,1"], "is not a plain file name"),
        (
            [
                "1,a.bin,0123456789abcdef0123456789abcdef,1",
                "2,a.bin,0123456789abcdef0123456789abcdef,1",
            ],
            "lists the same file name more than once: a.bin",
        ),
    ],
)
def test_malformed_registry_rows_are_clear_errors(tmp_path, rows, expected):
    registry = write_registry(tmp_path / "r.csv", rows)
    with pytest.raises(FigshareRegistryError, match=expected.replace(".", r"\.")):
        read_registry(registry, download_url="https://x.org/files", private_link=TOKEN)


def test_registry_with_wrong_header_and_missing_registry(tmp_path):
    bad = tmp_path / "r.csv"
    bad.write_text("file_id,name,md5\n")
    with pytest.raises(FigshareRegistryError, match="must start with the header id,name,md5,size"):
        read_registry(bad, download_url="https://x.org/files", private_link=TOKEN)
    with pytest.raises(FigshareRegistryError, match="does not exist"):
        read_registry(tmp_path / "nope.csv", download_url="https://x.org/files", private_link=TOKEN)


def test_settings_without_article_or_link_is_a_clear_error(tmp_path):
    with pytest.raises(FigshareRegistryError, match="set data.figshare.article_id"):
        download_figshare(FigshareSettings(article_id=None, private_link=None), tmp_path)


def test_settings_from_config_rejects_unknown_keys():
    with pytest.raises(ValueError, match=r"unknown data.figshare keys \['retry'\]"):
        FigshareSettings.from_config({"retry": 3})


def test_default_config_section_builds_settings(default_config):
    settings = FigshareSettings.from_config(default_config["data"]["figshare"])
    assert settings.private_link == TOKEN
    assert settings.article_id is None
    assert settings.registry == "data/figshare_registry.csv"


# --- bounds (issue 13, item 4) ----------------------------------------------


class _CountingFile:
    """A real output file that records how many bytes were written into it."""

    written: list[int] = []

    def __init__(self, path):
        self._fh = open(path, "wb")  # noqa: SIM115
        self.n = 0
        _CountingFile.written.append(0)
        self._slot = len(_CountingFile.written) - 1

    def write(self, data):
        self.n += len(data)
        _CountingFile.written[self._slot] = self.n
        return self._fh.write(data)

    def flush(self):
        self._fh.flush()

    def close(self):
        self._fh.close()


@pytest.fixture()
def counting(monkeypatch):
    _CountingFile.written = []
    monkeypatch.setattr(figshare.transfer, "_open_output", _CountingFile)
    return _CountingFile.written


@pytest.mark.parametrize(
    "announce", [False, True], ids=["no-content-length", "content-length-200MB"]
)
def test_body_longer_than_listed_is_stopped_at_listed_size_plus_slack(
    fake, sleeps, tmp_path, counting, announce
):
    fake.add(101, "a.bin", payload(1, 1000))  # the listing says 1,000 bytes
    fake.fail("/ndownloader/files/101", {"flood": 200_000_000, "announce": announce})
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(size_slack_bytes=4096), tmp_path)
    msg = str(err.value)
    assert "figshare file 'a.bin' (id 101)" in msg and "is larger than listed" in msg
    assert "the listing says 1000 bytes (+ data.figshare.size_slack_bytes = 4096)" in msg
    assert "not retried" in msg
    assert counting and max(counting) <= 1000 + 4096  # nothing beyond the limit reached the disk
    if announce:
        assert max(counting) == 0  # refused on the header, before the body
    deadline = time.monotonic() + 5
    while "/ndownloader/files/101" not in fake.sent and time.monotonic() < deadline:
        time.sleep(0.02)  # the server thread records what it sent when the client hangs up
    assert fake.sent["/ndownloader/files/101"] < 50_000_000  # far from the 200 MB
    assert fake.count("/ndownloader/files/101") == 1
    assert sleeps == []
    assert files_in(tmp_path / "files") == []
    assert not (tmp_path / ".partial").exists()
    assert not (tmp_path / "MANIFEST.csv").exists()


def test_body_within_the_slack_is_written_and_then_fails_the_md5(fake, sleeps, tmp_path, counting):
    fake.add(101, "a.bin", payload(1, 1000))
    fake.fail("/ndownloader/files/101", {"flood": 1500})
    with pytest.raises(FigshareDownloadError, match="md5 mismatch for figshare file 'a.bin'"):
        download_figshare(fake.settings(size_slack_bytes=4096), tmp_path)
    assert max(counting) == 1500


def test_a_one_byte_per_second_drip_fails_at_the_deadline(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1, 1000))
    # 1,000 bytes at one byte per 0.2 s would take 200 s; each read sees a byte well
    # within timeout_s, so only the overall deadline can end it.
    fake.fail("/ndownloader/files/101", {"drip": 1000, "interval": 0.2, "length": 1000})
    started = time.monotonic()
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(deadline_s=1.5, timeout_s=5, retries=3), tmp_path)
    elapsed = time.monotonic() - started
    msg = str(err.value)
    assert "figshare file 'a.bin' (id 101)" in msg
    assert "was not complete after data.figshare.deadline_s = 1.5 s" in msg
    assert elapsed < 15, elapsed  # bounded by the deadline, not by the 200 s drip
    assert fake.count("/ndownloader/files/101") == 1  # the deadline covers all attempts
    assert files_in(tmp_path / "files") == []
    assert not (tmp_path / "MANIFEST.csv").exists()


def test_retries_stop_when_the_next_would_start_after_the_deadline(fake, tmp_path, monkeypatch):
    fake.add(101, "a.bin", payload(1))
    fake.fail("/ndownloader/files/101", *[{"status": 503}] * 5)
    waited: list[float] = []
    monkeypatch.setattr(figshare.common, "_sleep", waited.append)
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(deadline_s=3, backoff_s=2, retries=5), tmp_path)
    assert "the next attempt would start after data.figshare.deadline_s = 3 s" in str(err.value)
    assert waited == [2.0]  # 2 s waited; the next 4 s would pass the deadline
    assert fake.count("/ndownloader/files/101") == 2


def test_a_dripping_listing_page_fails_at_the_deadline(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1))
    drip = {"drip": 1000, "interval": 0.2, "length": 1000, "ctype": "application/json"}
    fake.fail(f"/v2/articles/{ARTICLE}/files", drip, dict(drip))
    started = time.monotonic()
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(deadline_s=1, timeout_s=5, retries=2), tmp_path)
    assert time.monotonic() - started < 20
    assert "listing figshare article" in str(err.value) and "giving up after 2 attempts" in str(
        err.value
    )
    assert "answer not complete after data.figshare.deadline_s = 1 s" in str(err.value)


@pytest.mark.parametrize("announce", [False, True], ids=["no-content-length", "content-length"])
def test_a_300_MB_listing_page_is_refused_without_being_read_whole(
    fake, sleeps, tmp_path, announce
):
    import tracemalloc

    fake.fail(
        f"/v2/articles/{ARTICLE}/files",
        {"flood": 300_000_000, "announce": announce, "ctype": "application/json"},
    )
    tracemalloc.start()
    try:
        with pytest.raises(FigshareAPIError) as err:
            download_figshare(fake.settings(max_listing_bytes=1 << 20), tmp_path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    msg = str(err.value)
    assert (
        f"figshare API answer for {fake.base}/v2/articles/{ARTICLE}/files?page=1&page_size=100"
        in msg
    )
    if announce:
        assert (
            "announces 300000000 bytes, more than data.figshare.max_listing_bytes = 1048576" in msg
        )
    else:
        assert "is larger than data.figshare.max_listing_bytes = 1048576 bytes" in msg
    assert peak < 16_000_000, peak  # never the 300 MB in memory
    deadline = time.monotonic() + 5
    while f"/v2/articles/{ARTICLE}/files" not in fake.sent and time.monotonic() < deadline:
        time.sleep(0.02)
    assert fake.sent[f"/v2/articles/{ARTICLE}/files"] < 50_000_000
    assert fake.count(f"/v2/articles/{ARTICLE}/files") == 1  # not retried
    assert not (tmp_path / "files").exists()


BAD_NAMES = [
    ("S01_V0_01.c3d\n", "U+000A"),
    ("S01_V0_01\r.c3d", "U+000D"),
    ("S01\tV0_01.c3d", "U+0009"),
    ("S01_V0_\u202e10.c3d", "U+202E RIGHT-TO-LEFT OVERRIDE"),
    ("S01_V0_\u2066x\u2069.c3d", "U+2066 LEFT-TO-RIGHT ISOLATE"),
    ("x" * 300 + ".c3d", "is 304 bytes long (UTF-8); the file system allows at most 255"),
]


@pytest.mark.parametrize(
    ("name", "reason"), BAD_NAMES, ids=["LF", "CR", "TAB", "RLO", "LRI", "304-chars"]
)
def test_listed_file_names_with_control_characters_or_too_long_are_refused(
    fake, sleeps, tmp_path, name, reason
):
    fake.add(101, name, payload(1, 100))
    with pytest.raises(FigshareAPIError) as err:
        download_figshare(fake.settings(), tmp_path)
    msg = str(err.value)
    assert f"file name {name!r}" in msg  # shown with repr: the newline is visible as \n
    assert reason in msg
    assert "\n" not in msg and "\u202e" not in msg
    assert fake.count("/ndownloader/files/101") == 0  # refused before any download
    assert not (tmp_path / "files").exists()


@pytest.mark.parametrize(("name", "reason"), BAD_NAMES[:4], ids=["LF", "CR", "TAB", "RLO"])
def test_registry_file_names_with_control_characters_are_refused(tmp_path, name, reason):
    registry = tmp_path / "r.csv"
    with open(registry, "w", newline="") as fh:
        import csv

        writer = csv.writer(fh)
        writer.writerow(["id", "name", "md5", "size"])
        writer.writerow([1, name, "0" * 32, 1])
    with pytest.raises(FigshareRegistryError) as err:
        read_registry(registry, download_url="https://x.org/files", private_link=TOKEN)
    assert f"file name {name!r}" in str(err.value) and reason in str(err.value)


def test_a_name_longer_than_the_download_file_system_allows_is_refused_before_downloading(
    fake, sleeps, tmp_path, monkeypatch
):
    fake.add(101, "y" * 150 + ".c3d", payload(1, 100))
    real = os.pathconf
    monkeypatch.setattr(
        os, "pathconf", lambda p, key: 143 if key == "PC_NAME_MAX" else real(p, key)
    )  # eCryptfs-like limit
    with pytest.raises(FigshareDownloadError) as err:
        download_figshare(fake.settings(), tmp_path)
    assert "is 154 bytes long (UTF-8); the file system allows at most 143" in str(err.value)
    assert fake.count("/ndownloader/files/101") == 0


# --- DOI of the published article -------------------------------------------


def test_versioned_doi_downloads_that_versions_files(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1, 500))
    fake.add(102, "b.bin", payload(2, 500))
    fake.versions = {1: [101], 2: [101, 102]}
    fake.article_doi = f"10.6084/m9.figshare.{ARTICLE}.v1"
    table = download_figshare(
        fake.settings(article_id=None, doi=f"10.6084/m9.figshare.{ARTICLE}.v1"), tmp_path
    )
    assert table["name"].tolist() == ["a.bin"]
    assert f"/v2/articles/{ARTICLE}/versions/1" in fake.requests
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1, 500)


def test_unversioned_doi_lists_the_latest_files_page_by_page(fake, sleeps, tmp_path):
    for i in range(1, 4):
        fake.add(100 + i, f"f{i}.bin", payload(i, 100))
    fake.article_doi = f"10.6084/m9.figshare.{ARTICLE}.v3"
    table = download_figshare(
        fake.settings(
            article_id=None, doi=f"https://doi.org/10.6084/m9.figshare.{ARTICLE}", page_size=2
        ),
        tmp_path,
    )
    assert table["name"].tolist() == ["f1.bin", "f2.bin", "f3.bin"]
    pages = [r for r in fake.requests if r.startswith(f"/v2/articles/{ARTICLE}/files")]
    assert pages == [
        f"/v2/articles/{ARTICLE}/files?page=1&page_size=2",
        f"/v2/articles/{ARTICLE}/files?page=2&page_size=2",
    ]


def test_doi_of_another_article_is_a_clear_error(fake, sleeps, tmp_path):
    fake.add(101, "a.bin", payload(1, 100))
    fake.article_doi = "10.6084/m9.figshare.99999999.v1"
    with pytest.raises(
        FigshareAPIError, match=r"has DOI '10\.6084/m9\.figshare\.99999999\.v1', not"
    ):
        download_figshare(
            fake.settings(article_id=None, doi=f"10.6084/m9.figshare.{ARTICLE}"), tmp_path
        )
    assert fake.count("/ndownloader/files/101") == 0


def test_doi_that_is_not_figshares_is_refused_in_the_settings():
    from vprun.io.figshare import parse_figshare_doi

    assert parse_figshare_doi("10.6084/m9.figshare.14763051.v1") == (14763051, 1)
    assert parse_figshare_doi("doi:10.25405/data.ncl.12345678") == (12345678, None)
    with pytest.raises(ValueError, match="is not a figshare DOI"):
        FigshareSettings(doi="10.1098/rsos.200345x")


# --- registry from a saved listing: python -m vprun figshare registry --------


def _run_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "vprun", *args], capture_output=True, text=True, timeout=120
    )


def test_registry_command_writes_the_registry_and_the_private_link_downloads_with_it(
    fake, sleeps, tmp_path
):
    fake.add(501, "subjects.csv", payload(2, 50))
    fake.add(502, "S01_V0_01.c3d", payload(1))
    fake.need_link = TOKEN
    listing = tmp_path / "share-files.json"
    listing.write_text(json.dumps([fake.record(501), fake.record(502)]))
    out = tmp_path / "data" / "figshare_registry.csv"
    proc = _run_cli("figshare", "registry", str(listing), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "2 files" in proc.stdout
    assert out.read_text().splitlines()[1:] == [
        "id,name,md5,size",
        f"502,S01_V0_01.c3d,{md5(payload(1))},200000",
        f"501,subjects.csv,{md5(payload(2, 50))},50",
    ]
    table = download_figshare(
        fake.settings(article_id=None, private_link=TOKEN, registry=str(out)), tmp_path / "raw"
    )
    assert table["name"].tolist() == ["S01_V0_01.c3d", "subjects.csv"]
    assert (tmp_path / "raw" / "files" / "S01_V0_01.c3d").read_bytes() == payload(1)


def test_registry_command_accepts_an_article_record_with_files(tmp_path):
    record = {"id": 1, "files": [{"id": 7, "name": "a.c3d", "size": 3, "computed_md5": "a" * 32}]}
    listing = tmp_path / "article.json"
    listing.write_text(json.dumps(record))
    out = tmp_path / "r.csv"
    proc = _run_cli("figshare", "registry", str(listing), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert out.read_text().splitlines()[-1] == f"7,a.c3d,{'a' * 32},3"


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        ("<html>share page</html>", "is not JSON"),
        (
            json.dumps([{"id": 1, "name": "S01_V0_01.c3d\n", "size": 1, "computed_md5": "0" * 32}]),
            "U+000A",
        ),
        (json.dumps([{"id": 1, "name": "a.c3d", "size": 1}]), "computed_md5=None"),
        (json.dumps([]), "lists no files"),
    ],
)
def test_registry_command_refuses_a_bad_listing_and_writes_nothing(tmp_path, content, expected):
    listing = tmp_path / "listing.json"
    listing.write_text(content)
    out = tmp_path / "r.csv"
    proc = _run_cli("figshare", "registry", str(listing), "-o", str(out))
    assert proc.returncode == 1
    assert expected in proc.stderr
    assert proc.stderr.startswith("vprun figshare registry: ")
    assert "Traceback" not in proc.stderr
    assert not out.exists()


def test_registry_command_usage_error_exits_2(tmp_path):
    proc = _run_cli("figshare", "registry")
    assert proc.returncode == 2
    assert "usage:" in proc.stderr


def test_a_redirected_download_is_bounded_and_leaves_no_watchdog_running(fake, sleeps, tmp_path):

    fake.add(101, "a.bin", payload(1))
    fake.add(102, "b.bin", payload(2, 1000))
    fake.fail("/ndownloader/files/101", {"redirect": "/storage/101"})
    fake.fail("/ndownloader/files/102", {"redirect": "/storage/999"})  # lands on a flood
    fake.fail("/storage/999", {"flood": 200_000_000})
    with pytest.raises(FigshareDownloadError, match="'b.bin' .* is larger than listed"):
        download_figshare(fake.settings(size_slack_bytes=0), tmp_path)
    assert (tmp_path / "files" / "a.bin").read_bytes() == payload(1)  # followed the redirect
    assert fake.count("/storage/101") == 1
    for t in threading.enumerate():
        if t.name.startswith("vprun-deadline"):
            t.join(timeout=2)  # a cancelled timer ends at once; an armed one would wait 1800 s
    assert [t.name for t in threading.enumerate() if t.name.startswith("vprun-deadline")] == []
