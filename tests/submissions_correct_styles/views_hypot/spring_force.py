import numpy as np


class SpringForce:
    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints = tuple(endpoints)
        self.k, self.l0, self.b = float(k), float(l0), float(b)

    def _d(self, x):
        i, j = self.endpoints
        return x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]

    def energy(self, x, v, m):
        return np.float64(0.5 * self.k * (np.hypot(*self._d(x)) - self.l0) ** 2)

    def add_gradient(self, x, v, m, grad):
        i, j = self.endpoints
        d = self._d(x)
        l = np.hypot(d[0], d[1])
        n = d / l
        dv = v[2 * i:2 * i + 2] - v[2 * j:2 * j + 2]
        g = (self.k * (l - self.l0) + self.b * n.dot(dv)) * n
        gi = grad[2 * i:2 * i + 2]  # views: += writes into grad
        gj = grad[2 * j:2 * j + 2]
        gi += g
        gj -= g
        return grad
