"""The plain-float engine: a tiny scene stepped with Python floats, no numpy call per step.

numpy spends about a microsecond on each call whatever the array's length, and one reference
step makes about ten of them; for sun-earth's 4 state entries plain floats are several
times faster. Each operation is the numpy path's, in its order (``SpringForce.add_gradient``,
``GravitationalForce.add_gradient``, the scatter's i-sides before its j-sides, then the
integrator's updates), so results agree to the last bit except where ``math.hypot`` rounds
differently from numpy's ``hypot`` (1 ulp, about 0.2% of lengths; the numpy path uses hypot
for up to 64 pairs and sqrt(dx^2 + dy^2) above, and so does this one).

A division by zero (a spring or pair whose particles coincide) raises in Python where numpy
gives inf or NaN; that one step is then taken by the numpy integrator, so a blow-up is
reported exactly as on the numpy path.
"""
from __future__ import annotations

import math

from massspring.reference.engines.table import ForceTable

HYPOT_PAIRS = 64  # PairIncidence.length: hypot for up to this many pairs, sqrt above


class FloatStepper:
    name = "floats"

    def __init__(self, scene, table: ForceTable, integrator: str, fallback):
        self._fallback = fallback  # the numpy integrator, for a step that divides by zero
        self._symplectic = integrator == "symplectic-euler"
        self._inverse_mass = scene.inverse_mass.tolist()
        fixed = set(scene.fixed_dofs.tolist())
        self._free = [a for a in range(len(scene.x)) if a not in fixed]
        ends = table.spring_ends.tolist()
        zero = [float(l0) == 0.0 for l0 in table.l0.tolist()]
        self._springs = [(2 * i, 2 * j, k, k_l0, b, z) for (i, j), k, k_l0, b, z in
                         zip(ends, table.k.tolist(), table.k_l0.tolist(), table.b.tolist(), zero)]
        self._damped = table.damped
        self._spring_hypot = table.springs <= HYPOT_PAIRS
        self._pairs = [(2 * i, 2 * j, gmm) for (i, j), gmm in zip(table.pair_ends.tolist(), table.gmm.tolist())]
        self._pair_hypot = table.pairs <= HYPOT_PAIRS
        self._gravity = [g.tolist() for g in table.gravity]
        self._drag = list(table.drag)
        self._zeros = [0.0] * len(scene.x)

    def step(self, scene, dt: float) -> None:
        self.advance(scene, dt, 1)

    def advance(self, scene, dt: float, count: int) -> None:
        """``count`` steps of ``dt`` on scene.x and scene.v."""
        x, v = scene.x.tolist(), scene.v.tolist()
        for _ in range(count):
            try:
                self._step(x, v, dt)
            except ZeroDivisionError:  # numpy's inf/NaN for this step, as the numpy path has it
                scene.x[:], scene.v[:] = x, v
                self._fallback.step(scene, dt)
                x, v = scene.x.tolist(), scene.v.tolist()
        scene.x[:], scene.v[:] = x, v

    def _step(self, x: list, v: list, dt: float) -> None:
        g = self._gradient(x, v)  # raises before x or v changes
        inverse_mass, h = self._inverse_mass, -dt
        if self._symplectic:
            for a in range(len(v)):
                v[a] += g[a] * inverse_mass[a] * h
            for a in self._free:
                x[a] += v[a] * dt
        else:
            for a in self._free:
                x[a] += v[a] * dt
            for a in range(len(v)):
                v[a] += g[a] * inverse_mass[a] * h

    def _gradient(self, x: list, v: list) -> list:
        g = self._zeros.copy()
        if self._springs:
            self._add_springs(x, v, g)
        if self._pairs:
            self._add_pairs(x, g)
        for mg in self._gravity:
            for a in range(len(g)):
                g[a] -= mg[a]
        for b in self._drag:
            for a in range(len(g)):
                g[a] += b * v[a]
        return g

    def _add_springs(self, x: list, v: list, g: list) -> None:
        push = []
        hypot, sqrt, damped = self._spring_hypot, math.sqrt, self._damped
        for i, j, k, k_l0, b, zero in self._springs:
            dx, dy = x[i] - x[j], x[i + 1] - x[j + 1]
            l = math.hypot(dx, dy) if hypot else sqrt(dx * dx + dy * dy)
            c = k - (0.0 if zero else k_l0 / l)
            if damped:
                ll = l * l
                if not (zero and ll == 0.0):  # no direction, no damping
                    c += (dx * (v[i] - v[j]) + dy * (v[i + 1] - v[j + 1])) * b / ll
            push.append((dx * c, dy * c))
        _scatter(self._springs, push, g)

    def _add_pairs(self, x: list, g: list) -> None:
        push = []
        hypot, sqrt = self._pair_hypot, math.sqrt
        for i, j, gmm in self._pairs:
            dx, dy = x[i] - x[j], x[i + 1] - x[j + 1]
            l = math.hypot(dx, dy) if hypot else sqrt(dx * dx + dy * dy)
            c = gmm / (l * l * l)
            push.append((dx * c, dy * c))
        _scatter(self._pairs, push, g)


def _scatter(pairs: list, push: list, g: list) -> None:
    """+push on each i, then -push on each j: per state entry, the order of np.add.at then
    np.subtract.at (and of grad[i] += ...; grad[j] -= ... where indices are distinct)."""
    for (i, _j, *_), (px, py) in zip(pairs, push):
        g[i] += px
        g[i + 1] += py
    for (_i, j, *_), (px, py) in zip(pairs, push):
        g[j] -= px
        g[j + 1] -= py
