"""Force Jacobians (add_jacobian_x, add_jacobian_v) against finite differences and worked examples,
and the Jacobian accumulator they add into."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.jacobian import Jacobian, add_jacobians_x, solve
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.spring_force import SpringForce

SETTINGS = settings(deadline=None, max_examples=40)
EPS = 1e-6  # central-difference step; truncation ~EPS^2, rounding ~1e-16 / EPS


def jacobian_of(force, x, v, m, wrt: str) -> np.ndarray:
    J = Jacobian(len(x))
    getattr(force, f"add_jacobian_{wrt}")(x, v, m, J)
    return J.toarray()


def force_of(force, x, v, m) -> np.ndarray:
    grad = np.zeros(len(x))
    force.add_gradient(x, v, m, grad)
    return -grad


def finite_difference(force, x, v, m, wrt: str) -> np.ndarray:
    """Central differences of F = -gradU with respect to x or v, one column per state entry."""
    n = len(x)
    columns = []
    for c in range(n):
        e = np.zeros(n)
        e[c] = EPS
        if wrt == "x":
            plus, minus = force_of(force, x + e, v, m), force_of(force, x - e, v, m)
        else:
            plus, minus = force_of(force, x, v + e, m), force_of(force, x, v - e, m)
        columns.append((plus - minus) / (2 * EPS))
    return np.stack(columns, axis=1)


def assert_matches_finite_differences(force, x, v, m, wrt: str) -> None:
    analytic = jacobian_of(force, x, v, m, wrt)
    numeric = finite_difference(force, x, v, m, wrt)
    scale = max(1.0, float(np.abs(numeric).max()))
    error = float(np.abs(analytic - numeric).max())
    assert error <= 1e-6 * scale, (
        f"{type(force).__name__}.add_jacobian_{wrt} differs from central differences of -gradU by {error:.3g} "
        f"(scale {scale:.3g}):\nanalytic\n{analytic}\nnumeric\n{numeric}")


@st.composite
def configurations(draw, max_particles: int = 5):
    """(x, v, m, pairs): particles on a jittered unit grid (no two closer than 0.5), and pairs of them."""
    n = draw(st.integers(2, max_particles))
    unit = st.floats(-0.25, 0.25)
    grid = np.array([(p % 3, p // 3) for p in range(n)], dtype=float)
    x = (grid + np.array(draw(st.lists(st.tuples(unit, unit), min_size=n, max_size=n)))).ravel()
    v = np.array(draw(st.lists(st.floats(-3, 3), min_size=2 * n, max_size=2 * n)))
    masses = np.array(draw(st.lists(st.floats(0.5, 5), min_size=n, max_size=n)))
    ordered = [(i, j) for i in range(n) for j in range(n) if i != j]  # both orientations; repeats allowed
    pairs = np.array(draw(st.lists(st.sampled_from(ordered), min_size=1, max_size=6)), dtype=np.intp)
    return x, v, np.repeat(masses, 2), pairs


def per_pair(draw, pairs, low, high):
    return np.array(draw(st.lists(st.floats(low, high), min_size=len(pairs), max_size=len(pairs))))


@SETTINGS
@given(configurations(), st.data())
def test_spring_jacobian_x_matches_finite_differences(config, data):
    x, v, m, pairs = config
    force = SpringForce(pairs, per_pair(data.draw, pairs, 0.1, 100), per_pair(data.draw, pairs, 0, 3),
                        per_pair(data.draw, pairs, 0, 5))
    assert_matches_finite_differences(force, x, v, m, "x")


@SETTINGS
@given(configurations(), st.data())
def test_spring_jacobian_v_matches_finite_differences(config, data):
    x, v, m, pairs = config
    force = SpringForce(pairs, per_pair(data.draw, pairs, 0.1, 100), per_pair(data.draw, pairs, 0, 3),
                        per_pair(data.draw, pairs, 0, 5))
    assert_matches_finite_differences(force, x, v, m, "v")


@SETTINGS
@given(configurations(), st.data())
def test_undamped_spring_jacobian_x_is_symmetric_and_jacobian_v_is_zero(config, data):
    x, v, m, pairs = config
    force = SpringForce(pairs, per_pair(data.draw, pairs, 0.1, 100), per_pair(data.draw, pairs, 0, 3))
    J = jacobian_of(force, x, v, m, "x")
    np.testing.assert_allclose(J, J.T, rtol=0, atol=1e-12 * max(1.0, np.abs(J).max()))
    assert not jacobian_of(force, x, v, m, "v").any()


@SETTINGS
@given(configurations(), st.data())
def test_gravitation_jacobian_x_matches_finite_differences_and_is_symmetric(config, data):
    x, v, m, pairs = config
    force = GravitationalForce(pairs, per_pair(data.draw, pairs, 0.01, 10))
    assert_matches_finite_differences(force, x, v, m, "x")
    J = jacobian_of(force, x, v, m, "x")
    np.testing.assert_allclose(J, J.T, rtol=0, atol=1e-12 * max(1.0, np.abs(J).max()))
    assert not jacobian_of(force, x, v, m, "v").any()


@SETTINGS
@given(configurations(), st.floats(0, 10))
def test_drag_jacobians_are_zero_and_minus_b_identity(config, b):
    x, v, m, _ = config
    force = DragDampingForce(b)
    assert not jacobian_of(force, x, v, m, "x").any()
    np.testing.assert_array_equal(jacobian_of(force, x, v, m, "v"), -b * np.eye(len(x)))
    assert_matches_finite_differences(force, x, v, m, "v")


@SETTINGS
@given(configurations(), st.floats(-20, 20), st.floats(-20, 20))
def test_simple_gravity_jacobians_are_zero(config, fx, fy):
    x, v, m, _ = config
    force = SimpleGravityForce(fx, fy)
    for wrt in "xv":
        assert not jacobian_of(force, x, v, m, wrt).any()
        assert_matches_finite_differences(force, x, v, m, wrt)


def test_spring_jacobian_worked_example():
    # Particle 0 at (3, 4), particle 1 at the origin: d = (3, 4), l = 5, n = (0.6, 0.8).
    # k = 2, l0 = 2.5: elastic block -k [(1 - l0/l) I + (l0/l) n n^T] = -2 [0.5 I + 0.5 n n^T]
    #   = -[[1.36, 0.48], [0.48, 1.64]].
    # b = 1, w = v_0 - v_1 = (1, 0): p = n.w = 0.6; damping block -(b/l) [n w^T + p (I - 2 n n^T)]
    #   = -0.2 [[0.6, 0], [0.8, 0]] - 0.12 [[0.28, -0.96], [-0.96, -0.28]]
    #   = [[-0.1536, 0.1152], [-0.0448, 0.0336]].
    # Velocity block -b n n^T = -[[0.36, 0.48], [0.48, 0.64]].
    force = SpringForce((0, 1), 2.0, 2.5, 1.0)
    x, v, m = np.array([3.0, 4, 0, 0]), np.array([1.0, 0, 0, 0]), np.ones(4)
    B = np.array([[-1.36 - 0.1536, -0.48 + 0.1152], [-0.48 - 0.0448, -1.64 + 0.0336]])
    np.testing.assert_allclose(jacobian_of(force, x, v, m, "x"), np.block([[B, -B], [-B, B]]), rtol=1e-14, atol=1e-15)
    Bv = -np.array([[0.36, 0.48], [0.48, 0.64]])
    np.testing.assert_allclose(jacobian_of(force, x, v, m, "v"), np.block([[Bv, -Bv], [-Bv, Bv]]), rtol=1e-14)


def test_gravitation_jacobian_worked_example():
    # d = (3, 4), l = 5, G m_0 m_1 = 2 * 1.5 * 4 = 12: block -(12 / 125) (I - 3 n n^T).
    force = GravitationalForce((0, 1), 2.0)
    x, m = np.array([3.0, 4, 0, 0]), np.array([1.5, 1.5, 4, 4])
    n = np.array([0.6, 0.8])
    B = -(12 / 125) * (np.eye(2) - 3 * np.outer(n, n))
    np.testing.assert_allclose(jacobian_of(force, x, np.zeros(4), m, "x"), np.block([[B, -B], [-B, B]]), rtol=1e-14)


def test_jacobians_do_not_change_the_gradient():
    force = SpringForce([(0, 1), (1, 2)], [3.0, 4.0], [0.5, 2.0], [0.5, 0.0])
    x, v, m = np.array([0.0, 0, 1, 0.2, 2.1, -0.3]), np.array([0.1, 0, -1, 2, 0, 0.5]), np.ones(6)
    before = force_of(force, x, v, m)
    x_copy, v_copy = x.copy(), v.copy()
    jacobian_of(force, x, v, m, "x")
    jacobian_of(force, x, v, m, "v")
    np.testing.assert_array_equal(force_of(force, x, v, m), before)
    np.testing.assert_array_equal(x, x_copy)
    np.testing.assert_array_equal(v, v_copy)


# The accumulator


def test_accumulator_sums_repeated_entries_and_applies_the_factor():
    J = Jacobian(3)
    J.add(np.array([0, 0, 2]), np.array([1, 1, 2]), np.array([1.0, 2.0, 5.0]))
    J.factor = -0.5
    J.add_diagonal(4.0)
    expected = np.array([[-2.0, 3, 0], [0, -2, 0], [0, 0, 3]])
    np.testing.assert_array_equal(J.toarray(), expected)
    np.testing.assert_array_equal(J.tosparse().toarray(), expected)
    np.testing.assert_array_equal(J.assemble(dense=False).toarray(), expected)
    assert isinstance(J.assemble(), np.ndarray)  # 3 dofs: dense


def test_accumulator_makes_identity_rows_and_columns():
    J = Jacobian(4)
    J.add(np.repeat(np.arange(4), 4), np.tile(np.arange(4), 4), np.arange(1.0, 17.0))
    A = J.toarray(identity_dofs=np.array([1, 2]))
    expected = np.array([[1.0, 0, 0, 4], [0, 1, 0, 0], [0, 0, 1, 0], [13, 0, 0, 16]])
    np.testing.assert_array_equal(A, expected)
    np.testing.assert_array_equal(J.tosparse(identity_dofs=np.array([1, 2])).toarray(), expected)


def test_empty_accumulator_is_zero():
    np.testing.assert_array_equal(Jacobian(2).toarray(), np.zeros((2, 2)))
    np.testing.assert_array_equal(Jacobian(2).toarray(identity_dofs=np.array([0])), np.diag([1.0, 0]))


def test_a_force_without_jacobians_is_named_in_the_error():
    class PlainSpring:
        def add_gradient(self, x, v, m, grad):
            pass

    with pytest.raises(TypeError, match="PlainSpring has no add_jacobian_x"):
        add_jacobians_x([PlainSpring()], np.zeros(2), np.zeros(2), np.ones(2), Jacobian(2))


def test_a_singular_system_solves_to_nan_dense_and_sparse():
    J = Jacobian(3)
    J.add_diagonal(np.array([1.0, 0.0, 2.0]))
    for dense in (True, False):
        assert np.isnan(solve(J.assemble(dense=dense), np.ones(3))).all()
    J.add_diagonal(np.array([0.0, 4.0, 0.0]))
    for dense in (True, False):
        np.testing.assert_allclose(solve(J.assemble(dense=dense), np.ones(3)), [1, 0.25, 0.5], rtol=1e-15)
