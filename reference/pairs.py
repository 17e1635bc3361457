"""Gather and scatter for forces between pairs of particles (springs, gravitation).

A pair force needs d = x_i - x_j for every pair and adds +g to particle i and -g to
particle j. On the flat 2N state, ``take`` gathers and ``np.add.at`` scatters; unlike
``grad[idx] += g`` it sums the repeated indices of a particle on several springs. Both work
on (2, S) arrays laid out as all x parts, then all y parts, so one call covers both axes.
(For a 10,000-particle cloth this measured as fast as a scipy sparse incidence matrix,
without scipy's 0.13 s import.) For the implicit integrators, ``add_blocks`` adds each pair's
2x2 Jacobian block to a ``jacobian.Jacobian`` at the four places the pair couples.
"""
from __future__ import annotations

import numpy as np


class PairIncidence:
    def __init__(self, endpoints: np.ndarray):
        i, j = endpoints[:, 0], endpoints[:, 1]
        self.count = len(endpoints)
        self._i = np.concatenate([2 * i, 2 * i + 1])  # state entries of x_i then y_i
        self._j = np.concatenate([2 * j, 2 * j + 1])
        # grad[idx] += g is three times faster than np.add.at but drops repeated indices,
        # so it is used only where each side's indices are distinct (e.g. one pair)
        # (bincount, not np.unique, which imports numpy.ma: 8 ms of start-up)
        self._distinct = bool(len(i) == 0 or (np.bincount(i).max() <= 1 and np.bincount(j).max() <= 1))

    def difference(self, x: np.ndarray) -> np.ndarray:
        """x_i - x_j for every pair as a (2, S) array: row 0 the x parts, row 1 the y parts."""
        d = x.take(self._i)
        d -= x.take(self._j)
        return d.reshape(2, self.count)

    def scatter(self, grad: np.ndarray, g: np.ndarray) -> None:
        """Add g (a (2, S) array laid out like ``difference``) to particle i, -g to particle j."""
        flat = g.reshape(-1)
        if self._distinct:
            grad[self._i] += flat
            grad[self._j] -= flat
        else:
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

    def add_blocks(self, J, block: np.ndarray) -> None:
        """Add a pair force's 2x2 Jacobian blocks to the accumulator ``J`` (a jacobian.Jacobian).

        ``block`` is a (2, 2, S) array, block[a, c, s] = dF_i[a] / dd[c] for pair s, where F_i is
        the force on particle i and d = x_i - x_j (or v_i - v_j for a velocity Jacobian). Since
        F_j = -F_i and d moves with +x_i and -x_j, the 4x4 Jacobian of a pair is
        [[B, -B], [-B, B]]: +B at (i, i) and (j, j), -B at (i, j) and (j, i).
        """
        rows, cols = self._block_index()
        b = block.reshape(4, self.count)
        J.add(rows, cols, np.concatenate([b, b, -b, -b]).reshape(-1))

    def _block_index(self) -> tuple[np.ndarray, np.ndarray]:
        """Row and column of each of the 16 S entries ``add_blocks`` adds (built once)."""
        index = getattr(self, "_blocks", None)
        if index is None:
            i, j = self._i[:self.count], self._j[:self.count]  # 2i and 2j
            rows, cols = [], []
            for p, q in ((i, i), (j, j), (i, j), (j, i)):  # block order of add_blocks
                for a, c in ((0, 0), (0, 1), (1, 0), (1, 1)):  # row-major within a block
                    rows.append(p + a)
                    cols.append(q + c)
            index = self._blocks = (np.concatenate(rows), np.concatenate(cols))
        return index
