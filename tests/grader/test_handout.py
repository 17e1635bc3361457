"""``massspring handout``: built in a temporary folder, installed in a fresh venv, it grades a
correct submission to full marks and a broken one to the full grader's score, without the
reference solution."""
import json
import subprocess
import sys

import pytest

from massspring.grader.runner import grade, reference_runs
from massspring.grader.worker.submission import load_submission
from tests.conftest import SUBMISSIONS
from massspring.reference import package
from tests.grader.conftest import REPO
from tests.venvs import fresh_venv

SOLUTIONS = ("spring_force.py", "gravitational_force.py", "drag_damping_force.py", "symplectic_euler.py")
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def handout(tmp_path_factory, small_scenes):
    out = tmp_path_factory.mktemp("handout") / "handout"
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "handout", str(out), "--scenes", str(small_scenes)],
                          capture_output=True, text=True, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr
    return out


@pytest.fixture(scope="module")
def venv_python(tmp_path_factory, handout):
    return fresh_venv(tmp_path_factory.mktemp("venv") / "v", handout)


def test_the_handout_has_no_solution_source(handout):
    originals = {name: (package.solution() / name).read_bytes() for name in SOLUTIONS}
    for path in handout.rglob("*.py"):
        assert path.read_bytes() not in originals.values(), path
    for name in SOLUTIONS:
        text = (handout / "reference" / "solution" / name).read_text()
        assert "student_class" in text and "def add_gradient" not in text and "def step" not in text
    assert not (handout / "grader" / "instructor").exists() and not (handout / "grader" / "sandbox").exists()
    assert json.loads((handout / "grader" / "mode.json").read_text()) == {"reference": "stored"}
    graded = [p for p in (handout / "assets").rglob("*.xml") if p.stem != "long_run"]  # 1e6 steps: over the grader's cap
    assert len(list((handout / "assets").rglob("*.ref.npz"))) == len(graded)


def grade_in_venv(python, handout, submission, tmp_path) -> dict:
    out = tmp_path / f"{submission.name}.json"
    done = subprocess.run([str(python), "-m", "massspring.reference.cli", "grade", str(submission), "--scenes",
                           str(handout / "assets"), "--json", str(out)], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    assert done.returncode in (0, 1), done.stderr[-2000:]
    return json.loads(out.read_text())


def test_the_installed_handout_is_the_one_graded_with(venv_python, tmp_path):
    done = subprocess.run([str(venv_python), "-c", "import massspring.grader.oracle.stored as s, massspring.reference.solution.spring_force as r; "
                                                   "print(s.stored_only(), s.__file__, r.__file__)"],
                          capture_output=True, text=True, cwd=tmp_path)
    stored_only, grader_file, reference_file = done.stdout.split()
    assert stored_only == "True" and str(venv_python.parents[1]) in grader_file
    assert str(venv_python.parents[1]) in reference_file


def test_correct_scores_full_marks_and_a_bug_the_full_graders_score(venv_python, handout, tmp_path):
    correct = grade_in_venv(venv_python, handout, SUBMISSIONS / "correct", tmp_path)
    assert correct["score"] == pytest.approx(100.0)
    runs, _ = reference_runs(handout / "assets")  # the full grader, simulating the reference
    for name in ("spring_sign_flipped", "integrator_forgets_mass"):
        got = grade_in_venv(venv_python, handout, SUBMISSIONS / name, tmp_path)
        full = grade(load_submission(SUBMISSIONS / name), runs, free_run=False)
        assert got["score"] == pytest.approx(round(full.score, 6)) and got["score"] < 100
        assert [(t["name"], t["status"]) for t in got["tests"]] == [
            (f"{r.component}: {r.name}", "passed" if r.outcome.passed else "failed") for r in full.results]


def test_the_handout_grader_refuses_to_grade_a_missing_reference(venv_python, handout, tmp_path):
    done = subprocess.run([str(venv_python), "-m", "massspring.reference.cli", "grade", "--reference", "--scenes",
                           str(handout / "assets")], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 2 and "no reference solution" in done.stderr
