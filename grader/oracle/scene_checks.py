"""Scene checks: a submission's steps against the reference's, the course oracle's way.

From every reference frame k the candidate (the reference with one student class swapped
in) takes one step, which is compared with reference frame k + 1. The candidate's steps are
composed by grader.scene_steps from the student class's own numbers at each frame and the
reference's stored ones for everything else, so grading needs only a ReferenceRun (frames and
per-force gradients), never the reference solution's code. Per particle the residual
is the Euclidean norm of the position difference (and separately of the velocity
difference). A scene passes when every single residual is < 1e-10 and the accumulated
residuals (summed over particles and steps) are < 1e-6 (FOSSSIM.md). Restarting every step
from the reference means chaotic divergence never fails a correct solution, and a wrong one
is caught at its first wrong step, which is what the feedback names.

Frames after the reference itself leaves the range where absolute tolerances make sense
(non-finite, or larger than ``MAGNITUDE_LIMIT``: explicit Euler blowing up on a stiff scene)
are not graded; the result says so.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from massspring.reference.components import REFERENCE, Components, build_forces, build_scene
from massspring.reference.scene_file import SceneSpec
from massspring.reference.simulation import make_integrator, settings_for

from massspring.grader.checks.check_failed import CheckFailed

MAX_RESIDUAL = 1e-10
MAX_ACCUMULATED = 1e-6
MAGNITUDE_LIMIT = 1e3  # beyond it, round-off alone (eps * |x| * stiffness) nears the 1e-10 tolerance


FORCE_ORDER = ("SpringForce", "GravitationalForce", "SimpleGravityForce", "DragDampingForce")
"""The order in which a scene builds its forces and sums their gradients
(reference.components.build_forces)."""


@dataclass
class ReferenceRun:
    """What grading a scene needs, and all it needs: its spec, the reference's frames in the
    gradable range, and each force kind's gradient at those frames (grader.stored saves and
    loads exactly this, so a handout grades without the reference solution)."""

    name: str  # e.g. "SpringTests/test00symplectic"
    spec: SceneSpec
    x: np.ndarray  # (G + 1, 2N): frames 0..G, G = graded_steps
    v: np.ndarray  # (G + 1, 2N)
    grads: dict  # force kind (FORCE_ORDER) -> (G, 2N): that kind's gradU at frames 0..G-1
    steps: int  # steps the scene takes; more than G when the reference blows up
    hidden: bool = False  # hidden scenes' feedback never shows the reference's states

    @property
    def graded_steps(self) -> int:
        return len(self.x) - 1

    def total_gradient(self) -> np.ndarray:
        """(G, 2N): gradU of all forces at each frame, summed kind by kind in FORCE_ORDER."""
        cached = self.__dict__.get("_total")
        if cached is None:
            cached = fold_gradients(self, FORCE_ORDER, 0, self.graded_steps)
            self.__dict__["_total"] = cached
        return cached


def fold_gradients(run: ReferenceRun, kinds, a: int, b: int) -> np.ndarray:
    """Rows a..b-1 of the sum of ``kinds``' gradients, added kind by kind from zero (as a
    scene's grad_u adds its forces into one array)."""
    total = np.zeros((b - a, run.x.shape[1]))
    for kind in kinds:
        if kind in run.grads:
            total += run.grads[kind][a:b]
    return total


def gradable_frames(x: np.ndarray, v: np.ndarray) -> int:
    """Frames 0..F-1 that are finite and within MAGNITUDE_LIMIT, up to the first that is not."""
    sane = np.isfinite(x).all(1) & np.isfinite(v).all(1)
    sane &= (np.abs(x).max(1, initial=0) < MAGNITUDE_LIMIT) & (np.abs(v).max(1, initial=0) < MAGNITUDE_LIMIT)
    bad = np.flatnonzero(~sane)
    return len(sane) if len(bad) == 0 else int(bad[0])


def reference_gradients(spec: SceneSpec, x: np.ndarray, v: np.ndarray) -> dict:
    """Each force kind's gradU at every frame but the last, from the reference's own forces."""
    by_kind: dict = {}
    for force in build_forces(spec, REFERENCE):
        by_kind.setdefault(type(force).__name__, []).append(force)
    m = np.repeat(spec.mass.astype(np.float64), 2)
    grads = {}
    for kind in FORCE_ORDER:
        forces = by_kind.get(kind)
        if not forces:
            continue
        g = np.zeros((max(len(x) - 1, 0), x.shape[1]))
        for k in range(len(g)):
            for force in forces:
                force.add_gradient(x[k], v[k], m, g[k])
        grads[kind] = g
    return grads


