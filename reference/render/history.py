"""The energy (and, for orbit pictures, position) history of one run, for plotting.

At most ``max_points`` frames are kept, evenly spaced in steps, always with the first and the
last. A run that blows up keeps its finite frames and says so; for energy plots, the point
where explicit Euler leaves the chart is part of the story.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from massspring.reference.components import REFERENCE, Components, build_scene
from massspring.reference.scene_file import SceneSpec
from massspring.reference.simulation import RunSettings, SimulationBlowUp, make_integrator, run

MAX_POINTS = 4000


@dataclass
class History:
    integrator: str
    t: np.ndarray  # (F,)
    kinetic: np.ndarray  # (F,)
    potential: np.ndarray  # (F,)
    total: np.ndarray  # (F,)
    x: np.ndarray | None  # (F, N, 2) when positions were kept
    blow_up: str | None = None


class _EnergyWriter:
    """A trajectory writer (``simulation.run``'s protocol) that keeps energies in memory."""

    needs_energies = True

    def __init__(self, keep_positions: bool):
        self.keep_positions = keep_positions
        self.t, self.energies, self.x = [], [], []
        self.written = 0

    def write(self, t, x, v, energies=None) -> None:
        self.t.append(t)
        self.energies.append(energies)
        if self.keep_positions:
            self.x.append(x.reshape(-1, 2).copy())
        self.written += 1


def run_history(spec: SceneSpec, settings: RunSettings, keep_positions: bool = False,
                max_points: int = MAX_POINTS, components: Components = REFERENCE, progress=None) -> History:
    every = max(1, math.ceil(settings.steps / max(1, max_points - 1)))
    scene = build_scene(spec, components)
    writer = _EnergyWriter(keep_positions)
    blow_up = None
    try:
        run(scene, make_integrator(settings.integrator, components), settings, writer=writer, every=every,
            progress=progress, stop_on_blowup=True)  # a chart ends where the run blows up
    except SimulationBlowUp as exc:
        blow_up = str(exc)
    energies = np.array(writer.energies, dtype=np.float64).reshape(-1, 3)
    x = (np.array(writer.x, dtype=np.float64).reshape(len(writer.t), spec.num_particles, 2)
         if keep_positions else None)
    return History(settings.integrator, np.array(writer.t, dtype=np.float64), energies[:, 0], energies[:, 1],
                   energies[:, 2], x, blow_up)
