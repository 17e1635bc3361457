"""Composing the candidate's steps from the student's numbers and the stored reference numbers."""
import numpy as np
import pytest

from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.runner import components_exercised, grade, reference_submission
from massspring.grader.oracle.scene_checks import compare_steps
from massspring.grader.oracle.scene_steps import LocalEvaluator, candidate_steps, chunk_bounds, integrate, masses
from massspring.grader.worker.submission import load_submission
from massspring.reference.components import REFERENCE, build_scene
from massspring.reference.simulation import make_integrator, settings_for
from tests.conftest import SUBMISSIONS


def test_chunks_grow_and_cover_every_step():
    bounds = chunk_bounds(5000, 60)
    assert bounds[0] == (0, 1) and bounds[1] == (1, 8) and bounds[-1][1] == 5000
    assert all(a == b for (_, a), (b, _) in zip(bounds, bounds[1:]))
    assert max(b - a for a, b in chunk_bounds(10 ** 6, 20000)) * 20000 * 8 <= 4 << 20
    assert chunk_bounds(0, 4) == []


@pytest.mark.parametrize("rule", ["explicit-euler", "symplectic-euler"])
def test_integrate_is_the_reference_step_bit_for_bit(small_runs, rule):
    run = next(r for r in small_runs if r.spec.integrator == rule and r.spec.fixed.any()) if any(
        r.spec.integrator == rule and r.spec.fixed.any() for r in small_runs) else \
        next(r for r in small_runs if r.spec.integrator == rule)
    scene = build_scene(run.spec, REFERENCE)
    _, inverse, fixed = masses(run.spec)
    for k in (0, run.graded_steps - 1):
        scene.x[:], scene.v[:] = run.x[k], run.v[k]
        grad = scene.grad_u()
        make_integrator(rule, REFERENCE).step(scene, settings_for(run.spec).dt)
        x1, v1 = integrate(rule, run.x[k:k + 1], run.v[k:k + 1], grad[None], inverse, fixed, settings_for(run.spec).dt)
        assert np.array_equal(x1[0], scene.x) and np.array_equal(v1[0], scene.v)


def test_the_reference_reproduces_its_own_frames(small_runs):
    evaluator = LocalEvaluator(reference_submission().classes)
    for run in small_runs:
        for component in components_exercised(run):
            info = compare_steps(run, candidate_steps(run, component, evaluator, "ref"), "ref")
            assert info["max_position_residual"] < 1e-12 and info["steps_graded"] == run.graded_steps


def test_hidden_feedback_names_the_step_but_no_state(small_runs):
    hidden = [r for r in small_runs if r.name.startswith("SpringTests")]
    report = grade(load_submission(SUBMISSIONS / "spring_sign_flipped"), hidden, hidden=True, free_run=False)
    failed = [r for r in report.results if r.kind == "scene" and not r.outcome.passed]
    assert failed and all(r.visibility == "after_published" for r in failed)
    for r in failed:
        message = r.outcome.message
        assert "step 1 " in message and "hidden" in message and "opposite way" in message
        assert "expected (" not in message and "got (" not in message
        run = next(x for x in hidden if x.name in r.name)
        for value in np.concatenate([run.x[1], run.v[1]]):  # no reference number appears
            if value != 0:
                assert f"{value:.6g}" not in message


def test_hidden_scenes_hide_what_the_code_printed_and_raised(small_runs, tmp_path):
    folder = tmp_path / "leaky"
    folder.mkdir()
    for f in (SUBMISSIONS / "correct").glob("*.py"):
        (folder / f.name).write_text(f.read_text())
    (folder / "symplectic_euler.py").write_text(
        "class SymplecticEuler:\n    def step(self, scene, dt):\n        print('LEAK', list(scene.x))\n"
        "        raise ValueError('LEAK %r' % list(scene.x))\n")
    runs = [r for r in small_runs if r.spec.integrator == "symplectic-euler"][:2]
    report = grade(load_submission(folder), runs, hidden=True, free_run=False, components=("SymplecticEuler",))
    scenes = [r for r in report.results if r.kind == "scene"]
    assert scenes and all("raised ValueError" in r.outcome.message for r in scenes)
    for r, run in zip(scenes, runs):  # the message quotes the student's line, never the values
        text = r.outcome.message + r.outcome.output
        assert "LEAK [" not in text and repr(float(run.x[0][0])) not in text


def test_calling_grad_u_after_moving_is_explained(small_runs, tmp_path):
    folder = tmp_path / "late"
    folder.mkdir()
    (folder / "symplectic_euler.py").write_text(
        "class SymplecticEuler:\n    def step(self, scene, dt):\n        scene.x += dt * scene.v\n"
        "        scene.v -= dt * scene.grad_u() / scene.m\n")
    runs = [r for r in small_runs if r.spec.integrator == "symplectic-euler" and r.x[0].any() and r.v[0].any()][:1]
    report = grade(load_submission(folder), runs, free_run=False, components=("SymplecticEuler",))
    scene = next(r for r in report.results if r.kind == "scene")
    assert not scene.outcome.passed and "grad_u() after changing scene.x" in scene.outcome.message


def test_a_wrong_step_before_a_crash_is_what_is_reported(small_runs):
    run = next(r for r in small_runs if r.name == "SpringTests/test00symplectic")

    class WrongThenCrash:
        calls = 0

        def __init__(self, endpoints, k, l0, b=0.0):
            self.endpoints = endpoints

        def add_gradient(self, x, v, m, grad):
            WrongThenCrash.calls += 1
            if WrongThenCrash.calls > 3:
                raise RuntimeError("late crash")
            grad[0] += 1.0
    evaluator = LocalEvaluator({"SpringForce": WrongThenCrash})
    with pytest.raises(CheckFailed, match="step 1 "):
        compare_steps(run, candidate_steps(run, "SpringForce", evaluator, "w"), "w")
