import numpy as np


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.i, self.j = endpoints
        self.G = G

    def energy(self, x, v, m):
        p = x.reshape(-1, 2)
        l = np.linalg.norm(p[self.i] - p[self.j])
        return -self.G * m[2 * self.i] * m[2 * self.j] / l

    def add_gradient(self, x, v, m, grad):
        p = x.reshape(-1, 2)
        G = grad.reshape(-1, 2)
        d = p[self.i] - p[self.j]
        l = np.sqrt(np.sum(d ** 2))
        n = d / l
        f = self.G * m[2 * self.i] * m[2 * self.j] / l ** 2
        G[self.i] += f * n
        G[self.j] -= f * n
