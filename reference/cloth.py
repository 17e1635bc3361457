"""The damped cloth of FOSSSIM.md's speed figures, as scene-file text, at any size.

``rows`` x ``cols`` particles 0.1 apart (m = 1), structural springs between neighbours
(k = 100, l0 = 0.1, b = 0.1), simple gravity (0, -9.81), drag b = 0.1, the two top corners
fixed, symplectic Euler, dt = 0.001; ``steps`` sets the duration. cloth_xml(100) is the
10,000-particle, 19,800-spring cloth the C++ tool was timed on.
"""
from __future__ import annotations


def cloth_xml(n: int = 100, steps: int = 1000, dt: float = 0.001, integrator: str = "symplectic-euler",
              cols: int | None = None) -> str:
    rows, cols = n, n if cols is None else cols
    lines = ["<scene>", f'  <integrator type="{integrator}" dt="{dt}"/>',
             f'  <duration time="{steps * dt:.12g}"/>', '  <simplegravity fx="0" fy="-9.81"/>',
             '  <dragdamping b="0.1"/>']
    for r in range(rows):
        for c in range(cols):
            fixed = int(r == 0 and c in (0, cols - 1))
            lines.append(f'  <particle m="1" px="{0.1 * c:.12g}" py="{-0.1 * r:.12g}" vx="0" vy="0" fixed="{fixed}"/>')
    edges = []
    for r in range(rows):
        for c in range(cols):
            p = r * cols + c
            if c + 1 < cols:
                edges.append((p, p + 1))
            if r + 1 < rows:
                edges.append((p, p + cols))
    for i, j in edges:
        lines.append(f'  <edge i="{i}" j="{j}"/>')
    for e in range(len(edges)):
        lines.append(f'  <springforce edge="{e}" k="100" l0="0.1" b="0.1"/>')
    lines.append("</scene>")
    return "\n".join(lines) + "\n"
