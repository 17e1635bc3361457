"""The 2-particle sun-earth scene (GravityTests test00, 4000 steps) against the compiled tool.

    python benchmarks/sun_earth.py

Microseconds per step inside the process for explicit and symplectic Euler (target < 10 us),
split into force evaluation (scene.grad_u()) and integration, and the whole
``massspring simulate`` process (the compiled tool: 0.03 s), with the interpreter's own
start-up as the floor no Python process can go under. Asserts nothing. About 10 s.
"""
from __future__ import annotations

import sys
import time

import _common as c

from massspring.reference.components import build_scene
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import make_integrator, run, settings_for

SCENES = {"explicit-euler": c.ASSETS / "GravityTests" / "test00explicit.xml",
          "symplectic-euler": c.ASSETS / "GravityTests" / "test00symplectic.xml"}
STEP_TARGET = 10e-6
CXX_PROCESS = 0.03


def in_process(path) -> dict[str, float]:
    spec = load_scene(path)
    settings = settings_for(spec)
    steps, dt = settings.steps, settings.dt
    bare = []
    for _ in range(7):  # the whole 4000-step run from the initial state, min of 7
        scene = build_scene(spec)
        step = make_integrator(settings.integrator).step
        start = time.perf_counter()
        for _ in range(steps):
            step(scene, dt)
        bare.append((time.perf_counter() - start) / steps)
    looped = min(run(build_scene(spec), make_integrator(settings.integrator), settings).wall_time / steps
                 for _ in range(5))
    scene = build_scene(spec)
    grad = c.per_call(scene.grad_u, steps, repeats=7)
    return {"steps": steps, "step": min(bare), "run": looped, "grad_u": grad}


def main() -> None:
    c.header("Sun-earth benchmark: 2 particles, 1 gravitational pair, dt = 0.001, 4000 steps")
    print("Inside the process (min of 7 runs of the 4000 steps; grad_u min of 7 loops of 4000 calls)")
    rows = []
    other = c.OtherLoad().start()
    for name, path in SCENES.items():
        r = in_process(path)
        rows.append([name, c.fmt_us(r["step"]), c.fmt_us(r["run"]), c.fmt_us(r["grad_u"]),
                     c.fmt_us(max(r["step"] - r["grad_u"], 0.0)), f"{r['grad_u'] / r['step']:.0%}",
                     f"< {STEP_TARGET * 1e6:.0f} us", c.verdict(r["step"] < STEP_TARGET)])
    c.table(["integrator", "step", "run loop", "grad_u", "integration", "force share", "target", ""], rows)
    print("  (step: bare integrator.step loop; run loop: simulation.run as the CLI runs it;"
          " integration = step - grad_u)")
    other.stop()
    print(other.note())
    print()

    print("Whole process `massspring simulate SCENE` (no output), median of 5 runs after 1 warm-up")
    target = 1.5 * CXX_PROCESS
    other = c.OtherLoad().start()
    for name, path in SCENES.items():
        med, runs = c.median_process(c.cli("simulate", path), runs=5)
        c.result(name, c.fmt_s(med), f"<= {target:.3f} s (1.5 x C++ 0.03 s)", med <= target)
        print(f"      runs: {', '.join(f'{w:.3f}' for w in runs)} s (fastest {min(runs):.3f} s)")
    floor, _ = c.median_process([sys.executable, "-c", "pass"], runs=5)
    floor_s, _ = c.median_process([sys.executable, "-S", "-c", "pass"], runs=5)
    numpy_only, _ = c.median_process([sys.executable, "-c", "import numpy"], runs=5)
    imports, _ = c.median_process([sys.executable, "-c", "import massspring.reference.cli, massspring.reference.simulation, "
                                   "massspring.reference.trajectory, massspring.reference.progress, massspring.reference.summary"], runs=5)
    c.result("floor: `python -c pass`", c.fmt_s(floor), "(context)", None)
    c.result("floor: `python -S -c pass` (no site)", c.fmt_s(floor_s), "(context)", None)
    c.result("`python -c 'import numpy'`", c.fmt_s(numpy_only), "(context)", None)
    c.result("`python -c 'import massspring.reference.cli, ...'`", c.fmt_s(imports), "(context)", None)
    other.stop()
    print(other.note())
    print()
    print(f"load average at the end {c.load()}")


if __name__ == "__main__":
    main()
