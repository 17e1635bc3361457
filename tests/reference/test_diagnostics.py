"""reference.diagnostics and reference.watch: stability limits, the stiffest vibration, and the blow-up
messages of a run."""
from __future__ import annotations

import math

import numpy as np
import pytest

from massspring.reference import diagnostics
from massspring.reference.bench.analytic import spring_step_matrix
from massspring.reference.cli import main
from massspring.reference.components import build_scene
from massspring.reference.diagnostics import spring_vibrations, stability_limit, stiffest_vibration
from massspring.reference.implicit_euler import NewtonDidNotConverge
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import SimulationBlowUp, make_integrator, run, settings_for, simulate_spec
from massspring.reference.watch import ENERGY_GROWTH, energy_scale

from ._helpers import ASSETS, MemoryWriter, particle, spec_of


def spec_with(*lines, integrator="symplectic-euler", dt=0.01, duration=1.0, path="boom.xml"):
    return spec_of(f'<integrator type="{integrator}" dt="{dt}"/>', f'<duration time="{duration}"/>', *lines, path=path)


def blow_up(spec, **kwargs) -> str:
    with pytest.raises(SimulationBlowUp) as caught:
        simulate_spec(spec, settings_for(spec), stop_on_blowup=True, **kwargs)
    return str(caught.value)


# --- the stability limits -----------------------------------------------------------------------

def spectral_radius(integrator, omega, gamma, h):
    """The largest |eigenvalue| of one step; without a spring (omega = 0) the position's eigenvalue is 1
    whatever h (free drift), so only the velocity's counts."""
    values = np.linalg.eigvals(spring_step_matrix(omega, gamma, h, integrator))
    if omega == 0:
        values = values[np.abs(values - 1) > 1e-12]
    return float(np.max(np.abs(values)))


@pytest.mark.parametrize("omega, gamma", [(1000, 0), (1000, 200), (1000, 1999), (1000, 2000), (1000, 3000),
                                          (10, 50), (3, 0.01), (0, 4)],
                         ids=["undamped", "zeta-0.1", "near-critical", "critical", "zeta-1.5", "zeta-2.5",
                              "light", "drag-only"])
@pytest.mark.parametrize("integrator", ["explicit-euler", "symplectic-euler"])
def test_the_limit_is_where_the_step_matrix_stops_contracting(integrator, omega, gamma):
    # the formulas of the module docstring, checked against the eigenvalues of one step
    limit = stability_limit(integrator, omega, gamma)
    if limit == 0:  # explicit Euler, undamped: unstable for every h
        for h in (1e-9, 1e-4, 1e-2):
            assert spectral_radius(integrator, omega, gamma, h) > 1
        return
    below = spectral_radius(integrator, omega, gamma, limit * (1 - 1e-3))
    if gamma == 0:  # symplectic Euler, undamped: determinant 1, eigenvalues on the unit circle (bounded)
        assert below == pytest.approx(1, abs=1e-12)
    else:
        assert below < 1
    assert spectral_radius(integrator, omega, gamma, limit * (1 + 1e-3)) > 1


def test_the_formulas_of_the_issue():
    w, g = 1000.0, 200.0
    assert stability_limit("symplectic-euler", w) == pytest.approx(2 / w)
    assert stability_limit("symplectic-euler", w, g) == pytest.approx(4 / (g + math.sqrt(g * g + 4 * w * w)))
    assert stability_limit("explicit-euler", w, g) == pytest.approx(g / w ** 2)
    assert stability_limit("explicit-euler", w) == 0.0
    # overdamped, not in the issue: the fastest real root -gamma/2 - sqrt(gamma^2/4 - omega^2) must stay within 2/h
    assert stability_limit("explicit-euler", w, 3000) == pytest.approx(4 / (3000 + math.sqrt(3000 ** 2 - 4 * w * w)))
    assert stability_limit("explicit-euler", w, 3000) > stability_limit("symplectic-euler", w, 3000)
    for name in ("linearized-implicit-euler", "implicit-euler"):
        assert stability_limit(name, w, g) == math.inf
    assert stability_limit("explicit-euler", 0, 0) == math.inf  # no force, no limit


@pytest.mark.parametrize("integrator", ["linearized-implicit-euler", "implicit-euler"])
def test_the_implicit_step_contracts_at_every_step(integrator):
    for h in (1e-6, 1e-3, 1.0, 1e3):
        assert spectral_radius(integrator, 1000, 0, h) < 1


# --- vibrations -----------------------------------------------------------------------------------

