"""What the reference integrators share: acceleration and fixed particles.

They use only the contract's names (x, v, m, fixed, grad_u), so they run on any scene
object, the grader's test scenes included; a :class:`~reference.scene.Scene` also offers
its cached 1/m and fixed entries, which saves a few array operations per step.
"""
from __future__ import annotations

import numpy as np


def inverse_mass(scene) -> np.ndarray:
    """1/m per state entry, 0 on fixed particles (whose acceleration is zero)."""
    cached = getattr(scene, "inverse_mass", None)
    if cached is not None:
        return cached
    free = ~np.repeat(np.asarray(scene.fixed, dtype=bool), 2)
    inverse = np.zeros_like(scene.m, dtype=np.float64)
    np.divide(1.0, scene.m, out=inverse, where=free)
    return inverse


def fixed_dofs(scene) -> np.ndarray:
    cached = getattr(scene, "fixed_dofs", None)
    if cached is not None:
        return cached
    return np.flatnonzero(np.repeat(np.asarray(scene.fixed, dtype=bool), 2))
