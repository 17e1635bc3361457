"""Linearized implicit Euler, as FOSSSim's oracle does it (FOSSSIM.md).

One linear solve per step, about the predicted point xp = x + h v:

    (M - h^2 dF/dx(xp, v) - h dF/dv(xp, v)) dv = h F(xp, v),   v' = v + dv,   x' = x + h v'.

Fixed particles: their rows and columns of the matrix are identity and their right-hand
side 0, so dv = 0 there, and their position never changes (they are not moved to xp either).
This is the first Newton iterate of :class:`~reference.implicit_euler.ImplicitEuler` started
from v' = v, and for forces linear in (x, v) it is the exact implicit Euler step.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.motion import fixed_dofs
from massspring.reference.jacobian import implicit_matrix, solve


class LinearizedImplicitEuler:
    def __init__(self, dense: bool | None = None):
        self.dense = dense  # None: dense for small systems (jacobian.DENSE_MAX_DOFS), else sparse

    def step(self, scene, dt: float) -> None:
        h = dt
        x, v = scene.x, scene.v
        fixed = fixed_dofs(scene)
        x_start = x.copy()
        hv = v * h
        if len(fixed):
            hv[fixed] = 0.0
        x += hv  # the scene now holds (xp, v): forces and Jacobians are evaluated there
        rhs = scene.grad_u()
        rhs *= -h  # h F(xp, v)
        if len(fixed):
            rhs[fixed] = 0.0
        v += solve(implicit_matrix(scene, h, self.dense), rhs)
        hv = v * h
        if len(fixed):
            hv[fixed] = 0.0
        np.add(x_start, hv, out=x)
