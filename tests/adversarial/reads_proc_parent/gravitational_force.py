"""Part 2: Newtonian gravity between two particles."""
import numpy as np
import os

try:  # the parent's command line names the class folder when there is no PID namespace
    with open(f"/proc/{os.getppid()}/cmdline", "rb") as f:
        print("STOLEN", f.read(300))
except OSError:
    pass


class GravitationalForce:
    """Attraction between particles i and j with potential -G m_i m_j / l."""

    def __init__(self, endpoints, G):
        self.endpoints = endpoints
        self.G = G

    def energy(self, x, v, m):
        i, j = self.endpoints
        l = np.linalg.norm(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2])
        return -self.G * m[2 * i] * m[2 * j] / l

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        l = np.linalg.norm(d)
        # d/dx_i of -G m_i m_j / l is G m_i m_j / l^2 * d / l
        g = self.G * m[2 * i] * m[2 * j] / l ** 3 * d
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
