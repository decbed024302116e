"""Running independent per-subject tasks in forked worker processes, results in input order.

The experiment jobs handle all subjects in one job (their imports are paid once) and share the
subjects among ``workers`` processes forked after the imports. Each task depends on its own
item only and the results come back in the order of the items, so the outputs are the same
whatever the number of workers (``tests/test_exp_workers.py``).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable
from typing import TypeVar

__all__ = ["map_in_order"]

T = TypeVar("T")

#: The task of the running :func:`map_in_order`; forked workers inherit it (a closure need not
#: be picklable that way, only its results).
_TASK: Callable[[int], object] | None = None


def _run(k: int):
    return _TASK(k)


def map_in_order(task: Callable[[int], T], n: int, /, *, workers: int) -> list[T]:
    """``[task(0), ..., task(n - 1)]``, computed by up to ``workers`` forked processes.

    Parameters
    ----------
    task : callable
        ``k -> result`` for item ``k``; its results must be picklable when ``workers > 1``.
    n : int
        Number of items.
    workers : int
        Processes to use; 1 (or a single item) runs the tasks here, one after the other.

    Returns
    -------
    list
        The results, in the order of the items. An exception in a task is raised here.
    """
    global _TASK
    if n < 0:
        raise ValueError(f"n must be non-negative, got {n}")
    workers = max(1, min(int(workers), n))
    if workers == 1:
        return [task(k) for k in range(n)]
    if _TASK is not None:
        raise RuntimeError("map_in_order does not nest")
    _TASK = task
    try:
        # fork: the workers inherit the imports and the task; chunksize 1 hands out items one
        # by one, so a slow subject does not hold up the ones queued behind it
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            return pool.map(_run, range(n), chunksize=1)
    finally:
        _TASK = None
