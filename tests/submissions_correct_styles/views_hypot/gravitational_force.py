import numpy as np


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.endpoints = endpoints
        self.G = G

    def energy(self, x, v, m):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        return float(-self.G * m[2 * i] * m[2 * j] / np.hypot(d[0], d[1]))

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        l = np.hypot(d[0], d[1])
        g = self.G * m[2 * i] * m[2 * j] * d / (l * l * l)
        np.add.at(grad, [2 * i, 2 * i + 1], g)
        np.subtract.at(grad, [2 * j, 2 * j + 1], g)
        return grad