def reference_run(name: str, spec: SceneSpec) -> ReferenceRun:
    """Simulate ``spec`` with the reference, keeping every frame of the gradable range (no
    scripts: grading compares physics only), and each force kind's gradient there."""
    settings = settings_for(spec)
    scene = build_scene(spec, REFERENCE)
    integrator = make_integrator(settings.integrator, REFERENCE)
    x = np.empty((settings.steps + 1, len(scene.x)))
    v = np.empty_like(x)
    x[0], v[0] = scene.x, scene.v
    with np.errstate(all="ignore"):
        for n in range(1, settings.steps + 1):
            integrator.step(scene, settings.dt)
            x[n], v[n] = scene.x, scene.v
    frames = max(gradable_frames(x, v), 1)
    x, v = x[:frames].copy(), v[:frames].copy()
    return ReferenceRun(name, spec, x, v, reference_gradients(spec, x, v), settings.steps)


def forces_on(spec: SceneSpec, particle: int) -> str:
    """Plain words for what acts on one particle, for feedback."""
    parts = []
    springs = [s for s, (i, j) in enumerate(spec.spring_endpoints) if particle in (i, j)]
    if springs:
        listed = ", ".join(f"edge {spec.spring_edge[s]} (k = {spec.spring_k[s]:g}, l0 = {spec.spring_l0[s]:g}"
                           + (f", b = {spec.spring_b[s]:g})" if spec.spring_b[s] else ")") for s in springs[:4])
        parts.append(f"{len(springs)} spring(s): {listed}" + (" ..." if len(springs) > 4 else ""))
    pairs = [int(j if i == particle else i) for i, j in spec.gravitation_pairs if particle in (i, j)]
    if pairs:
        parts.append("gravitation with particle(s) " + ", ".join(map(str, pairs)))
    if spec.drag:
        parts.append(f"drag b = {sum(spec.drag):g}")
    if spec.gravity:
        parts.append("simple gravity")
    if spec.fixed[particle]:
        parts.append("it is fixed")
    return "; ".join(parts) or "no force"


def _vec(a: np.ndarray, i: int) -> str:
    return f"({a[2 * i]:.12g}, {a[2 * i + 1]:.12g})"


def compare_steps(run: ReferenceRun, steps, who: str, hidden: bool = False, observe=None) -> dict:
    """Compare the candidate's steps with the reference's; raise CheckFailed at the first wrong one.

    ``steps`` yields ``(k0, x1, v1, problem)``: the candidate's states after stepping from
    frames k0, k0 + 1, ... (grader.scene_steps composes them), and an exception to raise once
    those rows are compared (the candidate failed at the frame after them), or None. Returns
    informative figures (steps graded, largest residuals) when the scene passes. With
    ``hidden``, messages name the step, particle and residuals but never a reference state.
    ``observe(k0, x1, v1, mx, mv)``, if given, sees each compared chunk with its largest
    residual per step before any verdict (grader.oracle.step_trace keeps them for reports).
    """
    graded = run.graded_steps
    total_x = total_v = worst_x = worst_v = 0.0
    done = 0
    for k0, x1, v1, problem in steps:
        n = len(x1)
        if n:
            dx, dv = x1 - run.x[k0 + 1:k0 + 1 + n], v1 - run.v[k0 + 1:k0 + 1 + n]
            rx, rv = np.hypot(dx[:, 0::2], dx[:, 1::2]), np.hypot(dv[:, 0::2], dv[:, 1::2])
            mx, mv = rx.max(1, initial=0), rv.max(1, initial=0)
            if observe is not None:
                observe(k0, x1, v1, mx, mv)
            right = (mx < MAX_RESIDUAL) & (mv < MAX_RESIDUAL)  # also catches NaN
            if not right.all():
                i = int(np.argmin(right))
                raise CheckFailed(_first_wrong_step(run, x1[i], v1[i], k0 + i, rx[i], rv[i], who, hidden))
            for sx, sv in zip(rx.sum(1), rv.sum(1)):
                total_x += sx
                total_v += sv
            worst_x, worst_v = max(worst_x, float(mx.max())), max(worst_v, float(mv.max()))
        done = k0 + n
        if problem is not None:
            raise problem
    if done != graded:
        raise RuntimeError(f"grader error: {done} of {graded} steps of {run.name} were compared")
    if not (total_x < MAX_ACCUMULATED and total_v < MAX_ACCUMULATED):
        raise CheckFailed(f"{who}: every single step is within {MAX_RESIDUAL:g}, but the residuals accumulated "
                          f"over {graded} steps are {total_x:.3g} (position) and {total_v:.3g} (velocity); expected "
                          f"< {MAX_ACCUMULATED:g}. Some small term (a rounding shortcut, a missing factor close to 1) is off.")
    note = "" if graded == run.steps else (f"the reference leaves the gradable range after step {graded} "
                                           f"of {run.steps} (it blows up); later steps are not graded")
    return {"steps_graded": graded, "max_position_residual": worst_x, "max_velocity_residual": worst_v, "note": note}


