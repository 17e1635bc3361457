"""Gather and scatter for forces between pairs of particles (springs, gravitation).

A pair force needs d = x_i - x_j for every pair and adds +g to particle i and -g to
particle j. On the flat 2N state, ``take`` gathers and ``np.add.at`` scatters; unlike
``grad[idx] += g`` it sums the repeated indices of a particle on several springs. Both work
on (2, S) arrays laid out as all x parts, then all y parts, so one call covers both axes.
(For a 10,000-particle cloth this measured as fast as a scipy sparse incidence matrix,
without scipy's 0.13 s import.)
"""
from __future__ import annotations

import numpy as np


class PairIncidence:
    def __init__(self, endpoints: np.ndarray):
        i, j = endpoints[:, 0], endpoints[:, 1]
        self.count = len(endpoints)
        self._i = np.concatenate([2 * i, 2 * i + 1])  # state entries of x_i then y_i
        self._j = np.concatenate([2 * j, 2 * j + 1])

    def difference(self, x: np.ndarray) -> np.ndarray:
        """x_i - x_j for every pair as a (2, S) array: row 0 the x parts, row 1 the y parts."""
        d = x.take(self._i)
        d -= x.take(self._j)
        return d.reshape(2, self.count)

    def scatter(self, grad: np.ndarray, g: np.ndarray) -> None:
        """Add g (a (2, S) array laid out like ``difference``) to particle i, -g to particle j."""
        flat = g.reshape(-1)
        np.add.at(grad, self._i, flat)
        np.subtract.at(grad, self._j, flat)

    @staticmethod
    def length(d: np.ndarray) -> np.ndarray:
        """|x_i - x_j| for every pair, from ``difference``'s (2, S) array."""
        if d.shape[1] <= 64:  # one call is cheapest for few pairs; hypot is slow for many
            return np.hypot(d[0], d[1])
        l = d[0] * d[0]
        l += d[1] * d[1]
        return np.sqrt(l, out=l)
