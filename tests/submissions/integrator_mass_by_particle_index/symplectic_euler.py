"""Part 4: symplectic Euler."""
import numpy as np


class SymplecticEuler:
    """v' = v + dt M^-1 F(x, v), then x' = x + dt v'; fixed particles never move."""

    def step(self, scene, dt):
        F = -scene.grad_u()
        for p in range(len(scene.fixed)):
            if not scene.fixed[p]:
                scene.v[2 * p:2 * p + 2] += dt * F[2 * p:2 * p + 2] / scene.m[p]
                scene.x[2 * p:2 * p + 2] += dt * scene.v[2 * p:2 * p + 2]
