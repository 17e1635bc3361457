"""Part 1 of the mass-spring milestone: a spring between two particles.

Fill in ``energy`` and ``add_gradient``. This file is loaded on its own by the grader: use
numpy only and do not import other files of your folder.
"""
import numpy as np


class SpringForce:
    """A spring between particles i and j, with optional internal damping.

    Layout (shared by every force): x, v and m are float64 arrays of length 2N. Particle p's
    x coordinate is entry 2p and its y coordinate entry 2p+1, in x (positions, m), v
    (velocities, m/s) and m (masses, kg: each particle's mass is stored twice).

    With d = x_i - x_j, l = |d| and n = d / l (unit vector from j to i):

    - potential energy: 1/2 k (l - l0)^2
    - elastic force on i: -k (l - l0) n; on j the opposite, +k (l - l0) n
    - damping force on i: -b (n . (v_i - v_j)) n (only the relative velocity along the
      spring is damped); on j the opposite. Damping has no potential energy.

    Sign convention: forces add to a global gradient vector gradU, and the force is
    F = -gradU. So add the gradient of the potential (for the elastic part) and add minus
    the force (for the damping part).

    Args:
        endpoints: (i, j), the indices of the two particles (not array entries).
        k: stiffness, N/m.
        l0: rest length, m.
        b: internal damping coefficient, N s/m (0 means undamped).
    """

    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints = endpoints
        self.k = k
        self.l0 = l0
        self.b = b

    def energy(self, x, v, m):
        """Return the potential energy 1/2 k (l - l0)^2 as a float, in J.

        x, v, m: arrays of shape (2N,) as described in the class docstring. Do not modify them.
        """
        raise NotImplementedError("SpringForce.energy: part 1 of the mass-spring milestone "
                                  "(spring potential energy) is not implemented yet")

    def add_gradient(self, x, v, m, grad):
        """Add this spring's contribution to grad, in place; return nothing.

        grad: array of shape (2N,), already holding other forces' contributions. Add (+=)
        to entries 2i, 2i+1 and 2j, 2j+1 only, never overwrite, never replace the array.
        At particle i add +k (l - l0) n + b (n . (v_i - v_j)) n, at particle j the
        opposite (the force is minus the gradient). Units: N. Do not modify x, v or m.
        """
        raise NotImplementedError("SpringForce.add_gradient: part 1 of the mass-spring milestone "
                                  "(spring force and damping gradient) is not implemented yet")
