"""Where one step of the 100 x 100 cloth goes, and measured prototypes of faster variants.

    python benchmarks/cloth_profile.py

Part 1 times the pieces of one symplectic Euler step on the cloth of cloth.py (10,000
particles, 19,800 damped springs), each the min over loops of many calls: the spring force's
gather (x_i - x_j and v_i - v_j), length, arithmetic and scatter, gravity, drag, the gradient
buffer and the integrator's own updates. The spring pieces are replayed through the
reference's PairIncidence with the same formula as reference/spring_force.py, so their sum is a
model; the actual add_gradient is timed too, to compare.

Part 2 times prototypes of faster variants, defined here and swapped in through
``Components.with_`` (reference/ is not changed), and checks that 1000 steps with each give
bit-for-bit the same state as the reference. Asserts nothing. About 15 s.
"""
from __future__ import annotations

import time

import numpy as np

import _common as c
from cloth_scene import cloth_xml

from massspring.reference.pairs import PairIncidence
from massspring.reference.components import REFERENCE, build_scene
from massspring.reference.scene_file import parse_scene
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.spring_force import SpringForce
from massspring.reference.solution.symplectic_euler import SymplecticEuler

DT = 0.001
CALLS = 300


class ComplexViewSpringForce(SpringForce):
    """Prototype: the same formula with each particle's (x, y) read as one complex128.

    ``x.view(complex128)`` is particle i at entry i, so a gather is one ``take`` of S 16-byte
    items instead of two of 2S 8-byte ones, and the scatter one complex ``np.add.at`` per side.
    The arithmetic runs on the strided .real and .imag views. Every operation is the reference's
    in the same order, so the result is bit for bit the same. A prototype: it leaves out the
    reference's special case for zero rest length (the cloth's springs all have l0 = 0.1).
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._ei = np.ascontiguousarray(self.endpoints[:, 0])
        self._ej = np.ascontiguousarray(self.endpoints[:, 1])
        self._kl0 = self.k * self.l0

    def add_gradient(self, x, v, m, grad) -> None:
        ei, ej = self._ei, self._ej
        xc = x.view(np.complex128)
        d = xc.take(ei)
        d -= xc.take(ej)
        dx, dy = d.real, d.imag
        l = dx * dx
        l += dy * dy
        np.sqrt(l, out=l)
        coef = np.divide(self._kl0, l)
        np.subtract(self.k, coef, out=coef)
        if np.any(self.b != 0):
            vc = v.view(np.complex128)
            dv = vc.take(ei)
            dv -= vc.take(ej)
            power = dx * dv.real
            power += dy * dv.imag
            power *= self.b
            l *= l
            power /= l
            coef += power
        dx *= coef
        dy *= coef
        g = grad.view(np.complex128)
        np.add.at(g, ei, d)
        np.subtract.at(g, ej, d)


class CachedGravity(SimpleGravityForce):
    """Prototype: m * g computed once (a real version would refresh it in Scene.update_masses)."""

    def add_gradient(self, x, v, m, grad) -> None:
        cache = getattr(self, "_mg", None)
        if cache is None or cache[0] is not m or len(cache[1]) != len(x):
            cache = self._mg = (m, m * np.tile(self.g, len(x) // 2))
        grad -= cache[1]


def profile(spec) -> None:
    scene = build_scene(spec)
    integrator = SymplecticEuler()
    for _ in range(200):  # a moving cloth, not the rest state
        integrator.step(scene, DT)
    x, v, m = scene.x, scene.v, scene.m
    springs = next(f for f in scene.forces if isinstance(f, SpringForce))
    gravity = next(f for f in scene.forces if type(f).__name__ == "SimpleGravityForce")
    drag = next(f for f in scene.forces if type(f).__name__ == "DragDampingForce")
    pairs = PairIncidence(springs.endpoints)
    k, b, k_l0 = springs.k, springs.b, springs.k * springs.l0
    grad = np.zeros(len(x))
    d, dv = pairs.difference(x), pairs.difference(v)
    l = PairIncidence.length(d)

    def arithmetic():
        coef = np.divide(k_l0, l)
        np.subtract(k, coef, out=coef)
        power = d[0] * dv[0]
        power += d[1] * dv[1]
        power *= b
        l2 = l * l
        power /= l2
        coef += power
        return d * coef  # the reference multiplies d in place

    g = arithmetic()
    inverse_mass, fixed = scene.inverse_mass, scene.fixed_dofs
    xs, vs = x.copy(), v.copy()

    def updates():  # symplectic Euler's own array operations, replayed on copies
        a = grad * inverse_mass
        a *= -DT
        np.add(vs, a, out=vs)
        hv = vs * DT
        hv[fixed] = 0.0
        np.add(xs, hv, out=xs)

    pieces = {
        "spring: gather x_i - x_j (2 takes of 2S + subtract)": lambda: pairs.difference(x),
        "spring: gather v_i - v_j": lambda: pairs.difference(v),
        "spring: length sqrt(dx^2 + dy^2)": lambda: PairIncidence.length(d),
        "spring: arithmetic (coefficient, damping, d * c)": arithmetic,
        "spring: scatter (np.add.at + np.subtract.at, 2S each)": lambda: pairs.scatter(grad, g),
        "spring add_gradient as the reference runs it": lambda: springs.add_gradient(x, v, m, grad),
        "gravity add_gradient (m * g, subtract)": lambda: gravity.add_gradient(x, v, m, grad),
        "drag add_gradient (b * v, add)": lambda: drag.add_gradient(x, v, m, grad),
        "new gradient buffer np.zeros(2N)": lambda: np.zeros(len(x)),
        "integrator's array updates, replayed": updates,
        "scene.grad_u() (all forces)": scene.grad_u,
        "whole step": lambda: integrator.step(scene, DT),
    }
    best = dict.fromkeys(pieces, float("inf"))
    for _ in range(7):  # all pieces in turn, so a burst of other work hits them alike
        for name, fn in pieces.items():
            best[name] = min(best[name], c.per_call(fn, CALLS, repeats=1) * 1e6)
    step, grad_u = best["whole step"], best["scene.grad_u() (all forces)"]

    print(f"Part 1: one symplectic Euler step of the cloth, min of 7 loops of {CALLS} calls per piece, taken in turn")
    rows = []
    for name, us in best.items():
        if name == "spring add_gradient as the reference runs it":
            spring_parts = sum(v for n, v in best.items() if n.startswith("spring:"))
            rows.append(["  sum of the spring pieces above", f"{spring_parts:.1f}", ""])
        if name == "whole step":
            rows.append(["step - grad_u (the integrator's share)", f"{step - grad_u:.1f}", f"{(step - grad_u) / step:.0%}"])
        rows.append([name, f"{us:.1f}", f"{us / step:.0%}"])
    c.table(["piece", "us", "of step"], rows)


def prototypes(spec) -> None:
    variants = {
        "reference": REFERENCE,
        "complex-view springs": REFERENCE.with_(SpringForce=ComplexViewSpringForce),
        "complex-view springs + cached m*g": REFERENCE.with_(SpringForce=ComplexViewSpringForce,
                                                             SimpleGravityForce=CachedGravity),
    }
    best = dict.fromkeys(variants, float("inf"))
    finals = {}
    for _ in range(7):  # 1000 steps from the initial state, variants in turn, min of 7
        for name, components in variants.items():
            scene = build_scene(spec, components)
            integrator = components.SymplecticEuler()
            start = time.perf_counter()
            for _ in range(1000):
                integrator.step(scene, DT)
            best[name] = min(best[name], time.perf_counter() - start)
            finals[name] = (scene.x.copy(), scene.v.copy())
    rows = [[name, f"{t * 1e3:.1f}", t] for name, t in best.items()]
    ref_x, ref_v = finals["reference"]
    ref_time = rows[0][2]
    print("Part 2: prototypes (here, not in reference/), 1000 steps from the initial state, min of 7 runs taken in turn")
    c.table(["variant", "us/step", "vs reference", "bitwise equal after 1000 steps"],
            [[r[0], r[1], f"{r[2] / ref_time - 1:+.0%}",
              str(np.array_equal(finals[r[0]][0], ref_x) and np.array_equal(finals[r[0]][1], ref_v))] for r in rows])


def main() -> None:
    c.header("Cloth step profile: 100 x 100 damped cloth, symplectic Euler")
    spec = parse_scene(cloth_xml().encode(), "<cloth 100x100>")
    with np.errstate(all="ignore"):
        with c.OtherLoad() as other:
            profile(spec)
        print(other.note())
        print()
        with c.OtherLoad() as other:
            prototypes(spec)
        print(other.note())
        print()
    print(f"load average at the end {c.load()}")


if __name__ == "__main__":
    main()
