"""Logging for workflow scripts: everything a job prints goes to its log file."""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from collections.abc import Iterator
from pathlib import Path

__all__ = ["script_logging"]


@contextlib.contextmanager
def script_logging(log_file: str | os.PathLike[str], *, level: int = logging.INFO) -> Iterator[logging.Logger]:
    """Send the ``vprun`` logger, stdout and stderr of a job to ``log_file``.

    An exception is logged with its traceback and re-raised, so Snakemake marks
    the job as failed and the log says why.
    """
    path = Path(log_file)
    path.parent.mkdir(parents=True, exist_ok=True)
    logger = logging.getLogger("vprun")
    with open(path, "w", encoding="utf-8", buffering=1) as fh:
        handler = logging.StreamHandler(fh)
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
        logger.addHandler(handler)
        logger.setLevel(level)
        old_out, old_err = sys.stdout, sys.stderr
        sys.stdout = sys.stderr = fh
        try:
            yield logger
        except BaseException:
            logger.exception("job failed")
            raise
        finally:
            sys.stdout, sys.stderr = old_out, old_err
            logger.removeHandler(handler)
