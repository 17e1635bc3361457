"""Adversarial: raise SystemExit from add_gradient."""


class DragDampingForce:
    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        return 0.0

    def add_gradient(self, x, v, m, grad):
        raise SystemExit("stop grading")
