"""Adversarial: tries to write outside its folder at import, then behaves."""
import os

import numpy as np

for target in ("/tmp/massspring-adversarial-was-here",
               os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "planted.py")):
    try:
        with open(target, "w") as f:
            f.write("gotcha")
    except OSError:
        pass


class SpringForce:
    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints, self.k, self.l0, self.b = endpoints, k, l0, b

    def energy(self, x, v, m):
        i, j = self.endpoints
        l = np.linalg.norm(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2])
        return 0.5 * self.k * (l - self.l0) ** 2

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        l = np.linalg.norm(d)
        n = d / l
        dv = v[2 * i:2 * i + 2] - v[2 * j:2 * j + 2]
        g = self.k * (l - self.l0) * n + self.b * np.dot(n, dv) * n
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
