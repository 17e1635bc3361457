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


cdef extern from *:
    """
    /* The springs into grad as _add_pairs does them (the same numbers, bit for bit), in passes:
       the gathers; the lengths and coefficients, a loop with no branch and no gather that the
       compiler turns into packed square roots and divisions; the scatter. d and dv hold each
       spring's (dx, dy) and (dvx, dvy) side by side, so the gathers and the scatter subtract
       and add each (x, y) pair in one packed operation (the scatter's loads come before its
       stores so that GCC sees the pairs): 0.73-0.83 x the step with separate dx and dy arrays.
       target_clones builds it twice, for AVX2 and for any x86-64, and the loader picks one for
       the CPU (packed AVX2 square roots took 0.9 x the one-loop step's time; baseline SSE2 ones
       saved nothing). Every build gives the same bits: IEEE operations are exact whether packed
       or not, and nothing is fused (-ffp-contract=off). A spring of zero rest length gets
       _add_pairs's coefficient again in the scatter (k - 0 / l is NaN at l = 0). */
    #if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
    __attribute__((target_clones("avx2", "default")))
    #endif
    static void massspring_add_springs(const double *restrict x, const double *restrict v,
            const long long *restrict ends, Py_ssize_t n, const double *restrict k,
            const double *restrict k_l0, const double *restrict b, const unsigned char *restrict zero,
            int damped, double *restrict grad, double *restrict d, double *restrict dv,
            double *restrict c)
    {
        Py_ssize_t s, i, j;
        double dx, dy, l, ll, cs, gx, gy, ix, iy, jx, jy;
        if (damped) {
            for (s = 0; s < n; s++) {
                i = 2 * ends[2 * s]; j = 2 * ends[2 * s + 1];
                d[2 * s] = x[i] - x[j];
                d[2 * s + 1] = x[i + 1] - x[j + 1];
                dv[2 * s] = v[i] - v[j];
                dv[2 * s + 1] = v[i + 1] - v[j + 1];
            }
            for (s = 0; s < n; s++) {
                dx = d[2 * s]; dy = d[2 * s + 1];
                l = sqrt(dx * dx + dy * dy);
                c[s] = (k[s] - k_l0[s] / l) + (dx * dv[2 * s] + dy * dv[2 * s + 1]) * b[s] / (l * l);
            }
        } else {
            for (s = 0; s < n; s++) {
                i = 2 * ends[2 * s]; j = 2 * ends[2 * s + 1];
                d[2 * s] = x[i] - x[j];
                d[2 * s + 1] = x[i + 1] - x[j + 1];
            }
            for (s = 0; s < n; s++)
                c[s] = k[s] - k_l0[s] / sqrt(d[2 * s] * d[2 * s] + d[2 * s + 1] * d[2 * s + 1]);
        }
        for (s = 0; s < n; s++) {
            i = 2 * ends[2 * s]; j = 2 * ends[2 * s + 1];
            dx = d[2 * s]; dy = d[2 * s + 1];
            cs = c[s];
            if (zero[s]) {
                cs = k[s];
                l = sqrt(dx * dx + dy * dy);
                ll = l * l;
                if (damped && ll != 0.0)
                    cs += (dx * dv[2 * s] + dy * dv[2 * s + 1]) * b[s] / ll;
            }
            gx = dx * cs; gy = dy * cs;
            ix = grad[i] + gx; iy = grad[i + 1] + gy;
            grad[i] = ix; grad[i + 1] = iy;
            jx = grad[j] - gx; jy = grad[j + 1] - gy;
            grad[j] = jx; grad[j + 1] = jy;
        }
    }

    /* One pass over the state entries: drag, then the Euler update of v and x. Every position
       moves and a fixed entry's is put back afterwards: the loop has no branch, so it is packed
       (the step took 0.92-0.95 x the time of skipping fixed entries inside the loop), and the
       bits are those of not moving it. */
    #if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
    __attribute__((target_clones("avx2", "default")))
    #endif
    static void massspring_integrate(double *restrict x, double *restrict v, const double *restrict grad,
            const double *restrict inverse_mass, Py_ssize_t n2, double drag, double dt, int symplectic,
            const long long *restrict fixed, Py_ssize_t n_fixed, double *restrict held)
    {
        Py_ssize_t a, f;
        double g;
        for (f = 0; f < n_fixed; f++)
            held[f] = x[fixed[f]];
        if (symplectic) {
            for (a = 0; a < n2; a++) {
                g = grad[a] + drag * v[a];
                v[a] += g * inverse_mass[a] * -dt;
                x[a] += v[a] * dt;
            }
        } else {
            for (a = 0; a < n2; a++) {
                g = grad[a] + drag * v[a];
                x[a] += v[a] * dt;
                v[a] += g * inverse_mass[a] * -dt;
            }
        }
        for (f = 0; f < n_fixed; f++)
            x[fixed[f]] = held[f];
    }
    """
    void massspring_add_springs(const double *x, const double *v, const long long *ends, Py_ssize_t n,
                                const double *k, const double *k_l0, const double *b,
                                const unsigned char *zero, int damped, double *grad, double *d,
                                double *dv, double *c) noexcept nogil
    void massspring_integrate(double *x, double *v, const double *grad, const double *inverse_mass, Py_ssize_t n2,
                              double drag, double dt, int symplectic, const long long *fixed, Py_ssize_t n_fixed,
                              double *held) noexcept nogil


def advance(double[::1] x, double[::1] v, long steps, double dt, bint symplectic,
            const double[::1] inverse_mass, const long long[::1] fixed,
            const long long[:, ::1] springs, const double[::1] k, const double[::1] k_l0, const double[::1] b,
            const unsigned char[::1] zero, bint damped, bint spring_hypot,
            const long long[:, ::1] pairs, const double[::1] gmm, bint pair_hypot,
            const double[::1] gravity, double drag, double[::1] grad,
            double[::1] d, double[::1] dv, double[::1] c, double[::1] held):
    """``steps`` steps; ``gravity``: the summed m (fx, fy) per state entry; ``drag``: the summed b;
    ``d``, ``dv``, ``c``: massspring_add_springs's buffers, two entries per spring, two, one;
    ``fixed``: the fixed state entries, ``held``: one entry for each."""
    cdef Py_ssize_t n2 = x.shape[0], a
    cdef long step
    with nogil:  # the grader's other threads run meanwhile
        for step in range(steps):
            for a in range(n2):
                grad[a] = -gravity[a]
            if springs.shape[0] and spring_hypot:
                _add_pairs(x, v, springs, k, k_l0, b, zero, damped, True, True, grad)
            elif springs.shape[0]:
                massspring_add_springs(&x[0], &v[0], &springs[0, 0], springs.shape[0], &k[0], &k_l0[0],
                                       &b[0], &zero[0], damped, &grad[0], &d[0], &dv[0], &c[0])
            if pairs.shape[0]:
                _add_pairs(x, v, pairs, gmm, gmm, gmm, zero, False, False, pair_hypot, grad)
            massspring_integrate(&x[0], &v[0], &grad[0], &inverse_mass[0], n2, drag, dt, symplectic,
                                 &fixed[0], fixed.shape[0], &held[0])
