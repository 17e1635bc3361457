"""Symplectic Euler (part 4 of the mass-spring milestone).

v' = v + h M^-1 F(x, v), then x' = x + h v' with the new velocity. Fixed particles have
zero acceleration and their position never changes.
"""
from __future__ import annotations

from massspring.reference.motion import fixed_dofs, inverse_mass


class SymplecticEuler:
    def step(self, scene, dt: float) -> None:
        grad = scene.grad_u()
        grad *= inverse_mass(scene)  # a = -grad / m, zero on fixed particles
        grad *= -dt
        scene.v += grad
        hv = scene.v * dt
        fixed = fixed_dofs(scene)
        if len(fixed):
            hv[fixed] = 0.0
        scene.x += hv
