"""reference.bench.analytic: the closed forms of assets/Analytic against the integrators at tiny steps,
their own defining equations, and the integrators' exact discrete solutions."""
from __future__ import annotations

import math

import numpy as np
import pytest

from massspring.reference.bench.analytic import (INTEGRATORS, KeplerOrbit, NoClosedForm, damped_oscillation, drag_discrete,
                                      frame_energies, frame_momenta, projectile, solution_for, solve_kepler,
                                      spring_discrete)
from massspring.reference.components import build_scene
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import make_integrator

from ._helpers import ASSETS, particle, spec_of

ANALYTIC = sorted((ASSETS / "Analytic").glob("*.xml"))
NAMES = [p.stem for p in ANALYTIC]


def frames(spec, integrator, h, steps):
    scene, step = build_scene(spec), make_integrator(integrator).step
    X = np.empty((steps + 1, len(scene.x)))
    V = np.empty_like(X)
    X[0], V[0] = scene.x, scene.v
    for n in range(1, steps + 1):
        step(scene, h)
        X[n], V[n] = scene.x, scene.v
    return X, V


def test_the_analytic_scenes_are_there_and_not_test_scenes():
    assert NAMES == ["damped_critical", "damped_overdamped", "damped_underdamped", "harmonic_oscillator",
                     "kepler_ellipse", "projectile_drag"]


# --- the closed forms against numerics at tiny steps -------------------------------------------

@pytest.mark.parametrize("path", ANALYTIC, ids=NAMES)
def test_symplectic_euler_at_tiny_steps_converges_to_the_closed_form(path):
    # first order: the error at h is about C h, so 1/4 the step leaves about 1/4 the error, and
    # at 16,000 steps a run is within 2e-3 of the scene's length scale
    spec = load_scene(path)
    solution = solution_for(spec)
    errors = []
    for steps in (4000, 16000):
        h = spec.duration / steps
        X, _ = frames(spec, "symplectic-euler", h, steps)
        Xe, _ = solution.exact(h * np.arange(steps + 1))
        errors.append(np.abs(X - Xe).max() / solution.length)
    assert errors[1] < 2e-3
    assert errors[1] == pytest.approx(errors[0] / 4, rel=0.1)


@pytest.mark.parametrize("path", ANALYTIC, ids=NAMES)
def test_the_closed_form_starts_at_the_scene_and_its_velocity_is_its_derivative(path):
    spec = load_scene(path)
    solution = solution_for(spec)
    x0, v0 = solution.exact(np.array([0.0]))
    np.testing.assert_allclose(x0[0], spec.position.ravel(), atol=1e-12)
    np.testing.assert_allclose(v0[0], np.where(np.repeat(spec.fixed, 2), 0.0, spec.velocity.ravel()), atol=1e-12)
    t, dt = np.linspace(0.1, 0.9, 5) * spec.duration, 1e-6 * spec.duration
    Xp, _ = solution.exact(t + dt)
    Xm, _ = solution.exact(t - dt)
    _, V = solution.exact(t)
    np.testing.assert_allclose((Xp - Xm) / (2 * dt), V, rtol=1e-6, atol=1e-6 * np.abs(V).max())


@pytest.mark.parametrize("path", ANALYTIC, ids=NAMES)
def test_the_closed_form_obeys_newtons_law_with_the_reference_forces(path):
    spec = load_scene(path)
    solution = solution_for(spec)
    scene = build_scene(spec)
    t, dt = np.linspace(0.1, 0.9, 4) * spec.duration, 1e-5 * spec.duration
    _, Vp = solution.exact(t + dt)
    _, Vm = solution.exact(t - dt)
    X, V = solution.exact(t)
    free = ~np.repeat(spec.fixed, 2)
    for n in range(len(t)):
        scene.x[:], scene.v[:] = X[n], V[n]
        acceleration = -scene.grad_u() / scene.m
        np.testing.assert_allclose(((Vp[n] - Vm[n]) / (2 * dt))[free], acceleration[free], rtol=1e-5,
                                   atol=1e-5 * np.abs(acceleration[free]).max())


@pytest.mark.parametrize("path", [p for p in ANALYTIC if "damped" not in p.stem and "drag" not in p.stem],
                         ids=lambda p: p.stem)
def test_conservative_closed_forms_conserve_energy(path):
    spec = load_scene(path)
    X, V = solution_for(spec).exact(np.linspace(0, spec.duration, 50))
    E = frame_energies(spec, X, V)
    np.testing.assert_allclose(E, E[0], rtol=1e-12, atol=1e-12)


def test_frame_energies_agree_with_the_scene():
    spec = load_scene(ASSETS / "Analytic" / "kepler_ellipse.xml")
    X, V = solution_for(spec).exact(np.array([0.0, 0.3]))
    scene = build_scene(spec)
    scene.x[:], scene.v[:] = X[1], V[1]
    assert frame_energies(spec, X, V)[1] == pytest.approx(scene.energies()[2], rel=1e-13)


