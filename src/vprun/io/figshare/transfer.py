"""Downloading one figshare file with pooch, within bounds: size, deadline, retries, md5."""

from __future__ import annotations

import errno
import hashlib
import os
import socket
import sys
import threading
from pathlib import Path

from vprun.io.figshare import common
from vprun.io.figshare.api import _Deadline, _with_retries
from vprun.io.figshare.common import (
    RETRYABLE_STATUS,
    FigshareDownloadError,
    FigshareHTTPError,
    FigshareSettings,
    RemoteFile,
    _LocalWriteError,
    _TransientError,
    _TruncatedTransfer,
    log,
)

# --------------------------------------------------------------------------
# Downloading one file


def _open_output(path: str):
    """Open the temporary file pooch gives us (a seam for the disk-full tests)."""
    return open(path, "wb")  # noqa: SIM115 - closed by _GuardedWriter.close


class _Oversize(Exception):
    """The body is longer than the listed size plus the slack."""


class _DeadlinePassed(Exception):
    """The file was not complete within ``deadline_s``."""


class _GuardedWriter:
    """File-like object for pooch's HTTPDownloader: bounds, counts, hashes, tags write errors.

    ``limit`` is the listed size plus the slack: a chunk that would take the
    file beyond it is refused before it is written, so no byte beyond the
    limit ever reaches the disk.
    """

    def __init__(self, raw, *, limit: int | None = None):
        self._raw = raw
        self.limit = limit
        self.bytes_written = 0
        self.md5 = hashlib.md5(usedforsecurity=False)

    def write(self, data: bytes) -> int:
        if self.limit is not None and self.bytes_written + len(data) > self.limit:
            raise _Oversize(
                f"the server sent more than {self.limit} bytes "
                f"(at least {self.bytes_written + len(data)})"
            )
        try:
            n = self._raw.write(data)
        except OSError as exc:
            raise _LocalWriteError(exc) from exc
        self.bytes_written += len(data)
        self.md5.update(data)
        return n

    def flush(self) -> None:
        try:
            self._raw.flush()
        except OSError as exc:
            raise _LocalWriteError(exc) from exc

    def close(self) -> None:
        try:
            self._raw.close()
        except OSError as exc:
            raise _LocalWriteError(exc) from exc


class _LogProgress:
    """Progress object in pooch's protocol (``total``, ``update``, ``reset``, ``close``) that logs."""

    def __init__(self, name: str):
        self.name = name
        self.total = 0
        self._done = 0
        self._next_decile = 1

    def update(self, n: int) -> None:
        self._done += n
        if self.total <= 0:
            return
        fraction = min(self._done / self.total, 1.0)
        while self._next_decile <= 10 and fraction >= self._next_decile / 10:
            log.info("  %s: %d %%", self.name, self._next_decile * 10)
            self._next_decile += 1

    def reset(self) -> None:
        self._done = 0

    def close(self) -> None:
        pass


def _progressbar(name: str):
    """pooch's tqdm bar on a terminal when tqdm is installed, else log lines."""
    try:
        import tqdm  # noqa: F401
    except ImportError:
        return _LogProgress(name)
    return True if sys.stderr.isatty() else _LogProgress(name)


def _socket_of(response) -> socket.socket | None:
    """The socket under a streamed :class:`requests.Response` (urllib3 2 / http.client)."""
    fp = getattr(getattr(response, "raw", None), "_fp", None)  # http.client.HTTPResponse
    sock = getattr(getattr(getattr(fp, "fp", None), "raw", None), "_sock", None)  # SocketIO
    return sock if isinstance(sock, socket.socket) else None


