"""Scene checks: a submission's steps against the reference's, the course oracle's way.

From every reference frame k the candidate (the reference with one student class swapped
in) takes one step, which is compared with reference frame k + 1. Per particle the residual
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

from reference.components import REFERENCE, Components, build_scene
from reference.scene_file import SceneSpec
from reference.simulation import make_integrator, settings_for

from .check_failed import CheckFailed

MAX_RESIDUAL = 1e-10
MAX_ACCUMULATED = 1e-6
MAGNITUDE_LIMIT = 1e3  # beyond it, round-off alone (eps * |x| * stiffness) nears the 1e-10 tolerance


@dataclass
class ReferenceRun:
    """What grading a scene needs: its spec and the reference's frames."""

    name: str  # e.g. "SpringTests/test00symplectic"
    spec: SceneSpec
    x: np.ndarray  # (F, 2N)
    v: np.ndarray  # (F, 2N)

    @property
    def graded_steps(self) -> int:
        """Steps k -> k+1 whose both frames are finite and within MAGNITUDE_LIMIT."""
        sane = np.isfinite(self.x).all(1) & np.isfinite(self.v).all(1)
        sane &= (np.abs(self.x).max(1, initial=0) < MAGNITUDE_LIMIT) & (np.abs(self.v).max(1, initial=0) < MAGNITUDE_LIMIT)
        bad = np.flatnonzero(~sane)
        frames = len(sane) if len(bad) == 0 else bad[0]
        return max(frames - 1, 0)

    @property
    def steps(self) -> int:
        return len(self.x) - 1


def reference_run(name: str, spec: SceneSpec) -> ReferenceRun:
    """Simulate ``spec`` with the reference, keeping every frame (no scripts: grading compares
    physics only)."""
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
    return ReferenceRun(name, spec, x, v)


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


def _check_state(scene, who: str) -> None:
    for name in ("x", "v"):
        a = getattr(scene, name)
        if not isinstance(a, np.ndarray) or a.shape != (2 * scene.num_particles,):
            shape = getattr(a, "shape", type(a).__name__)
            raise CheckFailed(f"{who} left scene.{name} with shape {shape}; expected a flat array of "
                              f"length 2N = {2 * scene.num_particles}. Update scene.{name} in place.")


def compare_steps(run: ReferenceRun, components: Components, who: str) -> dict:
    """Step the candidate from each reference frame; raise CheckFailed at the first wrong step.

    Returns informative figures (steps graded, largest residuals) when the scene passes.
    """
    spec = run.spec
    settings = settings_for(spec)
    scene = build_scene(spec, components)
    integrator = make_integrator(settings.integrator, components)
    graded = run.graded_steps
    total_x = total_v = worst_x = worst_v = 0.0
    for k in range(graded):
        scene.x[:] = run.x[k]
        scene.v[:] = run.v[k]
        integrator.step(scene, settings.dt)
        _check_state(scene, who)
        dx, dv = scene.x - run.x[k + 1], scene.v - run.v[k + 1]
        rx, rv = np.hypot(dx[0::2], dx[1::2]), np.hypot(dv[0::2], dv[1::2])
        mx, mv = rx.max(initial=0), rv.max(initial=0)
        if not (mx < MAX_RESIDUAL and mv < MAX_RESIDUAL):  # also catches NaN
            raise CheckFailed(_first_wrong_step(run, scene, k, rx, rv, who))
        total_x += rx.sum()
        total_v += rv.sum()
        worst_x, worst_v = max(worst_x, mx), max(worst_v, mv)
    if not (total_x < MAX_ACCUMULATED and total_v < MAX_ACCUMULATED):
        raise CheckFailed(f"{who}: every single step is within {MAX_RESIDUAL:g}, but the residuals accumulated "
                          f"over {graded} steps are {total_x:.3g} (position) and {total_v:.3g} (velocity); expected "
                          f"< {MAX_ACCUMULATED:g}. Some small term (a rounding shortcut, a missing factor close to 1) is off.")
    note = "" if graded == run.steps else (f"the reference leaves the gradable range after step {graded} "
                                           f"of {run.steps} (it blows up); later steps are not graded")
    return {"steps_graded": graded, "max_position_residual": worst_x, "max_velocity_residual": worst_v, "note": note}


def _first_wrong_step(run: ReferenceRun, scene, k: int, rx, rv, who: str) -> str:
    bad = ~((rx < MAX_RESIDUAL) & (rv < MAX_RESIDUAL))
    p = int(np.flatnonzero(bad)[0])
    t = k * settings_for(run.spec).dt
    return (f"{who}: step {k + 1} (from t = {t:.6g} s) is wrong at particle {p} "
            f"(acted on by {forces_on(run.spec, p)}).\n"
            f"  position: got {_vec(scene.x, p)}, expected {_vec(run.x[k + 1], p)} (residual {rx[p]:.3g})\n"
            f"  velocity: got {_vec(scene.v, p)}, expected {_vec(run.v[k + 1], p)} (residual {rv[p]:.3g})\n"
            f"  Tolerance: {MAX_RESIDUAL:g} per particle and step. {int(bad.sum())} particle(s) are wrong at this step.")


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
