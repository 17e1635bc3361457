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


def test_computed_runs_are_cached_once_and_read_back_identical(scene, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    spec = load_scene(scene)
    first = stored.load_or_compute(scene, "S/a", spec)
    files = list((tmp_path / "xdg" / "massspring").iterdir())
    assert len(files) == 1 and files[0].name.startswith(stored.file_sha256(scene))
    assert stored.FORMAT and f"-f{stored.FORMAT}-" in files[0].name
    written = files[0].stat().st_mtime_ns

    def no_recompute(name, spec):
        raise AssertionError("a cached run was recomputed")
    monkeypatch.setattr(stored, "reference_run", no_recompute)
    again = stored.load_or_compute(scene, "S/b", spec)
    assert again.name == "S/b" and again.steps == first.steps
    for a, b in [(again.x, first.x), (again.v, first.v)] + [(again.grads[k], first.grads[k]) for k in first.grads]:
        assert np.array_equal(a, b)
    assert files[0].stat().st_mtime_ns == written
    assert not list((tmp_path / "xdg" / "massspring").glob("*.partial"))


def test_a_corrupt_cache_entry_is_recomputed_and_replaced(scene, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    spec = load_scene(scene)
    path = stored.cache_path(scene)
    path.parent.mkdir(parents=True)
    path.write_bytes(b"PK\x03\x04 half a file")
    run = stored.load_or_compute(scene, "s", spec)
    assert np.array_equal(run.x, reference_run("s", spec).x)
    assert np.array_equal(stored.load_run(scene, "s", spec, path).x, run.x)  # replaced by a good one


def test_another_scene_content_is_another_cache_entry(scene, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    before = stored.cache_path(scene)
    scene.write_text(scene.read_text().replace('k="', 'k="2'))
    assert stored.cache_path(scene) != before


def test_without_xdg_the_cache_is_under_the_home_folder(monkeypatch, tmp_path):
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    assert stored.cache_folder() == tmp_path / ".cache" / "massspring"


def test_an_unwritable_cache_folder_only_costs_the_recomputation(scene, tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))  # a file where the folder should be
    run = stored.load_or_compute(scene, "s", load_scene(scene))
    assert run.graded_steps > 0
