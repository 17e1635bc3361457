"""The evaluation paths (reference.engines) against the numpy path, on every bundled scene.

Each engine is checked the way the course oracle grades: from every frame of the numpy
path's own trajectory it takes one step, which must land on the numpy path's next frame to
rounding (per particle, far below the oracle's 1e-10). ``fused`` must be bit for bit equal
over the whole run. A run that blows up on numpy must blow up with the same message.
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from massspring.reference.components import REFERENCE, build_scene
from massspring.reference.engines import EngineError, choose, stepper_for
from massspring.reference.engines.select import native_available, numba_available
from massspring.reference.engines.table import force_table
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import (RunSettings, SimulationBlowUp, make_integrator, settings_for,
                                             simulate_spec)
from massspring.reference.solution.spring_force import SpringForce

from ._helpers import ASSETS, MemoryWriter, particle, scene_of, spec_of

EVERY_SCENE = sorted(ASSETS.rglob("*.xml"))
IDS = [str(p.relative_to(ASSETS)) for p in EVERY_SCENE]
ENGINES = (["floats", "fused", "lattice"] + (["numba"] if numba_available() else [])
           + (["native"] if native_available() else []))
MAX_STEPS = 1500  # enough to pass every scene's interesting part (and the blow-ups); keeps the file fast
# one step from the same state: per-particle residual, relative to the state's size (1 ulp is 2.2e-16)
STEP_TOLERANCE = 1e-13


def trajectory(spec, settings, engine):
    """(frames x, frames v, blow-up message or None) of a run on ``engine``."""
    writer = MemoryWriter()
    try:
        simulate_spec(spec, settings, engine=engine, writer=writer)
        failure = None
    except SimulationBlowUp as exc:
        failure = str(exc)
    return np.array(writer.x), np.array(writer.v), failure


def capped(spec):
    s = settings_for(spec)
    return RunSettings(s.integrator, s.dt, min(s.duration, MAX_STEPS * s.dt))


def residual(a, b):
    """Per-particle Euclidean norm of a - b, relative to 1 + the largest entry of b."""
    d = (a - b).reshape(-1, 2)
    return np.hypot(d[:, 0], d[:, 1]).max(initial=0.0) / (1.0 + np.abs(b).max(initial=0.0))


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("path", EVERY_SCENE, ids=IDS)
def test_engine_steps_like_numpy_on_every_bundled_scene(path, engine):
    spec = load_scene(path)
    settings = capped(spec)
    scene = build_scene(spec)
    scripted = spec.tag == "ParticleFountain"
    reason = choose(scene, settings.integrator, settings.steps, REFERENCE, scripted) == "numpy"
    if reason:  # only the numpy path may run it: asking for the engine is refused with a reason
        with pytest.raises(EngineError, match="cannot run this"):
            simulate_spec(spec, settings, engine=engine)
        return
    x, v, failure = trajectory(spec, settings, "numpy")
    ex, ev, engine_failure = trajectory(spec, settings, engine)
    assert engine_failure == failure  # the same blow-up report (step, particle, cause), or none
    # one step from each of the numpy path's finite frames lands on its next frame
    stepper = stepper_for(engine, scene, settings.integrator, make_integrator(settings.integrator))
    worst = 0.0
    with np.errstate(all="ignore"):
        for k in range(len(x) - 1):
            if not (np.isfinite(x[k + 1]).all() and np.isfinite(v[k + 1]).all()):
                break
            scene.x[:], scene.v[:] = x[k], v[k]
            stepper.step(scene, settings.dt)
            worst = max(worst, residual(scene.x, x[k + 1]), residual(scene.v, v[k + 1]))
    assert worst <= STEP_TOLERANCE, f"{engine}: largest one-step residual {worst:.2e}"
    if engine == "fused":  # the same operations in the same order: every bit of every frame
        assert np.array_equal(ex, x, equal_nan=True) and np.array_equal(ev, v, equal_nan=True)


def hand_scene(engine, integrator):
    """Two unit masses 1 apart along x, one spring k = 3, l0 = 0.5, b = 0; dt = 0.1, one step."""
    scene, integrator_ = scene_of(particle(px=0), particle(px=1), '<edge i="0" j="1"/>',
                                  '<springforce edge="0" k="3" l0="0.5"/>', integrator=integrator, dt=0.1)
    return scene, stepper_for(engine, scene, integrator, integrator_)


@pytest.mark.parametrize("engine", ENGINES)
def test_one_spring_step_by_hand(engine):
    # stretch 0.5: the force on particle 0 is +k 0.5 = 1.5 along x, on particle 1 -1.5.
    # symplectic: v0 = 0.1 * 1.5 = 0.15, x0 = 0.1 * 0.15 = 0.015; explicit: x unchanged, v the same
    scene, stepper = hand_scene(engine, "symplectic-euler")
    stepper.step(scene, 0.1)
    np.testing.assert_allclose(scene.v, [0.15, 0, -0.15, 0], atol=1e-15)
    np.testing.assert_allclose(scene.x, [0.015, 0, 0.985, 0], atol=1e-15)
    scene, stepper = hand_scene(engine, "explicit-euler")
    stepper.step(scene, 0.1)
    np.testing.assert_allclose(scene.x, [0, 0, 1, 0], atol=0)
    np.testing.assert_allclose(scene.v, [0.15, 0, -0.15, 0], atol=1e-15)


def test_zero_rest_length_springs_above_the_hypot_size():
    """More than HYPOT_PAIRS springs, so the compiled engines take their packed-square-root pass:
    springs of rest length 0 (one of them with both ends on the same spot, l = 0, where the
    packed k - 0 / l is NaN) must still push as SpringForce does: k d, and nothing at l = 0."""
    from massspring.reference.engines.floats import HYPOT_PAIRS

    n = HYPOT_PAIRS + 10
    lines = [particle(px=0.1 * p, py=0.01 * (p % 3), vx=0.01 * (p % 5)) for p in range(n)]
    lines.append(particle(px=0.1 * (n - 1), py=0.01 * ((n - 1) % 3)))  # on top of particle n - 1
    edges = [(p, p + 1) for p in range(n - 1)] + [(n - 1, n)]
    lines += [f'<edge i="{i}" j="{j}"/>' for i, j in edges]
    lines += [f'<springforce edge="{e}" k="10" l0="{0 if e % 4 == 0 or e == n - 1 else 0.1}" b="0.3"/>'
              for e in range(len(edges))]
    scene, integrator = scene_of(*lines, integrator="symplectic-euler", dt=0.001)
    assert force_table(scene).springs > HYPOT_PAIRS
    x0, v0 = scene.x.copy(), scene.v.copy()
    integrator.step(scene, 0.001)
    expected_x, expected_v = scene.x.copy(), scene.v.copy()
    for engine in ENGINES:
        scene.x[:], scene.v[:] = x0, v0
        stepper_for(engine, scene, "symplectic-euler", integrator).step(scene, 0.001)
        assert np.isfinite(scene.v).all(), engine
        assert residual(scene.x, expected_x) <= STEP_TOLERANCE and residual(scene.v, expected_v) <= STEP_TOLERANCE, engine
        # by hand: particle n's only spring has l0 = 0 and l = 0, so its push k d is 0 and its
        # damping is left out (SpringForce: no direction to damp along); nothing else acts on it
        assert scene.v[2 * n:].tolist() == [0.0, 0.0], engine


def test_a_student_class_keeps_the_numpy_path():
    class StudentSpring(SpringForce):  # a swapped-in class, even one that behaves like the reference
        pass

    spec = load_scene(ASSETS / "SpringTests" / "test00symplectic.xml")
    components = REFERENCE.with_(SpringForce=StudentSpring)
    scene = build_scene(spec, components)
    assert force_table(scene) is None
    assert choose(scene, "symplectic-euler", 100, components, False) == "numpy"
    for engine in ENGINES:
        with pytest.raises(EngineError, match="other than the reference"):
            choose(scene, "symplectic-euler", 100, components, False, engine)


def test_implicit_integrators_stay_on_numpy():
    spec = load_scene(ASSETS / "SpringTests" / "test00symplectic.xml")
    scene = build_scene(spec)
    for integrator in ("linearized-implicit-euler", "implicit-euler"):
        assert choose(scene, integrator, 100, REFERENCE, False) == "numpy"
        with pytest.raises(EngineError, match="numpy path only"):
            choose(scene, integrator, 100, REFERENCE, False, "fused")
        settings = RunSettings(integrator, spec.dt, 0.5)
        _, numpy_run = simulate_spec(spec, settings, engine="numpy")
        _, auto_run = simulate_spec(spec, settings, engine="auto")
        assert auto_run.energy_end == numpy_run.energy_end


def test_auto_picks_floats_for_sun_earth_and_a_batch_engine_for_a_cloth(monkeypatch):
    from massspring.reference.engines import select

    monkeypatch.setattr(select, "native_available", lambda: False)
    sun_earth = build_scene(load_scene(ASSETS / "GravityTests" / "test00symplectic.xml"))
    assert choose(sun_earth, "symplectic-euler", 4000, REFERENCE, False) == "floats"
    lines = [particle(px=0.1 * c) for c in range(60)]
    lines += [f'<edge i="{c}" j="{c + 1}"/>' for c in range(59)]
    lines += [f'<springforce edge="{e}" k="100" l0="0.1" b="0.1"/>' for e in range(59)]
    chain, _ = scene_of(*lines)
    assert choose(chain, "symplectic-euler", 10, REFERENCE, False) == "fused"
    if numba_available():
        assert choose(chain, "symplectic-euler", 10**9, REFERENCE, False) == "numba"


def grid_cloth(n: int, holes=()):
    """n x n unit-mass particles 0.1 apart, springs along rows (offset 1) and columns (offset n),
    except those starting at a particle in ``holes``; the top corners fixed, gravity and drag."""
    lines = [particle(px=0.1 * (p % n), py=-0.1 * (p // n), vx=0.01 * (p % 3), fixed=int(p in (0, n - 1)))
             for p in range(n * n)]
    edges = [(p, p + 1) for p in range(n * n) if p % n != n - 1] + [(p, p + n) for p in range(n * n - n)]
    edges = [e for e in edges if e[0] not in holes]
    lines += [f'<edge i="{i}" j="{j}"/>' for i, j in edges]
    lines += [f'<springforce edge="{e}" k="100" l0="0.1" b="0.1"/>' for e in range(len(edges))]
    lines += ['<simplegravity fx="0" fy="-9.81"/>', '<dragdamping b="0.1"/>']
    return scene_of(*lines, integrator="symplectic-euler", dt=0.001)


def test_lattice_bands_of_a_grid_cloth():
    from massspring.reference.engines.lattice import bands_of

    scene, _ = grid_cloth(6)  # 30 springs along rows, 30 along columns
    bands, rest = bands_of(force_table(scene), 36)
    assert [b.offset for b in bands] == [1, 6] and len(rest) == 0
    # offset 1 spans positions 0..34; a row's last particle (5, 11, ..., 29) starts no spring
    assert bands[0].holes.tolist() == [5, 11, 17, 23, 29]
    assert bands[1].holes.tolist() == []


def test_lattice_leaves_irregular_springs_to_the_reference():
    from massspring.reference.engines.lattice import bands_of, banded_share

    lines = [particle(px=0.1 * p) for p in range(10)]
    lines += ['<edge i="0" j="7"/>', '<edge i="2" j="3"/>', '<edge i="3" j="2"/>']  # offsets 7, 1, 1
    lines += [f'<springforce edge="{e}" k="1" l0="0.1"/>' for e in range(3)]
    scene, _ = scene_of(*lines)
    bands, rest = bands_of(force_table(scene), 10)
    assert bands == [] and rest.tolist() == [0, 1, 2]  # 1 of 3 positions, 2 of 9: neither fills half
    assert banded_share(force_table(scene), 10) == 0.0


def test_lattice_steps_a_cloth_with_holes_like_numpy():
    # springs missing inside the mesh are holes: pushes zeroed, the rest as the reference
    scene, integrator = grid_cloth(8, holes=(9, 20, 33))
    x0, v0 = scene.x.copy(), scene.v.copy()
    for _ in range(50):
        integrator.step(scene, 0.001)
    expected_x, expected_v = scene.x.copy(), scene.v.copy()
    scene.x[:], scene.v[:] = x0, v0
    stepper = stepper_for("lattice", scene, "symplectic-euler", integrator)
    assert len(stepper._bands) == 2
    for _ in range(50):
        stepper.step(scene, 0.001)
    assert residual(scene.x, expected_x) <= STEP_TOLERANCE * 50
    assert residual(scene.v, expected_v) <= STEP_TOLERANCE * 50


def test_auto_picks_lattice_for_a_large_grid_cloth(monkeypatch):
    from massspring.reference.engines import select

    monkeypatch.setattr(select, "native_available", lambda: False)
    monkeypatch.setattr(select, "numba_available", lambda: False)
    scene, _ = grid_cloth(24)  # 1,104 springs, all in two bands
    assert choose(scene, "symplectic-euler", 1000, REFERENCE, False) == "lattice"
    monkeypatch.setattr(select, "numba_available", lambda: True)  # numba only where it repays its start-up
    assert choose(scene, "symplectic-euler", 150_000, REFERENCE, False) == "lattice"  # 1.66e8 < 1.8e8 spring-steps
    assert choose(scene, "symplectic-euler", 10**6, REFERENCE, False) == "numba"


def test_without_numba_nothing_changes(monkeypatch):
    from massspring.reference.engines import select

    monkeypatch.setattr(select, "native_available", lambda: False)
    monkeypatch.setattr(select, "numba_available", lambda: False)
    lines = [particle(px=0.1 * c) for c in range(60)]
    lines += [f'<edge i="{c}" j="{c + 1}"/>' for c in range(59)]
    lines += [f'<springforce edge="{e}" k="100" l0="0.1"/>' for e in range(59)]
    chain, _ = scene_of(*lines)
    assert choose(chain, "symplectic-euler", 10**9, REFERENCE, False) == "fused"
    with pytest.raises(EngineError, match=r"massspring\[fast\]"):
        choose(chain, "symplectic-euler", 10, REFERENCE, False, "numba")


# --- massspring simulate --engine ---------------------------------------------------------------

def run_cli(capsys, *argv):
    from massspring.reference.cli import main

    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


@pytest.mark.parametrize("engine", ENGINES)
def test_simulate_engine_writes_the_numpy_trajectory(capsys, tmp_path, engine):
    scene = ASSETS / "SystemTests" / "test02symplectic.xml"  # 25 particles, 56 springs, 1000 steps
    runs = {}
    for name in ("numpy", engine):
        path = tmp_path / f"{name}.bin"
        status, _, err = run_cli(capsys, "simulate", scene, "-o", path, "--no-progress", "--engine", name)
        assert status == 0, err
        runs[name] = np.fromfile(path, dtype="<f8")
    assert runs[engine].size == runs["numpy"].size == 1001 * 4 * 25
    if engine == "fused":
        assert np.array_equal(runs[engine], runs["numpy"])
    else:  # rounding differences only, over the whole free run
        np.testing.assert_allclose(runs[engine], runs["numpy"], rtol=0, atol=1e-9)


@pytest.mark.parametrize("engine", ENGINES)
def test_every_kth_frame_is_the_same_frame(capsys, tmp_path, engine):
    # the engines take the steps between recorded frames in one call: the frames and times kept
    # must be those of the numpy path (0, 7, 14, ..., and the last, 500)
    frames = {}
    for name in ("numpy", engine):
        path = tmp_path / f"{name}.npz"
        status, _, err = run_cli(capsys, "simulate", ASSETS / "SpringTests" / "test00symplectic.xml", "-o", path,
                                 "--every", 7, "--no-progress", "--engine", name)
        assert status == 0, err
        with np.load(path) as data:
            frames[name] = (data["t"].copy(), data["x"].copy())
    t, x = frames["numpy"]
    np.testing.assert_array_equal(frames[engine][0], t)
    assert len(t) == 500 // 7 + 2
    np.testing.assert_allclose(frames[engine][1], x, rtol=0, atol=1e-12)


def test_an_engine_that_cannot_run_the_scene_is_a_one_line_error(capsys):
    status, _, err = run_cli(capsys, "simulate", ASSETS / "ParticleFountain.xml", "--engine", "floats", "--no-progress")
    assert status == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "script" in lines[0] and "numpy" in lines[0]


def test_auto_picks_native_for_all_but_tiny_scenes_where_it_is_built(monkeypatch):
    from massspring.reference.engines import select

    monkeypatch.setattr(select, "native_available", lambda: True)  # it costs nothing to start
    sun_earth = build_scene(load_scene(ASSETS / "GravityTests" / "test00symplectic.xml"))
    assert choose(sun_earth, "symplectic-euler", 4000, REFERENCE, False) == "floats"
    scene, _ = grid_cloth(24)
    assert choose(scene, "symplectic-euler", 10, REFERENCE, False) == "native"
    assert choose(scene, "symplectic-euler", 10**6, REFERENCE, False) == "native"
    assert choose(scene, "linearized-implicit-euler", 10, REFERENCE, False) == "numpy"


def test_native_unbuilt_says_how_to_get_it(monkeypatch):
    from massspring.reference.engines import select

    monkeypatch.setattr(select, "native_available", lambda: False)
    scene, _ = grid_cloth(4)
    with pytest.raises(EngineError, match="C compiler"):
        choose(scene, "symplectic-euler", 10, REFERENCE, False, "native")
    assert choose(scene, "symplectic-euler", 10, REFERENCE, False) in ("floats", "fused")


@pytest.mark.parametrize("engine", ["numpy", *ENGINES])
def test_a_scene_without_particles_runs_on_every_engine(engine):
    """scene_file reads it (with a warning); floats wrote "def advance(count, dt, constants, , ):"."""
    spec = spec_of('<integrator type="symplectic-euler" dt="0.1"/>', '<duration time="1"/>')
    assert spec.warnings and spec.num_particles == 0
    x, v, failure = trajectory(spec, settings_for(spec), engine)
    assert failure is None and x.shape == v.shape == (11, 0)


@pytest.mark.parametrize("integrator", ["symplectic-euler", "explicit-euler"])
@pytest.mark.parametrize("engine", ["numpy", *ENGINES])
def test_a_fixed_particle_with_a_velocity_stays_put_to_the_bit(engine, integrator):
    """The compiled engines move every position and put the fixed ones back: by hand, a fixed
    particle never moves and, with no inverse mass, keeps its velocity."""
    lines = [particle(px=-0.2, py=0.3, vx=0.5, vy=-0.25, fixed=1)]
    lines += [particle(px=0.1 * p, py=0.01 * (p % 3)) for p in range(1, 80)]
    lines += [f'<edge i="{p}" j="{p + 1}"/>' for p in range(79)]
    lines += [f'<springforce edge="{e}" k="10" l0="0.1" b="0.3"/>' for e in range(79)]
    lines += ['<simplegravity fx="0" fy="-9.81"/>', '<dragdamping b="0.2"/>']
    scene, integrator_ = scene_of(*lines, integrator=integrator, dt=0.001)
    stepper = stepper_for(engine, scene, integrator, integrator_) if engine != "numpy" else integrator_
    for _ in range(50):
        stepper.step(scene, 0.001)
    assert scene.x[:2].tolist() == [-0.2, 0.3], engine
    assert scene.v[:2].tolist() == [0.5, -0.25], engine
    assert scene.x[3] != 0.01  # the free particles did move


@pytest.mark.skipif(not os.environ.get("MASSSPRING_REQUIRE_NATIVE"), reason="only where the install must build it")
def test_the_install_built_the_native_engine():
    assert native_available(), "the native engine did not build: is a C compiler installed?"


@pytest.mark.skipif(not (native_available() and numba_available()), reason="needs both compiled engines")
def test_native_and_numba_run_the_same_loop_bit_for_bit():
    _, integrator = grid_cloth(8, holes=(9, 20))
    runs = []
    for name in ("native", "numba"):
        copy, _ = grid_cloth(8, holes=(9, 20))
        stepper_for(name, copy, "symplectic-euler", integrator).advance(copy, 0.001, 200)
        runs.append((copy.x, copy.v))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
