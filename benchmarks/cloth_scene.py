"""The 100 x 100 damped cloth of FOSSSIM.md, written as a scene file (reference/cloth.py).

10,000 particles 0.1 apart, 19,800 structural springs (k = 100, l0 = 0.1, b = 0.1), simple
gravity, drag b = 0.1, the two top corners fixed, symplectic Euler, dt = 0.001. ``steps`` sets
the duration. Run as a script to write the file: ``python benchmarks/cloth_scene.py OUT.xml``.
"""
from __future__ import annotations

import sys

from massspring.reference.cloth import cloth_xml

__all__ = ["cloth_xml"]

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "cloth.xml"
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    with open(out, "w") as f:
        f.write(cloth_xml(steps=steps))
    print(out)