class _CheckingDownloader:
    """One attempt through :class:`pooch.HTTPDownloader`, bounded in size and time.

    * A ``Content-Length`` above ``limit`` is refused before the body is read;
      :class:`_GuardedWriter` refuses a chunk that would pass ``limit``.
    * A watchdog shuts the socket down when ``deadline`` passes. pooch reads
      64 KiB chunks, and a read waits for the whole chunk, so a server that
      drips 1 byte/s never trips the per-read timeout; the shutdown ends the read.
    * After the body, a shortfall against the listed size is a truncated transfer.
    """

    def __init__(
        self, remote: RemoteFile, *, timeout_s: float, limit: int | None, deadline: _Deadline
    ):
        self.remote = remote
        self.timeout_s = timeout_s
        self.limit = limit
        self.deadline = deadline
        self.deadline_hit = False
        self.writer: _GuardedWriter | None = None
        self._watchdog: threading.Timer | None = None
        self._response = None

    def _on_response(self, response, *args, **kwargs):
        """requests response hook: check the announced length, arm the watchdog.

        Called for every response, redirects included (figshare's download links
        redirect to the storage host); only the final one carries the body.
        """
        if response.is_redirect:
            return response
        self._response = response
        announced = response.headers.get("Content-Length", "")
        if self.limit is not None and announced.isdigit() and int(announced) > self.limit:
            response.close()
            raise _Oversize(f"the server announces {int(announced)} bytes (Content-Length)")

        def expire():
            self.deadline_hit = True
            sock = _socket_of(response)
            try:
                if sock is not None:
                    sock.shutdown(socket.SHUT_RDWR)
                else:  # pragma: no cover - other transports
                    response.close()
            except OSError:
                pass

        if self._watchdog is not None:
            self._watchdog.cancel()
        self._watchdog = threading.Timer(max(self.deadline.left(), 0.0), expire)
        self._watchdog.name = f"vprun-deadline-{self.remote.file_id}"
        self._watchdog.daemon = True
        self._watchdog.start()
        return response

    def __call__(self, url: str, output_file: str, pooch_instance) -> None:
        import pooch

        if self.deadline.passed():
            self.deadline_hit = True
            raise _DeadlinePassed()
        downloader = pooch.HTTPDownloader(
            progressbar=_progressbar(self.remote.name),
            chunk_size=1 << 16,
            timeout=min(self.timeout_s, max(self.deadline.left(), 0.001)),
            headers={"User-Agent": "vprun"},
            hooks={"response": self._on_response},
        )
        self.writer = _GuardedWriter(_open_output(output_file), limit=self.limit)
        try:
            downloader(url, self.writer, pooch_instance)
        finally:
            if self._watchdog is not None:
                self._watchdog.cancel()
            if self._response is not None:
                # pooch leaves the response open when a write fails; closing it drops the
                # connection, so the server stops sending (the rest is never read).
                self._response.close()
            self.writer.close()
        if self.deadline_hit:
            raise _DeadlinePassed()
        got, want = self.writer.bytes_written, self.remote.size
        if want is not None and got < want:
            raise _TruncatedTransfer(f"transfer ended after {got} of {want} bytes")


def _classify_attempt(
    remote: RemoteFile,
    staging: Path,
    *,
    timeout_s: float,
    size_slack_bytes: int | None,
    deadline: _Deadline,
) -> Path:
    """One download attempt into ``staging``; failures mapped to transient or final errors."""
    import pooch
    import requests

    limit = (
        None if remote.size is None or size_slack_bytes is None else remote.size + size_slack_bytes
    )
    downloader = _CheckingDownloader(remote, timeout_s=timeout_s, limit=limit, deadline=deadline)
    label = f"figshare file {remote.name!r} (id {remote.file_id})"

    def deadline_error() -> FigshareDownloadError:
        got = downloader.writer.bytes_written if downloader.writer else 0
        return FigshareDownloadError(
            f"{label} from {remote.url} was not complete after data.figshare.deadline_s = "
            f"{deadline.seconds:g} s ({got} of {remote.size} bytes in the last attempt); "
            "the transfer was stopped and nothing was kept under its final name"
        )

    try:
        return Path(
            pooch.retrieve(
                remote.url,
                known_hash=f"md5:{remote.md5}",
                fname=remote.name,
                path=staging,
                downloader=downloader,
            )
        )
    except _Oversize as exc:
        raise FigshareDownloadError(
            f"{label} from {remote.url} is larger than listed: {exc}, but the listing says "
            f"{remote.size} bytes (+ data.figshare.size_slack_bytes = {size_slack_bytes}); "
            "the transfer was stopped, nothing beyond the limit was written and nothing was "
            "kept; not retried (check the size in the registry or on figshare)"
        ) from None
    except _DeadlinePassed:
        raise deadline_error() from None
    except requests.HTTPError as exc:
        status = exc.response.status_code if exc.response is not None else None
        reason = exc.response.reason if exc.response is not None else str(exc)
        if status is not None and (status >= 500 or status in RETRYABLE_STATUS):
            raise _TransientError(f"HTTP {status} {reason}") from None
        hint = (
            " (the private link token may be wrong or expired)"
            if status in (401, 403)
            else " (check the file id in the registry or article)"
        )
        raise FigshareHTTPError(
            f"cannot download {label} from {remote.url}: HTTP {status} {reason}, not retried{hint}"
        ) from None
    except (
        requests.ConnectionError,
        requests.Timeout,
        requests.exceptions.ChunkedEncodingError,
        requests.exceptions.ContentDecodingError,
        _TruncatedTransfer,
    ) as exc:
        if downloader.deadline_hit:
            raise deadline_error() from None
        raise _TransientError(f"{type(exc).__name__}: {exc}") from None
    except requests.RequestException as exc:
        raise FigshareHTTPError(
            f"cannot download {label} from {remote.url}: {type(exc).__name__}: {exc}"
        ) from None
    except _LocalWriteError as exc:
        code = errno.errorcode.get(exc.error.errno or 0, "?")
        advice = (
            "the disk is full: free space and rerun (verified files are kept, "
            "this one starts again)"
            if exc.error.errno == errno.ENOSPC
            else "check the download folder"
        )
        raise FigshareDownloadError(
            f"cannot write {label} into {staging} ({code}: {exc.error.strerror or exc}); "
            f"{advice}; nothing was kept under its final name"
        ) from None
    except ValueError as exc:
        if "does not match the known hash" not in str(exc):
            raise
        got = downloader.writer.md5.hexdigest() if downloader.writer else "?"
        raise FigshareDownloadError(
            f"md5 mismatch for {label} from {remote.url}: expected {remote.md5}, got {got} "
            f"({downloader.writer.bytes_written if downloader.writer else '?'} bytes); "
            "the download was deleted and not retried (the same URL serves the same bytes); "
            "check the md5 in the registry or on figshare"
        ) from None


