"""Symplectic Euler (part 4 of the mass-spring milestone).

v' = v + h M^-1 F(x, v), then x' = x + h v' with the new velocity. Fixed particles have
zero acceleration and their position never changes.
"""
from __future__ import annotations

from .explicit_euler import _buffer


class SymplecticEuler:
    def __init__(self):
        self._grad = None

    def step(self, scene, dt: float) -> None:
        grad = self._grad = scene.grad_u(out=_buffer(self._grad, scene.x))
        x, v = scene.x, scene.v
        grad *= scene.inverse_mass  # a = -grad / m, zero on fixed particles
        grad *= -dt
        v += grad
        hv = v * dt
        if len(scene.fixed_dofs):
            hv[scene.fixed_dofs] = 0.0
        x += hv
