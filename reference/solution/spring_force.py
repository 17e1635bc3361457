"""Springs with internal damping (part 1 of the mass-spring milestone).

For a spring between particles i and j with stiffness k, rest length l0 and damping b,
l = |x_i - x_j| and n = (x_i - x_j) / l:

- potential 1/2 k (l - l0)^2, whose gradient with respect to x_i is k (l - l0) n
  (and minus that for x_j);
- internal damping, a force -b (n . (v_i - v_j)) n on i and the opposite on j. It has no
  potential, so gradU gets minus the force: +b (n . (v_i - v_j)) n for i.

Jacobians (for the implicit integrators). With d = x_i - x_j, w = v_i - v_j, p = n . w and
dn/dd = (I - n n^T) / l, the force on i is F_i = -k (l - l0) n - b p n and F_j = -F_i. Its
2x2 block B = dF_i/dd is:

- elastic: -k [n n^T + (l - l0)/l (I - n n^T)] = -k [(1 - l0/l) I + (l0/l) n n^T]
  (symmetric);
- damping, through n: -(b/l) [n w^T (I - n n^T) + p (I - n n^T)] = -(b/l) [n w^T + p (I - 2 n n^T)]
  (not symmetric);
- so dF_i/dd = (-k (1 - l0/l) - b p / l) I + (-k l0/l + 2 b p / l) n n^T - (b/l) n w^T;
- with respect to the velocities: dF_i/dw = -b n n^T.

dF/dx of the pair is [[B, -B], [-B, B]] over (x_i, x_j), and dF/dv likewise with -b n n^T.

Zero rest length (l0 = 0). The elastic gradient k (l - l0) n is then k d, exact and linear
even where l = 0, so such springs are evaluated as k d (no division by l): the spring is
exactly linear. Their damping term has no direction where l = 0 and is taken as zero there;
their Jacobian blocks are -k I there. A spring with l0 > 0 whose particles coincide has no
defined force (its magnitude is k l0, its direction n = d / 0): it gives NaN, which the run
reports as a blow-up naming the spring (``reference.diagnostics``). Only scenes that have
zero-rest-length springs pay for the extra step.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.pairs import PairIncidence


class SpringForce:
    """Damped Hookean springs, all of a scene's springs evaluated as one batch.

    ``endpoints`` is one pair ``(i, j)`` of particle indices or an (S, 2) array of them;
    ``k`` (N/m), ``l0`` (m) and ``b`` (N s/m) are scalars or arrays of length S.
    State arrays are flat, length 2N: particle i at entries 2i (x) and 2i + 1 (y).
    """

    vectorized = True  # one instance may hold many springs

    def __init__(self, endpoints, k, l0, b=0.0):
        self.endpoints = np.atleast_2d(np.asarray(endpoints, dtype=np.intp))
        count = len(self.endpoints)
        self.k, self.l0, self.b = (np.broadcast_to(np.asarray(a, dtype=np.float64), (count,)).copy() for a in (k, l0, b))
        self._k_l0 = self.k * self.l0
        self._damped = bool(np.any(self.b != 0))
        self._pairs = PairIncidence(self.endpoints)
        zero = np.flatnonzero(self.l0 == 0)
        self._zero_rest = zero if len(zero) else None  # springs with l0 = 0: gradient k d, exact at l = 0

    def energy(self, x, v, m) -> float:
        stretch = PairIncidence.length(self._pairs.difference(x)) - self.l0
        return 0.5 * float((self.k * stretch * stretch).sum())

    def add_gradient(self, x, v, m, grad) -> None:
        d = self._pairs.difference(x)
        l = PairIncidence.length(d)
        # c d = k (l - l0) n + b (n . dv) n, with n = d / l
        zero = self._zero_rest
        if zero is None:
            c = np.divide(self._k_l0, l)
        else:
            with np.errstate(invalid="ignore"):  # 0 / 0 where l0 = 0 and l = 0: overwritten below
                c = np.divide(self._k_l0, l)
            c[zero] = 0.0
        np.subtract(self.k, c, out=c)
        if self._damped:
            dv = self._pairs.difference(v)
            power = d[0] * dv[0]
            power += d[1] * dv[1]
            power *= self.b
            l *= l
            if zero is None:
                power /= l
            else:
                with np.errstate(invalid="ignore"):
                    power /= l
                power[zero[l[zero] == 0]] = 0.0  # no direction, no damping
            c += power
        d *= c
        self._pairs.scatter(grad, d)

    def add_jacobian_x(self, x, v, m, J) -> None:
        """Add dF/dx (elastic and damping parts; see the module docstring) into ``J``.

        ``J`` is a :class:`reference.jacobian.Jacobian` for the 2N x 2N matrix, state layout.
        """
        d = self._pairs.difference(x)
        l = self._length_for_blocks(d)
        n = d / l
        nn = n[:, None, :] * n[None, :, :]  # (2, 2, S): n n^T per spring
        ratio = self.l0 / l
        identity = -self.k * (1.0 - ratio)  # coefficient of I
        outer = -self.k * ratio  # coefficient of n n^T
        if self._damped:
            w = self._pairs.difference(v)
            b_l = self.b / l
            b_p_l = b_l * (n[0] * w[0] + n[1] * w[1])
            identity -= b_p_l
            outer += 2.0 * b_p_l
            block = outer * nn
            block -= b_l * n[:, None, :] * w[None, :, :]
        else:
            block = outer * nn
        block[0, 0] += identity
        block[1, 1] += identity
        self._pairs.add_blocks(J, block)

    def add_jacobian_v(self, x, v, m, J) -> None:
        """Add dF/dv = -b n n^T per spring (as a pair block) into ``J``; nothing if undamped."""
        if not self._damped:
            return
        d = self._pairs.difference(x)
        n = d / self._length_for_blocks(d)
        self._pairs.add_blocks(J, -self.b * n[:, None, :] * n[None, :, :])

    def _length_for_blocks(self, d: np.ndarray) -> np.ndarray:
        """|d| per spring; 1 where a zero-rest-length spring has l = 0 (d = 0 there, so n = 0:
        its elastic block is then -k I and its damping blocks vanish, as for the gradient)."""
        l = PairIncidence.length(d)
        if self._zero_rest is not None:
            at_zero = self._zero_rest[l[self._zero_rest] == 0]
            l[at_zero] = 1.0
        return l
