class DragDampingForce:
    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return 0

    def add_gradient(self, x, v, m, grad):
        grad[:] += self.b * v
