"""``massspring simulate`` of a tiny scene, its whole process without numpy (README, Performance).

Importing numpy takes 0.1-0.2 s, sun-earth's 4000 steps on the floats engine 2 ms. Where
``auto`` would run a clean tiny scene (``tiny_scene``) on the floats engine, this runs it from
Python numbers instead: the same written step (``engines.floats``, so the same trajectory to
the bit), the same checks at the same steps (a finite state, and the energy watch every
CHECKPOINT_EVERY steps and at the end, as ``simulation.run`` and ``watch`` check) and the same
summary. Anything but the plain success (a scene it does not take, a step that divides by
zero, a state that stops being finite, an energy past the watch's threshold, an .npz output)
makes it decline before it prints anything: the command then runs the scene on the full path,
which says what happened in its own words. A failing run thus takes its steps twice; only
failing runs pay that.
"""
from __future__ import annotations

import math
import time

from massspring.reference.engines.floats import compile_advance
from massspring.reference.engines.select import EXPLICIT
from massspring.reference.progress import progress_bar
from massspring.reference.runs import CHECKPOINT_EVERY, RunResult, energy_grew, settings_for
from massspring.reference.scene_xml import SceneError
from massspring.reference.scripting import may_have_script
from massspring.reference.summary import describe_forces, print_summary
from massspring.reference.tiny_scene import TinyScene, read_tiny
from massspring.reference.trajectory import TrajectoryError, format_of, open_writer


class _Decline(Exception):
    """The full path is to run this scene (and report whatever went wrong)."""


def run_tiny(args) -> int | None:
    """Exit status 0 after the summary is printed, or None if the full path is to run the scene."""
    if args.engine != "auto" or args.every < 1 or args.max_steps < 0:
        return None
    scene = read_tiny(args.scene)
    if scene is None or may_have_script(scene.tag):
        return None
    try:
        if args.output and (format_of(args.output) != ".bin" or args.every != 1):
            return None
        settings = settings_for(scene, args.integrator, args.dt, args.duration, max_steps=args.max_steps)
        if settings.integrator not in EXPLICIT:
            return None
        writer = open_writer(args.output, len(scene.x)) if args.output else None
    except (SceneError, TrajectoryError):
        return None
    try:
        result = _run(scene, settings, writer, progress=not args.no_progress)
    except (_Decline, ZeroDivisionError):
        return None
    finally:
        if writer is not None:
            writer.close()
    print_summary(scene, settings, describe_forces(scene.force_counts()), result, args.output)
    return 0


def _run(scene: TinyScene, settings, writer, progress: bool) -> RunResult:
    advance, constants, _ = compile_advance(scene.forces(), settings.integrator == "symplectic-euler", scene.path)
    steps, dt = settings.steps, settings.dt
    x, v = scene.x, scene.v
    energy_start = scene.energies(x, v)
    e0, scale = energy_start[2], scene.energy_scale(energy_start)
    if not (math.isfinite(e0) and math.isfinite(scale) and scale > 0):
        raise _Decline  # the watch would take its scale from a later energy: the full path's case

    def check(energies) -> None:
        finite = all(map(math.isfinite, x)) and all(map(math.isfinite, v))
        if not finite or energy_grew(energies[2], e0, scale):
            raise _Decline

    if writer is not None:
        writer.write(0.0, x, v)
    n = 0
    with progress_bar(steps, enabled=progress) as shown:
        started = time.perf_counter()
        while n < steps:
            stop = n + 1 if writer is not None else min(steps, (n // CHECKPOINT_EVERY + 1) * CHECKPOINT_EVERY)
            done, x, v = advance(stop - n, dt, constants, *x, *v)
            if done < stop - n:
                raise _Decline  # a step divides by zero
            n = stop
            if writer is not None:
                writer.write(n * dt, x, v)
            if not n % CHECKPOINT_EVERY:
                check(scene.energies(x, v))
                if shown is not None:
                    shown(n)
        wall = time.perf_counter() - started
    energy_end = scene.energies(x, v)
    check(energy_end)
    return RunResult(steps, 0 if writer is None else writer.written, wall, energy_start, energy_end, [], "floats")