def test_the_kepler_scene_conserves_momentum_and_angular_momentum_exactly():
    spec = load_scene(ASSETS / "Analytic" / "kepler_ellipse.xml")
    solution = solution_for(spec)
    assert solution.conserves_momentum and solution.conserves_angular_momentum
    P, L = frame_momenta(spec, *solution.exact(np.linspace(0, 1, 40)))
    np.testing.assert_allclose(P, 0.0, atol=1e-12)
    np.testing.assert_allclose(L, L[0], rtol=1e-12)


# --- the pieces ---------------------------------------------------------------------------------

@pytest.mark.parametrize("e", [0.0, 0.3, 0.9, 0.999])
def test_kepler_equation_is_solved(e):
    M = np.linspace(-20, 20, 401)
    E = solve_kepler(M, e)
    np.testing.assert_allclose(E - e * np.sin(E), np.remainder(M + math.pi, 2 * math.pi) - math.pi, atol=1e-13)


def test_kepler_orbit_elements_from_a_state():
    mu, a, e = 4 * math.pi ** 2, 1.0, 0.5
    rp = a * (1 - e)
    orbit = KeplerOrbit.from_state([rp, 0.0], [0.0, math.sqrt(mu * (1 + e) / rp)], mu)
    assert (orbit.a, orbit.e, orbit.period) == (pytest.approx(a), pytest.approx(e), pytest.approx(1.0))
    r, _ = orbit.state([0.25, 0.5, 1.0])
    np.testing.assert_allclose(r[1], [-a * (1 + e), 0.0], atol=1e-12)  # apoapsis half a period later
    np.testing.assert_allclose(r[2], [rp, 0.0], atol=1e-12)  # back at periapsis
    assert r[0][1] > 0  # counterclockwise, as the velocity says


def test_a_retrograde_orbit_goes_clockwise():
    orbit = KeplerOrbit.from_state([1.0, 0.0], [0.0, -5.0], 39.47)
    assert orbit.state([0.05])[0][0][1] < 0


def test_unbound_bodies_have_no_closed_form():
    with pytest.raises(NoClosedForm, match="not bound"):
        KeplerOrbit.from_state([1.0, 0.0], [0.0, 10.0], 1.0)


@pytest.mark.parametrize("omega, gamma", [(10, 0), (10, 2), (10, 20), (10, 50)],
                         ids=["undamped", "underdamped", "critical", "overdamped"])
def test_damped_oscillation_solves_its_equation(omega, gamma):
    t, dt = np.linspace(0.05, 0.6, 12), 1e-6
    u, v = damped_oscillation(0.5, -1.0, omega, gamma, t)
    up, vp = damped_oscillation(0.5, -1.0, omega, gamma, t + dt)
    um, vm = damped_oscillation(0.5, -1.0, omega, gamma, t - dt)
    np.testing.assert_allclose((up - um) / (2 * dt), v, atol=1e-6)
    np.testing.assert_allclose((vp - vm) / (2 * dt), -omega ** 2 * u - gamma * v, atol=1e-4)
    assert damped_oscillation(0.5, -1.0, omega, gamma, 0.0) == (pytest.approx(0.5), pytest.approx(-1.0))


def test_projectile_without_drag_is_the_parabola():
    x, v = projectile([1, 2], [3, 4], [0, -9.81], 0.0, [2.0])
    np.testing.assert_allclose(x[0], [1 + 6, 2 + 8 - 9.81 * 2], rtol=1e-15)
    np.testing.assert_allclose(v[0], [3, 4 - 19.62], rtol=1e-15)
    slow, _ = projectile([1, 2], [3, 4], [0, -9.81], 1e-9, [2.0])
    np.testing.assert_allclose(slow[0], x[0], rtol=1e-8)  # continuous as the drag vanishes
    # either side of gamma t = 1e-3, where the formula switches to its series: no jump
    below, _ = projectile([1, 2], [3, 4], [0, -9.81], 5e-4 * (1 - 1e-12), [2.0])
    above, _ = projectile([1, 2], [3, 4], [0, -9.81], 5e-4 * (1 + 1e-12), [2.0])
    np.testing.assert_allclose(below, above, rtol=1e-12)


@pytest.mark.parametrize("lines, words", [
    ([particle(fixed=1), particle(px=1.5), particle(px=3), '<edge i="0" j="1"/>', '<edge i="1" j="2"/>',
      '<springforce edge="0" k="1" l0="1"/>', '<springforce edge="1" k="1" l0="1"/>'], "exactly one spring"),
    ([particle(fixed=1), particle(px=1.5, vy=1), '<edge i="0" j="1"/>', '<springforce edge="0" k="1" l0="1"/>'],
     "across the spring"),
    ([particle(fixed=1), particle(px=3), '<edge i="0" j="1"/>', '<springforce edge="0" k="1" l0="1"/>'],
     "reach the anchor"),
    ([particle(), particle(px=1, vy=10), '<gravitationalforce i="0" j="1" G="1"/>'], "not bound"),
    ([particle(), particle(px=1), '<edge i="0" j="1"/>', '<springforce edge="0" k="1" l0="1"/>',
      '<simplegravity fx="0" fy="-1"/>'], "no closed form"),
], ids=["two-springs", "sideways", "reaches-anchor", "unbound", "spring-and-gravity"])
def test_scenes_without_a_closed_form_say_why(lines, words):
    spec = spec_of('<integrator type="symplectic-euler" dt="0.01"/>', '<duration time="1"/>', *lines)
    with pytest.raises(NoClosedForm, match=words):
        solution_for(spec)