def _first_wrong_step(run: ReferenceRun, x, v, k: int, rx, rv, who: str, hidden: bool = False) -> str:
    bad = ~((rx < MAX_RESIDUAL) & (rv < MAX_RESIDUAL))
    p = int(np.flatnonzero(bad)[0])
    t = k * settings_for(run.spec).dt
    head = (f"{who}: step {k + 1} (from t = {t:.6g} s) is wrong at particle {p} "
            f"(acted on by {forces_on(run.spec, p)}).\n")
    tail = f"  Tolerance: {MAX_RESIDUAL:g} per particle and step. {int(bad.sum())} particle(s) are wrong at this step."
    if hidden:
        return (head + f"  position residual {rx[p]:.3g}, velocity residual {rv[p]:.3g}; "
                f"{_change_hint(run, v, k, p)}; {_energy_hint(run, v, k)}.\n" + tail
                + "\n  This scene is hidden: its states are not shown.")
    return (head + f"  position: got {_vec(x, p)}, expected {_vec(run.x[k + 1], p)} (residual {rx[p]:.3g})\n"
            f"  velocity: got {_vec(v, p)}, expected {_vec(run.v[k + 1], p)} (residual {rv[p]:.3g})\n" + tail)


def _change_hint(run: ReferenceRun, v, k: int, p: int) -> str:
    """How particle p's velocity change compares with the reference's: size ratio and angle."""
    got = np.asarray(v[2 * p:2 * p + 2]) - run.v[k, 2 * p:2 * p + 2]
    want = run.v[k + 1, 2 * p:2 * p + 2] - run.v[k, 2 * p:2 * p + 2]
    size_got, size_want = float(np.hypot(*got)), float(np.hypot(*want))
    if not np.isfinite(size_got):
        return "its new velocity is not finite"
    if size_want == 0:
        return "its velocity should not change in this step" if size_got else "its velocity change is right"
    if size_got == 0:
        return "its velocity does not change, but it should"
    cos = float(np.clip(np.dot(got, want) / (size_got * size_want), -1.0, 1.0))
    angle = np.degrees(np.arccos(cos))
    way = ("the opposite way (a sign?)" if angle > 179 else "the right way" if angle < 1
           else f"{angle:.0f} degrees off")
    return f"its velocity changes by {size_got / size_want:.3g} times the expected amount, {way}"


def _energy_hint(run: ReferenceRun, v, k: int) -> str:
    """How the step is wrong, in words that give away no state: kinetic energy gained or lost."""
    m = np.repeat(run.spec.mass.astype(np.float64), 2)
    got, want = 0.5 * float(np.dot(m * v, v)), 0.5 * float(np.dot(m * run.v[k + 1], run.v[k + 1]))
    if not np.isfinite(got):
        return "your step gives a non-finite velocity"
    if got == want:
        return "the total kinetic energy after it is right"
    if want == 0:
        return f"your step gives the system kinetic energy {got:.3g} where the reference has none"
    change = (got - want) / want
    return f"the step {'gains' if change > 0 else 'loses'} kinetic energy compared with the reference ({change:+.3g} relative)"


def free_run_divergence(run: ReferenceRun, components: Components) -> float:
    """Largest position distance to the reference when the candidate runs on its own (informative:
    chaos makes even correct solutions drift)."""
    settings = settings_for(run.spec)
    scene = build_scene(run.spec, components)
    integrator = make_integrator(settings.integrator, components)
    worst = 0.0
    with np.errstate(all="ignore"):
        for k in range(1, run.graded_steps + 1):
            integrator.step(scene, settings.dt)
            d = scene.x - run.x[k]
            distance = float(np.hypot(d[0::2], d[1::2]).max(initial=0))
            if not distance <= worst:  # larger, or NaN: a NaN stays
                worst = distance
                if distance != distance:
                    break
    return worst


def scene_name(path: str, root: str) -> str:
    return os.path.splitext(os.path.relpath(path, root))[0].replace(os.sep, "/")
