"""Explicit (forward) Euler: x' = x + h v ; v' = v + h M^-1 F(x, v)."""
from __future__ import annotations

from massspring.reference.motion import fixed_dofs, inverse_mass


class ExplicitEuler:
    def step(self, scene, dt: float) -> None:
        grad = scene.grad_u()
        hv = scene.v * dt
        fixed = fixed_dofs(scene)
        if len(fixed):
            hv[fixed] = 0.0
        grad *= inverse_mass(scene)  # a = -grad / m, zero on fixed particles
        grad *= -dt
        scene.x += hv
        scene.v += grad
