"""Explicit and symplectic Euler: one step against the update rule, fixed particles, momentum."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.explicit_euler import ExplicitEuler
from massspring.reference.solution.symplectic_euler import SymplecticEuler

from ._helpers import particle, scene_of

# Particle 0: fixed anchor at the origin. Particle 1: m = 2 at (3, 4) moving at (1, 0).
# Spring k = 10, l0 = 2 (l = 5): gradU_1 = 30 (0.6, 0.8) = (18, 24); gravity (0, -10): gradU_1 += -m g = (0, 20);
# drag b = 0.5: gradU_1 += b v = (0.5, 0). Total (18.5, 44), so a_1 = -(18.5, 44) / 2 = (-9.25, -22).
ONE_STEP_SCENE = (particle(m=1, fixed=1), particle(m=2, px=3, py=4, vx=1, vy=0),
                  '<edge i="0" j="1"/>', '<springforce edge="0" k="10" l0="2"/>',
                  '<simplegravity fx="0" fy="-10"/>', '<dragdamping b="0.5"/>')
H = 0.1


def test_explicit_euler_one_step():
    scene, integrator = scene_of(*ONE_STEP_SCENE, integrator="explicit-euler", dt=H)
    assert isinstance(integrator, ExplicitEuler)
    integrator.step(scene, H)
    # x' = x + h v = (3.1, 4); v' = v + h a = (1 - 0.925, -2.2)
    np.testing.assert_allclose(scene.x, [0, 0, 3.1, 4.0], rtol=1e-15, atol=0)
    np.testing.assert_allclose(scene.v, [0, 0, 0.075, -2.2], rtol=1e-14, atol=0)


def test_symplectic_euler_one_step():
    scene, integrator = scene_of(*ONE_STEP_SCENE, integrator="symplectic-euler", dt=H)
    assert isinstance(integrator, SymplecticEuler)
    integrator.step(scene, H)
    # v' = v + h a = (0.075, -2.2); x' = x + h v' = (3.0075, 3.78)
    np.testing.assert_allclose(scene.v, [0, 0, 0.075, -2.2], rtol=1e-14, atol=0)
    np.testing.assert_allclose(scene.x, [0, 0, 3.0075, 3.78], rtol=1e-15, atol=0)


@pytest.mark.parametrize("kind", ["explicit-euler", "symplectic-euler"])
def test_step_updates_the_scene_arrays_in_place(kind):
    scene, integrator = scene_of(*ONE_STEP_SCENE, integrator=kind, dt=H)
    x, v = scene.x, scene.v
    integrator.step(scene, H)
    assert scene.x is x and scene.v is v


@pytest.mark.parametrize("kind", ["explicit-euler", "symplectic-euler"])
def test_no_forces_means_straight_lines(kind):
    scene, integrator = scene_of(particle(m=3, px=1, py=2, vx=0.5, vy=-0.25), integrator=kind, dt=0.25)
    for _ in range(8):
        integrator.step(scene, 0.25)
    np.testing.assert_allclose(scene.x, [1 + 8 * 0.25 * 0.5, 2 - 8 * 0.25 * 0.25], rtol=1e-15)
    np.testing.assert_array_equal(scene.v, [0.5, -0.25])


@pytest.mark.parametrize("kind", ["explicit-euler", "symplectic-euler"])
def test_fixed_particles_never_move_and_have_zero_acceleration(kind):
    # fixed particle 0 has an initial velocity and feels a spring, gravitation, gravity and drag
    scene, integrator = scene_of(
        particle(m=5, px=0.5, py=-0.5, vx=1, vy=2, fixed=1), particle(m=1, px=2, py=0, vx=0, vy=1),
        particle(m=0, px=-1, py=0, fixed=1), particle(m=-3, px=0, py=1, fixed=1),
        '<edge i="0" j="1"/>', '<edge i="2" j="1"/>', '<edge i="1" j="3"/>',
        '<springforce edge="0" k="50" l0="1" b="1"/>', '<springforce edge="1" k="20" l0="1"/>',
        '<springforce edge="2" k="20" l0="1"/>', '<gravitationalforce i="0" j="1" G="1"/>',
        '<simplegravity fx="0" fy="-9.81"/>', '<dragdamping b="0.1"/>', integrator=kind, dt=0.01)
    x0, v0 = scene.x.copy(), scene.v.copy()
    for _ in range(200):
        integrator.step(scene, 0.01)
        assert np.isfinite(scene.x).all() and np.isfinite(scene.v).all()
    fixed = np.repeat([True, False, True, True], 2)
    np.testing.assert_array_equal(scene.x[fixed], x0[fixed])
    np.testing.assert_array_equal(scene.v[fixed], v0[fixed])  # zero acceleration: the velocity stays
    assert not np.allclose(scene.x[~fixed], x0[~fixed])        # while the free particle does move


@pytest.mark.parametrize("kind", ["explicit-euler", "symplectic-euler"])
def test_pair_forces_conserve_momentum(kind):
    # no fixed particles and no external forces: sum m v stays what it was (equal and opposite pair forces)
    scene, integrator = scene_of(
        particle(m=1, px=0, py=0, vx=0.3), particle(m=2, px=1.2, py=0.1, vy=0.5), particle(m=3, px=0.4, py=1.1, vx=-0.2),
        '<edge i="0" j="1"/>', '<edge i="1" j="2"/>', '<edge i="2" j="0"/>',
        '<springforce edge="0" k="30" l0="1" b="0.5"/>', '<springforce edge="1" k="10" l0="1"/>',
        '<springforce edge="2" k="20" l0="1.5" b="1"/>', '<gravitationalforce i="0" j="2" G="2"/>',
        integrator=kind, dt=0.005)
    momentum = (scene.m * scene.v).reshape(-1, 2).sum(axis=0)
    np.testing.assert_allclose(momentum, [0.3 - 0.6, 1.0], rtol=1e-15)
    for _ in range(300):
        integrator.step(scene, 0.005)
    np.testing.assert_allclose((scene.m * scene.v).reshape(-1, 2).sum(axis=0), momentum, rtol=0, atol=1e-12)


def test_explicit_uses_the_old_velocity_and_symplectic_the_new():
    # one particle under gravity (0, -10), at rest: explicit does not move it in step 1, symplectic moves it by h^2 g
    for kind, expected_y in (("explicit-euler", 0.0), ("symplectic-euler", -10 * 0.1 * 0.1)):
        scene, integrator = scene_of(particle(), '<simplegravity fx="0" fy="-10"/>', integrator=kind, dt=0.1)
        integrator.step(scene, 0.1)
        assert scene.x[1] == pytest.approx(expected_y, abs=1e-15)
        assert scene.v[1] == pytest.approx(-1.0, rel=1e-15)
