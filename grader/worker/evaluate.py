"""What a submission computes at the reference frames of one scene, frame by frame.

The scene checks never let a student's class compute a whole step with the reference around
it. Instead the student's class computes only its own numbers at every reference frame, and
the grader (scene_steps) composes them with the stored reference numbers of everything else.
This module is the student-facing half: it runs in-process for ``massspring grade`` and
inside the sandbox worker for ``massspring batch``, so both compute the same numbers the same
way. It imports numpy only: the worker has no reference solution to import.

- :class:`ForceFrames` holds a scene's student force objects (one per spring or pair, or one
  vectorized object) and the scene's own x, v, m arrays; at each frame it sets x and v to the
  reference frame, lets every object add into a fresh grad (starting from what the forces
  built before it added), and records grad and x, v afterwards (a force may change them).
- :class:`ReplayScene` is what a student integrator steps: the contract's x, v, m, fixed and
  ``grad_u()``, which returns the reference's forces at the frame being stepped from.

A failure is returned, not raised, as a :class:`Failure` after the frames that completed, so
the caller can first compare those (a wrong step before a crash is what the student sees).
"""
from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy

# The numpy functions used here, bound now: in the worker a submission may replace numpy's
# own (monkeypatching), which must change its own numbers only, never this bookkeeping.
np = SimpleNamespace(**{name: getattr(numpy, name) for name in (
    "ndarray", "float64", "array", "zeros", "empty", "array_equal", "repeat", "flatnonzero", "errstate", "dot")})

RAISED, STATE, OFF_FRAME = "raised", "state", "off-frame"


@dataclass
class Failure:
    kind: str  # RAISED (the student's code raised ``exc``), STATE, OFF_FRAME
    exc: BaseException | None = None
    name: str = ""  # STATE: which attribute ("x" or "v")
    shape: str = ""  # STATE: what it holds instead of a flat array


class OffFrame(Exception):
    """``grad_u()`` was called at a state other than the reference frame being stepped from."""


def pair_forces(cls, endpoints, *params) -> list:
    """One object for all pairs if ``cls.vectorized``, else one per pair with plain scalars
    (the student signature, e.g. ``SpringForce((i, j), k, l0, b)``)."""
    if getattr(cls, "vectorized", False):
        return [cls(endpoints, *params)]
    return [cls((int(e[0]), int(e[1])), *(float(p[s]) for p in params)) for s, e in enumerate(endpoints)]


def student_forces(cls, component: str, params: dict) -> list:
    """The objects a scene builds of one student force class, from its plain parameters."""
    if component == "SpringForce":
        return pair_forces(cls, params["endpoints"], params["k"], params["l0"], params["b"])
    if component == "GravitationalForce":
        return pair_forces(cls, params["pairs"], params["G"])
    if component == "DragDampingForce":
        return [cls(float(b)) for b in params["b"]]
    raise ValueError(f"not a student force: {component}")


class ForceFrames:
    """A scene's objects of one force kind, evaluated at reference frames."""

    def __init__(self, objects: list, m: np.ndarray):
        self.objects = objects
        self.m = np.array(m, dtype=np.float64)
        self.x = np.zeros(len(self.m))
        self.v = np.zeros(len(self.m))

    def evaluate(self, X: np.ndarray, V: np.ndarray, prior: np.ndarray | None):
        """(grad, x after, v after, failure) for frames X[i], V[i]; rows stop at a failure."""
        n, dofs = X.shape
        grads, xs, vs = np.empty((n, dofs)), np.empty((n, dofs)), np.empty((n, dofs))
        for i in range(n):
            self.x[:] = X[i]
            self.v[:] = V[i]
            grad = np.zeros(dofs) if prior is None else prior[i].copy()
            try:
                for force in self.objects:
                    force.add_gradient(self.x, self.v, self.m, grad)
            except BaseException as exc:  # the caller re-raises it after comparing rows < i
                return grads[:i], xs[:i], vs[:i], Failure(RAISED, exc)
            grads[i], xs[i], vs[i] = grad, self.x, self.v
        return grads, xs, vs, None


class ReplayScene:
    """The scene a student ``SymplecticEuler.step`` receives in scene checks.

    x, v: (2N,) float64, updated in place by the integrator; m: (2N,); fixed: (N,) bool;
    ``grad_u()``: a new (2N,) array, the reference's gradU at the frame being stepped from.
    """

    def __init__(self, m: np.ndarray, fixed: np.ndarray):
        self.m = np.array(m, dtype=np.float64)
        self.fixed = np.array(fixed, dtype=bool)
        self.x = np.zeros(len(self.m))
        self.v = np.zeros(len(self.m))
        self.t = 0.0
        self._frame = (self.x.copy(), self.v.copy(), np.zeros(len(self.m)))
        self.off_frame = False

    @property
    def num_particles(self) -> int:
        return len(self.fixed)

    def grad_u(self) -> np.ndarray:
        x, v, grad = self._frame
        if np.array_equal(self.x, x) and np.array_equal(self.v, v):
            return grad.copy()
        self.off_frame = True
        raise OffFrame("scene.grad_u() was called after scene.x or scene.v changed; the forces are "
                       "known only at the state the step starts from")

    def kinetic_energy(self) -> float:
        return 0.5 * float(np.dot(self.m * self.v, self.v))


def _shape_of(a) -> str:
    return str(getattr(a, "shape", type(a).__name__))


class IntegratorFrames:
    """One student integrator object stepping one :class:`ReplayScene` from reference frames."""

    def __init__(self, integrator, scene: ReplayScene, dt: float):
        self.integrator, self.scene, self.dt = integrator, scene, float(dt)

    def evaluate(self, X: np.ndarray, V: np.ndarray, G: np.ndarray):
        """(x', v', failure) stepping from frames X[i], V[i] with reference gradients G[i]."""
        n, dofs = X.shape
        xs, vs = np.empty((n, dofs)), np.empty((n, dofs))
        scene = self.scene
        for i in range(n):
            try:
                scene.x[:] = X[i]
                scene.v[:] = V[i]
            except BaseException as exc:
                return xs[:i], vs[:i], Failure(RAISED, exc)
            scene._frame = (X[i], V[i], G[i])
            scene.off_frame = False
            try:
                self.integrator.step(scene, self.dt)
            except BaseException as exc:
                failure = Failure(OFF_FRAME) if scene.off_frame else Failure(RAISED, exc)
                return xs[:i], vs[:i], failure
            if scene.off_frame:
                return xs[:i], vs[:i], Failure(OFF_FRAME)
            for name in ("x", "v"):
                a = getattr(scene, name)
                if not isinstance(a, np.ndarray) or a.shape != (dofs,):
                    return xs[:i], vs[:i], Failure(STATE, name=name, shape=_shape_of(a))
            try:
                xs[i], vs[i] = scene.x, scene.v
            except BaseException as exc:  # e.g. a complex or object array
                return xs[:i], vs[:i], Failure(RAISED, exc)
        return xs, vs, None


__all__ = ["Failure", "RAISED", "STATE", "OFF_FRAME", "OffFrame", "pair_forces", "student_forces",
           "ForceFrames", "ReplayScene", "IntegratorFrames"]
