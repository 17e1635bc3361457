"""The 100 x 100 damped cloth of FOSSSIM.md against the compiled FOSSSim tool.

    python benchmarks/cloth.py

(a) time per step inside the process, (b) the whole ``massspring simulate`` process for 1000 and
5000 steps, (c) parsing the scene file, (d) writing a .bin trajectory: wall time, peak memory
for 1000 and 3000 steps (it must not grow with the number of steps) and the file size.
Prints each figure next to its target; asserts nothing. About 30 s.
"""
from __future__ import annotations

import os
import statistics
import sys
import tempfile
import time

import _common as c
from cloth_scene import cloth_xml

from massspring.reference.components import build_scene
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import make_integrator, run, settings_for

CXX_STEP = 0.47 / 1000  # the compiled tool's 0.47 s for 1000 steps, parsing included
CXX_PROCESS_1000 = 0.47
CXX_PROCESS_BIN = 0.58
TARGET_PROCESS_1000 = 1.5 * CXX_PROCESS_1000
TARGET_PROCESS_5000 = 2.3
TARGET_PARSE = 0.15
STEP_TARGET = 0.45e-3


def write_scene(folder: str, steps: int) -> str:
    path = os.path.join(folder, f"cloth_{steps}.xml")
    with open(path, "w") as f:
        f.write(cloth_xml(steps=steps))
    return path


def step_time(spec, steps: int, repeats: int) -> tuple[float, float]:
    """Per step: (bare integrator.step loop, simulation.run's loop as the CLI runs it).

    Each run starts from the initial state; the two kinds alternate, so a burst of other work
    on the machine hits both alike. Min over ``repeats`` runs of each.
    """
    settings = settings_for(spec)
    bare, looped = [], []
    for _ in range(repeats):
        scene = build_scene(spec)
        step = make_integrator(settings.integrator).step
        dt = settings.dt
        start = time.perf_counter()
        for _ in range(steps):
            step(scene, dt)
        bare.append((time.perf_counter() - start) / steps)
        scene = build_scene(spec)
        looped.append(run(scene, make_integrator(settings.integrator), settings).wall_time / steps)
    return min(bare), min(looped)


