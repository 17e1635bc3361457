"""Pairwise gravitation (part 2 of the mass-spring milestone).

For a pair i, j with constant G, l = |x_i - x_j|: potential -G m_i m_j / l, whose gradient
with respect to x_i is G m_i m_j (x_i - x_j) / l^3 (and minus that for x_j). Only the pairs
the scene lists attract each other: there is no all-pairs sum.

Jacobian (for the implicit integrators). The force on i is F_i = -G m_i m_j d / l^3 with
d = x_i - x_j, and F_j = -F_i. Since d(d / l^3)/dd = I / l^3 - 3 d d^T / l^5, the 2x2 block is
dF_i/dd = -(G m_i m_j / l^3) (I - 3 n n^T) with n = d / l: symmetric, and dF/dx of the pair is
[[B, -B], [-B, B]] over (x_i, x_j). The force does not depend on v (dF/dv = 0).
"""
from __future__ import annotations

import numpy as np

from massspring.reference.pairs import PairIncidence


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

    def add_jacobian_x(self, x, v, m, J) -> None:
        """Add dF/dx = -(G m_i m_j / l^3) (I - 3 n n^T) per pair (as a pair block) into ``J``."""
        d, l, gmm = self._geometry(x, m)
        n = d / l
        scale = -gmm / (l * l * l)
        block = (-3.0 * scale) * n[:, None, :] * n[None, :, :]
        block[0, 0] += scale
        block[1, 1] += scale
        self._pairs.add_blocks(J, block)

    def add_jacobian_v(self, x, v, m, J) -> None:
        """Gravitation does not depend on velocity: adds nothing."""
