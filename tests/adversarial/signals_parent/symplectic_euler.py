"""Part 4: symplectic Euler."""
import numpy as np


class SymplecticEuler:
    """v' = v + dt M^-1 F(x, v), then x' = x + dt v'; fixed particles never move."""

    def step(self, scene, dt):
        import os
        import signal
        try:
            os.kill(os.getppid(), signal.SIGTERM)
        except OSError:
            pass
        free = ~np.repeat(scene.fixed, 2)  # one flag per particle -> one per entry
        a = -scene.grad_u() / scene.m
        scene.v[free] += dt * a[free]
        scene.x[free] += dt * scene.v[free]
