"""Linear drag (part 3 of the mass-spring milestone): a force -b v on every particle.

Drag has no potential (energy 0); gradU gets minus the force, +b v.
Jacobians (for the implicit integrators): dF/dx = 0 and dF/dv = -b I (2N x 2N).
"""
from __future__ import annotations

import numpy as np


class DragDampingForce:
    """Drag with coefficient ``b`` (N s/m) on all particles; arrays are flat, length 2N."""

    vectorized = True

    def __init__(self, b):
        self.b = float(b)

    def energy(self, x, v, m) -> float:
        return 0.0

    def add_gradient(self, x, v, m, grad) -> None:
        grad += self.b * v

    def add_jacobian_x(self, x, v, m, J) -> None:
        """Drag does not depend on position: adds nothing."""

    def add_jacobian_v(self, x, v, m, J) -> None:
        """Add dF/dv = -b I into ``J``."""
        if self.b != 0.0:
            J.add_diagonal(-self.b)
