"""reference.scripts.particle_fountain and the bundled-script lookup of reference.scripting."""
from __future__ import annotations

import dataclasses
import subprocess
import sys

import numpy as np

from massspring.reference.components import build_scene
from massspring.reference.scene_file import load_scene
from massspring.reference.scripting import scene_rng, script_for
from massspring.reference.scripts import particle_fountain
from massspring.reference.scripts.particle_fountain import FLOOR, TAG

from ._helpers import FOUNTAIN, REPO, particle, spec_of


class Frames:
    """A trajectory writer keeping positions and particle colours of every step."""

    needs_energies = False

    def __init__(self, scene):
        self.scene, self.x, self.colors, self.written = scene, [], [], 0

    def write(self, t, x, v, energies=None):
        self.x.append(x.reshape(-1, 2).copy())
        self.colors.append(self.scene.particle_color.copy())
        self.written += 1


def run_fountain(spec):
    from massspring.reference.simulation import make_integrator, run, settings_for

    scene = build_scene(spec)
    frames = Frames(scene)
    run(scene, make_integrator(spec.integrator), settings_for(spec), writer=frames)
    return np.array(frames.x), np.array(frames.colors)


def tagged_mask(spec):
    return np.array([tag == "teleport" for tag in spec.particle_tags])


def test_the_bundled_script_is_found_without_importing_it():
    code = ("import sys\n"
            "from massspring.reference.scripting import script_for\n"
            "assert 'massspring.reference.scripts' not in sys.modules\n"
            "fn = script_for('ParticleFountain')\n"
            "assert fn is not None and fn.__module__ == 'massspring.reference.scripts.particle_fountain', fn\n"
            "assert script_for('NoSuchTag') is None and script_for('') is None\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


def test_a_script_the_user_registered_first_is_not_replaced():
    code = ("from massspring.reference.scripting import script, script_for\n"
            "mine = script('ParticleFountain')(lambda scene, t, rng: None)\n"
            "assert script_for('ParticleFountain') is mine\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


def test_the_fountain_scene_is_tagged_for_its_script():
    spec = load_scene(FOUNTAIN)
    assert spec.warnings == [] and spec.tag == TAG and script_for(TAG) is particle_fountain.particle_fountain
    tagged = tagged_mask(spec)
    assert 24 <= tagged.sum() <= 100 and (~tagged).sum() >= 4
    assert spec.gravity and not FOUNTAIN.name.startswith("test")  # the grader only collects test*.xml


def test_fallen_tagged_particles_return_to_the_origin_with_a_random_upward_velocity():
    spec = spec_of('<scenetag tag="ParticleFountain"/>',
                   particle(px=0.5, py=-1.3, vx=1, vy=-2, tag="teleport"),  # fallen: teleports
                   particle(px=0.5, py=-1.2, vx=1, vy=-2, tag="teleport"),  # above the floor: stays
                   particle(px=0.5, py=-1.3, vx=1, vy=-2),  # untagged: stays
                   particle(px=0.5, py=-1.3, fixed=1, tag="teleport"),  # fixed: never moves
                   particle(px=-0.2, py=-5.0, vx=0, vy=-1, tag="teleport"))  # fallen: teleports
    scene = build_scene(spec)
    before_x, before_v, before_c = scene.x.copy(), scene.v.copy(), scene.particle_color.copy()
    particle_fountain.particle_fountain(scene, 0.01, scene_rng(scene))
    x, v = scene.x.reshape(-1, 2), scene.v.reshape(-1, 2)
    for i in (0, 4):
        assert tuple(x[i]) == (0.0, 0.0)
        assert -0.1 <= v[i, 0] <= 0.1 and 0.0 <= v[i, 1] <= 0.15
        assert not np.array_equal(scene.particle_color[i], before_c[i])
        assert ((0 <= scene.particle_color[i]) & (scene.particle_color[i] <= 1)).all()
    for i in (1, 2, 3):
        np.testing.assert_array_equal(x[i], before_x.reshape(-1, 2)[i])
        np.testing.assert_array_equal(v[i], before_v.reshape(-1, 2)[i])
        np.testing.assert_array_equal(scene.particle_color[i], before_c[i])


def test_the_fountain_is_reproducible():
    spec = load_scene(FOUNTAIN)
    x1, c1 = run_fountain(spec)
    x2, c2 = run_fountain(load_scene(FOUNTAIN))
    np.testing.assert_array_equal(x1, x2)
    np.testing.assert_array_equal(c1, c2)


def test_the_fountain_changes_only_tagged_particles():
    spec = load_scene(FOUNTAIN)
    scripted, colors = run_fountain(spec)
    plain, plain_colors = run_fountain(dataclasses.replace(spec, tag=""))  # the same scene without its script
    tagged = tagged_mask(spec)
    np.testing.assert_array_equal(scripted[:, ~tagged], plain[:, ~tagged])
    np.testing.assert_array_equal(colors[:, ~tagged], plain_colors[:, ~tagged])
    # untagged particles do cross the floor (the lanterns bob below it) and are left there
    assert (scripted[:, ~tagged & ~spec.fixed, 1] < FLOOR).any()
    # every drop teleported at least once over the run, and a drop never stays below the floor
    jumps = (scripted[1:, tagged, 1] == 0.0) & (scripted[:-1, tagged, 1] < FLOOR + 0.05)
    assert jumps.any(axis=0).all()
    assert (scripted[:, tagged, 1] >= FLOOR - 0.05).all()
    assert not np.array_equal(colors[-1, tagged], spec.particle_color[tagged])
