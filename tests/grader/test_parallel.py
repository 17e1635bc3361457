"""Grading on several cores gives the report one process gives, check for check.

The sequential path (jobs=1) is the grader as it was; a sample of the corpus is graded both
ways on the small scenes and the results compared field by field (status, message, points,
printed output, scene figures) and the notes (free runs) likewise. The sample has a bug in each
part and each way a submission goes wrong (an exception, a file that does not load, NaN, printing):
how work is split over cores depends on those, not on which formula is wrong (test_runner grades
the whole corpus in one process against what each submission's expected.json says).
"""
import json

import pytest

from massspring.grader.parallel import run_tasks
from massspring.grader.runner import STRIKES, grade
from massspring.grader.status import TIMED_OUT
from massspring.grader.worker.submission import load_submission
from tests.conftest import SUBMISSIONS


def _plain(value):
    """numpy values in a check's info (a failing scene's step trace), exactly, for comparing."""
    return value.tolist() if hasattr(value, "tolist") else repr(value)


def comparable(report, output=True):
    return ([(r.component, r.name, r.kind, r.outcome.status, r.outcome.message, r.outcome.output if output else "",
              r.max_score, json.dumps(r.info, sort_keys=True, default=_plain), r.visibility) for r in report.results], report.notes)


# Keeps state in its module (prints 5 MB once per process): forked workers print it once each, or
# not at all when the parent already did, so the captured output lands on other checks than in
# one process; statuses, messages and points are the same.
ONCE_PER_PROCESS = {"prints_megabytes"}


SAMPLE = ("correct", "spring_sign_flipped", "spring_mutates_x", "gravity_energy_positive", "drag_rebinds_grad",
          "integrator_force_sign", "moves_fixed_particles", "raises_in_method", "syntax_error", "wrong_class_name",
          "returns_nan", "prints_megabytes")


@pytest.mark.parametrize("name", SAMPLE)
def test_parallel_grading_gives_the_sequential_report(small_runs, name):
    submission = load_submission(SUBMISSIONS / name)
    free = name in ("correct", "spring_sign_flipped", "integrator_force_sign")
    one = grade(submission, small_runs, free_run=free, jobs=1)
    two = grade(submission, small_runs, free_run=free, jobs=2)
    output = name not in ONCE_PER_PROCESS
    assert comparable(two, output) == comparable(one, output)
    if free:
        assert two.notes


def test_after_a_time_out_the_components_later_checks_are_not_run_on_any_core(small_runs):
    """endless_loop times out STRIKES times; every later check of that component says so, as in one process."""
    submission = load_submission(SUBMISSIONS / "endless_loop")
    component = json.loads((SUBMISSIONS / "endless_loop" / "expected.json").read_text())["component"]
    short = [r for r in small_runs if r.steps <= 200][:3]
    one = grade(submission, short, free_run=False, components=(component,), jobs=1, limit=1.0)  # 1 s per strike
    two = grade(submission, short, free_run=False, components=(component,), jobs=2, limit=1.0)
    assert comparable(two) == comparable(one)
    messages = [r.outcome.message for r in two.results]
    timed = [i for i, r in enumerate(two.results) if r.outcome.status == TIMED_OUT and "not run" not in r.outcome.message]
    assert len(timed) == STRIKES
    assert messages[timed[-1] + 1:] and all("not run" in m for m in messages[timed[-1] + 1:])


def test_tasks_come_back_in_their_own_order_whatever_order_they_ran_in():
    tasks = list(range(12))
    assert run_tasks(lambda t: t * t, tasks, jobs=2, costs=[t % 5 for t in tasks]) == [t * t for t in tasks]
    assert run_tasks(lambda t: t + 1, tasks, jobs=1) == list(range(1, 13))


def test_a_worker_that_dies_leaves_its_task_to_this_process():
    import os

    parent = os.getpid()

    def fn(t):
        if t == 3 and os.getpid() != parent:
            os._exit(1)  # a submission ending its process
        return t
    assert run_tasks(fn, list(range(6)), jobs=2) == list(range(6))
