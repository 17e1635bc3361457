"""The plain-float engine: a tiny scene stepped with Python floats, no numpy call per step.

numpy spends about a microsecond on each call whatever the array's length, and one reference
step makes about ten of them; for sun-earth's 4 state entries plain floats are several times
faster. The engine writes, once per scene, one Python function whose local variables are the
state entries and the scene's constants, and whose lines are the numpy path's operations in
its order: ``SpringForce.add_gradient`` and ``GravitationalForce.add_gradient`` (each state
entry summing its i-side pushes, then its j-side ones, as ``np.add.at`` then
``np.subtract.at`` do), simple gravity, drag, then the integrator's updates. Results agree to
the last bit except where ``math.hypot`` rounds differently from numpy's ``hypot`` (1 ulp,
about 0.2% of lengths; the numpy path uses hypot for up to 64 pairs, sqrt(dx^2 + dy^2) above,
and so does this one). The function's source is kept in ``source`` for reading.

A division by zero (a spring or pair whose particles coincide) raises in Python where numpy
gives inf or NaN; that one step is then taken by the numpy integrator, so a blow-up is
reported exactly as on the numpy path.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

HYPOT_PAIRS = 64  # PairIncidence.length: hypot for up to this many pairs, sqrt above


@dataclass
class PlainForces:
    """A scene's forces and masses as Python numbers, in ``Scene.grad_u``'s order: what the
    written step reads (from a ForceTable, or from ``reference.tiny_scene`` without numpy)."""
    springs: list  # (i, j, k, k l0, b, l0) per spring
    pairs: list  # (i, j, G m_i m_j) per gravitating pair
    gravity: list  # per <simplegravity>: m (fx, fy) per state entry
    drag: list  # b per <dragdamping>
    inverse_mass: list  # 1/m per state entry, 0 on fixed particles
    fixed_dofs: set  # the state entries of fixed particles


def plain_forces(scene, table) -> PlainForces:
    """A ForceTable (and the scene's cached 1/m) as Python numbers."""
    springs = [(i, j, k, k_l0, b, l0) for (i, j), k, k_l0, b, l0 in zip(
        table.spring_ends.tolist(), table.k.tolist(), table.k_l0.tolist(), table.b.tolist(), table.l0.tolist())]
    pairs = [(i, j, gmm) for (i, j), gmm in zip(table.pair_ends.tolist(), table.gmm.tolist())]
    return PlainForces(springs, pairs, [g.tolist() for g in table.gravity], [float(b) for b in table.drag],
                       scene.inverse_mass.tolist(), set(scene.fixed_dofs.tolist()))


def compile_advance(forces: PlainForces, symplectic: bool, name: str):
    """(advance, its constants, its source): ``advance(count, dt, constants, x0, ..., v0, ...)``
    returns (steps done, x, v); fewer steps than ``count`` when the next one divides by zero."""
    source, constants = step_source(forces, symplectic)
    namespace = {"hypot": math.hypot, "sqrt": math.sqrt}
    exec(compile(source, f"<floats engine for {name}>", "exec"), namespace)
    return namespace["advance"], constants, source


class FloatStepper:
    name = "floats"

    def __init__(self, scene, table, integrator: str, fallback):
        self._fallback = fallback  # the numpy integrator, for a step that divides by zero
        self._run, self._constants, self.source = compile_advance(
            plain_forces(scene, table), integrator == "symplectic-euler", scene.spec.path)

    def step(self, scene, dt: float) -> None:
        self.advance(scene, dt, 1)

    def advance(self, scene, dt: float, count: int) -> None:
        """``count`` steps of ``dt`` on scene.x and scene.v."""
        while count > 0:
            done, x, v = self._run(count, dt, self._constants, *scene.x.tolist(), *scene.v.tolist())
            scene.x[:], scene.v[:] = x, v
            count -= done
            if count:  # step ``done + 1`` divided by zero: numpy's inf / NaN for it
                self._fallback.step(scene, dt)
                count -= 1


def step_source(forces: PlainForces, symplectic: bool) -> tuple[str, tuple]:
    """(source of ``advance(count, dt, constants, x0, ..., v0, ...)``, the constants it unpacks)."""
    n2 = len(forces.inverse_mass)
    names, values = [], []

    def constant(prefix: str, value: float) -> str:
        names.append(f"{prefix}{len(names)}")
        values.append(float(value))
        return names[-1]

    terms = [[] for _ in range(n2)]  # per state entry, what its gradient sums, in order
    body = []
    pushes = []
    damped = any(b != 0.0 for _i, _j, _k, _k_l0, b, _l0 in forces.springs)  # as SpringForce.__init__
    for s, (i, j, k, k_l0, b, l0) in enumerate(forces.springs):
        i, j = 2 * i, 2 * j
        body += _difference(i, j, len(forces.springs) <= HYPOT_PAIRS)
        zero = l0 == 0.0
        body.append(f"c = {constant('k', k)} - " + ("0.0" if zero else f"{constant('kl', k_l0)} / l"))
        if damped:
            body.append("ll = l * l")
            damping = f"c += (dx * (v{i} - v{j}) + dy * (v{i + 1} - v{j + 1})) * {constant('b', b)} / ll"
            body.append(f"if ll != 0.0: {damping}" if zero else damping)  # zero rest, l = 0: no damping
        body.append(f"sx{s} = dx * c; sy{s} = dy * c")
        pushes.append((i, j, f"sx{s}", f"sy{s}"))
    _scatter(pushes, terms)
    pushes = []
    for p, (i, j, gmm) in enumerate(forces.pairs):
        i, j = 2 * i, 2 * j
        body += _difference(i, j, len(forces.pairs) <= HYPOT_PAIRS)
        body.append(f"c = {constant('gmm', gmm)} / (l * l * l)")
        body.append(f"px{p} = dx * c; py{p} = dy * c")
        pushes.append((i, j, f"px{p}", f"py{p}"))
    _scatter(pushes, terms)
    for mg in forces.gravity:
        for a, value in enumerate(mg):
            terms[a].append(f"- {constant('mg', value)}")
    for b in forces.drag:
        drag = constant("drag", b)
        for a in range(n2):
            terms[a].append(f"+ {drag} * v{a}")
    body += [f"g{a} = 0.0 {' '.join(t)}".rstrip() for a, t in enumerate(terms)]
    inverse = [constant("im", w) for w in forces.inverse_mass]
    velocity = [f"v{a} = v{a} + g{a} * {inverse[a]} * h" for a in range(n2)]  # fixed: + 0 (or NaN, as numpy)
    position = [f"x{a} = x{a} + v{a} * dt" for a in range(n2) if a not in forces.fixed_dofs]
    update = velocity + position if symplectic else position + velocity
    xs = "".join(f"x{a}, " for a in range(n2))  # "" for a scene without particles
    vs = "".join(f"v{a}, " for a in range(n2))
    lines = [f"def advance(count, dt, constants, {xs}{vs}):",
             f"    {', '.join(names)}{',' if len(names) == 1 else ''} = constants" if names else "    pass",
             "    h = -dt",
             "    for n in range(count):",
             "        try:",
             *(f"            {line}" for line in body or ["pass"]),
             "        except ZeroDivisionError:",
             f"            return n, ({xs}), ({vs})",
             *(f"        {line}" for line in update),
             f"    return count, ({xs}), ({vs})"]
    return "\n".join(lines) + "\n", tuple(values)


def _difference(i: int, j: int, hypot: bool) -> list[str]:
    """d = x_i - x_j and l = |d|, as PairIncidence.difference and .length compute them."""
    length = "l = hypot(dx, dy)" if hypot else "l = sqrt(dx * dx + dy * dy)"
    return [f"dx = x{i} - x{j}; dy = x{i + 1} - x{j + 1}", length]


def _scatter(pushes: list, terms: list) -> None:
    """+push on each i, then -push on each j: per state entry, the order of np.add.at then
    np.subtract.at (and of grad[i] += ...; grad[j] -= ... where indices are distinct)."""
    for i, _j, px, py in pushes:
        terms[i].append(f"+ {px}")
        terms[i + 1].append(f"+ {py}")
    for _i, j, px, py in pushes:
        terms[j].append(f"- {px}")
        terms[j + 1].append(f"- {py}")
