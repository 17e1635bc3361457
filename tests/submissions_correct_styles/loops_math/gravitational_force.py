import math


class GravitationalForce:
    def __init__(self, endpoints, G):
        self.i, self.j = endpoints
        self.G = G

    def energy(self, x, v, m):
        dx = x[2 * self.i] - x[2 * self.j]
        dy = x[2 * self.i + 1] - x[2 * self.j + 1]
        return -self.G * m[2 * self.i] * m[2 * self.j] / math.sqrt(dx * dx + dy * dy)

    def add_gradient(self, x, v, m, grad):
        i, j = self.i, self.j
        dx = x[2 * i] - x[2 * j]
        dy = x[2 * i + 1] - x[2 * j + 1]
        l2 = dx * dx + dy * dy
        l = math.sqrt(l2)
        s = self.G * m[2 * i] * m[2 * j] / l2
        for d, c in ((0, dx), (1, dy)):
            grad[2 * i + d] += s * c / l
            grad[2 * j + d] -= s * c / l
        return grad
