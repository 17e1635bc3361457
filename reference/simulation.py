"""Running a scene: the step loop, recording frames, scripts, progress, blow-up checks."""
from __future__ import annotations

import sys
import time
from typing import Callable

import numpy as np

from massspring.reference.components import REFERENCE, Components, build_scene
from massspring.reference.watch import BlowUpWatch
from massspring.reference.implicit_euler import NewtonDidNotConverge
from massspring.reference.scene import Scene
from massspring.reference.runs import INTEGRATOR_CLASSES, RunResult, RunSettings, settings_for  # noqa: F401 (imported from here too)
from massspring.reference.scripting import scene_rng, script_for


class SimulationBlowUp(RuntimeError):
    """The state became non-finite (or, with ``stop_on_blowup``, the energy grew too much); the
    message says when, where and the likely cause (reference.watch, reference.diagnostics)."""


def warn_on_stderr(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)


def make_integrator(name: str, components: Components = REFERENCE):
    return getattr(components, INTEGRATOR_CLASSES[name])()


def recorded_steps(steps: int, every: int) -> list[int] | range:
    """Step numbers whose state is recorded: 0, every, 2 every, ... and always the last."""
    kept = range(0, steps + 1, every)
    return kept if kept[-1] == steps else [*kept, steps]


def check_finite(scene: Scene, step: int, last_finite: int | None = None, watch: BlowUpWatch | None = None) -> None:
    """Raise SimulationBlowUp unless the state is finite; ``last_finite`` is the last step known to be.
    With a ``watch``, the message also has the exact step and the likely cause."""
    if np.isfinite(scene.x).all() and np.isfinite(scene.v).all():
        return
    bad = np.flatnonzero(~(np.isfinite(scene.x) & np.isfinite(scene.v)))[0] // 2
    when = (f"became non-finite between step {last_finite} and step {step}"
            if last_finite is not None and last_finite < step - 1 else f"is not finite after step {step}")
    cause = ("the time step is probably too large for the stiffest force" if watch is None
             else watch.explain_non_finite(step, last_finite))
    raise SimulationBlowUp(f"{scene.spec.path}: the state {when} (particle {bad} first); {cause}")


def run(scene: Scene, integrator, settings: RunSettings, writer=None, every: int = 1,
        progress: Callable[[int], None] | None = None, stop_on_blowup: bool = False,
        warn: Callable[[str], None] | None = warn_on_stderr) -> RunResult:
    """Step ``scene`` ``settings.steps`` times, writing recorded frames to ``writer``.

    Only a non-finite state stops the run. A growing energy is said once through ``warn`` (and
    kept in the result's ``warnings``) and the run goes on unchanged; ``stop_on_blowup`` stops
    it there instead, with SimulationBlowUp."""
    steps, dt = settings.steps, settings.dt
    hook = script_for(scene.tag)
    rng = scene_rng(scene) if hook else None
    keep = set(recorded_steps(steps, every)) if writer is not None and every > 1 else None
    energy_start = scene.energies()
    warnings: list[str] = []

    checked = [0]  # the last step whose state was found finite

    def check(n: int, energies=None) -> None:
        check_finite(scene, n, checked[0], watch)
        grew = watch.after_finite(n, energies)  # the energy, where it is cheap; a checkpoint every 256 steps
        if grew:
            if stop_on_blowup:
                raise SimulationBlowUp(grew)
            warnings.append(grew)
            if warn is not None:
                warn(grew)
        checked[0] = n

    def record(n: int) -> None:
        energies = scene.energies() if writer.needs_energies else None
        check(n, energies)
        writer.write(scene.t, scene.x, scene.v, energies)

    check_finite(scene, 0)
    watch = BlowUpWatch(scene, integrator, settings.integrator, dt, scripted=hook is not None,
                        energies=energy_start, stop=stop_on_blowup)
    if writer is not None:
        record(0)
    started = time.perf_counter()
    with np.errstate(all="ignore"):  # a blow-up is reported by check_finite, not by warnings
        try:
            if hook is None and hasattr(integrator, "advance"):  # an engine (reference.engines)
                _advance_loop(scene, integrator.advance, steps, dt, writer, keep, record, check, progress)
            else:
                _loop(scene, integrator.step, steps, dt, hook, rng, writer, keep, record, check, progress)
        except NewtonDidNotConverge as exc:  # the scene holds the state before the failed step
            raise NewtonDidNotConverge(watch.explain_newton(str(exc), int(round(scene.t / dt)) + 1),
                                       exc.iterations, exc.residual) from None
    wall = time.perf_counter() - started
    with np.errstate(all="ignore"):
        energy_end = scene.energies()
    check(steps, energy_end)
    frames = 0 if writer is None else writer.written
    return RunResult(steps, frames, wall, energy_start, energy_end, warnings, getattr(integrator, "name", "numpy"))


def _loop(scene, step, steps, dt, hook, rng, writer, keep, record, check, progress) -> None:
    for n in range(1, steps + 1):
        step(scene, dt)
        scene.t = n * dt
        if hook is not None:
            hook(scene, scene.t, rng)
        if writer is not None and (keep is None or n in keep):
            record(n)
        elif not n & 255:  # unrecorded steps: a cheap look every 256 steps stops a blow-up early
            check(n)
        if progress is not None and not n & 255:
            progress(n)


def _advance_loop(scene, advance, steps, dt, writer, keep, record, check, progress) -> None:
    """_loop for an engine that takes many steps per call: the same records, checks and progress
    at the same step numbers, each batch of steps up to the next of them in one call."""
    marks = iter(sorted(keep)) if writer is not None and keep is not None else None
    mark, n = 0, 0
    while n < steps:
        stop = min(steps, (n | 255) + 1)  # the next check or progress step, every 256
        if writer is not None:
            while marks is not None and mark <= n:
                mark = next(marks, steps)
            stop = n + 1 if marks is None else min(stop, mark)
        advance(scene, dt, stop - n)
        n = stop
        scene.t = n * dt
        if writer is not None and (keep is None or n in keep):
            record(n)
        elif not n & 255:
            check(n)
        if progress is not None and not n & 255:
            progress(n)


def simulate_spec(spec: SceneSpec, settings: RunSettings, components: Components = REFERENCE,
                  engine: str = "numpy", **kwargs):
    """Build and run a scene; ``engine`` names its evaluation path (reference.engines; "auto" chooses)."""
    scene = build_scene(spec, components)
    integrator = make_integrator(settings.integrator, components)
    if engine != "numpy":
        from massspring.reference.engines import choose, stepper_for

        chosen = choose(scene, settings.integrator, settings.steps, components, script_for(scene.tag) is not None, engine)
        integrator = stepper_for(chosen, scene, settings.integrator, integrator)
    return scene, run(scene, integrator, settings, **kwargs)
