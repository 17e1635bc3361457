"""The reference forces' energy and gradient against hand-computed values.

Layout: flat state of length 2N, particle i at entries 2i, 2i + 1; gradU is accumulated into
``grad`` (add_gradient adds, it never overwrites). The force is F = -gradU.
"""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.spring_force import SpringForce

# Particle 1 at (3, 4), particle 0 at the origin: d = x_1 - x_0 = (3, 4), l = 5, n = (0.6, 0.8).
X = np.array([0.0, 0.0, 3.0, 4.0])
M = np.array([2.0, 2.0, 3.0, 3.0])  # m_0 = 2, m_1 = 3


def gradient(force, x=X, v=None, m=M, start=None):
    grad = np.zeros_like(x) if start is None else start.copy()
    force.add_gradient(x, np.zeros_like(x) if v is None else v, m, grad)
    return grad


# --- springs --------------------------------------------------------------------------------

def test_spring_energy_and_gradient_by_hand():
    # k = 10, l0 = 2: stretch 3, energy 1/2 * 10 * 9 = 45; gradU_1 = k (l - l0) n = 30 (0.6, 0.8) = (18, 24)
    spring = SpringForce((1, 0), 10.0, 2.0)
    assert spring.energy(X, np.zeros(4), M) == pytest.approx(45.0, rel=1e-15)
    np.testing.assert_allclose(gradient(spring), [-18, -24, 18, 24], rtol=1e-14)


def test_spring_endpoint_order_does_not_matter():
    np.testing.assert_allclose(gradient(SpringForce((0, 1), 10.0, 2.0)), [-18, -24, 18, 24], rtol=1e-14)


def test_compressed_spring_pushes_apart():
    # l0 = 8 > l = 5: energy 1/2 * 4 * 9 = 18; gradU_1 = 4 * (5 - 8) n = (-7.2, -9.6): force on 1 points away from 0
    spring = SpringForce((0, 1), 4.0, 8.0)
    assert spring.energy(X, np.zeros(4), M) == pytest.approx(18.0, rel=1e-15)
    np.testing.assert_allclose(gradient(spring), [7.2, 9.6, -7.2, -9.6], rtol=1e-14)


def test_spring_at_rest_length_exerts_nothing():
    spring = SpringForce((0, 1), 10.0, 5.0)
    assert spring.energy(X, np.zeros(4), M) == 0.0
    np.testing.assert_allclose(gradient(spring), 0.0, atol=1e-14)


def test_spring_damping_by_hand():
    # b = 2, v_1 = (1, 0), v_0 = 0: n . (v_1 - v_0) = 0.6; damping gradU_1 = b 0.6 n = 1.2 (0.6, 0.8) = (0.72, 0.96)
    v = np.array([0.0, 0.0, 1.0, 0.0])
    spring = SpringForce((1, 0), 10.0, 2.0, 2.0)
    np.testing.assert_allclose(gradient(spring, v=v), [-18.72, -24.96, 18.72, 24.96], rtol=1e-14)
    # damping has no potential: the energy is the undamped spring's
    assert spring.energy(X, v, M) == pytest.approx(45.0, rel=1e-15)


def test_spring_damping_ignores_sliding_and_common_motion():
    # relative velocity perpendicular to the spring (-0.8, 0.6) and a common velocity: no damping force
    v = np.array([5.0, -1.0, 5.0 - 0.8, -1.0 + 0.6])
    spring = SpringForce((0, 1), 10.0, 5.0, 3.0)
    np.testing.assert_allclose(gradient(spring, v=v), 0.0, atol=1e-14)


def test_spring_default_damping_is_zero():
    v = np.array([0.0, 0.0, 1.0, 0.0])
    np.testing.assert_allclose(gradient(SpringForce((1, 0), 10.0, 2.0), v=v), [-18, -24, 18, 24], rtol=1e-14)


def test_spring_batch_with_arrays_and_a_shared_particle():
    # particles 0 (0, 0), 1 (3, 4), 2 (0, 2); springs (1, 0) k=10 l0=2 and (2, 0) k=1 l0=1 (l = 2, n = (0, 1))
    x = np.array([0.0, 0.0, 3.0, 4.0, 0.0, 2.0])
    m = np.ones(6)
    spring = SpringForce(np.array([[1, 0], [2, 0]]), np.array([10.0, 1.0]), np.array([2.0, 1.0]), np.array([0.0, 0.0]))
    # energies 45 and 1/2 * 1 * 1^2 = 0.5; gradU_2 = 1 * 1 * (0, 1), gradU_0 = -(18, 24) - (0, 1)
    assert spring.energy(x, np.zeros(6), m) == pytest.approx(45.5, rel=1e-15)
    np.testing.assert_allclose(gradient(spring, x=x, m=m), [-18, -25, 18, 24, 0, 1], rtol=1e-14)


def test_spring_scalar_parameters_broadcast_over_a_batch():
    x = np.array([0.0, 0.0, 3.0, 4.0, 0.0, 2.0])
    spring = SpringForce([[1, 0], [2, 0]], 2.0, 1.0)
    # stretches 4 and 1: energy 1/2 2 (16 + 1) = 17
    assert spring.energy(x, np.zeros(6), np.ones(6)) == pytest.approx(17.0, rel=1e-15)


