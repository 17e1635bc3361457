"""``massspring bench speed``: every evaluation path's time per step, side by side, per scene size.

    massspring bench speed            # about 2 minutes on a quiet 2-core machine
    massspring bench speed --quick    # smaller sizes, fewer rounds, no whole-process runs

Three sections, each timed in turns (engine after engine, round after round) so a burst of
other work hits every path alike, and reported as medians:

1. inside the process, per scene size (sun-earth, and damped cloths of 10 to 99,856
   particles like FOSSSIM.md's): time per step of each engine (reference.engines), its ratio
   to today's numpy path, and the implied ratio to the C++ course tool, using FOSSSIM.md's
   measurement that the C++ tool takes 0.58 times the numpy path's time per step; and the
   peak memory (tracemalloc) of building the scene and its engine and taking a few steps;
2. whole ``massspring simulate`` processes for the 100 x 100 cloth at 1000 and 5000 steps and
   for sun-earth, per engine: wall time, peak RSS, ratio to numpy and implied ratio to C++
   (C++ = 0.52 x numpy's process at 1000 steps, 0.55 x at 5000); each engine's fixed cost and
   cost per step, and numba's break-even; sun-earth's ``auto`` is the tiny run, whose process
   never imports numpy (reference.tiny_run), beside ``floats``, the same step in the numpy process;
3. start-up: the interpreter, ``import numpy``, ``import numba``, the command line's imports,
   and parsing the 2.3 MB cloth scene;
4. the issue's targets beside this run's figures, met or not.

Nothing is compared with a stored figure: every ratio is between paths timed in this run.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time

CPP_PER_STEP = 0.58  # FOSSSIM.md: C++ time per step / numpy path's, measured side by side
CPP_PROCESS = {1000: 0.52, 5000: 0.55}  # C++ whole process / numpy path's, 100 x 100 cloth
SIZES = {"sun-earth": None, "10": (2, 5), "100": (10, 10), "1,024": (32, 32), "10,000": (100, 100),
         "99,856": (316, 316)}
QUICK_SIZES = ("sun-earth", "10", "100", "1,024", "10,000")
FLOATS_MAX_PARTICLES = 100  # above this plain floats are many times slower than numpy: not timed
ENGINE_ORDER = ("numpy", "floats", "fused", "lattice", "numba", "native")


def add_parser(sub) -> None:
    p = sub.add_parser("speed", help="time per step of every evaluation path, side by side",
                       description="Time every evaluation path (--engine) side by side per scene size, "
                                   "whole simulate processes and start-up; prints ratios measured in this run.")
    p.add_argument("--quick", action="store_true", help="sizes up to 10,000 particles, 3 rounds, no process runs")
    p.add_argument("--rounds", type=int, default=7, help="timed rounds per engine and size (default 7)")
    p.add_argument("--no-process", action="store_true", help="skip the whole-process and start-up sections")
    p.add_argument("--only-process", action="store_true", help="only the whole-process and start-up sections")
    p.add_argument("--sizes", nargs="+", choices=list(SIZES), metavar="SIZE",
                   help=f"scene sizes for section 1 (default all: {', '.join(SIZES)})")
    p.set_defaults(run=main)


def engines_here() -> list[str]:
    from massspring.reference.engines.select import native_available, numba_available

    built = {"numba": numba_available(), "native": native_available()}
    return [e for e in ENGINE_ORDER if built.get(e, True)]


def scene_spec(size: str):
    from massspring.reference.cloth import cloth_xml
    from massspring.reference.package import assets
    from massspring.reference.scene_file import load_scene, parse_scene

    if SIZES[size] is None:
        return load_scene(assets() / "GravityTests" / "test00symplectic.xml")
    rows, cols = SIZES[size]
    return parse_scene(cloth_xml(rows, steps=1, cols=cols).encode(), f"<cloth {rows}x{cols}>")


def build(spec, engine: str):
    """(scene, stepper with ``advance``) on ``engine``; numpy's integrator gets a plain loop."""
    from massspring.reference.components import REFERENCE, build_scene
    from massspring.reference.engines import choose, stepper_for
    from massspring.reference.simulation import make_integrator

    scene = build_scene(spec)
    integrator = make_integrator(spec.integrator)
    name = choose(scene, spec.integrator, 1, REFERENCE, False, engine)
    stepper = stepper_for(name, scene, spec.integrator, integrator)
    if name == "numpy":
        step = integrator.step

        def advance(scene_, dt, count):
            for _ in range(count):
                step(scene_, dt)
        return scene, advance
    return scene, stepper.advance


