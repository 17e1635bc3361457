"""What the compiled engines (numba, native) share: a kernel that runs whole steps in one loop.

A step: the gradient starts as minus simple gravity's m (fx, fy); the springs' (x, y)
differences are gathered, their coefficients computed in a loop of packed square roots and
divisions, and each push added to both ends (scenes small enough for hypot, and gravitational
pairs, do all three in one loop); one pass over the state entries adds drag and integrates,
moving every position and putting the fixed ones back. Sums round in another order
than the numpy path's (which adds every i-side push before any j-side one), so results agree
with it to rounding, far below the oracle's 1e-10.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.engines.floats import HYPOT_PAIRS
from massspring.reference.engines.table import ForceTable


class LoopStepper:
    """Steps with ``kernel(x, v, steps, dt, *args)``; flags are uint8 arrays, which both kernels take."""
    name = ""

    @staticmethod
    def kernel(x, v, steps, dt, *args) -> None:
        raise NotImplementedError

    def __init__(self, scene, table: ForceTable, integrator: str, fallback):
        n2 = len(scene.x)
        fixed = np.ascontiguousarray(scene.fixed_dofs, dtype=np.int64)
        s, p = table.springs, table.pairs
        gravity = np.sum(table.gravity, axis=0) if table.gravity else np.zeros(n2)
        self._args = (integrator == "symplectic-euler", scene.inverse_mass, fixed,
                      table.spring_ends.astype(np.int64), table.k, table.k_l0, table.b,
                      (table.l0 == 0).astype(np.uint8), table.damped, s <= HYPOT_PAIRS,
                      table.pair_ends.astype(np.int64), table.gmm, p <= HYPOT_PAIRS,
                      np.ascontiguousarray(gravity, dtype=np.float64), float(sum(table.drag)), np.empty(n2),
                      np.empty(2 * s), np.empty(2 * s), np.empty(s),  # the springs' (dx, dy), (dvx, dvy), coefficients
                      np.empty(len(fixed)))  # the fixed entries' positions, held while every one moves

    def step(self, scene, dt: float) -> None:
        self.advance(scene, dt, 1)

    def advance(self, scene, dt: float, count: int) -> None:
        self.kernel(scene.x, scene.v, count, float(dt), *self._args)
