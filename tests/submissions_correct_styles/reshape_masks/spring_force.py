import numpy as np


class SpringForce:
    def __init__(self, endpoints, k, l0, b=0.0):
        self.e = np.array(endpoints)
        self.k = k
        self.l0 = l0
        self.b = b

    def energy(self, x, v, m):
        p = x.reshape(-1, 2)
        d = p[self.e[0]] - p[self.e[1]]
        return 0.5 * self.k * (np.sqrt(d @ d) - self.l0) ** 2

    def add_gradient(self, x, v, m, grad):
        p, u = x.reshape(-1, 2), v.reshape(-1, 2)
        G = grad.reshape(-1, 2)  # a view of grad
        i, j = self.e
        d = p[i] - p[j]
        l = np.linalg.norm(d)
        n = d / l
        g = self.k * (l - self.l0) * n + self.b * np.dot(n, u[i] - u[j]) * n
        G[i] += g
        G[j] -= g
