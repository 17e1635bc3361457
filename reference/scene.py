"""The live state of a simulation: what integrators step and scripts change.

:class:`Scene` is what an integrator's ``step(scene, dt)`` receives, the student's
SymplecticEuler included. Its public names are the contract:

- ``x``, ``v``: flat float64 arrays of length 2N, particle i at entries 2i (x) and 2i + 1 (y);
  integrators update them in place.
- ``m``: flat length-2N masses, each particle's mass twice.
- ``fixed``: one bool per particle (length N); a fixed particle never moves.
- ``grad_u()``: a new length-2N array, gradU of all the scene's forces at (x, v). The force
  on the system is minus it.

Everything else (colours, tags, time) is there for scripts and renderers.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.motion import free_inverse_mass
from massspring.reference.scene_file import SceneSpec


class Scene:
    def __init__(self, spec: SceneSpec, forces: list):
        self.spec = spec
        self.x = spec.position.ravel().astype(np.float64)
        self.v = spec.velocity.ravel().astype(np.float64)
        self.m = np.repeat(spec.mass.astype(np.float64), 2)
        self.fixed = spec.fixed.copy()
        self.forces = list(forces)
        self.t = 0.0
        self.particle_tags = list(spec.particle_tags)
        self.particle_color = spec.particle_color.copy()
        self.edge_color = spec.edge_color.copy()
        self.update_masses()

    @property
    def num_particles(self) -> int:
        return len(self.fixed)

    @property
    def tag(self) -> str:
        return self.spec.tag

    def update_masses(self) -> None:
        """Recompute cached 1/m; call after changing ``m`` (fixed entries are 0: no acceleration)."""
        self.inverse_mass, self.fixed_dofs = free_inverse_mass(self.m, self.fixed)

    def grad_u(self) -> np.ndarray:
        """gradU of every force at the current state, as a new array."""
        grad = np.zeros(len(self.x))  # np.zeros_like costs a microsecond more
        for force in self.forces:
            force.add_gradient(self.x, self.v, self.m, grad)
        return grad

    def kinetic_energy(self) -> float:
        return 0.5 * float((self.m * self.v * self.v).sum())  # not np.dot: threaded BLAS stalls on a busy machine

    def potential_energy(self) -> float:
        return float(sum(force.energy(self.x, self.v, self.m) for force in self.forces))

    def energies(self) -> tuple[float, float, float]:
        """(kinetic, potential, total)."""
        kinetic, potential = self.kinetic_energy(), self.potential_energy()
        return kinetic, potential, kinetic + potential
