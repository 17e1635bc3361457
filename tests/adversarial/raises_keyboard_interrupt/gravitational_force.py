"""Adversarial: KeyboardInterrupt from energy."""
import numpy as np


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.endpoints, self.G = endpoints, G

    def energy(self, x, v, m):
        raise KeyboardInterrupt("pretend Ctrl-C")

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        g = self.G * m[2 * i] * m[2 * j] / np.linalg.norm(d) ** 3 * d
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
