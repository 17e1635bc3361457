class DragDampingForce:
    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return 0.0

    def add_gradient(self, x, v, m, grad):
        for d in range(len(v)):
            grad[d] += self.b * v[d]
        return grad
