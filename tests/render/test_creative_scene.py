"""assets/Creative: the creative scene runs stably, and its GIF is there and small enough for the README."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import settings_for, simulate_spec

from ._helpers import CREATIVE


def test_the_creative_scene_shows_off_the_milestone():
    spec = load_scene(CREATIVE)
    assert spec.warnings == [] and spec.description and not CREATIVE.name.startswith("test")
    assert spec.integrator == "symplectic-euler"
    assert (spec.spring_b > 0).all() and len(spec.gravitation_G) and spec.drag and spec.particle_paths


def test_the_creative_scene_runs_without_blowing_up():
    spec = load_scene(CREATIVE)
    scene, result = simulate_spec(spec, settings_for(spec))
    assert np.isfinite(scene.x).all()
    assert result.energy_end[2] < result.energy_start[2]  # drag and spring damping only take energy out


def test_the_creative_gif_is_under_3_mb():
    gif = CREATIVE.with_suffix(".gif")
    assert gif.exists(), "render it with: massspring render assets/Creative/creative.xml -o assets/Creative/creative.gif ..."
    assert gif.stat().st_size < 3_000_000
    Image = pytest.importorskip("PIL.Image")
    with Image.open(gif) as image:
        assert image.n_frames > 50
