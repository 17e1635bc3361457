"""The whole grader on the broken-submission corpus: each bug costs points in exactly the
component it breaks, through the check meant to catch it, with a message naming the problem.

Scenes are the bundled ones with at most MAX_STEPS steps, so the suite stays quick; the
cantilever and pendulum are graded in test_reference_scores_full_marks_on_every_scene.
"""
import json
import time

import pytest

from massspring.grader.status import NOT_IMPLEMENTED, PASSED, TIMED_OUT
from massspring.grader import runner
from massspring.grader.runner import STRIKES, components_exercised, grade, reference_runs, reference_submission
from massspring.grader.worker.submission import load_submission
from massspring.reference.contract import COMPONENT_NAMES
from tests.conftest import SUBMISSIONS

MAX_STEPS = 1000
REPO = SUBMISSIONS.parents[1]


@pytest.fixture(scope="session")
def all_runs():
    runs, problems = reference_runs(REPO / "assets")  # every .xml, the demos and hard cases too
    assert len(problems) == 2, problems  # a demo too long to grade, and a scene with no step to grade
    assert any("long_run.xml" in p and "more than the cap of 200000" in p for p in problems)
    assert any("coincident_particles.xml" in p and "no step can be graded" in p for p in problems)
    return runs


@pytest.fixture(scope="session")
def runs(all_runs):
    return [r for r in all_runs if r.steps <= MAX_STEPS]


@pytest.fixture(scope="session")
def short_runs(runs):
    """The scenes of at most 200 steps: enough for a bug whose expected checks are property checks."""
    return [r for r in runs if r.steps <= 200]


def corpus(crash=None):
    for folder in sorted(SUBMISSIONS.iterdir()):
        path = folder / "expected.json"
        if path.is_file():
            expected = json.loads(path.read_text())
            if crash is None or bool(expected.get("crash")) == crash:
                yield pytest.param(folder, expected, id=folder.name)


def scores(report):
    return {c: report.component_score(c) for c in COMPONENT_NAMES}


@pytest.fixture(scope="module")
def reference_report(all_runs):
    """The reference solution graded on every bundled scene (read, never changed, by the tests)."""
    return grade(reference_submission(), all_runs, free_run=False)


def test_reference_scores_full_marks_on_every_scene(reference_report):
    report = reference_report
    failed = [(r.name, r.outcome.message) for r in report.results if not r.outcome.passed]
    assert failed == []
    assert report.score == pytest.approx(100.0)


def test_correct_solution_scores_full_marks(runs):
    report = grade(load_submission(SUBMISSIONS / "correct"), runs)
    assert [(r.name, r.outcome.message) for r in report.results if not r.outcome.passed] == []
    assert report.score == pytest.approx(report.max_score) == pytest.approx(100.0)
    assert report.notes and "free-running" in report.notes[0]


def test_unedited_template_grades_cleanly_to_zero(runs):
    report = grade(load_submission(REPO / "student_template"), runs, free_run=False)
    assert report.score == 0.0
    assert {r.outcome.status for r in report.results} == {NOT_IMPLEMENTED}
    assert all("not implemented yet" in r.outcome.message for r in report.results)


@pytest.mark.parametrize("folder,expected", list(corpus(crash=False)))
def test_bug_costs_points_in_its_component(short_runs, folder, expected):
    """Only the broken component is graded here: the others are byte-identical to the correct
    solution (test_corpus checks that), which scores full marks. The checks expected to catch
    each bug are property checks (test_corpus), so the short scenes are enough."""
    broken = expected["component"]
    report = grade(load_submission(folder), short_runs, free_run=False, components=(broken,))
    got, out_of = report.component_score(broken)
    assert got < out_of, f"{folder.name}: {broken} kept full marks"
    failed = [r for r in report.results if r.component == broken and not r.outcome.passed]
    failed_checks = {r.name for r in failed}
    assert failed_checks & set(expected["checks"]), (folder.name, failed_checks)
    assert any(expected["message"] in r.outcome.message for r in failed), folder.name


def test_scene_failure_names_step_particle_and_forces(runs):
    report = grade(load_submission(SUBMISSIONS / "spring_sign_flipped"), runs, free_run=False)
    scene = next(r for r in report.results if r.kind == "scene" and not r.outcome.passed)
    message = scene.outcome.message
    assert "step 1 " in message and "particle" in message and "spring" in message
    assert "expected" in message and "got" in message


