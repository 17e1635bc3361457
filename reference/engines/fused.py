"""The fused numpy engine: the numpy path's arithmetic with fewer passes and no allocations.

Bit for bit the numpy path's results, from the same operations in the same order; what
changes is the memory traffic of a step:

- the state is gathered as complex numbers (x + i y), one ``take`` of S entries for each
  end instead of one of 2S floats, straight into a preallocated buffer;
- every temporary lives in a buffer made once, so a step allocates only its gradient;
- the scatter is one ``np.bincount`` over the i-sides then the j-sides (weights +g, -g),
  which sums each state entry in the order ``np.add.at`` then ``np.subtract.at`` do,
  about twice as fast;
- m (fx, fy) of simple gravity is computed once.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.engines.floats import HYPOT_PAIRS
from massspring.reference.engines.table import ForceTable


class FusedStepper:
    name = "fused"

    def __init__(self, scene, table: ForceTable, integrator: str, fallback):
        self._symplectic = integrator == "symplectic-euler"
        self._pairs = fallback_pairs(scene)  # gravitation stays the reference's own
        self._m = scene.m
        self._n2 = len(scene.x)
        self._inverse_mass, self._fixed = scene.inverse_mass, scene.fixed_dofs
        self._gravity = list(table.gravity)
        self._drag = list(table.drag)
        self._hv = np.empty(self._n2)
        self._has_springs = table.springs > 0
        self._build_springs(scene, table)

    def _build_springs(self, scene, table: ForceTable) -> None:
        """The constants and buffers of ``_springs`` (the lattice engine builds its own)."""
        s = table.springs
        self._k, self._k_l0, self._b, self._damped = table.k, table.k_l0, table.b, table.damped
        self._hypot = s <= HYPOT_PAIRS
        zero = np.flatnonzero(table.l0 == 0)
        self._zero = zero if len(zero) else None
        i, j = table.spring_ends[:, 0], table.spring_ends[:, 1]
        self._i, self._j = i.astype(np.intp), j.astype(np.intp)
        # bincount index: each spring's (x, y) entries at i, then at j (weights +g, then -g)
        self._scatter_index = np.concatenate([np.stack([2 * i, 2 * i + 1], 1).ravel(),
                                              np.stack([2 * j, 2 * j + 1], 1).ravel()]).astype(np.intp)
        self._weights = np.empty(4 * s)
        self._d = self._weights[:2 * s].view(np.complex128)  # x_i - x_j, then the push g, in place
        self._dj, self._w, self._wj = (np.empty(s, np.complex128) for _ in range(3))
        self._l, self._c, self._t = (np.empty(s) for _ in range(3))

    def step(self, scene, dt: float) -> None:
        grad = self.grad_u(scene.x, scene.v)
        x, v, hv = scene.x, scene.v, self._hv
        grad *= self._inverse_mass  # as SymplecticEuler.step / ExplicitEuler.step
        grad *= -dt
        if self._symplectic:
            v += grad
            np.multiply(v, dt, out=hv)
            hv[self._fixed] = 0.0
            x += hv
        else:
            np.multiply(v, dt, out=hv)
            hv[self._fixed] = 0.0
            x += hv
            v += grad

    def advance(self, scene, dt: float, count: int) -> None:
        for _ in range(count):
            self.step(scene, dt)

    def grad_u(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        grad = self._springs(x, v) if self._has_springs else np.zeros(self._n2)
        if self._pairs is not None:
            self._pairs.add_gradient(x, v, self._m, grad)
        for mg in self._gravity:
            grad -= mg
        t = self._hv
        for b in self._drag:
            np.multiply(v, b, out=t)  # b * v, as DragDampingForce (the commuted product is the same)
            grad += t
        return grad

    def _springs(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """SpringForce.add_gradient into a new gradient (springs are the first force summed)."""
        d, dj, l, c, t = self._d, self._dj, self._l, self._c, self._t
        z = x.view(np.complex128)
        # the indices are valid; in its default "raise" mode take copies through a buffer for out=
        z.take(self._i, out=d, mode="clip")
        z.take(self._j, out=dj, mode="clip")
        d -= dj
        dx, dy = d.real, d.imag
        if self._hypot:
            np.hypot(dx, dy, out=l)
        else:
            np.multiply(dx, dx, out=l)
            np.multiply(dy, dy, out=t)
            l += t
            np.sqrt(l, out=l)
        zero = self._zero
        with np.errstate(invalid="ignore", divide="ignore"):
            np.divide(self._k_l0, l, out=c)
            if zero is not None:
                c[zero] = 0.0
            np.subtract(self._k, c, out=c)
            if self._damped:
                w, wj = self._w, self._wj
                zv = v.view(np.complex128)
                zv.take(self._i, out=w, mode="clip")
                zv.take(self._j, out=wj, mode="clip")
                w -= wj
                power = np.multiply(dx, w.real, out=t)
                power += np.multiply(dy, w.imag, out=w.real)  # w.real is no longer needed
                power *= self._b
                l *= l
                power /= l
                if zero is not None:
                    power[zero[l[zero] == 0]] = 0.0
                c += power
        dx *= c
        dy *= c
        np.negative(self._weights[:len(self._weights) // 2], out=self._weights[len(self._weights) // 2:])
        return np.bincount(self._scatter_index, self._weights, minlength=self._n2)


def fallback_pairs(scene):
    """The scene's reference GravitationalForce, if it has one (few pairs in any scene)."""
    from massspring.reference.solution.gravitational_force import GravitationalForce

    return next((f for f in scene.forces if type(f) is GravitationalForce), None)
