"""What the accuracy and stability benchmarks share: integrator short names, the bundled scene
folders, the definition of a stable run, and plain-text tables."""
from __future__ import annotations

from pathlib import Path

SHORT = {"explicit-euler": "explicit", "symplectic-euler": "symplectic",
         "linearized-implicit-euler": "linearized", "implicit-euler": "implicit"}
STABLE_GROWTH = 100.0  # a stable run's energy stays at most E0 + STABLE_GROWTH * S


def default_scenes(folder: str) -> Path:
    """A folder of the bundled scenes."""
    from massspring.reference import package
    return package.assets() / folder


def table(headers: list[str], rows: list[list[str]], indent: str = "  ") -> list[str]:
    widths = [max(len(h), *(len(r[c]) for r in rows)) if rows else len(h) for c, h in enumerate(headers)]
    left = {0}

    def line(cells):
        return indent + "  ".join(c.ljust(w) if i in left else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths)))
    return [line(headers), indent + "  ".join("-" * w for w in widths)] + [line(r) for r in rows]
