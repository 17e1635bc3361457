"""The numba engine (the optional ``[fast]`` extra): loop.py's whole steps compiled by numba.

The functions are compiled on first use and cached on disk (``cache=True``), so only the first
run on a machine pays the compilation; every run pays importing numba and loading the cache,
which ``select`` weighs against the run's length. native.py runs the same loop, statement for
statement, built at install instead.
"""
from __future__ import annotations

import math

from numba import njit

from massspring.reference.engines.loop import LoopStepper


@njit(cache=True, error_model="numpy")  # x / 0 gives inf or NaN, as numpy, not an exception
def _add_pairs(x, v, ends, k, k_l0, b, zero, damped, spring, hypot, grad):
    """Springs (``spring``) or gravitational pairs (then ``k`` holds G m_i m_j) into grad."""
    for s in range(ends.shape[0]):
        i, j = 2 * ends[s, 0], 2 * ends[s, 1]
        dx = x[i] - x[j]
        dy = x[i + 1] - x[j + 1]
        l = math.hypot(dx, dy) if hypot else math.sqrt(dx * dx + dy * dy)
        if spring:
            c = k[s] - (0.0 if zero[s] else k_l0[s] / l)
            if damped:
                ll = l * l
                if not (zero[s] and ll == 0.0):
                    c += (dx * (v[i] - v[j]) + dy * (v[i + 1] - v[j + 1])) * b[s] / ll
        else:
            c = k[s] / (l * l * l)
        gx, gy = dx * c, dy * c
        grad[i] += gx
        grad[i + 1] += gy
        grad[j] -= gx
        grad[j + 1] -= gy


@njit(cache=True, error_model="numpy")
def _add_springs(x, v, ends, k, k_l0, b, zero, damped, grad, d, dv, c):
    """_native.pyx's massspring_add_springs: the springs into grad as _add_pairs does them (the
    same numbers, bit for bit), in passes, the middle one packed square roots and divisions;
    d and dv hold each spring's (dx, dy) and (dvx, dvy) side by side."""
    n = ends.shape[0]
    if damped:  # two gather loops: with the test inside, numba's steps took 1.1 x as long
        for s in range(n):
            i, j = 2 * ends[s, 0], 2 * ends[s, 1]
            d[2 * s] = x[i] - x[j]
            d[2 * s + 1] = x[i + 1] - x[j + 1]
            dv[2 * s] = v[i] - v[j]
            dv[2 * s + 1] = v[i + 1] - v[j + 1]
    else:
        for s in range(n):
            i, j = 2 * ends[s, 0], 2 * ends[s, 1]
            d[2 * s] = x[i] - x[j]
            d[2 * s + 1] = x[i + 1] - x[j + 1]
    if damped:
        for s in range(n):
            dx, dy = d[2 * s], d[2 * s + 1]
            l = math.sqrt(dx * dx + dy * dy)
            c[s] = (k[s] - k_l0[s] / l) + (dx * dv[2 * s] + dy * dv[2 * s + 1]) * b[s] / (l * l)
    else:
        for s in range(n):
            c[s] = k[s] - k_l0[s] / math.sqrt(d[2 * s] * d[2 * s] + d[2 * s + 1] * d[2 * s + 1])
    for s in range(n):
        i, j = 2 * ends[s, 0], 2 * ends[s, 1]
        dx, dy = d[2 * s], d[2 * s + 1]
        cs = c[s]
        if zero[s]:
            cs = k[s]
            l = math.sqrt(dx * dx + dy * dy)
            ll = l * l
            if damped and ll != 0.0:
                cs += (dx * dv[2 * s] + dy * dv[2 * s + 1]) * b[s] / ll
        gx, gy = dx * cs, dy * cs
        ix, iy = grad[i] + gx, grad[i + 1] + gy
        grad[i], grad[i + 1] = ix, iy
        jx, jy = grad[j] - gx, grad[j + 1] - gy
        grad[j], grad[j + 1] = jx, jy


@njit(cache=True, error_model="numpy")
def _integrate(x, v, grad, inverse_mass, drag, dt, symplectic, fixed, held):
    """_native.pyx's massspring_integrate: every position moves, a fixed entry's is put back."""
    for f in range(fixed.shape[0]):
        held[f] = x[fixed[f]]
    if symplectic:
        for a in range(x.shape[0]):
            g = grad[a] + drag * v[a]
            v[a] += g * inverse_mass[a] * -dt
            x[a] += v[a] * dt
    else:
        for a in range(x.shape[0]):
            g = grad[a] + drag * v[a]
            x[a] += v[a] * dt
            v[a] += g * inverse_mass[a] * -dt
    for f in range(fixed.shape[0]):
        x[fixed[f]] = held[f]


@njit(cache=True, error_model="numpy")
def _advance(x, v, steps, dt, symplectic, inverse_mass, fixed, springs, k, k_l0, b, zero, damped, spring_hypot,
             pairs, gmm, pair_hypot, gravity, drag, grad, d, dv, c, held):
    """``steps`` steps; ``gravity``: the summed m (fx, fy) per state entry; ``drag``: the summed b;
    ``d``, ``dv``, ``c``: _add_springs's buffers, two entries per spring, two, one; ``fixed``: the
    fixed state entries, ``held``: one entry for each."""
    for _ in range(steps):
        for a in range(x.shape[0]):
            grad[a] = -gravity[a]
        if springs.shape[0] and spring_hypot:
            _add_pairs(x, v, springs, k, k_l0, b, zero, damped, True, True, grad)
        elif springs.shape[0]:
            _add_springs(x, v, springs, k, k_l0, b, zero, damped, grad, d, dv, c)
        if pairs.shape[0]:
            _add_pairs(x, v, pairs, gmm, gmm, gmm, zero, False, False, pair_hypot, grad)
        _integrate(x, v, grad, inverse_mass, drag, dt, symplectic, fixed, held)


class CompiledStepper(LoopStepper):
    name = "numba"
    kernel = staticmethod(_advance)
