import math


class SpringForce:
    def __init__(self, endpoints, k, l0, b=0.0):
        self.i, self.j = endpoints
        self.k, self.l0, self.b = k, l0, b

    def energy(self, x, v, m):
        dx = x[2 * self.i] - x[2 * self.j]
        dy = x[2 * self.i + 1] - x[2 * self.j + 1]
        l = math.sqrt(dx * dx + dy * dy)
        return 0.5 * self.k * (l - self.l0) * (l - self.l0)

    def add_gradient(self, x, v, m, grad):
        i, j = self.i, self.j
        dx = x[2 * i] - x[2 * j]
        dy = x[2 * i + 1] - x[2 * j + 1]
        l = math.sqrt(dx * dx + dy * dy)
        nx, ny = dx / l, dy / l
        dvx = v[2 * i] - v[2 * j]
        dvy = v[2 * i + 1] - v[2 * j + 1]
        s = self.k * (l - self.l0) + self.b * (nx * dvx + ny * dvy)
        for d, n in ((0, nx), (1, ny)):
            grad[2 * i + d] += s * n
            grad[2 * j + d] -= s * n
        return grad