def test_spring_vibrations_use_the_reduced_mass():
    spec = spec_with(particle(m=2), particle(m=3, px=1), particle(m=5, px=2, fixed=1), particle(m=1, px=3, fixed=1),
                     '<edge i="0" j="1"/>', '<edge i="1" j="2"/>', '<edge i="2" j="3"/>',
                     '<springforce edge="0" k="12" l0="1" b="1.2"/>', '<springforce edge="1" k="27" l0="1"/>',
                     '<springforce edge="2" k="5" l0="1"/>', '<dragdamping b="0.6"/>')
    v = spring_vibrations(spec)
    np.testing.assert_allclose(v.mass, [1.2, 3.0, np.inf])  # free-free 2*3/5, free-fixed, fixed-fixed
    np.testing.assert_allclose(v.omega, [math.sqrt(10), 3.0, 0.0])
    # damping: (b + b_drag (m_i^2 + m_j^2) / (m_i + m_j)^2) / mu; to a fixed particle the whole drag counts
    np.testing.assert_allclose(v.gamma, [(1.2 + 0.6 * 13 / 25) / 1.2, 0.6 / 3.0, 0.0])


def test_the_stiffest_vibration_of_a_particle_on_many_springs_names_the_particle():
    spec = load_scene(ASSETS / "HardCases" / "fifty_springs.xml")
    mode = stiffest_vibration(spec)
    assert mode.omega == pytest.approx(50, rel=1e-3) and mode.particle == 0
    assert mode.what == "particle 0, held by 50 springs (total k = 5e+03), m = 1"
    assert max(spring_vibrations(spec).omega) == pytest.approx(10)  # one spring alone would say 10


@pytest.mark.parametrize("name, omega", [("test00", 109), ("test01", 194)], ids=["cantilever", "pendulum"])
def test_the_stiffest_vibration_of_the_canonical_systems(name, omega):
    # assets/README.md: h omega_max is about 1.09 (cantilever) and 1.94 (pendulum) at dt = 0.01
    mode = stiffest_vibration(load_scene(ASSETS / "SystemTests" / f"{name}explicit.xml"))
    assert mode.omega == pytest.approx(omega, rel=0.01)


def test_a_large_scene_uses_the_sparse_eigensolver_and_agrees_with_dense(monkeypatch):
    n = 12  # a 12 x 12 grid: 288 free unknowns, made to take the sparse path
    lines = [particle(px=c, py=r, fixed=int(r == 0)) for r in range(n) for c in range(n)]
    edges = [(r * n + c, r * n + c + 1) for r in range(n) for c in range(n - 1)]
    edges += [(r * n + c, (r + 1) * n + c) for r in range(n - 1) for c in range(n)]
    lines += [f'<edge i="{i}" j="{j}"/>' for i, j in edges]
    lines += [f'<springforce edge="{e}" k="{100 + e}" l0="1"/>' for e in range(len(edges))]
    spec = spec_with(*lines)
    dense = stiffest_vibration(spec)
    monkeypatch.setattr(diagnostics, "DENSE_MODE_MAX_DOFS", 10)
    sparse = stiffest_vibration(spec)
    assert sparse.omega == pytest.approx(dense.omega, rel=1e-6) and sparse.particle == dense.particle


def test_energy_scale_of_a_scene_at_rest_falls_back_to_the_springs():
    e0, scale = energy_scale(build_scene(load_scene(ASSETS / "SystemTests" / "test01symplectic.xml")))
    assert e0 == 0.0 and scale == pytest.approx(6 * 0.5 * 10000 * 1.0)


# --- the messages -----------------------------------------------------------------------------------

def test_the_example_of_the_issue_word_for_word():
    # a stiff spring (k = 1e6, m = 1) on edge 3 among soft ones, symplectic Euler at dt = 0.01
    spec = spec_with(particle(fixed=1), particle(px=1.1), particle(px=2.1), particle(px=3.1), particle(px=4.11),
                     *[f'<edge i="{i}" j="{i + 1}"/>' for i in range(4)],
                     '<springforce edge="0" k="1" l0="1"/>', '<springforce edge="1" k="1" l0="1"/>',
                     '<springforce edge="2" k="1" l0="1"/>', '<springforce edge="3" k="1e6" l0="1"/>')
    spec.mass[4] = 1e9  # so that the stiff spring's reduced mass is 1 (its other end is particle 3, m = 1)
    message = blow_up(spec)
    assert ("the time step dt = 0.01 is above the stability limit of about 0.002 for the spring on edge 3: "
            "k = 1e+06, reduced mass m = 1 (masses 1 and 1e+09); try dt <= 0.0018 or an implicit integrator") in message


def test_a_non_finite_state_is_found_at_its_exact_step_by_replaying():
    # gravity 1e308, dt = 10: the velocity overflows in step 1; unrecorded, the run looks at step 256
    spec = spec_with(particle(), '<simplegravity fx="-1e308" fy="0"/>', integrator="explicit-euler", dt=10,
                     duration=10 * 1000)
    message = blow_up(spec)
    assert "between step 0 and step 256 (particle 0 first); first in step 1 (particle 0)" in message
    assert "leave the range of float64" in message and "SimpleGravityForce" in message


def test_nothing_non_finite_is_ever_written():
    spec = load_scene(ASSETS / "HardCases" / "coincident_particles.xml")
    writer = MemoryWriter()
    blow_up(spec, writer=writer)
    assert writer.written == 1 and all(np.isfinite(x).all() for x in writer.x)


