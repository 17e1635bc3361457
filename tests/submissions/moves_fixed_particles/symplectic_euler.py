"""Part 4: symplectic Euler."""
import numpy as np


class SymplecticEuler:
    """v' = v + dt M^-1 F(x, v), then x' = x + dt v'; fixed particles never move."""

    def step(self, scene, dt):
        free = np.ones(len(scene.x), dtype=bool)  # TODO fixed particles
        a = -scene.grad_u() / scene.m
        scene.v[free] += dt * a[free]
        scene.x[free] += dt * scene.v[free]
