"""reference.simulation: settings, step count, recorded frames, blow-ups, the run loop."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.components import build_scene
from massspring.reference.scene_file import SceneError
from massspring.reference.simulation import (SimulationBlowUp, make_integrator, recorded_steps, run, settings_for,
                                  simulate_spec)

from ._helpers import MemoryWriter, particle, spec_of

COASTER = particle(m=2, px=1, py=-1, vx=0.5, vy=2)  # no forces: x(t) = (1 + 0.5 t, -1 + 2 t)


def coasting_spec(dt="0.01", duration="1.005", kind="explicit-euler"):
    return spec_of(f'<integrator type="{kind}" dt="{dt}"/>', f'<duration time="{duration}"/>', COASTER)


# --- settings -------------------------------------------------------------------------------

def test_settings_come_from_the_scene():
    settings = settings_for(coasting_spec())
    assert (settings.integrator, settings.dt, settings.duration, settings.steps) == ("explicit-euler", 0.01, 1.005, 101)


def test_settings_overrides():
    settings = settings_for(coasting_spec(), integrator="symplectic-euler", dt=0.1, duration=0.35)
    assert (settings.integrator, settings.dt, settings.duration, settings.steps) == ("symplectic-euler", 0.1, 0.35, 4)


def test_duration_override_of_zero_is_kept():
    assert settings_for(coasting_spec(), duration=0.0).steps == 0


@pytest.mark.parametrize("lines, words", [
    ([COASTER, '<duration time="1"/>'], ["<integrator", "--integrator"]),
    ([COASTER, '<integrator type="explicit-euler" dt="0.1"/>'], ["<duration", "--duration"]),
], ids=["no-integrator", "no-duration"])
def test_missing_settings_say_how_to_give_them(lines, words):
    with pytest.raises(SceneError) as caught:
        settings_for(spec_of(*lines, path="s.xml"))
    assert str(caught.value).startswith("s.xml")
    for word in words:
        assert word in str(caught.value)


@pytest.mark.parametrize("overrides", [{"dt": 0.0}, {"dt": -1.0}, {"dt": float("nan")}, {"dt": float("inf")},
                                       {"duration": -0.5}, {"duration": float("nan")}, {"duration": float("inf")}],
                         ids=lambda o: "-".join(f"{k}={v}" for k, v in o.items()))
def test_bad_overrides_are_scene_errors(overrides):
    with pytest.raises(SceneError, match="must be a finite number"):
        settings_for(coasting_spec(), **overrides)


# --- recorded frames ------------------------------------------------------------------------

@pytest.mark.parametrize("steps, every, expected", [
    (10, 1, list(range(11))),
    (10, 3, [0, 3, 6, 9, 10]),
    (10, 5, [0, 5, 10]),
    (10, 20, [0, 10]),
    (0, 4, [0]),
    (101, 10, [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 101]),
])
def test_recorded_steps(steps, every, expected):
    assert list(recorded_steps(steps, every)) == expected


def test_run_records_the_initial_state_and_every_step():
    spec = coasting_spec()
    writer = MemoryWriter()
    scene, result = simulate_spec(spec, settings_for(spec), writer=writer)
    assert result.steps == 101 and result.frames == writer.written == 102
    t = np.array(writer.t)
    np.testing.assert_allclose(t, 0.01 * np.arange(102), rtol=1e-15)
    x = np.array(writer.x)
    np.testing.assert_allclose(x, np.stack([1 + 0.5 * t, -1 + 2 * t], axis=1), rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(np.array(writer.v), np.tile([0.5, 2.0], (102, 1)))
    # energies: kinetic 1/2 * 2 * (0.25 + 4) = 4.25, no potential
    np.testing.assert_allclose(np.array(writer.energies), np.tile([4.25, 0.0, 4.25], (102, 1)), rtol=1e-15)
    assert result.energy_start == result.energy_end == (4.25, 0.0, 4.25)
    assert result.relative_energy_drift == 0.0
    assert scene.t == pytest.approx(1.01, rel=1e-15)


def test_run_with_every_keeps_multiples_and_the_last():
    spec = coasting_spec()
    writer = MemoryWriter()
    simulate_spec(spec, settings_for(spec), writer=writer, every=25)
    assert np.round(np.array(writer.t) / 0.01).astype(int).tolist() == [0, 25, 50, 75, 100, 101]
    np.testing.assert_allclose(np.array(writer.x)[:, 0], 1 + 0.5 * np.array(writer.t), rtol=1e-13)


def test_run_without_writer():
    spec = coasting_spec()
    scene, result = simulate_spec(spec, settings_for(spec))
    assert result.frames == 0 and result.steps == 101
    np.testing.assert_allclose(scene.x, [1 + 0.5 * 1.01, -1 + 2 * 1.01], rtol=1e-13)


def test_zero_duration_writes_only_the_initial_frame():
    spec = coasting_spec(duration="0")
    writer = MemoryWriter()
    scene, result = simulate_spec(spec, settings_for(spec), writer=writer)
    assert result.steps == 0 and writer.written == 1
    np.testing.assert_array_equal(writer.x[0], [1, -1])


def test_run_steps_the_given_scene_with_the_given_integrator():
    spec = coasting_spec(kind="symplectic-euler")
    settings = settings_for(spec)
    scene = build_scene(spec)
    integrator = make_integrator(settings.integrator)
    assert type(integrator).__name__ == "SymplecticEuler"
    result = run(scene, integrator, settings)
    assert result.steps == 101
    np.testing.assert_allclose(scene.x, [1 + 0.5 * 1.01, -1 + 2 * 1.01], rtol=1e-13)


def test_progress_is_reported_with_absolute_counts():
    spec = spec_of('<integrator type="explicit-euler" dt="0.001"/>', '<duration time="1"/>', COASTER)
    seen = []
    simulate_spec(spec, settings_for(spec), progress=seen.append)
    assert seen and seen == sorted(seen) and all(0 < n <= 1000 for n in seen)


# --- blow-up --------------------------------------------------------------------------------

def test_blow_up_names_the_step_and_the_particle():
    # gravity 1e308 with dt = 10: after step 1, v = 1e309 overflows to inf (explicit Euler keeps x finite)
    spec = spec_of('<integrator type="explicit-euler" dt="10"/>', '<duration time="100"/>', particle(fixed=1),
                   particle(px=1), '<simplegravity fx="0" fy="-1e308"/>', path="boom.xml")
    writer = MemoryWriter()
    with pytest.raises(SimulationBlowUp) as caught:
        simulate_spec(spec, settings_for(spec), writer=writer)
    message = str(caught.value)
    assert message.startswith("boom.xml") and "step 1 " in message and "particle 1" in message
    assert writer.written == 1  # only the finite initial frame was written


def overflowing_spec(duration):
    # as above: non-finite after step 1
    return spec_of('<integrator type="explicit-euler" dt="10"/>', f'<duration time="{duration}"/>', particle(),
                   '<simplegravity fx="-1e308" fy="0"/>')


def test_blow_up_without_writer_is_found_at_the_end():
    with pytest.raises(SimulationBlowUp, match="between step 0 and step 3 "):
        spec = overflowing_spec(30)
        simulate_spec(spec, settings_for(spec))


def test_blow_up_without_writer_stops_within_256_steps():
    spec = overflowing_spec(10 * 100_000)  # 100,000 steps
    with pytest.raises(SimulationBlowUp, match="between step 0 and step 256 "):
        simulate_spec(spec, settings_for(spec))


def test_blow_up_between_recorded_frames_gives_the_range():
    spec = overflowing_spec(10 * 1000)
    writer = MemoryWriter()
    with pytest.raises(SimulationBlowUp, match="between step 0 and step 100 "):
        simulate_spec(spec, settings_for(spec), writer=writer, every=100)
    assert writer.written == 1


def test_non_finite_initial_state_is_refused():
    spec = overflowing_spec(1)
    scene = build_scene(spec)
    scene.v[0] = np.inf
    with pytest.raises(SimulationBlowUp, match="after step 0 "):
        run(scene, make_integrator("explicit-euler"), settings_for(spec))