def test_the_energy_watch_stops_a_finite_run_that_is_blowing_up():
    # explicit Euler at h omega = 0.1: energy x 1.01 per step (exactly, while the swing stays short of the
    # anchor), past E0 + 10 S = 11 E0 at step 241, long before overflow; unrecorded, the watch looks at 256
    spec = spec_with(particle(fixed=1), particle(px=1.1), '<edge i="0" j="1"/>', '<springforce edge="0" k="100" l0="1"/>',
                     integrator="explicit-euler", duration=100)
    message = blow_up(spec)
    assert message.startswith("boom.xml: the energy grew from 0.5 to ")
    assert "by step 256, " in message  # a check every 256 steps, the first one: nothing depends on timing
    # E(256) / E0 = 1.01^256 = 12.77, so E - E0 is 11.77 times the scale E0 = 0.5
    assert f"11.77 times its initial scale 0.5 (the watch's threshold is {ENERGY_GROWTH:g})" in message
    assert "explicit Euler is unstable for every time step" in message and "1 + (dt omega)^2 = 1.01" in message


def test_the_energy_watch_uses_the_recorded_frames_energies():
    spec = spec_with(particle(fixed=1), particle(px=1.1), '<edge i="0" j="1"/>', '<springforce edge="0" k="100" l0="1"/>',
                     integrator="explicit-euler", duration=100)
    writer = MemoryWriter()  # needs energies: every frame is watched
    message = blow_up(spec, writer=writer)
    n = int(message.split("by step ")[1].split(",")[0])
    assert n == writer.written  # stopped at the first frame past the bound, which was not written
    assert n == 241 and 1.01 ** n - 1 > ENERGY_GROWTH > 1.01 ** (n - 1) - 1


def test_a_scripted_scene_has_no_energy_watch(script_tag):
    from massspring.reference.scripting import script

    @script(script_tag)
    def pump(scene, t, rng):
        scene.v *= 2.0  # adds energy on purpose

    spec = spec_with(f'<scenetag tag="{script_tag}"/>', particle(vx=1), duration=3)
    scene, result = simulate_spec(spec, settings_for(spec))
    assert result.energy_end[0] > 1e50


def test_the_watch_looks_at_most_every_256_steps_without_output():
    class Counter:  # a force that only counts how often energies are asked for
        calls = 0

        def energy(self, x, v, m):
            Counter.calls += 1
            return 0.0

        def add_gradient(self, x, v, m, grad):
            pass

    spec = spec_with(particle(vx=1), duration=25.6)  # 2560 steps
    scene = build_scene(spec)
    scene.forces.append(Counter())
    run(scene, make_integrator("symplectic-euler"), settings_for(spec))
    assert 2 <= Counter.calls <= 2560 // 256 + 2  # start and end, and at most one per 256 steps


def test_coincident_at_the_predicted_positions_is_named_for_linearized_implicit_euler():
    # the free particle reaches the anchor exactly at the predicted point x + h v of step 1
    spec = spec_with(particle(fixed=1), particle(px=1, vx=-100), '<edge i="0" j="1"/>',
                     '<springforce edge="0" k="10" l0="1"/>', integrator="linearized-implicit-euler")
    message = blow_up(spec)
    assert "at the same point (0, 0) at the start (at the predicted positions x + dt v)" in message


@pytest.mark.filterwarnings("ignore:divide by zero")  # the run's initial energy, l = 0
def test_coincident_gravitating_particles_are_named():
    spec = spec_with(particle(), particle(), '<gravitationalforce i="0" j="1" G="1"/>', integrator="explicit-euler")
    message = blow_up(spec)
    assert "particles 0 and 1, which attract each other by gravitation (G = 1), are at the same point" in message
    assert "infinite" in message


def test_newton_failure_in_a_run_names_the_step_and_the_cause():
    spec = load_scene(ASSETS / "HardCases" / "near_collision.xml")
    with pytest.raises(NewtonDidNotConverge) as caught:
        simulate_spec(spec, settings_for(spec, "implicit-euler"))
    message = str(caught.value)
    assert message.startswith(f"{spec.path}: step 497: implicit Euler: Newton's method did not converge")
    assert "likely cause: particles 0 and 1, attracted by gravitation" in message


def test_simulate_exits_3_with_one_line_when_newton_fails(capsys, write_scene, tmp_path):
    text = (ASSETS / "HardCases" / "near_collision.xml").read_text()
    path = write_scene(text)
    out = tmp_path / "orbit.npz"
    status = main(["simulate", str(path), "--integrator", "implicit-euler", "-o", str(out), "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 3 and len(err) == 1
    assert err[0].startswith("error: ") and "Newton" in err[0] and "Traceback" not in err[0]
    assert "finite frames before it are in" in err[0] and out.exists()


def test_a_good_run_is_not_disturbed():
    spec = load_scene(ASSETS / "GravityTests" / "test00explicit.xml")  # explicit Euler spirals out, as it should
    scene, result = simulate_spec(spec, settings_for(spec))
    assert result.energy_end[2] > result.energy_start[2]
