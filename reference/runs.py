"""What a run is asked to do (:class:`RunSettings`) and what it did (:class:`RunResult`).

No numpy here: ``simulation`` (the full path) and ``tiny_run`` (a tiny scene's whole process
without numpy) share them, and so the words of their errors.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from massspring.reference.scene_xml import MAX_STEPS, SceneError, check_step_count, steps_for

INTEGRATOR_CLASSES = {"explicit-euler": "ExplicitEuler", "symplectic-euler": "SymplecticEuler",
                      "linearized-implicit-euler": "LinearizedImplicitEuler", "implicit-euler": "ImplicitEuler"}
ENERGY_GROWTH = 10.0  # warn (or stop) when E - E0 exceeds this many times the initial scale (watch.energy_scale)
CHECKPOINT_EVERY = 256  # steps between a run's checks of its state (and kept states, energy checks: watch)


def energy_grew(total: float, e0: float, scale: float) -> bool:
    """Whether a total energy is past the watch's threshold: non-finite, or above E0 + ENERGY_GROWTH * S."""
    return not (math.isfinite(total) and total - e0 <= ENERGY_GROWTH * scale)


@dataclass
class RunSettings:
    integrator: str
    dt: float
    duration: float

    @property
    def steps(self) -> int:
        return steps_for(self.duration, self.dt)


def settings_for(spec, integrator: str | None = None, dt: float | None = None,
                 duration: float | None = None, max_steps: int = MAX_STEPS) -> RunSettings:
    """The scene's own settings, with command-line overrides; a clear error if any is missing,
    or if the run would take more than ``max_steps`` steps."""
    integrator = integrator or spec.integrator
    dt = spec.dt if dt is None else dt
    duration = spec.duration if duration is None else duration
    if integrator is None or dt is None:
        raise SceneError(f"{spec.path}: the scene has no <integrator type=... dt=...> element; add one or pass --integrator and --dt")
    if duration is None:
        raise SceneError(f"{spec.path}: the scene has no <duration time=...> element; add one or pass --duration")
    if integrator not in INTEGRATOR_CLASSES:
        raise SceneError(f"{spec.path}: integrator {integrator!r} is not available; "
                         f"expected one of {', '.join(INTEGRATOR_CLASSES)}")
    if not dt > 0 or not math.isfinite(dt):
        raise SceneError(f"{spec.path}: dt = {dt} must be a finite number > 0")
    if not duration >= 0 or not math.isfinite(duration):
        raise SceneError(f"{spec.path}: duration = {duration} must be a finite number >= 0")
    check_step_count(spec.path, float(duration), float(dt), max_steps)
    return RunSettings(integrator, float(dt), float(duration))


@dataclass
class RunResult:
    steps: int
    frames: int
    wall_time: float
    energy_start: tuple[float, float, float]
    energy_end: tuple[float, float, float]
    warnings: list[str] = field(default_factory=list)  # the energy watch's (at most one)
    engine: str = "numpy"  # the evaluation path that stepped it (reference.engines)

    @property
    def relative_energy_drift(self) -> float:
        e0, e1 = self.energy_start[2], self.energy_end[2]
        return (e1 - e0) / abs(e0) if e0 != 0 else e1 - e0
