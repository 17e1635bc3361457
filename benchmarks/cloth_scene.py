"""The 100 x 100 damped cloth of FOSSSIM.md, written as a scene file.

10,000 particles 0.1 apart, 19,800 structural springs (k = 100, l0 = 0.1, b = 0.1), simple
gravity, drag b = 0.1, the two top corners fixed, symplectic Euler, dt = 0.001. ``steps`` sets
the duration. Run as a script to write the file: ``python benchmarks/cloth_scene.py OUT.xml``.
"""
from __future__ import annotations

import sys


def cloth_xml(n: int = 100, steps: int = 1000, dt: float = 0.001, integrator: str = "symplectic-euler") -> str:
    lines = ["<scene>", f'  <integrator type="{integrator}" dt="{dt}"/>',
             f'  <duration time="{steps * dt:.12g}"/>', '  <simplegravity fx="0" fy="-9.81"/>',
             '  <dragdamping b="0.1"/>']
    for r in range(n):
        for c in range(n):
            fixed = int(r == 0 and c in (0, n - 1))
            lines.append(f'  <particle m="1" px="{0.1 * c:.12g}" py="{-0.1 * r:.12g}" vx="0" vy="0" fixed="{fixed}"/>')
    edges = []
    for r in range(n):
        for c in range(n):
            p = r * n + c
            if c + 1 < n:
                edges.append((p, p + 1))
            if r + 1 < n:
                edges.append((p, p + n))
    for i, j in edges:
        lines.append(f'  <edge i="{i}" j="{j}"/>')
    for e in range(len(edges)):
        lines.append(f'  <springforce edge="{e}" k="100" l0="0.1" b="0.1"/>')
    lines.append("</scene>")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "cloth.xml"
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    with open(out, "w") as f:
        f.write(cloth_xml(steps=steps))
    print(out)
