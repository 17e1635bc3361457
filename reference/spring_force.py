"""Springs with internal damping (part 1 of the mass-spring milestone).

For a spring between particles i and j with stiffness k, rest length l0 and damping b,
l = |x_i - x_j| and n = (x_i - x_j) / l:

- potential 1/2 k (l - l0)^2, whose gradient with respect to x_i is k (l - l0) n
  (and minus that for x_j);
- internal damping, a force -b (n . (v_i - v_j)) n on i and the opposite on j. It has no
  potential, so gradU gets minus the force: +b (n . (v_i - v_j)) n for i.
"""
from __future__ import annotations

import numpy as np

from ._pairs import PairIncidence


class SpringForce:
    """Damped Hookean springs, all of a scene's springs evaluated as one batch.

    ``endpoints`` is one pair ``(i, j)`` of particle indices or an (S, 2) array of them;
    ``k`` (N/m), ``l0`` (m) and ``b`` (N s/m) are scalars or arrays of length S.
    State arrays are flat, length 2N: particle i at entries 2i (x) and 2i + 1 (y).
    """

    vectorized = True  # one instance may hold many springs

    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints = np.atleast_2d(np.asarray(endpoints, dtype=np.intp))
        count = len(self.endpoints)
        self.k, self.l0, self.b = (np.broadcast_to(np.asarray(a, dtype=np.float64), (count,)).copy() for a in (k, l0, b))
        self._k_l0 = self.k * self.l0
        self._damped = bool(np.any(self.b != 0))
        self._pairs = PairIncidence(self.endpoints)

    def energy(self, x, v, m) -> float:
        stretch = PairIncidence.length(self._pairs.difference(x)) - self.l0
        return 0.5 * float(np.dot(self.k * stretch, stretch))

    def add_gradient(self, x, v, m, grad) -> None:
        d = self._pairs.difference(x)
        l = PairIncidence.length(d)
        # c d = k (l - l0) n + b (n . dv) n, with n = d / l
        c = np.divide(self._k_l0, l)
        np.subtract(self.k, c, out=c)
        if self._damped:
            dv = self._pairs.difference(v)
            power = d[0] * dv[0]
            power += d[1] * dv[1]
            power *= self.b
            l *= l
            power /= l
            c += power
        d *= c
        self._pairs.scatter(grad, d)
