"""The compiled engine (the optional ``[fast]`` extra): whole steps in one numba loop.

One pass over the springs computes each spring's push in registers and adds it to its i
end; a second adds minus the pushes to the j ends (the numpy path's order per state entry,
so sums round the same); one pass over the state entries integrates. The functions are
compiled on first use and cached on disk (``cache=True``), so only the first run on a
machine pays the compilation; every run pays importing numba and loading the cache, which
``select`` weighs against the run's length.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from massspring.reference.engines.floats import HYPOT_PAIRS
from massspring.reference.engines.table import ForceTable


@njit(cache=True, error_model="numpy")  # x / 0 gives inf or NaN, as numpy, not an exception
def _pair_gradient(x, v, ends, k, k_l0, b, zero, damped, spring, hypot, push, grad):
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
        push[s, 0], push[s, 1] = gx, gy
        grad[i] += gx
        grad[i + 1] += gy
    for s in range(ends.shape[0]):
        j = 2 * ends[s, 1]
        grad[j] -= push[s, 0]
        grad[j + 1] -= push[s, 1]


@njit(cache=True, error_model="numpy")  # x / 0 gives inf or NaN, as numpy, not an exception
def _advance(x, v, steps, dt, symplectic, inverse_mass, free,
             springs, k, k_l0, b, zero, damped, spring_hypot, spring_push,
             pairs, gmm, pair_hypot, pair_push, gravity, drag, grad):
    n2 = x.shape[0]
    for _ in range(steps):
        grad[:] = 0.0
        if springs.shape[0]:
            _pair_gradient(x, v, springs, k, k_l0, b, zero, damped, True, spring_hypot, spring_push, grad)
        if pairs.shape[0]:
            _pair_gradient(x, v, pairs, gmm, gmm, gmm, zero, False, False, pair_hypot, pair_push, grad)
        for g in range(gravity.shape[0]):
            for a in range(n2):
                grad[a] -= gravity[g, a]
        for d in range(drag.shape[0]):
            for a in range(n2):
                grad[a] += drag[d] * v[a]
        if symplectic:
            for a in range(n2):
                v[a] += grad[a] * inverse_mass[a] * -dt
                if free[a]:
                    x[a] += v[a] * dt
        else:
            for a in range(n2):
                if free[a]:
                    x[a] += v[a] * dt
                v[a] += grad[a] * inverse_mass[a] * -dt


class CompiledStepper:
    name = "numba"

    def __init__(self, scene, table: ForceTable, integrator: str, fallback):
        n2 = len(scene.x)
        self._symplectic = integrator == "symplectic-euler"
        free = np.ones(n2, dtype=np.bool_)
        free[scene.fixed_dofs] = False
        s, p = table.springs, table.pairs
        self._args = (self._symplectic, scene.inverse_mass, free,
                      table.spring_ends.astype(np.int64), table.k, table.k_l0, table.b,
                      table.l0 == 0, table.damped, s <= HYPOT_PAIRS, np.empty((s, 2)),
                      table.pair_ends.astype(np.int64), table.gmm, p <= HYPOT_PAIRS, np.empty((p, 2)),
                      np.array(table.gravity).reshape(len(table.gravity), n2), np.array(table.drag, dtype=np.float64),
                      np.empty(n2))

    def step(self, scene, dt: float) -> None:
        self.advance(scene, dt, 1)

    def advance(self, scene, dt: float, count: int) -> None:
        a = self._args
        _advance(scene.x, scene.v, count, float(dt), a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8],
                 a[9], a[10], a[11], a[12], a[13], a[14], a[15], a[16], a[17])
