"""reference.render.recording: frames at a video's times, trail samples, colours, blow-ups."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference import scripting
from massspring.reference.render.recording import TRAIL_SAMPLES_PER_FRAME, frame_times, record

from ._helpers import particle, settings_of, spec_of

# one particle gliding along x at 1 unit/s, no forces
GLIDER = (particle(px=0, py=0, vx=1, vy=0), '<particlepath i="0" duration="0.5" r="1" g="0" b="0"/>')


def test_frame_times_start_at_zero_and_end_at_the_duration():
    np.testing.assert_allclose(frame_times(1.0, 30), np.arange(31) / 30)
    assert len(frame_times(10.0, 30)) == 301
    np.testing.assert_allclose(frame_times(10.0, 30, speed=5.0), np.arange(61) * 5 / 30)
    assert list(frame_times(0.0, 30)) == [0.0]


def test_each_frame_is_the_step_nearest_its_time():
    spec = spec_of(*GLIDER, dt=0.01, duration=1.0)
    rec = record(spec, settings_of(spec), frame_times(1.0, 30))
    assert rec.frames == 31 and rec.x.shape == (31, 1, 2)
    steps = np.rint(np.arange(31) / 30 / 0.01)
    np.testing.assert_allclose(rec.t, steps * 0.01, rtol=1e-12)
    np.testing.assert_allclose(rec.x[:, 0, 0], steps * 0.01, rtol=1e-12, atol=1e-15)  # x = t
    assert rec.blow_up is None


def test_path_particles_are_sampled_between_frames():
    spec = spec_of(*GLIDER, dt=0.001, duration=1.0)
    rec = record(spec, settings_of(spec), frame_times(1.0, 10))
    assert list(rec.trail_particles) == [0]
    spacing = np.diff(rec.trail_t)  # a whole number of steps, at most an eighth of a frame
    stride = int(0.1 / TRAIL_SAMPLES_PER_FRAME / 0.001)
    np.testing.assert_allclose(spacing, stride * 0.001, rtol=1e-9)
    assert len(rec.trail_t) >= TRAIL_SAMPLES_PER_FRAME * (rec.frames - 1)
    np.testing.assert_allclose(rec.trail_x[:, 0, 0], rec.trail_t, rtol=1e-12, atol=1e-15)


def test_unchanged_colours_are_shared_between_frames():
    spec = spec_of(*GLIDER)
    rec = record(spec, settings_of(spec), frame_times(1.0, 30))
    assert not rec.colors_change
    assert all(c is rec.particle_color[0] for c in rec.particle_color)
    np.testing.assert_array_equal(rec.particle_color[0], spec.particle_color)


def test_colours_a_script_changes_are_kept_per_frame():
    tag = "RenderRecordingColourTest"

    @scripting.script(tag)
    def redden(scene, t, rng):
        if t >= 0.5:
            scene.particle_color[0] = (1.0, 0.0, 0.0)

    try:
        spec = spec_of(f'<scenetag tag="{tag}"/>', *GLIDER, dt=0.01, duration=1.0)
        rec = record(spec, settings_of(spec), frame_times(1.0, 10))
    finally:
        scripting.unregister(tag)
    assert rec.colors_change
    before = [tuple(c[0]) for c, t in zip(rec.particle_color, rec.t) if t < 0.5 - 1e-9]
    after = [tuple(c[0]) for c, t in zip(rec.particle_color, rec.t) if t >= 0.5 - 1e-9]
    assert set(before) == {tuple(spec.particle_color[0])} and set(after) == {(1.0, 0.0, 0.0)}
    assert len({id(c) for c in rec.particle_color}) == 2  # one array before, one after


def test_a_blow_up_ends_the_recording_at_the_last_finite_frame():
    # a very stiff spring under explicit Euler with a large step: the state overflows
    spec = spec_of(particle(px=0), particle(px=1.5), '<edge i="0" j="1"/>', '<springforce edge="0" k="1e6" l0="1"/>',
                   integrator="explicit-euler", dt=0.1, duration=100.0)
    rec = record(spec, settings_of(spec), frame_times(100.0, 30))
    assert rec.blow_up and "finite" in rec.blow_up and "time step" in rec.blow_up
    assert 0 < rec.frames < len(frame_times(100.0, 30))
    assert np.isfinite(rec.x).all()


@pytest.mark.parametrize("fps", [1000.0, 7.0])
def test_frames_faster_than_the_time_step_repeat_the_nearest_step(fps):
    spec = spec_of(*GLIDER, dt=0.01, duration=0.1)
    rec = record(spec, settings_of(spec), frame_times(0.1, fps))
    assert rec.frames == len(frame_times(0.1, fps))
    assert np.all(np.abs(rec.t - frame_times(0.1, fps)) <= 0.005 + 1e-12)
