# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""The native engine's kernel: whole steps in one C loop, built at install (engines/native.py).

The same loop as compiled.py's numba kernel, statement for statement, so the two give the same
numbers bit for bit. ``cdivision``: x / 0 gives inf or NaN, as numpy, not an exception.
"""
from libc.math cimport hypot, sqrt


cdef void _add_pairs(const double[::1] x, const double[::1] v, const long long[:, ::1] ends,
                     const double[::1] k, const double[::1] k_l0, const double[::1] b,
                     const unsigned char[::1] zero, bint damped, bint spring, bint use_hypot,
                     double[::1] grad) noexcept nogil:
    """Springs (``spring``) or gravitational pairs (then ``k`` holds G m_i m_j) into grad."""
    cdef Py_ssize_t s, i, j
    cdef double dx, dy, l, ll, c, gx, gy
    for s in range(ends.shape[0]):
        i = 2 * ends[s, 0]
        j = 2 * ends[s, 1]
        dx = x[i] - x[j]
        dy = x[i + 1] - x[j + 1]
        l = hypot(dx, dy) if use_hypot else sqrt(dx * dx + dy * dy)
        if spring:
            c = k[s] - (0.0 if zero[s] else k_l0[s] / l)
            if damped:
                ll = l * l
                if not (zero[s] and ll == 0.0):
                    c += (dx * (v[i] - v[j]) + dy * (v[i + 1] - v[j + 1])) * b[s] / ll
        else:
            c = k[s] / (l * l * l)
        gx = dx * c
        gy = dy * c
        grad[i] += gx
        grad[i + 1] += gy
        grad[j] -= gx
        grad[j + 1] -= gy


def advance(double[::1] x, double[::1] v, long steps, double dt, bint symplectic,
            const double[::1] inverse_mass, const unsigned char[::1] free,
            const long long[:, ::1] springs, const double[::1] k, const double[::1] k_l0, const double[::1] b,
            const unsigned char[::1] zero, bint damped, bint spring_hypot,
            const long long[:, ::1] pairs, const double[::1] gmm, bint pair_hypot,
            const double[::1] gravity, double drag, double[::1] grad):
    """``steps`` steps; ``gravity``: the summed m (fx, fy) per state entry; ``drag``: the summed b."""
    cdef Py_ssize_t n2 = x.shape[0], a
    cdef long step
    cdef double g
    with nogil:  # the grader's other threads run meanwhile
        for step in range(steps):
            for a in range(n2):
                grad[a] = -gravity[a]
            if springs.shape[0]:
                _add_pairs(x, v, springs, k, k_l0, b, zero, damped, True, spring_hypot, grad)
            if pairs.shape[0]:
                _add_pairs(x, v, pairs, gmm, gmm, gmm, zero, False, False, pair_hypot, grad)
            for a in range(n2):
                g = grad[a] + drag * v[a]
                if symplectic:
                    v[a] += g * inverse_mass[a] * -dt
                    if free[a]:
                        x[a] += v[a] * dt
                else:
                    if free[a]:
                        x[a] += v[a] * dt
                    v[a] += g * inverse_mass[a] * -dt
