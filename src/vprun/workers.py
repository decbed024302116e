"""Independent tasks in forked worker processes, results in the order of the items.

Jobs that handle many items in one process (the preprocessing and VP analysis of all subjects,
the synthetic generator's trials) pay their imports once and share the items among ``workers``
processes forked after the imports. Each task depends on its own item only and the results come
back in the order of the items, so a job's outputs are the same whatever the number of workers
(``tests/test_workers.py``).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterator
from typing import TypeVar

__all__ = ["iter_in_order", "map_in_order"]

T = TypeVar("T")

#: The task of the running :func:`iter_in_order`; forked workers inherit it (a closure need not
#: be picklable that way, only its results).
_TASK: Callable[[int], object] | None = None


def _run(k: int):
    return _TASK(k)


def iter_in_order(task: Callable[[int], T], n: int, /, *, workers: int) -> Iterator[T]:
    """Yield ``task(0), ..., task(n - 1)`` as they are done, computed by up to ``workers``
    forked processes.

    Parameters
    ----------
    task : callable
        ``k -> result`` for item ``k``; its results must be picklable when ``workers > 1``.
    n : int
        Number of items.
    workers : int
        Processes to use; 1 (or a single item) runs the tasks here, one after the other.

    Yields
    ------
    object
        The results, in the order of the items (a caller may log progress while they come). An
        exception in a task is raised here.
    """
    global _TASK
    if n < 0:
        raise ValueError(f"n must be non-negative, got {n}")
    workers = max(1, min(int(workers), n))
    if workers == 1:
        for k in range(n):
            yield task(k)
        return
    if _TASK is not None:
        raise RuntimeError("iter_in_order does not nest")
    _TASK = task
    try:
        # fork: the workers inherit the imports and the task; chunksize 1 hands out items one
        # by one, so a slow item does not hold up the ones queued behind it
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            yield from pool.imap(_run, range(n), chunksize=1)
    finally:
        _TASK = None


def map_in_order(task: Callable[[int], T], n: int, /, *, workers: int) -> list[T]:
    """``[task(0), ..., task(n - 1)]``: :func:`iter_in_order`, collected."""
    return list(iter_in_order(task, n, workers=workers))
