"""reference.scripting: a callback registered for a scene tag runs after every step."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference import scripting
from massspring.reference.simulation import settings_for, simulate_spec

from ._helpers import MemoryWriter, particle, spec_of


def tagged_spec(tag, dt="0.1", duration="0.5"):
    # a particle falling under (0, -10) from rest, symplectic Euler
    return spec_of(f'<scenetag tag="{tag}"/>', f'<integrator type="symplectic-euler" dt="{dt}"/>',
                   f'<duration time="{duration}"/>', particle(m=1, px=0, py=0), particle(m=1, px=5, py=0, tag="ball"),
                   '<simplegravity fx="0" fy="-10"/>')


def test_script_runs_after_every_step_and_can_change_the_scene(script_tag):
    calls = []

    @scripting.script(script_tag)
    def bounce(scene, t, rng):
        calls.append((t, scene.x.copy()))
        ball = scene.particle_tags.index("ball")
        scene.v[2 * ball + 1] = 0.0  # stop the tagged particle's fall
        scene.x[2 * ball + 1] = 0.0
        scene.particle_color[ball] = (1.0, 0.0, 0.0)

    spec = tagged_spec(script_tag)
    writer = MemoryWriter()
    scene, result = simulate_spec(spec, settings_for(spec), writer=writer)
    # 5 steps, one call after each, with the time after the step
    assert result.steps == 5
    np.testing.assert_allclose([t for t, _ in calls], [0.1, 0.2, 0.3, 0.4, 0.5], rtol=1e-15)
    # the call sees the state after the step: particle 0 falls as symplectic Euler says, y_n = -10 h^2 n(n+1)/2
    np.testing.assert_allclose([x[1] for _, x in calls], [-0.1, -0.3, -0.6, -1.0, -1.5], rtol=1e-13)
    # the change is what gets recorded and what the next step starts from: the ball never falls
    np.testing.assert_array_equal(np.array(writer.x)[:, 3], 0.0)
    assert scene.v[3] == 0.0 and scene.v[1] == pytest.approx(-5.0, rel=1e-14)
    assert tuple(scene.particle_color[1]) == (1.0, 0.0, 0.0)


def test_script_is_only_for_its_tag(script_tag):
    calls = []
    scripting.script(script_tag)(lambda scene, t, rng: calls.append(t))
    spec = tagged_spec("SomeOtherTag")
    simulate_spec(spec, settings_for(spec))
    assert calls == []
    assert scripting.script_for("") is None


def test_unregister(script_tag):
    scripting.script(script_tag)(lambda scene, t, rng: None)
    assert scripting.script_for(script_tag) is not None
    scripting.unregister(script_tag)
    assert scripting.script_for(script_tag) is None
    scripting.unregister(script_tag)  # unregistering twice is harmless


def test_script_random_numbers_are_reproducible(script_tag):
    draws = []
    scripting.script(script_tag)(lambda scene, t, rng: draws.append(rng.random()))
    spec = tagged_spec(script_tag)
    simulate_spec(spec, settings_for(spec))
    first, draws[:] = list(draws), []
    simulate_spec(spec, settings_for(spec))
    assert len(first) == 5 and draws == first
