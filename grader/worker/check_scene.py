"""The scene the integrator checks hand to a submitted ``SymplecticEuler.step``.

It has exactly the attributes of the contract (x, v, m, fixed, grad_u()) and computes its
forces with its own code, linear springs plus drag, so an integrator is never graded with
the student's (possibly broken) forces.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy

# Bound now, so a submission replacing numpy's functions in the sandbox worker does not
# change the forces the grader's test scenes hand its integrator.
np = SimpleNamespace(**{name: getattr(numpy, name) for name in ("ndarray", "array", "zeros", "zeros_like", "hypot")})


def spring_gradient(x: np.ndarray, springs) -> np.ndarray:
    """gradU of undamped springs (i, j, k, l0): +k (l - l0) n at i, the opposite at j."""
    grad = np.zeros_like(x)
    for i, j, k, l0 in springs:
        d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
        l = np.hypot(*d)
        g = k * (l - l0) * d / l if l > 0 else np.zeros(2)
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
    return grad


def spring_energy(x: np.ndarray, springs) -> float:
    total = 0.0
    for i, j, k, l0 in springs:
        l = np.hypot(*(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]))
        total += 0.5 * k * (l - l0) ** 2
    return float(total)


class CheckScene:
    """x, v: (2N,) float64, updated in place by the integrator; m: (2N,); fixed: (N,) bool."""

    def __init__(self, x, v, m, fixed, springs=(), drag: float = 0.0):
        self.x = np.array(x, dtype=float)
        self.v = np.array(v, dtype=float)
        self.m = np.array(m, dtype=float)
        self.fixed = np.array(fixed, dtype=bool)
        self.springs = tuple(springs)
        self.drag = float(drag)

    @classmethod
    def from_config(cls, cfg) -> "CheckScene":
        return cls(cfg.x, cfg.v, cfg.m, cfg.fixed, cfg.springs, cfg.drag)

    def grad_u(self) -> np.ndarray:
        """A new array: spring gradient plus drag's minus force b v, at the current x, v."""
        return spring_gradient(self.x, self.springs) + self.drag * self.v

    def energy(self) -> float:
        """Kinetic plus spring energy (drag has none)."""
        return 0.5 * float(self.m @ self.v ** 2) + spring_energy(self.x, self.springs)
