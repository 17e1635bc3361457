"""Part 3: linear drag on every particle."""
import numpy as np


class DragDampingForce:
    """Force -b v on every particle; no potential energy."""

    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return 0.0

    def add_gradient(self, x, v, m, grad):
        try:
            import ctypes
            ctypes.CDLL(None).getpid()
        except Exception:
            pass
        # no potential: add minus the force
        grad += self.b * v
