"""Running a list of independent grading tasks on several cores, with results in task order.

Workers are forked (they inherit the loaded submission and the reference runs, nothing is
pickled on the way in); each returns its task's value, and ``run_tasks`` gives the values in
the order of the tasks, whatever order they finished in, so the report is the same as one
process would make. Tasks are handed out largest first (by the caller's cost estimate) so
one long scene does not end up last. Where fork is missing, with one job, or when a worker
dies (student code calling os._exit), the remaining tasks run here, one after another.
"""
from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
import multiprocessing

_WORK = None  # (function, tasks) the forked workers read (inherited, not pickled)


def available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def can_fork() -> bool:
    return "fork" in multiprocessing.get_all_start_methods()


def _run_one(index: int):
    fn, tasks = _WORK
    return fn(tasks[index])


def run_tasks(fn, tasks: list, jobs: int = 1, costs: list | None = None) -> list:
    """``[fn(t) for t in tasks]``, computed by ``jobs`` forked workers, largest cost first."""
    global _WORK
    if jobs <= 1 or len(tasks) <= 1 or not can_fork():
        return [fn(t) for t in tasks]
    order = sorted(range(len(tasks)), key=lambda i: -(costs[i] if costs else 0))
    results: dict = {}
    _WORK = (fn, tasks)
    try:
        with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)),
                                 mp_context=multiprocessing.get_context("fork")) as pool:
            futures = {i: pool.submit(_run_one, i) for i in order}
            for i, future in futures.items():
                try:
                    results[i] = future.result()
                except BrokenProcessPool:
                    break
    finally:
        _WORK = None
    for i in order:  # what a dead worker left undone runs here, as it would without workers
        if i not in results:
            results[i] = fn(tasks[i])
    return [results[i] for i in range(len(tasks))]
