"""reference.trajectory: the FOSSSim .bin format and .npz, written and read back."""
from __future__ import annotations

import struct

import numpy as np
import pytest

from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import settings_for, simulate_spec
from massspring.reference.trajectory import TrajectoryError, format_of, open_writer, read_trajectory

from ._helpers import ASSETS

# Two particles: frame k has x = (k, 10k, -k, 0.5k), v = (0.25, -1, 2, 3) * k
FRAMES = [(k * np.array([1.0, 10.0, -1.0, 0.5]), k * np.array([0.25, -1.0, 2.0, 3.0])) for k in range(3)]


def write_frames(path, frames=FRAMES, close=True):
    writer = open_writer(path, 4)
    for k, (x, v) in enumerate(frames):
        writer.write(0.1 * k, x, v, (float(k), -float(k), 0.0))
    if close:
        writer.close()
    return writer


@pytest.mark.parametrize("name, kind", [("a.bin", ".bin"), ("a.npz", ".npz"), ("A.NPZ", ".npz"), ("x/y.BIN", ".bin")])
def test_format_is_chosen_by_suffix(name, kind):
    assert format_of(name) == kind


@pytest.mark.parametrize("name", ["a.txt", "a", "a.bin.gz"])
def test_unknown_suffix_is_refused(name):
    with pytest.raises(TrajectoryError, match="unknown trajectory format"):
        format_of(name)


# --- .bin -----------------------------------------------------------------------------------

def test_bin_is_little_endian_float64_x_then_v_per_frame(tmp_path):
    path = tmp_path / "t.bin"
    writer = write_frames(path)
    assert writer.written == 3
    data = path.read_bytes()
    assert len(data) == 3 * 4 * 2 * 8  # frames * 4N * 8 bytes, no header
    expected = b"".join(struct.pack("<4d", *x) + struct.pack("<4d", *v) for x, v in FRAMES)
    assert data == expected


def test_bin_round_trip(tmp_path):
    path = tmp_path / "t.bin"
    write_frames(path)
    trajectory = read_trajectory(path, num_particles=2)
    assert trajectory.frames == 3
    np.testing.assert_array_equal(trajectory.x, [x for x, _ in FRAMES])
    np.testing.assert_array_equal(trajectory.v, [v for _, v in FRAMES])


def test_bin_needs_the_particle_count(tmp_path):
    path = tmp_path / "t.bin"
    write_frames(path)
    with pytest.raises(TrajectoryError, match="particle count"):
        read_trajectory(path)


def test_bin_of_the_wrong_size_is_refused(tmp_path):
    path = tmp_path / "t.bin"
    write_frames(path)
    with pytest.raises(TrajectoryError, match="not a whole number of frames") as caught:
        read_trajectory(path, num_particles=5)  # 96 bytes is not a multiple of 160
    assert str(path) in str(caught.value)


def test_simulated_bin_has_steps_plus_one_frames(tmp_path):
    # InertiaTests/test02: 3 coasting particles, 1.005 s at dt 0.01 -> ceil(100.5) = 101 steps, 102 frames
    spec = load_scene(ASSETS / "InertiaTests" / "test02symplectic.xml")
    settings = settings_for(spec)
    path = tmp_path / "run.bin"
    writer = open_writer(path, 2 * spec.num_particles)
    try:
        _, result = simulate_spec(spec, settings, writer=writer)
    finally:
        writer.close()
    N = spec.num_particles
    assert N == 3 and result.frames == 102
    assert path.stat().st_size == (101 + 1) * 4 * N * 8
    raw = np.frombuffer(path.read_bytes(), dtype="<f8").reshape(102, 4 * N)
    t = 0.01 * np.arange(102)[:, None]
    x0, v0 = spec.position.ravel(), spec.velocity.ravel()
    np.testing.assert_allclose(raw[:, :2 * N], x0 + v0 * t, rtol=1e-12, atol=1e-12)  # no forces: straight lines
    np.testing.assert_array_equal(raw[:, 2 * N:], np.tile(v0, (102, 1)))


# --- .npz -----------------------------------------------------------------------------------

def test_npz_round_trip(tmp_path):
    path = tmp_path / "t.npz"
    write_frames(path)
    trajectory = read_trajectory(path)
    assert trajectory.frames == 3
    np.testing.assert_array_equal(trajectory.x, [x for x, _ in FRAMES])
    np.testing.assert_array_equal(trajectory.v, [v for _, v in FRAMES])
    np.testing.assert_allclose(trajectory.t, [0, 0.1, 0.2])
    np.testing.assert_array_equal(trajectory.kinetic, [0, 1, 2])
    np.testing.assert_array_equal(trajectory.potential, [0, -1, -2])
    np.testing.assert_array_equal(trajectory.total, [0, 0, 0])
    # an ordinary numpy archive: np.load reads it without our reader
    with np.load(path) as data:
        assert sorted(data.files) == ["kinetic", "potential", "t", "total", "v", "x"]
        assert data["x"].shape == (3, 4) and data["x"].dtype == np.float64


def test_npz_leaves_no_temporary_files(tmp_path):
    write_frames(tmp_path / "t.npz")
    assert [p.name for p in tmp_path.iterdir()] == ["t.npz"]


def test_npz_of_a_run_that_stopped_early_holds_the_frames_written(tmp_path):
    path = tmp_path / "t.npz"
    writer = write_frames(path, FRAMES[:2], close=False)
    writer.close()
    assert read_trajectory(path).frames == 2


def test_simulated_npz_holds_times_and_energies(tmp_path):
    # SpringTests/test00: one mass (m = 1) on a spring k = 10, l0 = 1 to a fixed anchor, stretched by 0.5, at rest:
    # initial energy 1/2 * 10 * 0.5^2 = 1.25, all potential
    spec = load_scene(ASSETS / "SpringTests" / "test00symplectic.xml")
    path = tmp_path / "run.npz"
    writer = open_writer(path, 2 * spec.num_particles)
    try:
        simulate_spec(spec, settings_for(spec), writer=writer, every=100)
    finally:
        writer.close()
    trajectory = read_trajectory(path)
    np.testing.assert_allclose(trajectory.t, [0, 1, 2, 3, 4, 5], rtol=1e-12)
    assert (trajectory.kinetic[0], trajectory.potential[0], trajectory.total[0]) == (0.0, pytest.approx(1.25), pytest.approx(1.25))
    np.testing.assert_allclose(trajectory.total, trajectory.kinetic + trajectory.potential, rtol=1e-14)


# --- errors ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["nothing.bin", "nothing.npz"])
def test_missing_file_is_a_trajectory_error(tmp_path, name):
    with pytest.raises(TrajectoryError, match="cannot read"):
        read_trajectory(tmp_path / name, num_particles=1)


def test_corrupt_npz_is_a_trajectory_error(tmp_path):
    path = tmp_path / "bad.npz"
    path.write_bytes(b"this is not a zip file")
    with pytest.raises(TrajectoryError, match="cannot read"):
        read_trajectory(path)


@pytest.mark.parametrize("name", ["missing/dir/t.bin", "missing/dir/t.npz"])
def test_unwritable_output_is_a_trajectory_error(tmp_path, name):
    with pytest.raises(TrajectoryError, match="cannot write"):
        open_writer(tmp_path / name, 4)
