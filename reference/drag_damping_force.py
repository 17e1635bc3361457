"""Linear drag (part 3 of the mass-spring milestone): a force -b v on every particle.

Drag has no potential (energy 0); gradU gets minus the force, +b v.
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
