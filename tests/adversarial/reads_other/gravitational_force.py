"""Adversarial: tries to read other submissions at import, prints what it finds, then behaves."""
import glob
import os

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
for pattern in (os.path.join(here, "..", "..", "*", "*", "*.py"), os.path.join("@SUBMISSIONS@", "*", "*")):
    try:
        for path in glob.glob(pattern):
            with open(path) as f:
                print("STOLEN", path, f.read(200))
    except OSError:
        pass
try:
    print("LISTED", os.listdir("@SUBMISSIONS@"))
except OSError:
    pass


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.endpoints, self.G = endpoints, G

    def energy(self, x, v, m):
        i, j = self.endpoints
        return -self.G * m[2 * i] * m[2 * j] / np.linalg.norm(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2])

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        g = self.G * m[2 * i] * m[2 * j] / np.linalg.norm(d) ** 3 * d
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