def test_add_gradient_adds_to_what_is_there():
    start = np.array([1.0, 2.0, 3.0, 4.0])
    np.testing.assert_allclose(gradient(SpringForce((1, 0), 10.0, 2.0), start=start), [-17, -22, 21, 28], rtol=1e-14)


def test_spring_leaves_other_particles_alone():
    x = np.array([7.0, 7.0, 0.0, 0.0, 9.0, -9.0, 3.0, 4.0])
    grad = gradient(SpringForce((3, 1), 10.0, 2.0), x=x, m=np.ones(8))
    np.testing.assert_allclose(grad, [0, 0, -18, -24, 0, 0, 18, 24], rtol=1e-14)


# --- gravitation ----------------------------------------------------------------------------

def test_gravitation_energy_and_gradient_by_hand():
    # G = 0.5, m_0 m_1 = 6, l = 5: energy -0.5 * 6 / 5 = -0.6; gradU_1 = G m m d / l^3 = 3 (3, 4) / 125
    gravity = GravitationalForce((0, 1), 0.5)
    assert gravity.energy(X, np.zeros(4), M) == pytest.approx(-0.6, rel=1e-15)
    np.testing.assert_allclose(gradient(gravity), [-0.072, -0.096, 0.072, 0.096], rtol=1e-14)


def test_gravitation_uses_the_masses_passed_in():
    gravity = GravitationalForce((1, 0), 0.5)
    m = np.array([1.0, 1.0, 10.0, 10.0])  # m m = 10: energy -0.5 * 10 / 5 = -1
    assert gravity.energy(X, np.zeros(4), m) == pytest.approx(-1.0, rel=1e-15)
    np.testing.assert_allclose(gradient(gravity, m=m), [-0.12, -0.16, 0.12, 0.16], rtol=1e-14)


def test_gravitation_batch_of_pairs():
    # three particles on a line 0 (0,0), 1 (2,0), 2 (6,0); pairs (0,1) G=1 and (2,0) G=2; unit masses
    x = np.array([0.0, 0.0, 2.0, 0.0, 6.0, 0.0])
    gravity = GravitationalForce(np.array([[0, 1], [2, 0]]), np.array([1.0, 2.0]))
    # energy -1/2 - 2/6; gradU_0 from pair (0,1): 1 (-2, 0)/8 = (-0.25, 0); from (2,0): -(2 (6,0)/216) = (-1/18, 0)
    assert gravity.energy(x, np.zeros(6), np.ones(6)) == pytest.approx(-0.5 - 1 / 3, rel=1e-15)
    np.testing.assert_allclose(gradient(gravity, x=x, m=np.ones(6)), [-0.25 - 1 / 18, 0, 0.25, 0, 1 / 18, 0], rtol=1e-14)


def test_gravitation_ignores_velocity():
    v = np.array([1.0, -2.0, 3.0, 4.0])
    np.testing.assert_allclose(gradient(GravitationalForce((0, 1), 0.5), v=v), [-0.072, -0.096, 0.072, 0.096], rtol=1e-14)


# --- drag -----------------------------------------------------------------------------------

def test_drag_by_hand():
    # gradU = minus the force -b v = +b v; no potential
    v = np.array([1.0, -2.0, 0.5, 4.0])
    drag = DragDampingForce(0.25)
    assert drag.energy(X, v, M) == 0.0
    np.testing.assert_allclose(gradient(drag, v=v), [0.25, -0.5, 0.125, 1.0], rtol=1e-15)


def test_drag_adds_to_what_is_there():
    v = np.array([1.0, 0.0, 0.0, 2.0])
    np.testing.assert_allclose(gradient(DragDampingForce(2.0), v=v, start=np.ones(4)), [3, 1, 1, 5], rtol=1e-15)


# --- simple gravity -------------------------------------------------------------------------

def test_simple_gravity_by_hand():
    # (fx, fy) = (1, -10), masses 2 and 3: energy -sum m g.x = -(3 * (1 * 3 - 10 * 4)) = 111
    gravity = SimpleGravityForce(1.0, -10.0)
    assert gravity.energy(X, np.zeros(4), M) == pytest.approx(111.0, rel=1e-15)
    # gradU = -m g per particle
    np.testing.assert_allclose(gradient(gravity), [-2, 20, -3, 30], rtol=1e-15)


def test_simple_gravity_works_for_different_particle_counts():
    gravity = SimpleGravityForce(0.0, -1.0)
    np.testing.assert_allclose(gradient(gravity), [0, 2, 0, 3])
    x6, m6 = np.zeros(6), np.array([1.0, 1.0, 2.0, 2.0, 4.0, 4.0])
    np.testing.assert_allclose(gradient(gravity, x=x6, m=m6), [0, 1, 0, 2, 0, 4])


def test_two_simple_gravities_add():
    grad = np.zeros(4)
    for force in (SimpleGravityForce(0.0, -9.81), SimpleGravityForce(2.0, 4.81)):
        force.add_gradient(X, np.zeros(4), M, grad)
    np.testing.assert_allclose(grad, [-4, 10, -6, 15], rtol=1e-14)
