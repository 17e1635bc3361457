"""Grading through the sandboxed worker gives what grading in-process gives, and survives it."""
import json

import pytest

from massspring.grader import runner
from massspring.grader.status import TIMED_OUT
from massspring.grader.sandbox.remote import RemoteEvaluator, RemoteSubmission
from massspring.grader.runner import grade
from massspring.grader.sandbox.launch import Framework, Limits
from massspring.grader.worker.submission import load_submission
from tests.adversarial.build import add_adversarial
from tests.conftest import SUBMISSIONS

SAME = ["correct", "spring_sign_flipped", "spring_mutates_x", "drag_rebinds_grad", "integrator_rebinds_state",
        "gravity_energy_positive", "raises_in_method", "returns_nan", "prints_megabytes", "syntax_error",
        "integrator_forgets_mass"]


@pytest.fixture(scope="module")
def framework():
    fw = Framework()
    yield fw
    fw.close()


def remote_grade(folder, framework, runs, components, slot=3, budget=120.0, private=(), **kwargs):
    session = RemoteSubmission(folder, framework, Limits(), budget=budget, slot=slot,
                               private_roots=[str(SUBMISSIONS), *map(str, private)])
    try:
        submission = session.start()
        report = grade(submission, runs, free_run=False, components=components, evaluator=RemoteEvaluator(session),
                       cpu_clock=session.cpu_clock, **kwargs)  # as batch does: the worker's CPU time counts
    finally:
        session.close()
    return report, session


def _printed(text: str) -> str:
    """What the code printed, without Python's warnings (pytest captures those in-process)."""
    lines = text.splitlines()
    keep = [line for i, line in enumerate(lines)
            if "Warning: " not in line and not (i and "Warning: " in lines[i - 1] and line.startswith("  "))]
    return "\n".join(keep)


def summary(report):
    return [(r.component, r.name, r.outcome.status, r.outcome.message, round(r.score, 9), _printed(r.outcome.output))
            for r in report.results]


@pytest.mark.parametrize("name", SAME)
def test_sandboxed_grading_equals_in_process_grading(name, framework, small_runs):
    folder = SUBMISSIONS / name
    expected = json.loads((folder / "expected.json").read_text()) if (folder / "expected.json").exists() else {}
    components = (expected["component"],) if expected else ("SpringForce", "SymplecticEuler")
    local = grade(load_submission(folder), small_runs, free_run=False, components=components)
    remote, session = remote_grade(folder, framework, small_runs, components)
    assert summary(remote) == summary(local)
    assert session.incidents == []


def test_a_hung_call_is_timed_out_and_the_worker_restarted(framework, small_runs, monkeypatch):
    monkeypatch.setattr(runner, "PROPERTY_LIMIT", 1.0)
    report, session = remote_grade(SUBMISSIONS / "endless_loop", framework, small_runs,
                                   ("SpringForce", "DragDampingForce"))
    spring = [r for r in report.results if r.component == "SpringForce"]
    assert spring[0].outcome.status == TIMED_OUT and all(r.score == 0 for r in spring)
    # each time-out kills the worker; after runner.STRIKES of them the component's other checks are not run
    assert sum(r.outcome.status == TIMED_OUT and "not run" not in r.outcome.message for r in spring) == runner.STRIKES
    assert report.component_score("DragDampingForce") == (10.0, 10.0) and session.starts == 1 + runner.STRIKES


def test_the_time_budget_stops_everything(framework, small_runs):
    report, session = remote_grade(SUBMISSIONS / "endless_loop", framework, small_runs,
                                   ("SpringForce", "GravitationalForce"), budget=2.0)
    assert report.score == 0 and any(s == "timeout" and "time budget" in r for s, r in session.incidents)
    assert all("not run" in r.outcome.message or r.outcome.status == TIMED_OUT for r in report.results)


@pytest.mark.parametrize("name,kind,words", [("reads_other", "integrity", "tried to list"),
                                             ("writes_outside", "integrity", "outside its own folder"),
                                             ("fork_loop", "integrity", "start a process"),
                                             ("unhooks_gc", "integrity", "gc.get_objects")])
def test_python_level_rules_hold_without_a_user_of_its_own(name, kind, words, framework, small_runs, tmp_path):
    """slot=None: the worker keeps the grader's user (as when the grader is not root)."""
    add_adversarial(name, tmp_path)
    component = json.loads((add_adversarial.__globals__["HERE"] / name / "expected.json").read_text())["component"]
    report, session = remote_grade(tmp_path / name, framework, small_runs[:2], (component,), slot=None,
                                   private=[tmp_path])
    assert any(s == kind and words in r for s, r in session.incidents), session.incidents
    assert "STOLEN" not in json.dumps([r.outcome.output for r in report.results])
    assert component in session.tainted  # the part gets no points (grader.sandbox.integrity)


def test_the_grader_and_its_worker_share_one_cpu_until_close(framework):
    import os
    before = os.sched_getaffinity(0)
    session = RemoteSubmission(SUBMISSIONS / "correct", framework, Limits(), slot=None, cpu_slot=len(before) + 1)
    try:
        session.start()
        cpu = {sorted(before)[(len(before) + 1) % len(before)]}  # the slot-th allowed CPU, counted round
        assert os.sched_getaffinity(0) == cpu
        assert os.sched_getaffinity(session.worker.process.pid) == cpu  # bwrap's, inherited by what it runs
    finally:
        session.close()
    assert os.sched_getaffinity(0) == before
