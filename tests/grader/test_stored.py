"""Stored reference data: the compact form a handout grades with."""
import shutil

import numpy as np
import pytest

from massspring.grader.oracle import stored
from massspring.grader.oracle.scene_checks import reference_run
from massspring.reference.scene_file import SceneError, load_scene
from tests.grader.conftest import REPO


@pytest.fixture()
def scene(tmp_path):
    path = tmp_path / "test00symplectic.xml"
    shutil.copy(REPO / "assets/SpringDampingTests/test00symplectic.xml", path)
    return path


def test_a_stored_run_is_the_computed_run(scene):
    spec = load_scene(scene)
    run = reference_run("S/test00symplectic", spec)
    out = stored.save_run(run, scene)
    assert out.name == "test00symplectic.ref.npz" and out.stat().st_size < run.x.nbytes * 3
    back = stored.load_run(scene, "S/test00symplectic", spec)
    assert back.steps == run.steps and set(back.grads) == set(run.grads) == {"SpringForce"}
    for a, b in [(back.x, run.x), (back.v, run.v)] + [(back.grads[k], run.grads[k]) for k in run.grads]:
        assert a.dtype == np.float64 and np.array_equal(a, b)


def test_data_for_another_version_of_the_scene_is_refused(scene):
    spec = load_scene(scene)
    stored.save_run(reference_run("s", spec), scene)
    scene.write_text(scene.read_text().replace('k="', 'k="2'))
    with pytest.raises(SceneError, match="another version"):
        stored.load_run(scene, "s", load_scene(scene))


def test_missing_or_broken_data_is_a_clear_error(scene):
    spec = load_scene(scene)
    with pytest.raises(SceneError, match="no stored reference data"):
        stored.load_run(scene, "s", spec)
    stored.stored_path(scene).write_bytes(b"not an npz")
    with pytest.raises(SceneError, match="unreadable"):
        stored.load_run(scene, "s", spec)


def test_the_repository_grades_with_the_reference_itself():
    assert not stored.stored_only()
