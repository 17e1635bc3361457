"""Pairwise gravitation (part 2 of the mass-spring milestone).

For a pair i, j with constant G, l = |x_i - x_j|: potential -G m_i m_j / l, whose gradient
with respect to x_i is G m_i m_j (x_i - x_j) / l^3 (and minus that for x_j). Only the pairs
the scene lists attract each other: there is no all-pairs sum.
"""
from __future__ import annotations

import numpy as np

from ._pairs import PairIncidence


class GravitationalForce:
    """Newtonian attraction between listed pairs, evaluated as one batch.

    ``endpoints`` is one pair ``(i, j)`` or an (P, 2) array; ``G`` a scalar or length-P array.
    Masses come from the flat 2N mass vector ``m`` (each particle's mass twice).
    """

    vectorized = True

    def __init__(self, endpoints, G):
        self.endpoints = np.atleast_2d(np.asarray(endpoints, dtype=np.intp))
        self.G = np.broadcast_to(np.asarray(G, dtype=np.float64), (len(self.endpoints),)).copy()
        self._mass_index = 2 * self.endpoints.T  # (2, P): where m holds m_i and m_j
        self._pairs = PairIncidence(self.endpoints)

    def _geometry(self, x, m):
        d = self._pairs.difference(x)
        l = PairIncidence.length(d)
        gmm = np.multiply.reduce(m.take(self._mass_index))
        gmm *= self.G
        return d, l, gmm

    def energy(self, x, v, m) -> float:
        _, l, gmm = self._geometry(x, m)
        return -float(np.sum(gmm / l))

    def add_gradient(self, x, v, m, grad) -> None:
        d, l, gmm = self._geometry(x, m)
        d *= np.divide(gmm, l * l * l, out=gmm)  # G m_i m_j / l^3
        self._pairs.scatter(grad, d)
