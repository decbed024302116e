"""map_in_order and iter_in_order: tasks in forked workers, results in the order of the items."""

from __future__ import annotations

import os
import time

import pytest

from vprun.workers import iter_in_order, map_in_order


def _slow_first(k: int) -> tuple[int, int]:
    # item 0 finishes last: results in completion order would put it at the end
    time.sleep(0.2 if k == 0 else 0.0)
    return k, k * k


@pytest.mark.parametrize("workers", [1, 2, 8])
def test_results_come_back_in_the_order_of_the_items(workers):
    assert map_in_order(_slow_first, 5, workers=workers) == [(k, k * k) for k in range(5)]


def test_a_closure_runs_in_forked_workers():
    offset = 10  # a closure is not picklable; the forked workers inherit it

    def task(k):
        return k + offset, os.getpid()

    results = map_in_order(task, 4, workers=2)
    assert [r[0] for r in results] == [10, 11, 12, 13]
    assert os.getpid() not in {pid for _, pid in results}  # they ran in other processes


def test_one_worker_or_one_item_runs_here():
    assert map_in_order(lambda k: os.getpid(), 3, workers=1) == [os.getpid()] * 3
    assert map_in_order(lambda k: os.getpid(), 1, workers=4) == [os.getpid()]
    assert map_in_order(lambda k: k, 0, workers=2) == []


def test_an_error_in_a_task_is_raised_to_the_caller():
    def task(k):
        if k == 2:
            raise ValueError(f"item {k} failed")
        return k

    with pytest.raises(ValueError, match="item 2 failed"):
        map_in_order(task, 4, workers=2)
    # and the next call works (the task slot was released)
    assert map_in_order(lambda k: -k, 3, workers=2) == [0, -1, -2]


def test_a_second_pool_inside_a_running_one_is_refused():
    outer = iter_in_order(_slow_first, 3, workers=2)
    next(outer)
    with pytest.raises(RuntimeError, match="does not nest"):
        map_in_order(_slow_first, 2, workers=2)
    assert list(outer) == [(1, 1), (2, 4)]
