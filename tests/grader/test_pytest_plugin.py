"""The pytest plugin: ``pytest --massspring DIR`` from an empty folder, counted from pytest's own
summary line, for the template (all skipped), the correct solution (all pass) and a broken
one (SpringForce failures only, shown without tracebacks). The plugin from an installed wheel is
tested in tests/test_installed.py.

Scenes are the small set of tests/grader/conftest.py (--massspring-scenes) so the runs stay
short; the installed-wheel test runs the bundled scenes of the one part -k selects.
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from massspring.grader.runner import PROPERTY_CHECKS, components_exercised
from massspring.reference.contract import COMPONENT_NAMES
from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO


def pytest_run(python, cwd: Path, *args: str, timeout: float = 900) -> tuple[dict, str]:
    """pytest in ``cwd`` with the ini file there (an empty one unless the test wrote it): not this
    project's pyproject.toml, which pytest would find above the submission folders (-n auto)."""
    ini = cwd / "pytest.ini"
    if not ini.exists():
        ini.write_text("[pytest]\n")
    done = subprocess.run([str(python), "-m", "pytest", "-c", str(ini), "-p", "no:cacheprovider", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)
    summary = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else ""
    counts = {word: int(n) for n, word in re.findall(r"(\d+) (passed|failed|skipped|deselected|error)", summary)}
    return counts, done.stdout + done.stderr


def expected_total(runs, components=COMPONENT_NAMES) -> int:
    """Property checks plus (component, scene) pairs: what the grader's report lists."""
    return sum(len(PROPERTY_CHECKS[c]) + sum(c in components_exercised(r) for r in runs) for c in components)


@pytest.fixture()
def empty(tmp_path) -> Path:
    folder = tmp_path / "elsewhere"
    folder.mkdir()
    return folder


def test_the_template_is_all_skipped_with_the_reason(empty, small_scenes, small_runs):
    counts, out = pytest_run(sys.executable, empty, "--massspring", REPO / "student_template",
                             "--massspring-scenes", small_scenes, "-rs")
    assert counts == {"skipped": expected_total(small_runs)}, out
    assert "not implemented yet: SpringForce.add_gradient: part 1" in out


def test_the_correct_solution_passes_every_check(empty, small_scenes, small_runs):
    counts, out = pytest_run(sys.executable, empty, "--massspring", SUBMISSIONS / "correct",
                             "--massspring-scenes", small_scenes, "-v")
    assert counts == {"passed": expected_total(small_runs)}, out
    assert "SpringForce::check_newtons_third_law PASSED" in out
    assert "SpringForce::SpringTests/test00symplectic PASSED" in out
    assert "SymplecticEuler::SpringTests/test00symplectic PASSED" in out


def test_a_broken_spring_fails_in_spring_force_only_with_the_graders_message(empty, small_scenes, small_runs):
    counts, out = pytest_run(sys.executable, empty, "--massspring", SUBMISSIONS / "spring_sign_flipped",
                             "--massspring-scenes", small_scenes, "-rf")
    # the summary may put the path from here to pytest's rootdir before the id: skip to the part
    failed = re.findall(r"^FAILED \S*?((?:%s)::\S+)" % "|".join(COMPONENT_NAMES), out, re.M)
    assert failed and all(name.startswith("SpringForce::") for name in failed), out
    assert "SpringForce::check_hookes_law" in failed and "SpringForce::SpringTests/test00explicit" in failed
    assert counts == {"failed": len(failed), "passed": expected_total(small_runs) - len(failed)}
    assert "although the spring is" in out  # the grader's message, with the shrunk example
    assert "x_i = (0, 0), x_j = (3, 0)" in out
    assert "Traceback" not in out and "spring_force.py:" not in out and "raise " not in out


def test_k_selects_a_part_by_its_short_name(empty, small_scenes, small_runs):
    """-k spring is the SpringForce part: not the integrator's checks on SpringTests scenes."""
    counts, out = pytest_run(sys.executable, empty, "--massspring", SUBMISSIONS / "correct",
                             "--massspring-scenes", small_scenes, "-k", "spring", "-q")
    assert counts == {"passed": expected_total(small_runs, ["SpringForce"]),
                      "deselected": expected_total(small_runs) - expected_total(small_runs, ["SpringForce"])}, out


def test_the_ini_option_names_the_submission_without_a_conftest(empty, small_scenes, small_runs):
    shutil.copytree(SUBMISSIONS / "correct", empty / "mine")
    (empty / "pytest.ini").write_text(f"[pytest]\nmassspring_submission = mine\nmassspring_scenes = {small_scenes}\n")
    counts, out = pytest_run(sys.executable, empty, "-q", "-k", "drag")
    assert counts == {"passed": expected_total(small_runs, ["DragDampingForce"]),
                      "deselected": expected_total(small_runs) - expected_total(small_runs, ["DragDampingForce"])}, out


def test_a_missing_folder_is_a_usage_error(empty):
    done = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "--massspring", "nowhere"],
                          cwd=empty, capture_output=True, text=True, timeout=300)
    assert done.returncode == 4 and "no such submission folder" in done.stderr + done.stdout
