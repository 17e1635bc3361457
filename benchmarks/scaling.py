"""Time per step against size: square damped cloths from 9 to 99,856 particles.

    python benchmarks/scaling.py

The cloth of cloth_scene.py with n x n particles, n in 3, 10, 32, 100, 316 (2 n (n - 1) springs,
simple gravity, drag). For explicit and symplectic Euler: microseconds per step, per
particle-step, and the split between force evaluation (scene.grad_u()) and integration
(step - grad_u). Loops of about 25 ms (fewer steps for the big cloths), min of 7 each;
asserts nothing. About 15 s.
"""
from __future__ import annotations

import time

import numpy as np

import _common as c
from cloth_scene import cloth_xml

from massspring.reference.components import build_scene
from massspring.reference.scene_file import parse_scene
from massspring.reference.simulation import make_integrator

SIDES = (3, 10, 32, 100, 316)
INTEGRATORS = ("explicit-euler", "symplectic-euler")
DT = 0.001


def measure(spec, integrator: str, repeats: int = 7, loop_seconds: float = 0.025) -> tuple[int, float, float, bool]:
    """(steps per loop, seconds per step, seconds per grad_u call, state still finite).

    A loop is sized to about ``loop_seconds`` from a first estimate (20 to 2000 steps). Step
    loops and grad_u loops alternate, so a burst of other work hits both alike; the minimum of
    ``repeats`` of each is kept.
    """
    scene = build_scene(spec)
    step = make_integrator(integrator).step
    with np.errstate(all="ignore"):
        for _ in range(3):  # warm up (first-call allocations)
            step(scene, DT)
        estimate = c.best_time(lambda: step(scene, DT), 5)
        steps = int(min(2000, max(20, loop_seconds / estimate)))

        def steps_loop():
            for _ in range(steps):
                step(scene, DT)

        def grad_loop():
            for _ in range(steps):
                scene.grad_u()
        per_step = per_grad = float("inf")
        for _ in range(repeats):
            per_step = min(per_step, c.best_time(steps_loop, 1) / steps)
            per_grad = min(per_grad, c.best_time(grad_loop, 1) / steps)
    finite = bool(np.isfinite(scene.x).all() and np.isfinite(scene.v).all())
    return steps, per_step, per_grad, finite


def main() -> None:
    c.header("Scaling benchmark: n x n damped cloth, time per step against size")
    rows = []
    notes = []
    other = c.OtherLoad().start()
    for n in SIDES:
        spec = parse_scene(cloth_xml(n=n, steps=1).encode(), f"<cloth {n}x{n}>")
        particles, springs = spec.num_particles, len(spec.spring_k)
        for integrator in INTEGRATORS:
            steps, per_step, grad, finite = measure(spec, integrator)
            if not finite:
                notes.append(f"{n}x{n} {integrator}: the state became non-finite; its row is not representative")
            rows.append([f"{particles:,}", f"{springs:,}", integrator, f"{steps}",
                         f"{per_step * 1e6:.1f}", f"{per_step * 1e6 / particles:.4f}",
                         f"{grad * 1e6:.1f}", f"{max(per_step - grad, 0.0) * 1e6:.1f}", f"{grad / per_step:.0%}"])
    other.stop()
    c.table(["particles", "springs", "integrator", "steps", "us/step", "us/particle-step",
             "grad_u us", "integration us", "force share"], rows)
    print("  (us/step: bare integrator.step loop, min of 7 loops of `steps` steps; grad_u: scene.grad_u(),"
          " min of 7 loops taken in turn with them; integration = step - grad_u)")
    for note in notes:
        print("  note:", note)
    print(other.note())
    print()
    print(f"load average at the end {c.load()}")


if __name__ == "__main__":
    start = time.perf_counter()
    main()
    print(f"({time.perf_counter() - start:.1f} s)")
