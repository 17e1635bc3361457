"""Part 4 of the mass-spring milestone: the symplectic Euler time integrator.

Fill in ``step``. This file is loaded on its own by the grader: use numpy only and do not
import other files of your folder.
"""
import numpy as np


class SymplecticEuler:
    """Symplectic (semi-implicit) Euler: new velocity first, then move with it.

    With the force F(x, v) = -gradU(x, v) and step size dt (s):

        v' = v + dt M^-1 F(x, v)      (M^-1 F is F divided entry by entry by m)
        x' = x + dt v'                (the NEW velocity: the old one would be explicit Euler)

    Fixed particles have zero acceleration (their velocity stays as it is) and their
    position never changes, even if their velocity is not zero.
    """

    def step(self, scene, dt):
        """Advance scene by one step of dt seconds, in place; return nothing.

        The scene provides:
            scene.x, scene.v: float64 arrays of shape (2N,), particle p at entries 2p (x)
                and 2p+1 (y). Update them in place (scene.x += ..., scene.v[...] = ...),
                never replace them with new arrays.
            scene.m: shape (2N,), each particle's mass twice, in kg.
            scene.fixed: bool array of shape (N,), one entry per PARTICLE; np.repeat(
                scene.fixed, 2) gives the matching (2N,) mask.
            scene.grad_u(): a new (2N,) array, gradU of all the scene's forces at the
                current scene.x and scene.v. The force is minus it.
        """
        raise NotImplementedError("SymplecticEuler.step: part 4 of the mass-spring milestone "
                                  "(symplectic Euler time step) is not implemented yet")
