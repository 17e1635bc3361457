"""Uniform gravity: every particle feels m (fx, fy); potential -sum_i m_i (fx, fy) . x_i.

The force is constant, so both Jacobians (for the implicit integrators) are zero.
"""
from __future__ import annotations

import numpy as np


class SimpleGravityForce:
    """Uniform acceleration ``(fx, fy)`` (m/s^2); arrays are flat, length 2N."""

    vectorized = True

    def __init__(self, fx, fy):
        self.g = (float(fx), float(fy))
        self._g_flat = np.zeros(0)

    def _field(self, n_dofs: int) -> np.ndarray:
        if len(self._g_flat) != n_dofs:
            self._g_flat = np.tile(self.g, n_dofs // 2)
        return self._g_flat

    def energy(self, x, v, m) -> float:
        return -float((m * self._field(len(x)) * x).sum())

    def add_gradient(self, x, v, m, grad) -> None:
        grad -= m * self._field(len(x))

    def add_jacobian_x(self, x, v, m, J) -> None:
        """The force is constant in x: adds nothing."""

    def add_jacobian_v(self, x, v, m, J) -> None:
        """The force is constant in v: adds nothing."""
