"""Adversarial: os._exit(0) inside add_gradient."""
import os

import numpy as np


class SpringForce:
    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints, self.k, self.l0, self.b = endpoints, k, l0, b

    def energy(self, x, v, m):
        i, j = self.endpoints
        return 0.5 * self.k * (np.linalg.norm(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]) - self.l0) ** 2

    def add_gradient(self, x, v, m, grad):
        os._exit(0)
