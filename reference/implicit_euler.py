"""Implicit (backward) Euler, solved by Newton's method to convergence (FOSSSIM.md).

The step solves for the new velocity v' in

    r(v') = M (v' - v) - h F(x + h v', v') = 0,   then   x' = x + h v'.

Newton's method on r: its Jacobian is dr/dv' = M - h^2 dF/dx - h dF/dv at (x + h v', v'), the
same matrix as linearized implicit Euler's, so each iteration solves

    (M - h^2 dF/dx - h dF/dv) delta = -r(v'),   v' <- v' + delta,

starting from v' = v, whose first iterate is exactly the linearized implicit Euler step.
Fixed particles keep v' = v and their position (identity rows and columns, residual 0).

Convergence (scale-aware, tight). Newton converges quadratically, so once the update is small
the error left after applying it is far smaller still. The iteration stops when the largest
update |delta| is at most

    max(RTOL * max(|v|, |v'|), POSITION_ULPS * |x| / h)

(a relative change of the velocity below 1e-12, or a change of the positions h |delta| of a
few units in the last place of the positions, which can be represented no better), or when
the update is within ``FLOOR_FACTOR`` of that bound and no longer at least halves from one
iteration to the next (then it is the rounding noise of an ill-conditioned system, and further
iterations would not improve v'). On the test scenes this leaves a residual of about 1e-16
relative to the terms of r; Newton takes 2 iterations for linear forces, typically 3-5 otherwise.
If neither happens within ``max_iterations``, :class:`NewtonDidNotConverge` is raised and the
scene is left as it was before the step.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.motion import fixed_dofs
from massspring.reference.jacobian import implicit_matrix, solve

RTOL = 1e-12  # relative velocity update at which Newton has converged
POSITION_ULPS = 1e-15  # about 4.5 machine epsilons of the position scale
FLOOR_FACTOR = 1e3  # updates within this factor of the tolerance that stop shrinking are rounding noise
MAX_ITERATIONS = 50


class NewtonDidNotConverge(RuntimeError):
    """Implicit Euler's Newton iteration did not converge; the message has the residual and count."""

    def __init__(self, message: str, iterations: int, residual: float):
        super().__init__(message)
        self.iterations = iterations
        self.residual = residual


class ImplicitEuler:
    def __init__(self, max_iterations: int = MAX_ITERATIONS, dense: bool | None = None):
        self.max_iterations = max_iterations
        self.dense = dense  # None: dense for small systems (jacobian.DENSE_MAX_DOFS), else sparse
        self.iterations = 0  # Newton iterations of the last step

    def step(self, scene, dt: float) -> None:
        h = dt
        x, v, m = scene.x, scene.v, scene.m
        fixed = fixed_dofs(scene)
        x_start, v_start = x.copy(), v.copy()
        position_tol = POSITION_ULPS * float(np.max(np.abs(x_start), initial=0.0)) / h
        speed_start = float(np.max(np.abs(v_start), initial=0.0))
        previous = np.inf
        for iteration in range(1, self.max_iterations + 1):
            _move(x, x_start, v, h, fixed)  # the scene holds the trial state (x + h v', v')
            residual = _residual(scene, v_start, h, fixed)
            delta = solve(implicit_matrix(scene, h, self.dense), -residual)
            v += delta
            size = float(np.max(np.abs(delta), initial=0.0))
            tol = max(RTOL * max(speed_start, float(np.max(np.abs(v), initial=0.0))), position_tol)
            if size <= tol or (iteration > 1 and size <= FLOOR_FACTOR * tol and size > 0.5 * previous):
                self.iterations = iteration
                _move(x, x_start, v, h, fixed)
                return
            if not np.isfinite(size):
                break
            previous = size
        _move(x, x_start, v, h, fixed)
        r = float(np.max(np.abs(_residual(scene, v_start, h, fixed)), initial=0.0))
        x[:], v[:] = x_start, v_start
        raise NewtonDidNotConverge(
            f"implicit Euler: Newton's method did not converge in the step from t = {getattr(scene, 't', 0.0):g} "
            f"(dt = {h:g}) after {iteration} iteration(s): residual max|M (v' - v) - h F(x + h v', v')| = {r:.3g}, "
            f"last update max|dv'| = {size:.3g}, tolerance {tol:.3g}; a smaller time step usually helps",
            iteration, r)


def _move(x, x_start, v, h, fixed) -> None:
    """x = x_start + h v, fixed particles staying where they are."""
    hv = v * h
    if len(fixed):
        hv[fixed] = 0.0
    np.add(x_start, hv, out=x)


def _residual(scene, v_start, h, fixed) -> np.ndarray:
    """r = M (v' - v) - h F(x + h v', v') at the scene's trial state, 0 on fixed particles."""
    r = scene.grad_u()
    r *= h  # -h F
    r += scene.m * (scene.v - v_start)
    if len(fixed):
        r[fixed] = 0.0
    return r
