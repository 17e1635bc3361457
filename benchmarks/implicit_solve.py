"""Where a sparse implicit solve beats a dense one: prints the time per linearized implicit step.

For damped cloths of n x n particles (the scene of ``cloth_scene.py``, 2 n^2 unknowns) and
chains of n particles (a multiple pendulum, 2 n unknowns), it times one step of
:class:`~reference.linearized_implicit_euler.LinearizedImplicitEuler` (forces, Jacobians, assembly
and solve) with the system built dense (``numpy.linalg.solve``) and sparse (scipy CSC and SuperLU,
``jacobian.solve``), best of several repeats, and the assembly-and-solve part alone. The crossover
sets ``reference.jacobian.DENSE_MAX_DOFS``. Run: ``python benchmarks/implicit_solve.py``. Dense figures
above about 100 unknowns depend on OpenBLAS threads and machine load; ``OPENBLAS_NUM_THREADS=1``
gives steadier ones.
"""
from __future__ import annotations

import os
import sys
import timeit

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from massspring.reference.components import build_scene  # noqa: E402
from massspring.reference.jacobian import implicit_matrix, solve  # noqa: E402
from massspring.reference.linearized_implicit_euler import LinearizedImplicitEuler  # noqa: E402
from massspring.reference.scene_file import parse_scene  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cloth_scene import cloth_xml  # noqa: E402

CLOTH_SIDES = (2, 4, 6, 7, 8, 9, 10, 12, 16, 20)
CHAIN_LENGTHS = (4, 16, 32, 48, 64, 80, 96, 128, 256)


def chain_xml(n: int) -> str:
    lines = ["<scene>", '  <integrator type="linearized-implicit-euler" dt="0.01"/>', '  <duration time="1"/>',
             '  <simplegravity fx="0" fy="-9.81"/>']
    lines += [f'  <particle m="1" px="{p}" py="0" vx="0" vy="0" fixed="{int(p == 0)}"/>' for p in range(n)]
    lines += [f'  <edge i="{p}" j="{p + 1}"/>' for p in range(n - 1)]
    lines += [f'  <springforce edge="{p}" k="10000" l0="1" b="1"/>' for p in range(n - 1)]
    return "\n".join(lines + ["</scene>"])


def best(fn, repeat: int = 5) -> float:
    number = max(1, int(0.02 / min(timeit.repeat(fn, number=1, repeat=3))))
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def measure(xml: str) -> tuple[int, float, float, float, float]:
    scene = build_scene(parse_scene(xml.encode()))
    dofs = len(scene.x)
    step = {dense: LinearizedImplicitEuler(dense=dense) for dense in (True, False)}
    rhs = scene.grad_u()
    times = []
    for dense in (True, False):
        x, v = scene.x.copy(), scene.v.copy()

        def one_step():
            scene.x[:], scene.v[:] = x, v
            step[dense].step(scene, 0.01)

        times.append(best(one_step))
        times.append(best(lambda: solve(implicit_matrix(scene, 0.01, dense), rhs)))
    return dofs, *times


def main() -> None:
    print(f"{'scene':<12}{'dofs':>6}  {'dense step':>11}{'sparse step':>12}  {'dense solve':>12}{'sparse solve':>13}"
          "  (us; solve = assembly + solve)")
    for kind, sizes, make in (("cloth", CLOTH_SIDES, lambda n: cloth_xml(n, steps=1)), ("chain", CHAIN_LENGTHS, chain_xml)):
        for n in sizes:
            dofs, dense_step, dense_solve, sparse_step, sparse_solve = measure(make(n))
            faster = "sparse" if sparse_step < dense_step else "dense"
            print(f"{kind} {n:<6}{dofs:>6}  {dense_step * 1e6:>11.0f}{sparse_step * 1e6:>12.0f}  "
                  f"{dense_solve * 1e6:>12.0f}{sparse_solve * 1e6:>13.0f}  {faster}")


if __name__ == "__main__":
    main()