def main() -> None:
    c.header("Cloth benchmark: 100 x 100 damped cloth (10,000 particles, 19,800 springs), symplectic Euler, dt = 0.001")
    with tempfile.TemporaryDirectory(prefix="massspring-bench-") as tmp:
        scene_1000 = write_scene(tmp, 1000)
        scene_5000 = write_scene(tmp, 5000)
        scene_3000 = write_scene(tmp, 3000)

        # (c) first: parsing, in process
        with c.OtherLoad() as parse_load:
            first = time.perf_counter()
            spec = load_scene(scene_1000)
            first = time.perf_counter() - first
            parse = c.best_time(lambda: load_scene(scene_1000), repeats=5)
            n = spec.num_particles
            build = c.best_time(lambda: build_scene(spec), repeats=5)

        # (a) time per step, in process
        with c.OtherLoad() as other:
            bare, looped = step_time(spec, 1000, repeats=7)
        print("(a) time per step inside the process (1000 steps from the initial state, min of 7 runs)")
        c.result("integrator.step loop", c.fmt_us(bare), f"<= {STEP_TARGET * 1e6:.0f} us (C++ tool)", bare <= STEP_TARGET)
        c.result("simulation.run loop (what the CLI times)", c.fmt_us(looped), f"<= {STEP_TARGET * 1e6:.0f} us (C++ tool)",
                 looped <= STEP_TARGET)
        print(other.note())
        print()

        # (b) the whole process
        print("(b) whole process `massspring simulate SCENE` (no output), median of 5 runs after 1 warm-up")
        walls = {}
        other = c.OtherLoad().start()
        for steps, path, target, note in ((1000, scene_1000, TARGET_PROCESS_1000, "1.5 x C++ 0.47 s"),
                                          (5000, scene_5000, TARGET_PROCESS_5000, "target")):
            med, all_runs = c.median_process(c.cli("simulate", path), runs=5)
            walls[steps] = med
            c.result(f"{steps} steps", c.fmt_s(med), f"<= {target:.3f} s ({note})", med <= target)
            print(f"      runs: {', '.join(f'{w:.3f}' for w in all_runs)} s (fastest {min(all_runs):.3f} s)")
        # where a process's time goes: interpreter, imports, parsing, stepping
        start_up, _ = c.median_process([sys.executable, "-c", "pass"], runs=5)
        imports, _ = c.median_process([sys.executable, "-c", "import massspring.reference.cli, massspring.reference.simulation, "
                                       "massspring.reference.trajectory, massspring.reference.progress, massspring.reference.summary"], runs=5)
        parts = start_up + (imports - start_up) + parse + build
        print("      where the 1000-step process goes (medians; parse and stepping from (a) and (c)):")
        print(f"        interpreter start {start_up:.3f} s + imports {imports - start_up:.3f} s + parse {parse:.3f} s"
              f" + build {build:.3f} s + 1000 x step {1000 * bare:.3f} s = {parts + 1000 * bare:.3f} s"
              f" (measured {walls[1000]:.3f} s)")
        print(f"        fixed cost before the first step: {parts:.3f} s; 5000 steps predicted {parts + 5000 * bare:.3f} s"
              f" (measured {walls[5000]:.3f} s)")
        other.stop()
        print(other.note())
        print()

        print("(c) parsing the 1000-step scene file (reference.scene_file.load_scene, in process)")
        c.result("load_scene, min of 5", c.fmt_s(parse), f"< {TARGET_PARSE} s", parse < TARGET_PARSE)
        c.result("load_scene, first call", c.fmt_s(first), f"< {TARGET_PARSE} s", first < TARGET_PARSE)
        c.result(f"file size {os.path.getsize(scene_1000) / 1e6:.2f} MB; build_scene", c.fmt_s(build), "(context)", None)
        print(parse_load.note())
        print()

        # (d) .bin output: wall time, peak memory, size
        print("(d) `massspring simulate SCENE -o OUT.bin`: wall time, peak RSS of the child, file size")
        other = c.OtherLoad().start()
        floor = c.checked(c.run_child([sys.executable, "-c", "import numpy, lxml.etree"], memory=True), ["floor"])
        argv = c.cli("simulate", scene_1000)
        no_output = c.checked(c.run_child(argv, memory=True), argv)
        rows = {}
        for steps, path, runs in ((1000, scene_1000, 3), (3000, scene_3000, 1)):
            out = os.path.join(tmp, f"cloth_{steps}.bin")
            argv = c.cli("simulate", path, "-o", out)
            results = []
            for _ in range(runs):
                results.append(c.checked(c.run_child(argv, memory=True), argv))
                size = os.path.getsize(out)
                os.remove(out)  # 320 MB per 1000 steps: do not keep it
            rows[steps] = (statistics.median(r.wall for r in results), max(r.maxrss for r in results), size)
        other.stop()
        wall_1000, rss_1000, size_1000 = rows[1000]
        wall_3000, rss_3000, size_3000 = rows[3000]
        target_bin = 1.5 * CXX_PROCESS_BIN
        c.result("1000 steps to .bin, wall (median of 3)", c.fmt_s(wall_1000), f"<= {target_bin:.3f} s (1.5 x C++ 0.58 s)",
                 wall_1000 <= target_bin)
        c.result("3000 steps to .bin, wall (1 run)", c.fmt_s(wall_3000), "(context)", None)
        c.result("peak RSS, python importing numpy and lxml", c.fmt_mb(floor.maxrss), "(context: the floor)", None)
        c.result("peak RSS, 1000 steps, no output", c.fmt_mb(no_output.maxrss), "(context)", None)
        c.result("peak RSS, 1000 steps to .bin", c.fmt_mb(rss_1000), "(context)", None)
        flat = rss_3000 <= 1.05 * rss_1000 + 8 * 2**20
        c.result("peak RSS, 3000 steps to .bin", c.fmt_mb(rss_3000), "flat: <= 1000-step + 5% + 8M", flat)
        for steps, size in ((1000, size_1000), (3000, size_3000)):
            expected = (steps + 1) * 4 * n * 8
            c.result(f".bin size, {steps} steps", f"{size:,} B", f"== (steps+1)*4N*8 = {expected:,}", size == expected)
        print(other.note())
    print()
    print(f"load average at the end {c.load()}")


if __name__ == "__main__":
    main()
