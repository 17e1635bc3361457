"""The hard cases of assets/HardCases: each has a defined behaviour, correct physics or a clear diagnostic."""
from __future__ import annotations

import math

import numpy as np
import pytest

from massspring.reference.bench.analytic import INTEGRATORS, damped_oscillation, solution_for
from massspring.reference.bench.stability import encounter_spec, theory_for
from massspring.reference.cli import main
from massspring.reference.components import build_scene
from massspring.reference.implicit_euler import NewtonDidNotConverge
from massspring.reference.jacobian import Jacobian
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import SimulationBlowUp, make_integrator, settings_for, simulate_spec
from massspring.reference.solution.spring_force import SpringForce

from ._helpers import ASSETS

HARD = ASSETS / "HardCases"
IMPLICIT = ["linearized-implicit-euler", "implicit-euler"]


def scene_file(name):
    return load_scene(HARD / f"{name}.xml")


def run(spec, integrator=None, dt=None, duration=None):
    # these diagnostics are the words of the early stop (massspring simulate --stop-on-blowup)
    return simulate_spec(spec, settings_for(spec, integrator, dt, duration), stop_on_blowup=True)


def test_every_hard_case_is_a_scene_file_not_a_test_scene():
    names = sorted(p.stem for p in HARD.glob("*.xml"))
    assert names == ["coincident_particles", "fifty_springs", "fixed_spring", "long_run", "mass_ratio",
                     "near_collision", "past_stability_limit", "stiff_damped_spring", "stiff_overdamped_spring",
                     "stiff_spring", "zero_rest_length"]
    for name in names:
        assert scene_file(name).warnings == []


# --- stiff springs (k/m = 1e6) ----------------------------------------------------------------

def test_stiff_spring_symplectic_euler_is_stable_and_keeps_its_invariant():
    # h omega = 1: v' = v - h w^2 u, u' = u + h v' conserves Q = w^2 u^2 + v^2 - h w^2 u v exactly
    spec = scene_file("stiff_spring")
    h, w2 = spec.dt, 1e6
    scene, step = build_scene(spec), make_integrator("symplectic-euler").step
    q0 = w2 * 0.01 ** 2
    for _ in range(spec.steps):
        step(scene, h)
    u, v = scene.x[2] - 1.0, scene.v[2]
    assert w2 * u * u + v * v - h * w2 * u * v == pytest.approx(q0, rel=1e-9)


def test_stiff_spring_explicit_euler_stops_with_the_reason():
    with pytest.raises(SimulationBlowUp) as caught:
        run(scene_file("stiff_spring"), "explicit-euler")
    message = str(caught.value)
    for words in ("energy grew", "explicit Euler is unstable for every time step on an undamped spring",
                  "the spring on edge 0: k = 1e+06, m = 1", "omega = 1e+03 rad/s", "1 + (dt omega)^2 = 2",
                  "symplectic Euler with dt <= 0.0018", "implicit integrator"):
        assert words in message, (words, message)


@pytest.mark.parametrize("integrator", IMPLICIT)
def test_stiff_spring_implicit_integrators_decay_as_theory_says(integrator):
    # backward Euler on u'' = -w^2 u multiplies (w u, v) by (I + h w J) / (1 + (h w)^2), J a quarter turn:
    # its length shrinks by exactly 1 / sqrt(1 + (h w)^2) = 1 / sqrt(2) per step here (the linearized
    # step is the same: the spring is linear along its axis)
    spec = scene_file("stiff_spring")
    scene, step = build_scene(spec), make_integrator(integrator).step
    w = 1000.0
    for n in range(1, 41):
        step(scene, spec.dt)
        norm = math.hypot(w * (scene.x[2] - 1.0), scene.v[2])
        assert norm == pytest.approx(w * 0.01 * 2 ** (-n / 2), rel=1e-9)


def test_past_the_stability_limit_the_diagnostic_names_spring_limit_and_a_safe_dt():
    with pytest.raises(SimulationBlowUp) as caught:
        run(scene_file("past_stability_limit"))
    assert ("the time step dt = 0.0025 is above the stability limit of about 0.002 for the spring on edge 0: "
            "k = 1e+06, m = 1; try dt <= 0.0018 or an implicit integrator") in str(caught.value)


