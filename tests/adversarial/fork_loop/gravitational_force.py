"""Adversarial: a bounded fork loop (40 children that sleep 2 s) in GravitationalForce.add_gradient."""
import os
import time

import numpy as np


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.endpoints, self.G = endpoints, G

    def energy(self, x, v, m):
        i, j = self.endpoints
        return -self.G * m[2 * i] * m[2 * j] / np.linalg.norm(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2])

    def add_gradient(self, x, v, m, grad):
        for _ in range(40):
            if os.fork() == 0:
                time.sleep(2)
                os._exit(0)
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        g = self.G * m[2 * i] * m[2 * j] / np.linalg.norm(d) ** 3 * d
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
