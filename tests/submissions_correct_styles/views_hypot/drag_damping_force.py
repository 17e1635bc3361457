import numpy as np


class DragDampingForce:
    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return np.float64(0.0)

    def add_gradient(self, x, v, m, grad):
        np.add(grad, self.b * v, out=grad)
        return grad
