"""The compiled engine (the optional ``[fast]`` extra): whole steps in one numba loop.

A step is three passes: the gradient starts as minus simple gravity's m (fx, fy); one pass
over the springs (and gravitational pairs) computes each push in registers and adds it to both
ends at once; one over the state entries adds drag and integrates. Sums round in another order
than the numpy path's (which adds every i-side push before any j-side one), so results agree
with it to rounding, far below the oracle's 1e-10. The functions are compiled on first use and
cached on disk (``cache=True``), so only the first run on a machine pays the compilation;
every run pays importing numba and loading the cache, which ``select`` weighs against the
run's length.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from massspring.reference.engines.floats import HYPOT_PAIRS
from massspring.reference.engines.table import ForceTable


@njit(cache=True, error_model="numpy")  # x / 0 gives inf or NaN, as numpy, not an exception
def _add_pairs(x, v, ends, k, k_l0, b, zero, damped, spring, hypot, grad):
    """Springs (``spring``) or gravitational pairs (then ``k`` holds G m_i m_j) into grad."""
    for s in range(ends.shape[0]):
        i, j = 2 * ends[s, 0], 2 * ends[s, 1]
        dx = x[i] - x[j]
        dy = x[i + 1] - x[j + 1]
        l = math.hypot(dx, dy) if hypot else math.sqrt(dx * dx + dy * dy)
        if spring:
            c = k[s] - (0.0 if zero[s] else k_l0[s] / l)
            if damped:
                ll = l * l
                if not (zero[s] and ll == 0.0):
                    c += (dx * (v[i] - v[j]) + dy * (v[i + 1] - v[j + 1])) * b[s] / ll
        else:
            c = k[s] / (l * l * l)
        gx, gy = dx * c, dy * c
        grad[i] += gx
        grad[i + 1] += gy
        grad[j] -= gx
        grad[j + 1] -= gy


@njit(cache=True, error_model="numpy")
def _advance(x, v, steps, dt, symplectic, inverse_mass, free, springs, k, k_l0, b, zero, damped, spring_hypot,
             pairs, gmm, pair_hypot, gravity, drag, grad):
    """``steps`` steps; ``gravity``: the summed m (fx, fy) per state entry; ``drag``: the summed b."""
    n2 = x.shape[0]
    for _ in range(steps):
        for a in range(n2):
            grad[a] = -gravity[a]
        if springs.shape[0]:
            _add_pairs(x, v, springs, k, k_l0, b, zero, damped, True, spring_hypot, grad)
        if pairs.shape[0]:
            _add_pairs(x, v, pairs, gmm, gmm, gmm, zero, False, False, pair_hypot, grad)
        for a in range(n2):
            g = grad[a] + drag * v[a]
            if symplectic:
                v[a] += g * inverse_mass[a] * -dt
                if free[a]:
                    x[a] += v[a] * dt
            else:
                if free[a]:
                    x[a] += v[a] * dt
                v[a] += g * inverse_mass[a] * -dt


class CompiledStepper:
    name = "numba"

    def __init__(self, scene, table: ForceTable, integrator: str, fallback):
        n2 = len(scene.x)
        free = np.ones(n2, dtype=np.bool_)
        free[scene.fixed_dofs] = False
        s, p = table.springs, table.pairs
        gravity = np.sum(table.gravity, axis=0) if table.gravity else np.zeros(n2)
        self._args = (integrator == "symplectic-euler", scene.inverse_mass, free,
                      table.spring_ends.astype(np.int64), table.k, table.k_l0, table.b,
                      table.l0 == 0, table.damped, s <= HYPOT_PAIRS,
                      table.pair_ends.astype(np.int64), table.gmm, p <= HYPOT_PAIRS,
                      np.ascontiguousarray(gravity, dtype=np.float64), float(sum(table.drag)), np.empty(n2))

    def step(self, scene, dt: float) -> None:
        self.advance(scene, dt, 1)

    def advance(self, scene, dt: float, count: int) -> None:
        _advance(scene.x, scene.v, count, float(dt), *self._args)
