"""Force Jacobians for the implicit integrators: the ``J`` forces add into, and the system solve.

The representation
    A force's ``add_jacobian_x(x, v, m, J)`` and ``add_jacobian_v(x, v, m, J)`` add dF/dx and
    dF/dv of its force F = -gradU into ``J``, a :class:`Jacobian`: an accumulator of COO
    triplets for a 2N x 2N matrix, rows and columns in the state layout (particle i at 2i for x
    and 2i + 1 for y). A force calls ``J.add(rows, cols, values)`` with flat arrays, all of its
    springs or pairs in one call (pair forces via ``PairIncidence.add_blocks``), or
    ``J.add_diagonal(values)``. Entries at the same (row, col) sum. Nothing is summed until the
    matrix is built: ``J.toarray()`` (numpy), ``J.tosparse()`` (scipy CSC) or ``J.assemble()``,
    which picks dense for small systems. Every value added is multiplied by ``J.factor`` (1 by
    default), so an integrator accumulates M - h^2 dF/dx - h dF/dv into one ``J`` by setting the
    factor before each sum.

Dense or sparse
    A system of at most ``DENSE_MAX_DOFS`` unknowns is built as a numpy array and solved with
    ``numpy.linalg.solve`` (scipy is then never imported); a larger one as a scipy CSC matrix
    solved by ``scipy.sparse.linalg.splu`` (SuperLU; see :func:`solve`). ``benchmarks/implicit_solve.py``
    measures the crossover. scipy is imported only here and only for a sparse system, since
    importing ``scipy.sparse`` costs about 0.13 s that explicit runs must not pay.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.motion import fixed_dofs

DENSE_MAX_DOFS = 100  # dense assembly and solve up to here; sparse wins from about 128-200 (benchmarks/implicit_solve.py)


class Jacobian:
    """COO triplets of a ``n_dofs`` x ``n_dofs`` matrix, summed when the matrix is built."""

    def __init__(self, n_dofs: int, factor: float = 1.0):
        self.n_dofs = int(n_dofs)
        self.factor = float(factor)
        self.rows: list[np.ndarray] = []
        self.cols: list[np.ndarray] = []
        self.values: list[np.ndarray] = []

    def add(self, rows: np.ndarray, cols: np.ndarray, values: np.ndarray) -> None:
        """Add ``factor * values[k]`` at (``rows[k]``, ``cols[k]``) for every k (flat, equal lengths)."""
        if self.factor != 1.0:
            values = values * self.factor
        self.rows.append(rows)
        self.cols.append(cols)
        self.values.append(values)

    def add_diagonal(self, values, dofs: np.ndarray | None = None) -> None:
        """Add ``factor * values`` (a scalar or one per dof) on the diagonal, at ``dofs`` or all."""
        dofs = np.arange(self.n_dofs) if dofs is None else np.asarray(dofs, dtype=np.intp)
        self.add(dofs, dofs, np.broadcast_to(np.asarray(values, dtype=np.float64), dofs.shape))

    def triplets(self, identity_dofs: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """All (rows, cols, values); with ``identity_dofs``, their rows and columns made identity."""
        if self.rows:
            rows, cols, values = (np.concatenate(parts) for parts in (self.rows, self.cols, self.values))
        else:
            rows, cols, values = np.zeros(0, np.intp), np.zeros(0, np.intp), np.zeros(0)
        if identity_dofs is not None and len(identity_dofs):
            pinned = np.zeros(self.n_dofs, bool)
            pinned[identity_dofs] = True
            keep = ~(pinned[rows] | pinned[cols])
            rows = np.concatenate([rows[keep], identity_dofs])
            cols = np.concatenate([cols[keep], identity_dofs])
            values = np.concatenate([values[keep], np.ones(len(identity_dofs))])
        return rows, cols, values

    def toarray(self, identity_dofs: np.ndarray | None = None) -> np.ndarray:
        """The matrix as a dense (n_dofs, n_dofs) numpy array."""
        n = self.n_dofs
        rows, cols, values = self.triplets(identity_dofs)
        return np.bincount(rows * n + cols, weights=values, minlength=n * n).reshape(n, n)

    def tosparse(self, identity_dofs: np.ndarray | None = None):
        """The matrix as a scipy.sparse CSC matrix (duplicates summed)."""
        from scipy.sparse import csc_matrix

        rows, cols, values = self.triplets(identity_dofs)
        return csc_matrix((values, (rows, cols)), shape=(self.n_dofs, self.n_dofs))

    def assemble(self, identity_dofs: np.ndarray | None = None, dense: bool | None = None):
        """Dense array if ``dense`` (default: n_dofs <= DENSE_MAX_DOFS), else scipy CSC."""
        if dense is None:
            dense = self.n_dofs <= DENSE_MAX_DOFS
        return self.toarray(identity_dofs) if dense else self.tosparse(identity_dofs)


def add_jacobians_x(forces, x, v, m, J: Jacobian) -> None:
    """Add dF/dx of every force in ``forces`` into ``J``."""
    for force in forces:
        _method(force, "add_jacobian_x")(x, v, m, J)


def add_jacobians_v(forces, x, v, m, J: Jacobian) -> None:
    """Add dF/dv of every force in ``forces`` into ``J``."""
    for force in forces:
        _method(force, "add_jacobian_v")(x, v, m, J)


def _method(force, name: str):
    method = getattr(force, name, None)
    if method is None:
        raise TypeError(f"{type(force).__name__} has no {name}(x, v, m, J) method; the implicit integrators "
                        "need both force Jacobians (add_jacobian_x and add_jacobian_v) of every force in the scene")
    return method


def implicit_matrix(scene, h: float, dense: bool | None = None):
    """M - h^2 dF/dx - h dF/dv at the scene's current (x, v), fixed particles' rows and columns identity.

    The forces are the scene's ``forces`` list; dense or sparse as :meth:`Jacobian.assemble`.
    """
    J = Jacobian(len(scene.x))
    J.add_diagonal(scene.m)
    J.factor = -h * h
    add_jacobians_x(scene.forces, scene.x, scene.v, scene.m, J)
    J.factor = -h
    add_jacobians_v(scene.forces, scene.x, scene.v, scene.m, J)
    return J.assemble(identity_dofs=fixed_dofs(scene), dense=dense)


def solve(A, b: np.ndarray) -> np.ndarray:
    """A^-1 b for a dense numpy array or a scipy sparse CSC matrix ``A``; all NaN if A is singular.

    Sparse systems are factorised by SuperLU with a minimum-degree ordering of A^T + A and a
    preference for diagonal pivots (still with partial pivoting): the implicit matrix has a
    symmetric pattern, and on a 100 x 100 cloth this is three times faster than spsolve's default
    column ordering, with the same accuracy. A singular system gives NaN rather than an
    exception, for both kinds alike, so it is reported the way any other blow-up is.
    """
    if isinstance(A, np.ndarray):
        try:
            return np.linalg.solve(A, b)
        except np.linalg.LinAlgError:
            return np.full_like(b, np.nan)
    from scipy.sparse.linalg import splu

    try:
        factor = splu(A, permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})
    except RuntimeError:  # "Factor is exactly singular"
        return np.full_like(b, np.nan)
    return factor.solve(b)