def traced_peak(spec, engine: str) -> float:
    """Peak bytes numpy and Python allocate to build the scene and engine and take 3 steps."""
    import tracemalloc

    tracemalloc.start()
    scene, advance = build(spec, engine)
    advance(scene, spec.dt, 3)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def time_size(spec, engines: list[str], rounds: int, loop_seconds: float = 0.03) -> dict[str, float]:
    """Median seconds per step of each engine, loops of the same step count taken in turns."""
    import numpy as np

    runs = {e: build(spec, e) for e in engines}
    dt = spec.dt
    with np.errstate(all="ignore"):
        for scene, advance in runs.values():
            advance(scene, dt, 3)  # first calls: numba's cache load, allocations
        scene, advance = runs["numpy"]
        start = time.perf_counter()
        advance(scene, dt, 5)
        steps = int(min(20000, max(5, loop_seconds / ((time.perf_counter() - start) / 5))))
        times = {e: [] for e in engines}
        for _ in range(rounds):
            for e, (scene, advance) in runs.items():
                start = time.perf_counter()
                advance(scene, dt, steps)
                times[e].append((time.perf_counter() - start) / steps)
    return {e: statistics.median(t) for e, t in times.items()}


def table(headers: list[str], rows: list[list[str]]) -> None:
    widths = [max(len(h), *(len(r[c]) for r in rows)) for c, h in enumerate(headers)]
    print("  " + "  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(headers, widths))))
    print("  " + "  ".join("-" * w for w in widths))
    for r in rows:
        print("  " + "  ".join(v.ljust(w) if i == 0 else v.rjust(w) for i, (v, w) in enumerate(zip(r, widths))))


def section_steps(sizes, rounds: int) -> dict[str, dict[str, float]]:
    """Prints section 1; returns each size's seconds per step by engine."""
    from massspring.reference.components import REFERENCE, build_scene
    from massspring.reference.engines import choose

    print(f"1. inside the process: time per step (median of {rounds} rounds taken in turns), "
          "implied C++ ratio = (engine / numpy) / 0.58")
    headers = ["particles", "springs", "engine", "us/step", "x numpy", "x C++", "peak MiB"]
    widths = [9, 7, 26, 9, 7, 5, 8]
    print("  " + "  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(headers, widths))))
    print("  " + "  ".join("-" * w for w in widths))
    measured = {}
    for size in sizes:
        rows = []
        spec = scene_spec(size)
        engines = [e for e in engines_here() if e != "floats" or spec.num_particles <= FLOATS_MAX_PARTICLES]
        per_step = measured[size] = time_size(spec, engines, rounds)
        auto = choose(build_scene(spec), spec.integrator, 1000, REFERENCE, False)
        for e in engines:
            ratio = per_step[e] / per_step["numpy"]
            rows.append([size if e == engines[0] else "", f"{len(spec.spring_k):,}" if e == engines[0] else "",
                         e + (" (auto, 1000 steps)" if e == auto else ""), f"{per_step[e] * 1e6:.2f}",
                         f"{ratio:.3f}", f"{ratio / CPP_PER_STEP:.2f}", f"{traced_peak(spec, e) / 2**20:.2f}"])
        for r in rows:
            print("  " + "  ".join(v.ljust(w) if i == 0 else v.rjust(w) for i, (v, w) in enumerate(zip(r, widths))),
                  flush=True)
    print("  (x C++ <= 1.0 is as fast as the course tool; peak MiB: tracemalloc peak of building the scene and "
          "its engine and 3 steps)")
    print()
    return measured


_LAUNCHER = ("import resource, subprocess, sys, time\n"
             "t = time.perf_counter(); rc = subprocess.call(sys.argv[2:], stdout=subprocess.DEVNULL); "
             "t = time.perf_counter() - t\n"
             "open(sys.argv[1], 'w').write(f'{rc} {t!r} {resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}')\n")


def child(argv: list[str], folder: str) -> tuple[float, int]:
    """(wall seconds, peak RSS bytes) of ``argv``, timed by a small launcher (its RSS is the floor)."""
    report = os.path.join(folder, "rusage")
    rc = subprocess.call([sys.executable, "-c", _LAUNCHER, report, *argv], stdin=subprocess.DEVNULL)
    with open(report) as f:
        status, wall, rss = f.read().split()
    if rc or int(status):
        raise SystemExit(f"failed: {' '.join(argv)}")
    return float(wall), int(rss) * 1024


def simulate_argv(path: str, engine: str) -> list[str]:
    return [sys.executable, "-m", "massspring.reference.cli", "simulate", path, "--engine", engine, "--no-progress"]


def section_process(rounds: int) -> dict[tuple[str, str], float]:
    """Prints section 2; returns the median seconds by (scene label, engine)."""
    from massspring.reference.cloth import cloth_xml
    from massspring.reference.package import assets

    engines = [e for e in engines_here() if e != "floats"] + ["auto"]
    print(f"2. whole `massspring simulate SCENE --engine E` processes (median of {rounds} rounds taken in turns, "
          "after one warm-up each)")
    with tempfile.TemporaryDirectory(prefix="massspring-speed-") as folder:
        scenes = {}
        for steps in CPP_PROCESS:
            scenes[steps] = os.path.join(folder, f"cloth{steps}.xml")
            with open(scenes[steps], "w") as f:
                f.write(cloth_xml(100, steps=steps))
        sun_earth = str(assets() / "GravityTests" / "test00symplectic.xml")
        jobs = [(f"cloth 100x100, {s} steps", scenes[s], e, s) for s in CPP_PROCESS for e in engines]
        jobs += [("sun-earth, 4000 steps", sun_earth, e, None) for e in ("numpy", "floats", "auto")]
        for _, path, engine, _ in jobs:
            child(simulate_argv(path, engine), folder)  # warm-up: file cache, numba's disk cache
        walls = {j: [] for j in range(len(jobs))}
        rss = {}
        for _ in range(rounds):
            for n, (_, path, engine, _) in enumerate(jobs):
                wall, peak = child(simulate_argv(path, engine), folder)
                walls[n].append(wall)
                rss[n] = max(rss.get(n, 0), peak)
    median = {n: statistics.median(w) for n, w in walls.items()}
    numpy_of = {label: median[n] for n, (label, _, e, _) in enumerate(jobs) if e == "numpy"}
    rows = []
    for n, (label, _, engine, steps) in enumerate(jobs):
        ratio = median[n] / numpy_of[label]
        cpp = f"{ratio / CPP_PROCESS[steps]:.2f}" if steps else ""
        shown = "auto (tiny run: no numpy)" if engine == "auto" and steps is None else engine
        rows.append([label if engine == "numpy" else "", shown, f"{median[n]:.3f}", f"{min(walls[n]):.3f}",
                     f"{ratio:.3f}", cpp, f"{rss[n] / 2**20:.1f}"])
    table(["scene", "engine", "median s", "fastest s", "x numpy", "x C++", "peak RSS MiB"], rows)
    print("  (x C++ from FOSSSIM.md: the C++ tool's process is 0.52 x numpy's at 1000 steps, 0.55 x at 5000; "
          "sun-earth: C++ 0.019 s; the issue's target for its whole process is <= 0.12 s)")
    fixed = {}
    for engine in ("fused", "lattice", "numba", "native"):
        if engine not in engines:
            continue
        t1 = median[next(n for n, j in enumerate(jobs) if j[2] == engine and j[3] == 1000)]
        t5 = median[next(n for n, j in enumerate(jobs) if j[2] == engine and j[3] == 5000)]
        per_step = (t5 - t1) / 4000
        fixed[engine] = (t1 - 1000 * per_step, per_step)
        print(f"  {engine}: fixed cost {fixed[engine][0]:.3f} s + {per_step * 1e6:.1f} us per step (from the two runs)")
    base = "lattice"  # what auto runs the cloth on without numba
    if "numba" in fixed and fixed[base][1] > fixed["numba"][1]:
        even = (fixed["numba"][0] - fixed[base][0]) / (fixed[base][1] - fixed["numba"][1])
        print(f"  numba's break-even against {base} on this cloth: {even:,.0f} steps = {even * 19800:.2e} "
              "spring-steps (reference.engines.select.NUMBA_SPRING_STEPS)")
    print()
    return {(label, engine): median[n] for n, (label, _, engine, _) in enumerate(jobs)}


SIMULATE_PARSER = "from massspring.reference.cli import build_parser; build_parser(only_simulate=True)"


def section_startup(rounds: int) -> None:
    from massspring.reference.cloth import cloth_xml
    from massspring.reference.scene_file import load_scene

    print(f"3. start-up (median of {rounds} processes) and parsing (in process, median of {rounds})")
    probes = [("python -c pass", "pass"), ("import numpy", "import numpy"),
              ("import lxml.etree", "import lxml.etree"),
              ("massspring command line (imports + every command's parser)",
               "from massspring.reference.cli import build_parser; build_parser()"),
              ("simulate's command line (imports + its parser alone)", SIMULATE_PARSER),
              ("... and simulate's imports", SIMULATE_PARSER + "; import massspring.reference.simulation, "
               "massspring.reference.trajectory, massspring.reference.summary, massspring.reference.progress"),
              ("... a tiny run's imports instead (no numpy)", SIMULATE_PARSER + "; import massspring.reference.tiny_run")]
    from massspring.reference.engines.select import numba_available
    if numba_available():
        probes.append(("import numba", "import numba"))
    rows = []
    with tempfile.TemporaryDirectory(prefix="massspring-speed-") as folder:
        for label, code in probes:
            walls = [child([sys.executable, "-c", code], folder)[0] for _ in range(rounds + 1)][1:]
            rows.append([label, f"{statistics.median(walls) * 1e3:.1f}"])
        path = os.path.join(folder, "cloth.xml")
        with open(path, "w") as f:
            f.write(cloth_xml(100, steps=1000))
        size = os.path.getsize(path)
        parse = []
        for _ in range(rounds):
            start = time.perf_counter()
            load_scene(path)
            parse.append(time.perf_counter() - start)
    rows.append([f"parse the cloth scene ({size / 1e6:.2f} MB, load_scene)", f"{statistics.median(parse) * 1e3:.1f}"])
    table(["what", "ms"], rows)
    print()


def section_targets(steps: dict[str, dict[str, float]], processes: dict[tuple[str, str], float]) -> None:
    """The issue's targets beside this run's figures (x C++ implied from FOSSSIM.md's ratios)."""
    rows = []

    def row(what: str, value: float, unit: str, target: float) -> None:
        rows.append([what, f"{value:.2f}{unit}", f"<= {target:g}{unit}", "met" if value <= target else "not met"])

    cloth = steps.get("10,000")
    if cloth:
        numpy_only = min((e for e in cloth if e in ("numpy", "fused", "lattice")), key=cloth.get)
        row(f"cloth per step, numpy alone ({numpy_only})", cloth[numpy_only] / cloth["numpy"] / CPP_PER_STEP, " x C++", 1.0)
        compiled = [e for e in ("native", "numba") if e in cloth]
        if compiled:
            row(f"cloth per step, compiled ({compiled[0]})", cloth[compiled[0]] / cloth["numpy"] / CPP_PER_STEP,
                " x C++", 0.6)
    if "sun-earth" in steps:
        row("sun-earth per step (floats)", steps["sun-earth"]["floats"] * 1e6, " us", 2)
    for n, target in ((1000, 1.2), (5000, 0.8)):
        label = f"cloth 100x100, {n} steps"
        if (label, "auto") in processes:
            row(f"cloth whole process, {n} steps (auto)",
                processes[label, "auto"] / processes[label, "numpy"] / CPP_PROCESS[n], " x C++", target)
    if ("sun-earth, 4000 steps", "auto") in processes:
        row("sun-earth whole process (auto)", processes["sun-earth, 4000 steps", "auto"], " s", 0.12)
    if rows:
        print("4. the issue's targets (x C++ implied from FOSSSIM.md's side-by-side ratios; the C++ tool itself "
              "is not run here)")
        table(["figure", "this run", "target", ""], rows)
        print()


def header() -> None:
    import platform

    import numpy as np

    title = "Evaluation paths side by side (massspring bench speed)"
    print(title)
    print("=" * len(title))
    load = " ".join(f"{x:.2f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    print(f"{time.strftime('%Y-%m-%d %H:%M')}  Python {platform.python_version()}  numpy {np.__version__}  "
          f"{os.cpu_count()} CPUs  load average {load}  engines: {', '.join(engines_here())}")
    print()


def main(args) -> int:
    started = time.perf_counter()
    header()
    rounds = 3 if args.quick else args.rounds
    steps, processes = {}, {}
    if not args.only_process:
        steps = section_steps(args.sizes or (QUICK_SIZES if args.quick else list(SIZES)), rounds)
    if not (args.quick or args.no_process):
        processes = section_process(max(3, rounds // 2 + 1))
        section_startup(max(3, rounds // 2 + 1))
    section_targets(steps, processes)
    load = " ".join(f"{x:.2f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    print(f"load average at the end {load}; {time.perf_counter() - started:.0f} s")
    return 0
