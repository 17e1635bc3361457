"""The candidate's steps in a scene check, composed from the student's numbers and the reference's.

For a force component C (say SpringForce) at reference frame k the scene's gradient is built
the way a scene's ``grad_u`` builds it, kind by kind in FORCE_ORDER: the reference's stored
gradients of the kinds before C, then the student's C objects adding into that array in
place, then the stored gradients of the kinds after C. The scene's own integrator rule
(explicit or symplectic Euler, written out here exactly as reference/explicit_euler.py and
reference/symplectic_euler.py compute it) then gives the candidate's next state. For the
SymplecticEuler component the student's ``step`` runs on a ReplayScene whose ``grad_u()`` is
the stored total gradient at frame k.

Only the student's part runs student code, through an *evaluator*: ``LocalEvaluator`` calls
the classes in this process (``massspring grade``); ``grader.remote.RemoteEvaluator`` asks the
sandboxed worker (``massspring batch``). Both run grader.evaluate, so they return the same
numbers and the scores agree. Frames go out in chunks that grow (1, 7, 56, ... frames), so a
wrong submission is stopped after a few frames and a correct one costs few round trips.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.motion import free_inverse_mass
from massspring.reference.simulation import settings_for

from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.worker.evaluate import OFF_FRAME, RAISED, STATE, ForceFrames, IntegratorFrames, ReplayScene, student_forces
from massspring.grader.oracle.scene_checks import FORCE_ORDER, ReferenceRun, fold_gradients

STEP_RULES = ("explicit-euler", "symplectic-euler")  # scene integrators a force component is graded with
CHUNK_BYTES = 4 << 20  # largest chunk of one (frames, 2N) array sent at once
FIRST_CHUNKS = (1, 7, 56, 448)


def chunk_bounds(graded: int, dofs: int) -> list[tuple[int, int]]:
    """(a, b) frame ranges covering 0..graded: growing, then as large as CHUNK_BYTES allows."""
    cap = max(1, CHUNK_BYTES // max(8 * dofs, 1))
    bounds, a = [], 0
    sizes = iter(FIRST_CHUNKS)
    while a < graded:
        size = min(next(sizes, cap), cap)
        bounds.append((a, min(a + size, graded)))
        a = bounds[-1][1]
    return bounds


def force_params(spec, component: str) -> dict:
    """The plain parameters a scene builds ``component``'s objects from."""
    if component == "SpringForce":
        return {"endpoints": np.asarray(spec.spring_endpoints, dtype=np.intp), "k": np.asarray(spec.spring_k, float),
                "l0": np.asarray(spec.spring_l0, float), "b": np.asarray(spec.spring_b, float)}
    if component == "GravitationalForce":
        return {"pairs": np.asarray(spec.gravitation_pairs, dtype=np.intp), "G": np.asarray(spec.gravitation_G, float)}
    if component == "DragDampingForce":
        return {"b": np.asarray(spec.drag, float)}
    raise ValueError(component)


def masses(spec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(m, 1/m with 0 on fixed entries, fixed entries), as reference.scene.Scene has them."""
    m = np.repeat(spec.mass.astype(np.float64), 2)
    inverse, fixed_dofs = free_inverse_mass(m, spec.fixed)
    return m, inverse, fixed_dofs


def integrate(rule: str, x, v, grad, inverse, fixed_dofs, dt: float):
    """Next (x, v) rows from rows of x, v and gradU, operation for operation as the reference."""
    if rule == "symplectic-euler":
        a = grad * inverse
        a *= -dt
        v1 = v + a
        hv = v1 * dt
        hv[:, fixed_dofs] = 0.0
        return x + hv, v1
    if rule == "explicit-euler":
        hv = v * dt
        hv[:, fixed_dofs] = 0.0
        a = grad * inverse
        a *= -dt
        return x + hv, v + a
    raise ValueError(f"no step rule for {rule}")


def problem(failure, who: str):
    """The exception a Failure from grader.evaluate stands for, or None."""
    if failure is None:
        return None
    if failure.kind == RAISED:
        return failure.exc
    if failure.kind == STATE:
        return CheckFailed(f"{who} left scene.{failure.name} with shape {failure.shape}; expected a flat array of "
                           f"length 2N. Update scene.{failure.name} in place.")
    if failure.kind == OFF_FRAME:
        return CheckFailed(f"{who}: step called scene.grad_u() after changing scene.x or scene.v. Symplectic Euler "
                           "needs the forces only at the state the step starts from, and that is the only state the "
                           "grader has them for: compute F = -scene.grad_u() once, first, then update v and x.")
    raise ValueError(failure.kind)


def force_steps(run: ReferenceRun, component: str, evaluator, who: str):
    """The candidate's steps with the student's ``component`` and the reference for the rest."""
    kinds = [k for k in FORCE_ORDER if k in run.grads]
    before, after = kinds[:kinds.index(component)], kinds[kinds.index(component) + 1:]
    settings = settings_for(run.spec)
    _, inverse, fixed_dofs = masses(run.spec)
    frames = evaluator.force(component, run)
    try:
        for a, b in chunk_bounds(run.graded_steps, run.x.shape[1]):
            prior = fold_gradients(run, before, a, b) if before else None
            grad, x, v, failure = frames.evaluate(run.x[a:b], run.v[a:b], prior)
            n = len(grad)
            for kind in after:
                grad = grad + run.grads[kind][a:a + n]
            x1, v1 = integrate(settings.integrator, x, v, grad, inverse, fixed_dofs, settings.dt)
            yield a, x1, v1, problem(failure, who)
            if failure is not None:
                return
    finally:
        frames.close()


def integrator_steps(run: ReferenceRun, evaluator, who: str):
    """The student's integrator stepping from each frame with the reference's forces."""
    total = run.total_gradient()
    frames = evaluator.integrator(run)
    try:
        for a, b in chunk_bounds(run.graded_steps, run.x.shape[1]):
            x1, v1, failure = frames.evaluate(run.x[a:b], run.v[a:b], total[a:b])
            yield a, x1, v1, problem(failure, who)
            if failure is not None:
                return
    finally:
        frames.close()


def candidate_steps(run: ReferenceRun, component: str, evaluator, who: str):
    if component == "SymplecticEuler":
        return integrator_steps(run, evaluator, who)
    return force_steps(run, component, evaluator, who)


class _Local:
    def __init__(self, frames):
        self.evaluate = frames.evaluate

    def close(self) -> None:
        pass


class LocalEvaluator:
    """Student classes run in this process (``massspring grade``)."""

    def __init__(self, classes: dict):
        self.classes = classes

    def force(self, component: str, run: ReferenceRun):
        m, _, _ = masses(run.spec)
        objects = student_forces(self.classes[component], component, force_params(run.spec, component))
        return _Local(ForceFrames(objects, m))

    def integrator(self, run: ReferenceRun):
        m, _, _ = masses(run.spec)
        integrator = self.classes["SymplecticEuler"]()
        return _Local(IntegratorFrames(integrator, ReplayScene(m, run.spec.fixed), settings_for(run.spec).dt))
