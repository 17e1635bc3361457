"""Hypothesis properties of the reference forces.

Configurations are built well-conditioned from the start (a pair at a length that is a factor
of its scale along a random direction; jittered lattices whose particles stay at least 0.6
spacings apart), so nothing is filtered out. Finite differences are central, with a step of
6e-6 times the local length; a gradient entry is compared against max(|analytic|, |fd|, the
force's scale), so entries that are zero by symmetry do not make the check ill-posed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.spring_force import SpringForce

PROPERTY = settings(deadline=None, max_examples=60, database=None)
FD_RTOL = 1e-6


def floats(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def vectors(size, lo, hi):
    return arrays(np.float64, size, elements=floats(lo, hi))


# --- configurations -------------------------------------------------------------------------

@dataclass
class PairState:
    n: int          # particles
    i: int          # the pair's two particles
    j: int
    length: float   # |x_i - x_j|
    x: np.ndarray   # (2n,)
    v: np.ndarray
    m: np.ndarray   # (2n,), each mass twice


@st.composite
def pair_states(draw, scale):
    """n particles anywhere; two of them, i and j, exactly ``length = factor * scale`` apart."""
    n = draw(st.integers(2, 5))
    i, j = draw(st.permutations(range(n)))[:2]
    length = draw(floats(0.3, 3.0)) * scale
    theta = draw(floats(0.0, 2 * math.pi))
    centre = draw(vectors(2, -50, 50))
    x = draw(vectors(2 * n, -50, 50))
    half = 0.5 * length * np.array([math.cos(theta), math.sin(theta)])
    x[2 * i:2 * i + 2] = centre + half
    x[2 * j:2 * j + 2] = centre - half
    v = draw(vectors(2 * n, -10, 10))
    m = np.repeat(draw(vectors(n, 0.1, 10)), 2)
    return PairState(n, i, j, float(np.hypot(*(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]))), x, v, m)


@st.composite
def springs(draw):
    """(state, k, l0, b): one spring whose current length is 0.3 to 3 times its rest length."""
    l0 = draw(floats(0.1, 10))
    state = draw(pair_states(l0))
    return state, draw(floats(0.01, 1e4)), l0, draw(st.one_of(st.just(0.0), floats(0.0, 100)))


@st.composite
def gravitating_pairs(draw):
    state = draw(pair_states(draw(floats(0.1, 10))))
    return state, draw(floats(1e-3, 1e3))


@dataclass
class Lattice:
    x: np.ndarray
    v: np.ndarray
    m: np.ndarray
    pairs: np.ndarray  # (S, 2)
    k: np.ndarray
    l0: np.ndarray
    b: np.ndarray
    spacing: float


@st.composite
def lattices(draw, max_side=4):
    """A jittered nx x ny grid with springs to the right, up and along both diagonals (random end order).

    Up to 4 x 4 that is at most 42 springs; 7 x 7 has 156, past the 64 where the batched length
    switches from np.hypot to an in-place square root, so both code paths are drawn."""
    nx, ny = draw(st.integers(2, max_side)), draw(st.integers(2, max_side))
    n = nx * ny
    spacing = draw(floats(0.1, 5))
    grid = np.array([(ix, iy) for iy in range(ny) for ix in range(nx)], dtype=float)
    jitter = draw(arrays(np.float64, (n, 2), elements=floats(-0.2, 0.2)))
    x = ((grid + jitter) * spacing + draw(vectors(2, -20, 20))).ravel()
    index = lambda ix, iy: iy * nx + ix  # noqa: E731
    pairs = []
    for iy in range(ny):
        for ix in range(nx):
            for dx, dy in ((1, 0), (0, 1), (1, 1), (-1, 1)):
                if 0 <= ix + dx < nx and iy + dy < ny:
                    pairs.append((index(ix, iy), index(ix + dx, iy + dy)))
    flips = draw(st.lists(st.booleans(), min_size=len(pairs), max_size=len(pairs)))
    pairs = np.array([(j, i) if flip else (i, j) for (i, j), flip in zip(pairs, flips)])
    S = len(pairs)
    rest = np.hypot(*(grid[pairs[:, 0]] - grid[pairs[:, 1]]).T) * spacing  # 1 or sqrt 2 spacings
    l0 = rest * draw(vectors(S, 0.5, 2.0))
    k = draw(vectors(S, 0.1, 1000))
    b = draw(arrays(np.float64, S, elements=st.one_of(st.just(0.0), floats(0, 10))))
    v = draw(vectors(2 * n, -5, 5))
    m = np.repeat(draw(vectors(n, 0.1, 10)), 2)
    return Lattice(x, v, m, pairs, k, l0, b, spacing)


# --- helpers written for the tests ----------------------------------------------------------

def gradient(force, x, v, m):
    grad = np.zeros_like(x)
    force.add_gradient(x, v, m, grad)
    return grad


def fd_gradient(energy, x, length):
    """Central differences of ``energy(x)``, step 6e-6 * length (the step actually represented is used)."""
    g = np.empty_like(x)
    for a in range(len(x)):
        plus, minus = x.copy(), x.copy()
        plus[a] += 6e-6 * length
        minus[a] -= 6e-6 * length
        g[a] = (energy(plus) - energy(minus)) / (plus[a] - minus[a])
    return g


def assert_matches_fd(who, analytic, fd, scale):
    bound = np.maximum(np.maximum(np.abs(analytic), np.abs(fd)), scale)
    error = np.abs(analytic - fd) / bound
    worst = int(np.argmax(error))
    assert error[worst] <= FD_RTOL, (
        f"{who}: gradU is not the derivative of the energy: entry {worst} is {analytic[worst]!r}, "
        f"central finite differences give {fd[worst]!r} (relative error {error[worst]:.2e} > {FD_RTOL:g})")


def part(a, p):
    return a[2 * p:2 * p + 2]


def spring_loop_gradient(x, v, pairs, k, l0, b):
    """gradU of springs one at a time: k (l - l0) n + b (n . (v_i - v_j)) n on i, minus that on j."""
    grad = np.zeros_like(x)
    for (i, j), ks, ls, bs in zip(pairs, k, l0, b):
        d = part(x, i) - part(x, j)
        l = math.hypot(d[0], d[1])
        n = d / l
        g = ks * (l - ls) * n + bs * np.dot(n, part(v, i) - part(v, j)) * n
        grad[2 * i:2 * i + 2] += g
        grad[2 * j:2 * j + 2] -= g
    return grad


def spring_loop_energy(x, pairs, k, l0):
    return sum(0.5 * ks * (math.hypot(*(part(x, i) - part(x, j))) - ls) ** 2 for (i, j), ks, ls in zip(pairs, k, l0))


def assert_pair_is_central(who, grad, state):
    gi, gj = part(grad, state.i), part(grad, state.j)
    size = max(np.abs(gi).max(), 1e-300)
    assert np.abs(gi + gj).max() <= 1e-12 * size, f"{who}: the two endpoint forces sum to {gi + gj}, expected (0, 0)"
    d = part(state.x, state.i) - part(state.x, state.j)
    cross = gi[0] * d[1] - gi[1] * d[0]
    assert abs(cross) <= 1e-12 * size * state.length, f"{who}: the force {-gi} on particle i is not along x_i - x_j = {d}"
    others = np.delete(grad.reshape(-1, 2), [state.i, state.j], axis=0)
    assert not others.any(), f"{who}: particles other than i and j got {others}"


# --- springs --------------------------------------------------------------------------------

@PROPERTY
@given(springs())
def test_spring_gradient_is_the_energy_derivative(spring):
    state, k, l0, b = spring
    force = SpringForce((state.i, state.j), k, l0, b)
    still = np.zeros_like(state.v)  # at rest the damping term vanishes, whatever b is
    fd = fd_gradient(lambda x: force.energy(x, still, state.m), state.x, state.length)
    assert_matches_fd("SpringForce", gradient(force, state.x, still, state.m), fd, scale=k * l0)


@PROPERTY
@given(springs())
def test_spring_energy_is_half_k_stretch_squared_and_ignores_damping(spring):
    state, k, l0, b = spring
    expected = 0.5 * k * (state.length - l0) ** 2
    for force in (SpringForce((state.i, state.j), k, l0, b), SpringForce((state.i, state.j), k, l0)):
        energy = force.energy(state.x, state.v, state.m)
        assert math.isclose(energy, expected, rel_tol=1e-9, abs_tol=1e-12 * k * l0 * l0), (energy, expected)


@PROPERTY
@given(springs())
def test_spring_forces_are_equal_opposite_and_along_the_spring(spring):
    state, k, l0, b = spring
    assert_pair_is_central("SpringForce", gradient(SpringForce((state.i, state.j), k, l0, b), state.x, state.v, state.m),
                           state)


@PROPERTY
@given(springs())
def test_spring_damping_is_b_times_the_closing_speed_and_never_adds_energy(spring):
    state, k, l0, b = spring
    pair = (state.i, state.j)
    damped = gradient(SpringForce(pair, k, l0, b), state.x, state.v, state.m)
    undamped = gradient(SpringForce(pair, k, l0, 0.0), state.x, state.v, state.m)
    damping = damped - undamped  # gradU of the damping alone (minus its force)
    d = part(state.x, state.i) - part(state.x, state.j)
    n = d / state.length
    dv = part(state.v, state.i) - part(state.v, state.j)
    expected_i = b * np.dot(n, dv) * n
    scale = k * l0 + k * state.length + b * np.abs(dv).max() + 1e-300
    np.testing.assert_allclose(part(damping, state.i), expected_i, rtol=0, atol=1e-9 * scale)
    power = -float(np.dot(damping, state.v))  # F . v of the damping force
    assert power <= 1e-9 * scale * np.abs(state.v).max(), f"spring damping adds energy: power {power} > 0"


# --- gravitation ----------------------------------------------------------------------------

@PROPERTY
@given(gravitating_pairs())
def test_gravitation_gradient_is_the_energy_derivative(pair):
    state, G = pair
    force = GravitationalForce((state.i, state.j), G)
    fd = fd_gradient(lambda x: force.energy(x, state.v, state.m), state.x, state.length)
    mm = state.m[2 * state.i] * state.m[2 * state.j]
    assert_matches_fd("GravitationalForce", gradient(force, state.x, state.v, state.m), fd,
                      scale=G * mm / state.length ** 2)


@PROPERTY
@given(gravitating_pairs())
def test_gravitation_energy_and_direction(pair):
    state, G = pair
    force = GravitationalForce((state.i, state.j), G)
    mm = state.m[2 * state.i] * state.m[2 * state.j]
    assert math.isclose(force.energy(state.x, state.v, state.m), -G * mm / state.length, rel_tol=1e-12)
    grad = gradient(force, state.x, state.v, state.m)
    assert_pair_is_central("GravitationalForce", grad, state)
    d = part(state.x, state.i) - part(state.x, state.j)
    assert np.dot(part(grad, state.i), d) > 0, "gravitation must pull i towards j (gradU_i along +d)"
    assert math.isclose(np.hypot(*part(grad, state.i)), G * mm / state.length ** 2, rel_tol=1e-12)


# --- simple gravity and drag ----------------------------------------------------------------

@PROPERTY
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(vectors(2 * n, -50, 50), vectors(n, 0.1, 10))),
       vectors(2, -20, 20))
def test_simple_gravity_gradient_is_the_energy_derivative(xm, g):
    x, masses = xm
    m = np.repeat(masses, 2)
    force = SimpleGravityForce(*g)
    v = np.zeros_like(x)
    fd = fd_gradient(lambda y: force.energy(y, v, m), x, 1.0)
    scale = float(np.abs(m).max() * (np.abs(g).max() + 1))
    assert_matches_fd("SimpleGravityForce", gradient(force, x, v, m), fd, scale=scale)
    np.testing.assert_allclose(gradient(force, x, v, m), -m * np.tile(g, len(masses)), rtol=1e-15)


@PROPERTY
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(vectors(2 * n, -50, 50), vectors(2 * n, -10, 10))),
       floats(0, 100))
def test_drag_is_minus_b_v_and_never_adds_energy(xv, b):
    x, v = xv
    force = DragDampingForce(b)
    m = np.ones_like(x)
    grad = gradient(force, x, v, m)
    np.testing.assert_allclose(grad, b * v, rtol=1e-15)
    assert force.energy(x, v, m) == 0.0
    assert -float(np.dot(grad, v)) <= 0.0


# --- translation invariance -----------------------------------------------------------------

@PROPERTY
@given(springs(), gravitating_pairs(), vectors(2, -30, 30))
def test_translation_invariance(spring, pair, shift):
    state, k, l0, b = spring
    gstate, G = pair
    for who, force, s, scale in (("SpringForce", SpringForce((state.i, state.j), k, l0, b), state, k * (l0 + state.length)),
                                 ("GravitationalForce", GravitationalForce((gstate.i, gstate.j), G), gstate,
                                  G * gstate.m.max() ** 2 / gstate.length ** 2)):
        moved = s.x + np.tile(shift, s.n)
        e0, e1 = force.energy(s.x, s.v, s.m), force.energy(moved, s.v, s.m)
        assert math.isclose(e0, e1, rel_tol=1e-8, abs_tol=1e-8 * scale * s.length), f"{who}: energy {e0} -> {e1}"
        np.testing.assert_allclose(gradient(force, moved, s.v, s.m), gradient(force, s.x, s.v, s.m),
                                   rtol=0, atol=1e-8 * scale, err_msg=who)
    # simple gravity: same gradient, energy lower by sum m g . shift; drag: unchanged
    g = (0.5, -9.81)
    gravity, drag = SimpleGravityForce(*g), DragDampingForce(0.7)
    moved = state.x + np.tile(shift, state.n)
    np.testing.assert_array_equal(gradient(gravity, moved, state.v, state.m), gradient(gravity, state.x, state.v, state.m))
    drop = float(np.sum(state.m[::2]) * np.dot(g, shift))
    assert math.isclose(gravity.energy(moved, state.v, state.m), gravity.energy(state.x, state.v, state.m) - drop,
                        rel_tol=1e-9, abs_tol=1e-9 * float(np.sum(state.m) * 100))
    np.testing.assert_array_equal(gradient(drag, moved, state.v, state.m), gradient(drag, state.x, state.v, state.m))


# --- many springs sharing particles ---------------------------------------------------------

@PROPERTY
@given(lattices(max_side=7))
def test_springs_sharing_particles_accumulate(lattice):
    L = lattice
    batch = SpringForce(L.pairs, L.k, L.l0, L.b)
    got = gradient(batch, L.x, L.v, L.m)
    expected = spring_loop_gradient(L.x, L.v, L.pairs, L.k, L.l0, L.b)
    scale = float((L.k * (L.l0 + 2 * L.spacing)).max() + (L.b * 10 * 5).max())
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-11 * scale)
    # the same as one single-spring instance per spring (pair and scalar arguments)
    singles = np.zeros_like(L.x)
    for (i, j), k, l0, b in zip(L.pairs, L.k, L.l0, L.b):
        SpringForce((int(i), int(j)), float(k), float(l0), float(b)).add_gradient(L.x, L.v, L.m, singles)
    np.testing.assert_allclose(got, singles, rtol=0, atol=1e-11 * scale)
    energy = spring_loop_energy(L.x, L.pairs, L.k, L.l0)
    assert math.isclose(batch.energy(L.x, L.v, L.m), energy, rel_tol=1e-12, abs_tol=1e-15 * scale * L.spacing)


@PROPERTY
@given(lattices())
def test_lattice_gradient_is_the_energy_derivative_and_conserves_momentum(lattice):
    L = lattice
    batch = SpringForce(L.pairs, L.k, L.l0, L.b)
    still = np.zeros_like(L.v)
    fd = fd_gradient(lambda x: batch.energy(x, still, L.m), L.x, L.spacing)
    assert_matches_fd("SpringForce (lattice)", gradient(batch, L.x, still, L.m), fd,
                      scale=float((L.k * L.l0).max()))
    # internal forces: no net force, no net torque (each pair force is central), with damping too
    grad = gradient(batch, L.x, L.v, L.m).reshape(-1, 2)
    size = float(np.abs(grad).max()) + 1e-300
    np.testing.assert_allclose(grad.sum(axis=0), 0.0, atol=1e-11 * size * len(grad))
    x = L.x.reshape(-1, 2)
    torque = float(np.sum(x[:, 0] * grad[:, 1] - x[:, 1] * grad[:, 0]))
    assert abs(torque) <= 1e-10 * size * len(grad) * float(np.abs(x).max() + 1)


@PROPERTY
@given(lattices(max_side=7), floats(1e-3, 1e3))
def test_gravitation_pairs_sharing_particles_accumulate(lattice, G):
    L = lattice
    got = gradient(GravitationalForce(L.pairs, G), L.x, L.v, L.m)
    expected = np.zeros_like(L.x)
    energy = 0.0
    for i, j in L.pairs:
        d = part(L.x, i) - part(L.x, j)
        l = math.hypot(d[0], d[1])
        mm = L.m[2 * i] * L.m[2 * j]
        expected[2 * i:2 * i + 2] += G * mm * d / l ** 3
        expected[2 * j:2 * j + 2] -= G * mm * d / l ** 3
        energy -= G * mm / l
    scale = G * 100 / (0.6 * L.spacing) ** 2
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * scale)
    assert math.isclose(GravitationalForce(L.pairs, G).energy(L.x, L.v, L.m), energy, rel_tol=1e-12)
