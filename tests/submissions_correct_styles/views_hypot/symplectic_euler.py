import numpy as np


class SymplecticEuler:
    def step(self, scene, dt):
        free = np.repeat(~np.asarray(scene.fixed, dtype=bool), 2)
        force = -scene.grad_u()
        a = np.zeros_like(force)
        np.divide(force, scene.m, out=a, where=free)  # no division for fixed particles (their m may be 0)
        scene.v[:] = np.where(free, scene.v + dt * a, scene.v)
        scene.x[:] = np.where(free, scene.x + dt * scene.v, scene.x)