def test_a_zero_rest_length_spring_is_linear_in_every_direction():
    spec = load_scene(ASSETS / "HardCases" / "zero_rest_length.xml")
    solution = solution_for(spec)
    X, _ = solution.exact(np.array([math.pi / 4, math.pi / 2]))  # omega = 2: a quarter and half period
    np.testing.assert_allclose(X[0, 2:], [0.5, 0.25], atol=1e-15)  # v0 / omega at the turning point
    np.testing.assert_allclose(X[1, 2:], [0.0, 0.0], atol=1e-15)  # back through the anchor


# --- exact discrete solutions ----------------------------------------------------------------------

def assert_close(actual, expected, tol=1e-12):
    np.testing.assert_allclose(actual, expected, rtol=0, atol=tol * max(1.0, float(np.abs(expected).max())))


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_free_fall_follows_the_formulas_of_the_issue(integrator):
    # explicit: x0 + v0 t + g t^2/2 - g h t/2; symplectic and both implicit ones: + g h t/2
    # (dF/dx = dF/dv = 0: the implicit system matrix is M, so the step is v' = v + h g, x' = x + h v')
    h, steps = 0.01, 150
    spec = spec_of(f'<integrator type="{integrator}" dt="{h}"/>', '<duration time="1.5"/>',
                   particle(m=2, px=1, py=2, vx=3, vy=4), '<simplegravity fx="1.5" fy="-3"/>')
    X, V = frames(spec, integrator, h, steps)
    t = (h * np.arange(steps + 1))[:, None]
    g, x0, v0 = np.array([1.5, -3.0]), np.array([1.0, 2.0]), np.array([3.0, 4.0])
    sign = -1.0 if integrator == "explicit-euler" else 1.0
    assert_close(X, x0 + v0 * t + g * t * t / 2 + sign * g * h * t / 2)
    assert_close(V, v0 + g * t)
    dx, dv = drag_discrete(x0, v0, g, 0.0, h, steps, integrator)
    assert_close(dx, X)
    assert_close(dv, V)


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_gravity_and_drag_follow_the_discrete_solution(integrator):
    h, steps, m, b = 0.05, 200, 2.0, 0.8
    spec = spec_of(f'<integrator type="{integrator}" dt="{h}"/>', '<duration time="10"/>',
                   particle(m=m, vx=10, vy=10), '<simplegravity fx="0" fy="-9.81"/>', f'<dragdamping b="{b}"/>')
    X, V = frames(spec, integrator, h, steps)
    dx, dv = drag_discrete([0, 0], [10, 10], [0, -9.81], b / m, h, steps, integrator)
    assert_close(X, dx)
    assert_close(V, dv)


@pytest.mark.parametrize("path", [p for p in ANALYTIC if "kepler" not in p.stem], ids=lambda p: p.stem)
@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_each_integrator_matches_its_exact_discrete_solution(path, integrator):
    spec = load_scene(path)
    solution = solution_for(spec)
    steps = 200
    h = spec.duration / steps
    X, V = frames(spec, integrator, h, steps)
    dx, dv = solution.discrete(integrator, h, steps)
    assert_close(X, dx, 1e-11)
    assert_close(V, dv, 1e-11)


def test_kepler_has_no_discrete_solution():
    solution = solution_for(load_scene(ASSETS / "Analytic" / "kepler_ellipse.xml"))
    assert solution.discrete("symplectic-euler", 0.01, 10) is None


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_the_zero_rest_length_spring_matches_its_discrete_solution_through_the_anchor(integrator):
    spec = load_scene(ASSETS / "HardCases" / "zero_rest_length.xml")
    solution = solution_for(spec)
    steps, h = 500, 0.01
    X, V = frames(spec, integrator, h, steps)
    dx, dv = solution.discrete(integrator, h, steps)
    assert_close(X, dx, 1e-11)
    assert_close(V, dv, 1e-11)


def test_spring_discrete_is_the_recurrence():
    u, v = spring_discrete(0.5, 0.0, 10.0, 2.0, 0.01, 3, "symplectic-euler")
    uu, vv = 0.5, 0.0
    for n in range(1, 4):
        vv = vv + 0.01 * (-100 * uu - 2 * vv)
        uu = uu + 0.01 * vv
        assert (u[n], v[n]) == (pytest.approx(uu, rel=1e-14), pytest.approx(vv, rel=1e-14))