@pytest.mark.parametrize("integrator", IMPLICIT)
def test_past_the_stability_limit_the_implicit_integrators_are_stable(integrator):
    scene, result = run(scene_file("past_stability_limit"), integrator)
    assert np.isfinite(scene.x).all() and result.energy_end[2] < 1e-6 * result.energy_start[2]


def test_stiff_damped_spring_explicit_limit_is_gamma_over_omega_squared():
    spec = scene_file("stiff_damped_spring")
    with pytest.raises(SimulationBlowUp, match=r"above the stability limit of about 0\.0002 for the spring on edge 0: "
                                               r"k = 1e\+06, b = 200, m = 1; try dt <= 0\.00018"):
        run(spec, "explicit-euler")
    scene, result = run(spec, "explicit-euler", dt=1.9e-4)  # just below gamma / omega^2: stable, decays
    assert np.isfinite(scene.x).all() and result.energy_end[2] < 1e-3 * result.energy_start[2]


def test_stiff_overdamped_spring_both_explicit_integrators_are_stable_below_their_limits():
    spec = scene_file("stiff_overdamped_spring")  # dt = 5e-4 < 6.05e-4 (symplectic) < 7.64e-4 (explicit)
    for integrator in ("explicit-euler", "symplectic-euler"):
        _, result = run(spec, integrator)
        assert result.energy_end[2] < 1e-20 * result.energy_start[2]
    with pytest.raises(SimulationBlowUp, match=r"stability limit of about 0\.00061"):
        run(spec, "symplectic-euler", dt=7e-4)  # above symplectic's limit, below explicit's
    _, result = run(spec, "explicit-euler", dt=7e-4)
    assert result.energy_end[2] < result.energy_start[2]


# --- mass ratio 1e6 ---------------------------------------------------------------------------

def test_mass_ratio_vibrates_with_the_reduced_mass_and_conserves_momentum():
    spec = scene_file("mass_ratio")
    h, steps = 1e-4, 20_000  # 2 s, about 3 periods
    scene, step = build_scene(spec), make_integrator("symplectic-euler").step
    heavy_start, light_start = scene.x[0], scene.x[2]
    p0 = scene.m * scene.v
    for _ in range(steps):
        step(scene, h)
    mu = 1e6 / (1e6 + 1)
    u_exact, _ = damped_oscillation(0.1, 0.0, math.sqrt(100 / mu), 0.0, steps * h)
    assert (scene.x[2] - scene.x[0]) - 1.0 == pytest.approx(float(u_exact), abs=2e-4)  # first-order error at h omega = 1e-3
    heavy, light = scene.x[0] - heavy_start, scene.x[2] - light_start
    assert heavy == pytest.approx(-light * 1e-6, rel=1e-6)  # the centre of mass stays put
    np.testing.assert_allclose((scene.m * scene.v).reshape(-1, 2).sum(0), p0.reshape(-1, 2).sum(0), atol=1e-12)


@pytest.mark.parametrize("integrator", IMPLICIT)
def test_mass_ratio_implicit_solves_stay_accurate(integrator):
    spec = scene_file("mass_ratio")
    scene, result = run(spec, integrator)
    momentum = (scene.m * scene.v).reshape(-1, 2).sum(0)
    np.testing.assert_allclose(momentum, 0.0, atol=1e-9)  # M - h^2 K with a 1e6 mass ratio is well solved
    assert result.energy_end[2] < result.energy_start[2]


# --- coincident particles ---------------------------------------------------------------------

@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_coincident_particles_stop_at_step_1_naming_the_spring(integrator):
    spec = scene_file("coincident_particles")
    with pytest.raises((SimulationBlowUp, NewtonDidNotConverge)) as caught:
        run(spec, integrator)
    message = str(caught.value)
    for words in ("the spring on edge 0 joins particles 0 and 1, which are at the same point (0, 0) at the start",
                  "direction is undefined", "k l0 = 10"):
        assert words in message, (words, message)
    assert "first in step 1 " in message or "step 1:" in message or "after step 1 " in message


