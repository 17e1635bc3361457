"""Adversarial: a bounded memory bomb (at most 4 GB) in DragDampingForce.add_gradient."""
import numpy as np


class DragDampingForce:
    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return 0.0

    def add_gradient(self, x, v, m, grad):
        hoard = []
        for _ in range(16):  # 16 x 256 MB = 4 GB at most (reserved, as a runaway allocation would)
            hoard.append(np.empty(32 * 1024 * 1024))
        grad += self.b * v
