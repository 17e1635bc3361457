"""Part 2 of the mass-spring milestone: Newtonian gravity between two particles.

Fill in ``energy`` and ``add_gradient``. This file is loaded on its own by the grader: use
numpy only and do not import other files of your folder.
"""
import numpy as np


class GravitationalForce:
    """The gravitational attraction between particles i and j.

    Layout (shared by every force): x, v and m are float64 arrays of length 2N. Particle p's
    x coordinate is entry 2p and its y coordinate entry 2p+1, in x (positions, m), v
    (velocities, m/s) and m (masses, kg: each particle's mass is stored twice, so particle
    p's mass is m[2p]).

    With d = x_i - x_j, l = |d| and n = d / l (unit vector from j to i):

    - potential energy: -G m_i m_j / l (always negative)
    - force on i: G m_i m_j / l^2 towards j, that is -G m_i m_j / l^2 n; on j the opposite

    Sign convention: forces add to a global gradient vector gradU, and the force is
    F = -gradU. So add the gradient of the potential: +G m_i m_j / l^2 n at particle i.

    Args:
        endpoints: (i, j), the indices of the two particles (not array entries).
        G: gravitational constant, N m^2 / kg^2 (in the scene's units).
    """

    def __init__(self, endpoints, G):
        self.endpoints = endpoints
        self.G = G

    def energy(self, x, v, m):
        """Return the potential energy -G m_i m_j / l as a float, in J.

        x, v, m: arrays of shape (2N,) as described in the class docstring. Do not modify them.
        """
        raise NotImplementedError("GravitationalForce.energy: part 2 of the mass-spring milestone "
                                  "(gravitational potential energy) is not implemented yet")

    def add_gradient(self, x, v, m, grad):
        """Add the gradient of the potential to grad, in place; return nothing.

        grad: array of shape (2N,), already holding other forces' contributions. Add (+=)
        to entries 2i, 2i+1 and 2j, 2j+1 only, never overwrite, never replace the array.
        At particle i add +G m_i m_j / l^2 n, at particle j the opposite. Units: N.
        Do not modify x, v or m.
        """
        raise NotImplementedError("GravitationalForce.add_gradient: part 2 of the mass-spring "
                                  "milestone (gravitational force gradient) is not implemented yet")
