"""What the reference integrators share: acceleration and fixed particles.

They use only the contract's names (x, v, m, fixed, grad_u), so they run on any scene
object, the grader's test scenes included; a :class:`~reference.scene.Scene` also offers
its cached 1/m and fixed entries, which saves a few array operations per step.
"""
from __future__ import annotations

import numpy as np


def free_inverse_mass(m: np.ndarray, fixed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(1/m per state entry with 0 on fixed particles, the fixed particles' state entries)."""
    dofs = np.flatnonzero(np.repeat(np.asarray(fixed, dtype=bool), 2))
    with np.errstate(divide="ignore"):  # a fixed particle may have m = 0
        inverse = 1.0 / np.asarray(m, dtype=np.float64)
    inverse[dofs] = 0.0
    return inverse, dofs


def inverse_mass(scene) -> np.ndarray:
    """1/m per state entry, 0 on fixed particles (whose acceleration is zero)."""
    cached = getattr(scene, "inverse_mass", None)
    return cached if cached is not None else free_inverse_mass(scene.m, scene.fixed)[0]


def fixed_dofs(scene) -> np.ndarray:
    cached = getattr(scene, "fixed_dofs", None)
    return cached if cached is not None else np.flatnonzero(np.repeat(np.asarray(scene.fixed, dtype=bool), 2))
