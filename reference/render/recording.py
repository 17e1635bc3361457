"""Run a scene with the reference simulator and keep what a picture needs, at chosen times.

A movie at ``fps`` frames per second of video, ``speed`` simulated seconds per second of video,
shows the state at t = k * speed / fps. The simulator steps at the scene's dt; a frame shows
the step nearest its time (the same state ``massspring simulate`` writes). Scripts run as
usual, and the colours they change are kept per frame. Particles with a <particlepath> are
also sampled at least eight times per frame (every step when steps are coarser), so their
trails stay smooth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from massspring.reference.components import REFERENCE, Components, build_scene
from massspring.reference.scene_file import SceneSpec
from massspring.reference.simulation import RunSettings, SimulationBlowUp, make_integrator, run

TRAIL_SAMPLES_PER_FRAME = 8


@dataclass
class Recording:
    """Frames of one run. Particle i of frame k is ``x[k, i]``."""

    spec: SceneSpec
    settings: RunSettings
    t: np.ndarray  # (F,) simulated time of each frame, seconds
    x: np.ndarray  # (F, N, 2) positions
    particle_color: list[np.ndarray]  # F arrays (N, 3), 0..1; consecutive frames share unchanged arrays
    edge_color: list[np.ndarray]  # F arrays (E, 3)
    trail_particles: np.ndarray  # (P,) particles that have a <particlepath>
    trail_t: np.ndarray  # (T,) times of the trail samples
    trail_x: np.ndarray  # (T, P, 2) their positions
    blow_up: str | None = None  # why the run stopped early, if it did

    @property
    def frames(self) -> int:
        return len(self.t)

    @property
    def colors_change(self) -> bool:
        """Whether a script changed any colour during the run."""
        return any(c is not self.particle_color[0] for c in self.particle_color) or \
            any(c is not self.edge_color[0] for c in self.edge_color)


def frame_times(duration: float, fps: float, speed: float = 1.0) -> np.ndarray:
    """t = k * speed / fps for every k with t <= duration (so the first frame is t = 0)."""
    count = int(math.floor(duration * fps / speed + 1e-9)) + 1
    return np.arange(count) * (speed / fps)


class _Sampler:
    """A trajectory writer (the protocol of ``simulation.run``) that keeps only chosen steps."""

    needs_energies = False

    def __init__(self, scene, settings: RunSettings, times: np.ndarray, trail_interval: float | None):
        self.scene, self.dt = scene, settings.dt
        self.frame_steps = np.minimum(np.rint(np.asarray(times) / self.dt), settings.steps).astype(np.int64)
        self.next = 0
        self.trail_particles = np.unique([p.particle for p in scene.spec.particle_paths]).astype(np.intp)
        self.trail_stride = max(1, int(trail_interval / self.dt + 1e-9)) if trail_interval else 1
        self.t, self.x, self.particle_color, self.edge_color = [], [], [], []
        self.trail_t, self.trail_x = [], []
        self.written = 0

    def write(self, t: float, x: np.ndarray, v: np.ndarray, energies=None) -> None:
        self.written += 1
        n = int(round(t / self.dt))
        if len(self.trail_particles) and n % self.trail_stride == 0:
            self.trail_t.append(t)
            self.trail_x.append(x.reshape(-1, 2)[self.trail_particles].copy())
        while self.next < len(self.frame_steps) and self.frame_steps[self.next] <= n:
            self.t.append(t)
            self.x.append(x.reshape(-1, 2).copy())
            self.particle_color.append(_unless_unchanged(self.scene.particle_color, self.particle_color))
            self.edge_color.append(_unless_unchanged(self.scene.edge_color, self.edge_color))
            self.next += 1


def _unless_unchanged(current: np.ndarray, kept: list[np.ndarray]) -> np.ndarray:
    """The previous frame's array when the colours did not change, else a copy."""
    if kept and np.array_equal(kept[-1], current):
        return kept[-1]
    return current.copy()


def record(spec: SceneSpec, settings: RunSettings, times: np.ndarray, components: Components = REFERENCE,
           progress=None) -> Recording:
    """Run ``spec`` and keep the frames nearest ``times`` (sorted, seconds).

    A blow-up does not raise: the recording ends at the last finite frame and says why in
    ``blow_up``.
    """
    times = np.asarray(times, dtype=np.float64)
    interval = float(np.min(np.diff(times))) / TRAIL_SAMPLES_PER_FRAME if len(times) > 1 else None
    scene = build_scene(spec, components)
    sampler = _Sampler(scene, settings, times, interval)
    blow_up = None
    try:
        run(scene, make_integrator(settings.integrator, components), settings, writer=sampler, progress=progress,
            stop_on_blowup=True)  # a movie ends where the run blows up
    except SimulationBlowUp as exc:
        blow_up = str(exc)
    n, p = spec.num_particles, len(sampler.trail_particles)
    return Recording(
        spec=spec, settings=settings,
        t=np.array(sampler.t, dtype=np.float64),
        x=np.array(sampler.x, dtype=np.float64).reshape(len(sampler.t), n, 2),
        particle_color=sampler.particle_color, edge_color=sampler.edge_color,
        trail_particles=sampler.trail_particles,
        trail_t=np.array(sampler.trail_t, dtype=np.float64),
        trail_x=np.array(sampler.trail_x, dtype=np.float64).reshape(len(sampler.trail_t), p, 2),
        blow_up=blow_up)
