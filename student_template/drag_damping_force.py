"""Part 3 of the mass-spring milestone: linear drag on every particle.

Fill in ``energy`` and ``add_gradient``. This file is loaded on its own by the grader: use
numpy only and do not import other files of your folder.
"""
import numpy as np


class DragDampingForce:
    """Linear drag: every particle feels the force -b v (like moving through honey).

    Layout (shared by every force): x, v and m are float64 arrays of length 2N. Particle p's
    x coordinate is entry 2p and its y coordinate entry 2p+1, in x (positions, m), v
    (velocities, m/s) and m (masses, kg, each particle's mass stored twice).

    Drag is dissipative: it has no potential energy, so energy is 0. Sign convention: forces
    add to a global gradient vector gradU and the force is F = -gradU, so a force with no
    potential adds minus itself: +b v.

    Args:
        b: drag coefficient, N s/m, the same for every particle.
    """

    def __init__(self, b):
        self.b = b

    def energy(self, x, v, m):
        """Return 0.0: drag has no potential energy. x, v, m: shape (2N,); do not modify them."""
        raise NotImplementedError("DragDampingForce.energy: part 3 of the mass-spring milestone "
                                  "(drag has no potential energy) is not implemented yet")

    def add_gradient(self, x, v, m, grad):
        """Add minus the drag force, +b v, to grad, in place; return nothing.

        grad: array of shape (2N,), already holding other forces' contributions. Add (+=)
        to every entry (both x and y of every particle), never overwrite, never replace the
        array. Units: N. Do not modify x, v or m.
        """
        raise NotImplementedError("DragDampingForce.add_gradient: part 3 of the mass-spring "
                                  "milestone (drag force gradient) is not implemented yet")