def download_file(
    remote: RemoteFile,
    dest_dir: str | os.PathLike[str],
    *,
    staging_dir: str | os.PathLike[str],
    retries: int = 4,
    backoff_s: float = 1.0,
    timeout_s: float = 60.0,
    deadline_s: float = FigshareSettings.deadline_s,
    size_slack_bytes: int | None = FigshareSettings.size_slack_bytes,
) -> str:
    """Download one file into ``dest_dir`` unless a verified copy is there.

    Parameters
    ----------
    remote
        The file (name, URL, expected md5 and size).
    dest_dir
        Folder of verified files; ``dest_dir / remote.name`` appears only after its md5 matched.
    staging_dir
        Folder where pooch streams (same file system as ``dest_dir``).
    retries, backoff_s, timeout_s
        Retry policy (attempts, first wait in s doubling each time, request timeout in s).
    deadline_s
        Seconds the file may take over all its attempts and waits.
    size_slack_bytes
        Bytes the body may exceed ``remote.size`` by; ``None``: no size bound.

    Returns
    -------
    str
        ``"verified"`` if an existing file already had the right md5, ``"downloaded"`` otherwise.

    Raises
    ------
    FigshareHTTPError
        On 404/403 and other non-retryable statuses (names the file and URL).
    FigshareDownloadError
        On an md5 mismatch, a body larger than listed, a passed deadline, a full
        disk, or when every attempt failed.
    """
    from pooch.core import download_action

    dest_dir, staging = Path(dest_dir), Path(staging_dir)
    final = dest_dir / remote.name
    # pooch's cache check (the one pooch.retrieve runs): "fetch" = present with the right hash.
    action, _ = download_action(final, f"md5:{remote.md5}")
    if action == "fetch":
        log.info("%s: already downloaded, md5 verified, skipped", remote.name)
        return "verified"
    if action == "update":
        log.info("%s: present but md5 differs; removed, downloading again", remote.name)
        final.unlink()
    dest_dir.mkdir(parents=True, exist_ok=True)
    staging.mkdir(parents=True, exist_ok=True)
    size = "unknown size" if remote.size is None else f"{remote.size} bytes"
    log.info("%s: downloading %s from %s", remote.name, size, remote.url)
    deadline = _Deadline(deadline_s)
    what = f"downloading figshare file {remote.name!r} (id {remote.file_id})"

    def wait(delay: float) -> None:
        if delay >= deadline.left():
            raise FigshareDownloadError(
                f"{what}: the next attempt would start after data.figshare.deadline_s = "
                f"{deadline.seconds:g} s; giving up on {remote.url}"
            )
        common._sleep(delay)

    try:
        staged = _with_retries(
            lambda: _classify_attempt(
                remote,
                staging,
                timeout_s=timeout_s,
                size_slack_bytes=size_slack_bytes,
                deadline=deadline,
            ),
            what=what,
            url=remote.url,
            retries=retries,
            backoff_s=backoff_s,
            wait=wait,
        )
        os.replace(staged, final)
    finally:
        (staging / remote.name).unlink(missing_ok=True)
    log.info("%s: downloaded, md5 %s verified", remote.name, remote.md5)
    return "downloaded"