def test_scene_check_attributes_each_component(reference_report, all_runs):
    """A scene with springs and symplectic Euler is run once for each of the two."""
    report = reference_report  # every scene, so this one too
    name = "scene SpringTests/test00symplectic"
    assert {r.component for r in report.results if r.name == name} == {"SpringForce", "SymplecticEuler"}
    run = next(r for r in all_runs if r.name == "GravityTests/test00explicit")
    assert components_exercised(run) == ["GravitationalForce"]


@pytest.mark.parametrize("name", ["syntax_error", "wrong_class_name"])
def test_unloadable_file_scores_zero_for_its_component_only(runs, name):
    expected = json.loads((SUBMISSIONS / name / "expected.json").read_text())
    report = grade(load_submission(SUBMISSIONS / name), runs, free_run=False)
    got = scores(report)
    assert got[expected["component"]][0] == 0
    load = next(r for r in report.results if r.kind == "load")
    assert expected["message"] in load.outcome.message
    assert sum(g for g, _ in got.values()) == pytest.approx(100 - got[expected["component"]][1])


def test_crashing_submissions_never_break_the_grader(runs, monkeypatch):
    monkeypatch.setattr(runner, "PROPERTY_LIMIT", 1.0)  # CPU seconds: the endless loop's two strikes
    short = [r for r in runs if r.steps <= 200][:4]
    for name in ("raises_in_method", "returns_nan", "endless_loop", "prints_megabytes"):
        expected = json.loads((SUBMISSIONS / name / "expected.json").read_text())
        report = grade(load_submission(SUBMISSIONS / name), short, free_run=False)
        mine = [r for r in report.results if r.component == expected["component"]]
        if expected.get("expect_pass"):
            assert all(r.outcome.passed for r in mine), name
            assert any(expected["message"] in r.outcome.output for r in mine), name
            assert max(len(r.outcome.output) for r in mine) < 10_000
        else:
            assert any(expected["message"] in r.outcome.message for r in mine if not r.outcome.passed), name
        if name == "endless_loop":  # STRIKES time-outs, then the component's other checks are skipped
            assert sum(r.outcome.status == TIMED_OUT and "not run" not in r.outcome.message for r in mine) == STRIKES
            assert all("CPU time limit" in r.outcome.message for r in mine if r.outcome.status == TIMED_OUT
                       and "not run" not in r.outcome.message)
        others = [r for r in report.results if r.component != expected["component"]]
        assert all(r.outcome.passed for r in others), name


def test_time_limits_are_cpu_time_with_a_wall_clock_backstop():
    from massspring.grader.checks.guard import CPU, WALL, TimeLimit, guarded

    def spin():
        while True:
            pass

    busy = guarded(spin, TimeLimit(cpu=0.5, wall=60.0))
    assert busy.status == TIMED_OUT and busy.timeout == CPU and "CPU time limit of 0.5 s" in busy.message
    asleep = guarded(lambda: time.sleep(60), TimeLimit(cpu=0.5, wall=1.0))  # sleeping uses no CPU time
    assert asleep.status == TIMED_OUT and asleep.timeout == WALL and "wall-clock backstop of 1 s" in asleep.message
    # a fake CPU clock that does not advance: only the wall clock can end the check
    frozen = guarded(spin, TimeLimit(cpu=0.5, wall=1.0), cpu_clock=lambda: 0.0)
    assert frozen.timeout == WALL


def test_one_slow_check_does_not_cost_the_components_other_checks(monkeypatch):
    from massspring.grader.checks.guard import TimeLimit

    class Once:  # the first add_gradient call spins until its check's CPU time is up; later ones are fine
        spun = False

    class SlowFirstDrag:
        def __init__(self, b):
            self.b = b

        def energy(self, x, v, m):
            return 0.0

        def add_gradient(self, x, v, m, grad):
            if not Once.spun:
                Once.spun = True
                while True:
                    pass
            grad += self.b * v

    submission = reference_submission()
    submission.classes["DragDampingForce"] = SlowFirstDrag
    report = grade(submission, [], free_run=False, components=("DragDampingForce",), limit=TimeLimit(0.5, 60.0))
    statuses = [r.outcome.status for r in report.results]
    assert statuses.count(TIMED_OUT) == 1 and statuses.count(PASSED) == len(statuses) - 1, statuses
