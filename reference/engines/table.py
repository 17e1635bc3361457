"""A scene's reference forces as plain constants, in the order ``Scene.grad_u`` adds them.

The engines read the reference classes' own attributes (so their constants are the ones the
numpy path uses) and refuse any other class: a student's class swapped in through
``Components.with_`` keeps the numpy path, whose contract the grader relies on.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.solution.spring_force import SpringForce

_RANK = {SpringForce: 0, GravitationalForce: 1, SimpleGravityForce: 2, DragDampingForce: 3}


@dataclass
class ForceTable:
    """Springs: endpoints (S, 2), k, l0, b, k l0, damped; gravitation: endpoints (P, 2) and
    G m_i m_j per pair; gravity: m (fx, fy) per state entry for each <simplegravity>; drag: b
    for each <dragdamping>."""
    spring_ends: np.ndarray
    k: np.ndarray
    l0: np.ndarray
    b: np.ndarray
    k_l0: np.ndarray
    damped: bool
    pair_ends: np.ndarray
    gmm: np.ndarray
    gravity: list  # of (2N,) arrays m * (fx, fy)
    drag: list  # of floats

    @property
    def springs(self) -> int:
        return len(self.k)

    @property
    def pairs(self) -> int:
        return len(self.gmm)


def force_table(scene) -> ForceTable | None:
    """The scene's forces as constants, or None if any force is not a reference class, or the
    forces are not in build_forces' order (then only the numpy path sums them the same way)."""
    forces = scene.forces
    ranks = [_RANK.get(type(f)) for f in forces]
    if None in ranks or ranks != sorted(ranks) or ranks.count(0) > 1 or ranks.count(1) > 1:
        return None
    none = np.zeros((0, 2), dtype=np.intp)
    table = ForceTable(none, np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), False, none, np.zeros(0), [], [])
    for f in forces:
        if type(f) is SpringForce:
            table.spring_ends, table.k, table.l0, table.b = f.endpoints, f.k, f.l0, f.b
            table.k_l0, table.damped = f.k * f.l0, bool(np.any(f.b != 0))  # as SpringForce.__init__
        elif type(f) is GravitationalForce:
            table.pair_ends = f.endpoints
            gmm = np.multiply.reduce(scene.m.take(2 * f.endpoints.T))  # as GravitationalForce._geometry
            gmm *= f.G
            table.gmm = gmm
        elif type(f) is SimpleGravityForce:
            table.gravity.append(scene.m * np.tile(f.g, len(scene.x) // 2))
        else:
            table.drag.append(f.b)
    return table
