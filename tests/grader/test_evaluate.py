"""grader.evaluate: the student's numbers at reference frames, as a scene would compute them."""
import numpy as np
import pytest

from massspring.grader.worker.evaluate import OFF_FRAME, RAISED, STATE, ForceFrames, IntegratorFrames, ReplayScene, student_forces
from massspring.grader.worker.submission import load_submission
from tests.conftest import SUBMISSIONS

CORRECT = load_submission(SUBMISSIONS / "correct").classes
X = np.array([[0.0, 0.0, 1.5, 0.0], [0.0, 0.0, 2.0, 0.5]])
V = np.array([[0.0, 0.0, 0.0, 1.0], [0.1, 0.0, 0.0, 0.0]])
M = np.array([1.0, 1.0, 2.0, 2.0])


def spring(k=10.0, l0=1.0, b=0.0):
    params = {"endpoints": np.array([[0, 1]]), "k": np.array([k]), "l0": np.array([l0]), "b": np.array([b])}
    return student_forces(CORRECT["SpringForce"], "SpringForce", params)


def test_forces_add_into_the_prior_gradient():
    frames = ForceFrames(spring(), M)
    prior = np.array([[1.0, 2.0, 3.0, 4.0]] * 2)
    grad, x, v, failure = frames.evaluate(X, V, prior)
    alone, _, _, _ = frames.evaluate(X, V, None)
    assert failure is None and np.allclose(grad - prior, alone)
    assert np.array_equal(x, X) and np.array_equal(v, V)


def test_a_force_that_changes_x_is_recorded():
    class Mutates:
        def __init__(self, *a):
            pass

        def add_gradient(self, x, v, m, grad):
            x[0] += 1.0
    frames = ForceFrames([Mutates()], M)
    _, x, _, _ = frames.evaluate(X, V, None)
    assert np.array_equal(x[:, 0], X[:, 0] + 1.0)


def test_a_raise_returns_the_frames_before_it():
    class Second:
        calls = 0

        def add_gradient(self, x, v, m, grad):
            Second.calls += 1
            if Second.calls == 2:
                raise ValueError("boom")
    grad, x, v, failure = ForceFrames([Second()], M).evaluate(X, V, None)
    assert len(grad) == len(x) == 1 and failure.kind == RAISED and str(failure.exc) == "boom"


def test_replay_scene_gives_the_reference_forces_at_the_frame_only():
    scene = ReplayScene(M, np.array([False, True]))
    G = np.array([[1.0, 1.0, 1.0, 1.0]] * 2)
    x1, v1, failure = IntegratorFrames(CORRECT["SymplecticEuler"](), scene, 0.1).evaluate(X, V, G)
    assert failure is None
    assert np.allclose(v1[:, :2], V[:, :2] - 0.1 * G[:, :2] / M[:2]) and np.array_equal(x1[:, 2:], X[:, 2:])

    class Late:
        def step(self, scene, dt):
            scene.x += dt * scene.v
            scene.grad_u()
    _, _, failure = IntegratorFrames(Late(), ReplayScene(M, [False, False]), 0.1).evaluate(X + 0, V + 1, G)
    assert failure.kind == OFF_FRAME


def test_an_integrator_that_replaces_the_state_is_a_state_failure():
    class Rebinds:
        def step(self, scene, dt):
            scene.v = scene.v[:2].copy()
    _, _, failure = IntegratorFrames(Rebinds(), ReplayScene(M, [False, False]), 0.1).evaluate(X, V, np.zeros_like(X))
    assert failure.kind == STATE and failure.name == "v" and failure.shape == "(2,)"


def test_monkeypatched_numpy_does_not_change_the_bookkeeping(monkeypatch):
    monkeypatch.setattr(np, "array_equal", lambda *a, **k: False)
    monkeypatch.setattr(np, "zeros", lambda *a, **k: None)
    x1, v1, failure = IntegratorFrames(CORRECT["SymplecticEuler"](), ReplayScene(M, [False, False]), 0.1) \
        .evaluate(X, V, np.zeros_like(X))
    assert failure is None


@pytest.mark.parametrize("vectorized", [False, True])
def test_pair_forces_follow_the_vectorized_flag(vectorized):
    built = []

    class Cls:
        def __init__(self, *args):
            built.append(args)
    Cls.vectorized = vectorized
    params = {"pairs": np.array([[0, 1], [1, 2]]), "G": np.array([1.0, 2.0])}
    student_forces(Cls, "GravitationalForce", params)
    if vectorized:
        assert len(built) == 1 and built[0][0] is params["pairs"]
    else:
        assert built == [((0, 1), 1.0), ((1, 2), 2.0)] and type(built[0][1]) is float
