"""Fixtures for the instructor-tool tests: a small set of scenes (every component, few steps)."""
import shutil
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# one explicit and one symplectic scene per family that needs few steps: springs, damping,
# gravitation, drag, simple gravity and inertia, so every component is graded on scenes
SMALL_SCENES = [f"{family}/test00{kind}.xml" for family in ("SpringTests", "SpringDampingTests", "LinearDragTests",
                                                            "SimpleGravityTests", "InertiaTests")
                for kind in ("explicit", "symplectic")] + ["AccuracyTests/test02explicit.xml",
                                                           "AccuracyTests/test02symplectic.xml"]


def copy_scenes(dest: Path, names=SMALL_SCENES) -> Path:
    for name in names:
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(REPO / "assets" / name, dest / name)
    return dest


@pytest.fixture(scope="session")
def small_scenes(tmp_path_factory) -> Path:
    return copy_scenes(tmp_path_factory.mktemp("scenes"))


@pytest.fixture(scope="session")
def small_runs(small_scenes):
    from massspring.grader.runner import reference_runs
    runs, problems = reference_runs(small_scenes)
    assert not problems and len(runs) == len(SMALL_SCENES)
    return runs


@pytest.fixture(scope="session")
def batch_scenes(tmp_path_factory) -> Path:
    """The small public scenes and one hidden scene (a spring scene with another k)."""
    folder = copy_scenes(tmp_path_factory.mktemp("batch-scenes"))
    (folder / "Hidden").mkdir()
    text = (REPO / "assets/SpringTests/test00symplectic.xml").read_text()
    (folder / "Hidden/test90symplectic.xml").write_text(text.replace('k="', 'k="3'))
    return folder