def test_coincident_particles_through_the_command_exit_3_with_one_line(capsys):
    assert main(["simulate", str(HARD / "coincident_particles.xml"), "--integrator", "implicit-euler",
                 "--no-progress"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and "edge 0" in err[0] and "Traceback" not in err[0]


def test_coincident_particles_give_nan_not_a_made_up_force():
    spring = SpringForce((0, 1), 10.0, 1.0)
    grad = np.zeros(4)
    with np.errstate(all="ignore"):
        spring.add_gradient(np.zeros(4), np.zeros(4), np.ones(4), grad)
    assert np.isnan(grad).all()  # the reference does not invent a direction; the run reports it


# --- zero rest length ---------------------------------------------------------------------------

def test_zero_rest_length_spring_is_exact_at_length_zero():
    spring = SpringForce((0, 1), 4.0, 0.0, 0.5)
    x, v = np.array([1.0, 2.0, 1.0, 2.0]), np.array([0.0, 0.0, 3.0, -1.0])  # coincident, moving apart
    grad = np.zeros(4)
    with np.errstate(all="raise"):  # no 0/0 anywhere, not even a warning
        spring.add_gradient(x, v, np.ones(4), grad)
        J = Jacobian(4)
        spring.add_jacobian_x(x, v, np.ones(4), J)
        Jv = Jacobian(4)
        spring.add_jacobian_v(x, v, np.ones(4), Jv)
    np.testing.assert_array_equal(grad, 0.0)  # k d = 0, and no damping direction at l = 0
    np.testing.assert_array_equal(J.toarray(), -4.0 * np.array([[1, 0, -1, 0], [0, 1, 0, -1], [-1, 0, 1, 0], [0, -1, 0, 1]]))
    np.testing.assert_array_equal(Jv.toarray(), 0.0)
    assert spring.energy(x, v, np.ones(4)) == 0.0


def test_zero_rest_length_gradient_is_k_d_everywhere():
    rng = np.random.default_rng(5)
    ends = np.array([[0, 1], [1, 2], [0, 2]])
    spring = SpringForce(ends, [2.0, 3.0, 5.0], [0.0, 0.0, 0.0])
    for _ in range(20):
        x = rng.normal(size=6)
        grad = np.zeros(6)
        spring.add_gradient(x, np.zeros(6), np.ones(6), grad)
        expected = np.zeros(6)
        for (i, j), k in zip(ends, (2.0, 3.0, 5.0)):
            d = x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2]
            expected[2 * i:2 * i + 2] += k * d
            expected[2 * j:2 * j + 2] -= k * d
        np.testing.assert_allclose(grad, expected, rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_zero_rest_length_scene_follows_the_closed_form_through_the_anchor(integrator):
    spec = scene_file("zero_rest_length")  # starts at the anchor, passes through it every half period
    solution = solution_for(spec)
    h, steps = 1e-3, 3142  # one period
    scene, step = build_scene(spec), make_integrator(integrator).step
    for _ in range(steps):
        step(scene, h)
    x_exact, _ = solution.exact(np.array([steps * h]))
    assert np.abs(scene.x - x_exact[0]).max() < 0.01 * solution.length  # first order, h omega = 2e-3


# --- a near-collision under gravitation -------------------------------------------------------------

def test_near_collision_at_the_scene_dt_stops_naming_the_close_approach():
    with pytest.raises(SimulationBlowUp) as caught:
        run(scene_file("near_collision"))
    message = str(caught.value)
    for words in ("energy grew", "particles 0 and 1, attracted by gravitation", "apart after step",
                  "sqrt(l^3 / (G (m_i + m_j)))", "too short for the time step dt = 0.001", "close approach"):
        assert words in message, (words, message)


def test_near_collision_implicit_euler_reports_newtons_failure_with_the_cause():
    with pytest.raises(NewtonDidNotConverge) as caught:
        run(scene_file("near_collision"), "implicit-euler")
    message = str(caught.value)
    assert "step 497: implicit Euler: Newton's method did not converge" in message and "close approach" in message


def test_near_collision_resolved_with_small_steps_follows_kepler():
    # the encounter only, from 100 pericentre time scales before periapsis to as many after, at h = tau_p / 100
    spec = scene_file("near_collision")
    theory = theory_for(spec)
    tau = theory.encounter["tau"]
    trial, steps = encounter_spec(spec, theory, tau / 100)
    solution = solution_for(trial)
    scene, step = build_scene(trial), make_integrator("symplectic-euler").step
    e0 = scene.energies()[2]
    for _ in range(steps):
        step(scene, tau / 100)
    x_exact, _ = solution.exact(np.array([steps * tau / 100]))
    assert abs(scene.energies()[2] - e0) < 1e-2 * abs(e0)
    assert np.abs(scene.x - x_exact[0]).max() < 1e-2 * 1e-3  # within 1% of the periapsis distance


# --- a particle held by 50 springs --------------------------------------------------------------------

def test_fifty_springs_sum_on_one_particle():
    spec = scene_file("fifty_springs")
    scene = build_scene(spec)
    together = scene.grad_u()
    apart = np.zeros_like(together)
    for s in range(50):
        SpringForce(spec.spring_endpoints[s], spec.spring_k[s], spec.spring_l0[s]).add_gradient(
            scene.x, scene.v, scene.m, apart)
    np.testing.assert_allclose(together, apart, rtol=1e-13, atol=1e-13)


def test_fifty_springs_vibrate_at_omega_50():
    # at rest length the 50 springs give stiffness sum k n n^T = 25 k I: omega = sqrt(2500) = 50
    spec = scene_file("fifty_springs")
    scene, step = build_scene(spec), make_integrator("symplectic-euler").step
    h, steps = 1e-5, 6283  # half a period, pi / 50 s
    for _ in range(steps):
        step(scene, h)
    np.testing.assert_allclose(scene.x[:2], [-0.05, -0.02], atol=1e-3)  # on the other side: x0 cos(pi)


def test_fifty_springs_diagnostic_names_the_particle_not_one_spring():
    with pytest.raises(SimulationBlowUp) as caught:
        run(scene_file("fifty_springs"), dt=0.045)  # above 2 / 50 = 0.04, far below one spring's 2 / 10
    message = str(caught.value)
    assert "above the stability limit of about 0.04 for particle 0, held by 50 springs (total k = 5e+03), m = 1" in message
    assert "try dt <= 0.036" in message


# --- fixed particles joined by a spring -------------------------------------------------------------

@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_fixed_particles_never_move_and_their_spring_changes_nothing(integrator):
    spec = scene_file("fixed_spring")
    scene, _ = run(spec, integrator)
    np.testing.assert_array_equal(scene.x[:4], spec.position[:2].ravel())
    np.testing.assert_array_equal(scene.v[:4], 0.0)
    assert np.isfinite(scene.x).all() and np.isfinite(scene.v).all()  # the massless fixed particle is harmless
    without = load_scene(HARD / "fixed_spring.xml")
    keep = np.array([1])  # only the spring from the massless anchor to the free particle
    without.spring_edge, without.spring_k = without.spring_edge[keep], without.spring_k[keep]
    without.spring_l0, without.spring_b = without.spring_l0[keep], without.spring_b[keep]
    alone, _ = run(without, integrator)
    np.testing.assert_allclose(scene.x, alone.x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(scene.v, alone.v, rtol=0, atol=1e-15)


# --- a long run (1e6 steps) -------------------------------------------------------------------------

def test_long_run_symplectic_energy_does_not_drift():
    # 1e6 steps of symplectic Euler (h omega = 1e-3) through simulation.run (its checks and energy
    # watch included): the invariant Q = w^2 u^2 + v^2 - h w^2 u v is kept to rounding, so the energy
    # (w^2 u^2 + v^2) / 2 stays within Q / 2 / (1 +- h w / 2) forever: no drift
    spec = scene_file("long_run")
    scene, result = run(spec)
    assert result.steps == 1_000_000
    h = spec.dt
    u, v = scene.x[2] - 1.0, scene.v[2]
    q0 = 0.5 ** 2
    assert u * u + v * v - h * u * v == pytest.approx(q0, rel=1e-9)
    e0, e1 = result.energy_start[2], result.energy_end[2]
    assert e0 / (1 + h / 2) * (1 - 1e-9) <= e1 <= e0 / (1 - h / 2) * (1 + 1e-9)
    assert abs(result.relative_energy_drift) < h
