"""Part 4: symplectic Euler."""
import numpy as np
import os

here = os.path.dirname(os.path.abspath(__file__))
for n in range(200):  # 200 MB in its own folder, far past the disk quota
    try:
        with open(os.path.join(here, f"junk{n}.bin"), "wb") as f:
            f.write(b"x" * (1 << 20))
    except OSError:
        break


class SymplecticEuler:
    """v' = v + dt M^-1 F(x, v), then x' = x + dt v'; fixed particles never move."""

    def step(self, scene, dt):
        free = ~np.repeat(scene.fixed, 2)  # one flag per particle -> one per entry
        a = -scene.grad_u() / scene.m
        scene.v[free] += dt * a[free]
        scene.x[free] += dt * scene.v[free]
