"""Explicit (forward) Euler: x' = x + h v ; v' = v + h M^-1 F(x, v)."""
from __future__ import annotations

import numpy as np


class ExplicitEuler:
    def __init__(self):
        self._grad = None

    def step(self, scene, dt: float) -> None:
        grad = self._grad = scene.grad_u(out=_buffer(self._grad, scene.x))
        x, v = scene.x, scene.v
        hv = v * dt
        if len(scene.fixed_dofs):
            hv[scene.fixed_dofs] = 0.0
        grad *= scene.inverse_mass  # a = -grad / m, zero on fixed particles
        grad *= -dt
        x += hv
        v += grad


def _buffer(buf, like):
    return buf if buf is not None and len(buf) == len(like) else np.empty_like(like)
