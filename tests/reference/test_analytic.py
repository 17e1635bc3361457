"""The reference integrators against closed-form solutions of their own recurrences.

Free fall and linear drag have exact discrete solutions; the undamped linear spring has an
exact energy law under explicit Euler and an exact invariant under symplectic Euler; the
sun-earth orbit shows the integrators' classic qualitative difference.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from massspring.reference.components import build_scene
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import make_integrator, settings_for, simulate_spec

from ._helpers import ASSETS, MemoryWriter, particle, scene_of, spec_of

KINDS = ["explicit-euler", "symplectic-euler"]


def frames(spec):
    writer = MemoryWriter()
    simulate_spec(spec, settings_for(spec), writer=writer)
    return np.array(writer.x), np.array(writer.v)


def assert_close(actual, expected, rtol=1e-12):
    scale = max(float(np.abs(expected).max()), 1.0)
    np.testing.assert_allclose(actual, expected, rtol=0, atol=rtol * scale)


# --- free fall ------------------------------------------------------------------------------

def free_fall(x0, v0, g, h, n, kind):
    """After n steps of size h under uniform acceleration g, t = n h:
    explicit   x = x0 + v0 t + g t^2 / 2 - g h t / 2   (x_n = x0 + h sum_{k<n} v_k)
    symplectic x = x0 + v0 t + g t^2 / 2 + g h t / 2   (x_n = x0 + h sum_{k<=n} v_k)
    and in both v = v0 + g t."""
    t = (n * h)[:, None]
    sign = -1.0 if kind == "explicit-euler" else 1.0
    return x0 + v0 * t + g * t * t / 2 + sign * g * h * t / 2, v0 + g * t


@pytest.mark.parametrize("kind", KINDS)
def test_free_fall(kind):
    g = np.array([1.5, -3.0])
    spec = spec_of(f'<integrator type="{kind}" dt="0.01"/>', '<duration time="1.5"/>',
                   particle(m=0.001, px=1, py=2, vx=3, vy=4), particle(m=100, px=-1, py=0, vx=-0.5, vy=10),
                   particle(m=1, px=0.25, py=0.5, fixed=1), '<simplegravity fx="1.5" fy="-3"/>')
    x, v = frames(spec)
    n = np.arange(151)
    x0, v0 = np.array([[1, 2], [-1, 0]]), np.array([[3, 4], [-0.5, 10]])
    for p in range(2):
        expected_x, expected_v = free_fall(x0[p], v0[p], g, 0.01, n, kind)
        assert_close(x[:, 2 * p:2 * p + 2], expected_x)
        assert_close(v[:, 2 * p:2 * p + 2], expected_v)
    np.testing.assert_array_equal(x[:, 4:6], np.tile([0.25, 0.5], (151, 1)))  # the fixed one stays
    np.testing.assert_array_equal(v[:, 4:6], 0.0)


@pytest.mark.parametrize("kind", ["explicit", "symplectic"])
def test_free_fall_bundled_scene(kind):
    # SimpleGravityTests/test02: two simplegravity elements that add up, 0.2505 / 0.001 -> 251 steps
    spec = load_scene(ASSETS / "SimpleGravityTests" / f"test02{kind}.xml")
    g = np.sum(spec.gravity, axis=0)
    x, v = frames(spec)
    n = np.arange(spec.steps + 1)
    assert len(n) == 252
    for p in range(spec.num_particles):
        if spec.fixed[p]:
            np.testing.assert_array_equal(x[:, 2 * p:2 * p + 2], np.tile(spec.position[p], (252, 1)))
            continue
        expected_x, expected_v = free_fall(spec.position[p], spec.velocity[p], g, spec.dt, n, spec.integrator)
        assert_close(x[:, 2 * p:2 * p + 2], expected_x)
        assert_close(v[:, 2 * p:2 * p + 2], expected_v)


# --- linear drag ----------------------------------------------------------------------------

@pytest.mark.parametrize("kind", KINDS)
def test_drag_decay(kind):
    # v_n = r^n v0 with r = 1 - h b / m for both integrators; the position sums the old (explicit)
    # or new (symplectic) velocities: x_n = x0 + h v0 (1 - r^n) / (1 - r), times r for symplectic
    m, b, h = 2.0, 0.6, 0.01
    spec = spec_of(f'<integrator type="{kind}" dt="{h}"/>', '<duration time="3"/>',
                   particle(m=m, px=1, py=-1, vx=4, vy=-2), f'<dragdamping b="{b}"/>')
    x, v = frames(spec)
    r = 1 - h * b / m
    n = np.arange(301)[:, None]
    v0, x0 = np.array([4.0, -2.0]), np.array([1.0, -1.0])
    assert_close(v, v0 * r ** n)
    geometric = (1 - r ** n) / (1 - r) * (1.0 if kind == "explicit-euler" else r)
    assert_close(x, x0 + h * v0 * geometric)


# --- undamped spring ------------------------------------------------------------------------

def oscillate(kind, steps, k=0.1, m=1.0, h=0.01, l0=1.0, stretch=0.5):
    """A mass on a spring to a fixed anchor at the origin, along x, released at rest: the stretch u and velocity."""
    scene, integrator = scene_of(particle(m=1, fixed=1), particle(m=m, px=l0 + stretch), '<edge i="0" j="1"/>',
                                 f'<springforce edge="0" k="{k}" l0="{l0}"/>', integrator=kind, dt=h)
    u, v = np.empty(steps + 1), np.empty(steps + 1)
    u[0], v[0] = stretch, 0.0
    step = integrator.step
    for n in range(1, steps + 1):
        step(scene, h)
        u[n], v[n] = scene.x[2] - l0, scene.v[2]
    assert np.all(u + l0 > 0) and scene.x[3] == 0.0  # stays on the positive x axis: a linear spring
    return u, v


def test_explicit_euler_spring_energy_grows_by_exactly_1_plus_h2_omega2_per_step():
    # x' = x + h v, v' = v - h w^2 u  =>  w^2 u'^2 + v'^2 = (1 + h^2 w^2)(w^2 u^2 + v^2)
    k, h, steps = 0.1, 0.01, 100_000
    u, v = oscillate("explicit-euler", steps, k=k, h=h)
    energy = 0.5 * v * v + 0.5 * k * u * u
    expected = energy[0] * (1 + h * h * k) ** np.arange(steps + 1)
    np.testing.assert_allclose(energy, expected, rtol=1e-9)
    assert energy[-1] > 2.7 * energy[0]  # (1 + 1e-5)^1e5 ~ e


def test_symplectic_euler_spring_energy_stays_bounded():
    # v' = v - h w^2 u, u' = u + h v' conserves Q = w^2 u^2 + v^2 - h w^2 u v exactly; since
    # |u v| <= E / w, the energy E = (w^2 u^2 + v^2) / 2 stays within Q/2 / (1 +- h w / 2)
    k, h, steps = 0.1, 0.01, 100_000
    u, v = oscillate("symplectic-euler", steps, k=k, h=h)
    w2 = k
    invariant = w2 * u * u + v * v - h * w2 * u * v
    np.testing.assert_allclose(invariant, invariant[0], rtol=1e-10)
    energy = 0.5 * (w2 * u * u + v * v)
    hw = h * math.sqrt(w2)
    assert energy.max() <= invariant[0] / 2 / (1 - hw / 2) * (1 + 1e-10)
    assert energy.min() >= invariant[0] / 2 / (1 + hw / 2) * (1 - 1e-10)
    assert np.abs(energy / energy[0] - 1).max() < hw  # bounded after 50 periods, no drift


# --- the sun-earth orbit --------------------------------------------------------------------

def orbit(kind):
    spec = load_scene(ASSETS / "GravityTests" / f"test00{kind}.xml")
    scene, integrator = build_scene(spec), make_integrator(spec.integrator)
    radius = np.empty(spec.steps)
    energy0 = scene.energies()[2]
    for n in range(spec.steps):
        integrator.step(scene, spec.dt)
        radius[n] = math.hypot(scene.x[2] - scene.x[0], scene.x[3] - scene.x[1])
    return radius.reshape(4, -1), energy0, scene.energies()[2]  # one row per simulated year


def test_sun_earth_orbit_stays_closed_under_symplectic_euler():
    years, e0, e1 = orbit("symplectic")
    assert np.abs(years - 1).max() < 0.03
    np.testing.assert_allclose(years.max(axis=1), years[0].max(), rtol=1e-4)  # no drift from year to year
    np.testing.assert_allclose(years.min(axis=1), years[0].min(), rtol=1e-4)
    assert abs(e1 - e0) < 1e-4 * abs(e0)


def test_sun_earth_orbit_spirals_outward_under_explicit_euler():
    years, e0, e1 = orbit("explicit")
    assert np.all(np.diff(years.min(axis=1)) > 0.02)  # each year stays further out than the last
    assert years[-1].min() > years[0].max()           # not an ellipse: a spiral
    assert years[-1, -1] > 1.2
    assert e1 > e0 + 0.1 * abs(e0)                    # the orbit gains energy
