"""grader.submission.load_submission: isolation, error messages, captured output."""
import shutil
import sys
from pathlib import Path

import pytest

from massspring.reference.contract import FILES
from massspring.grader.worker.submission import OUTPUT_LIMIT, load_submission

SUBMISSIONS = Path(__file__).resolve().parents[2] / "tests" / "submissions"


@pytest.fixture
def folder(tmp_path):
    """A writable copy of the correct submission."""
    dest = tmp_path / "student"
    shutil.copytree(SUBMISSIONS / "correct", dest)
    return dest


def test_correct_submission_loads_all_four_classes():
    sub = load_submission(SUBMISSIONS / "correct")
    assert sub.errors == {}
    assert sorted(sub.classes) == sorted(FILES)
    assert all(cls.__name__ == name for name, cls in sub.classes.items())


def test_syntax_error_names_file_and_line():
    folder = SUBMISSIONS / "syntax_error"
    lines = (folder / "symplectic_euler.py").read_text().splitlines()
    line = next(n for n, text in enumerate(lines, 1) if text.strip() == "def step(self, scene, dt)")
    sub = load_submission(folder)
    message = sub.errors["SymplecticEuler"]
    assert f"symplectic_euler.py line {line}" in message and "SyntaxError" in message
    assert "SymplecticEuler" not in sub.classes
    assert sorted(sub.classes) == ["DragDampingForce", "GravitationalForce", "SpringForce"]


def test_wrong_class_name_says_what_was_found():
    sub = load_submission(SUBMISSIONS / "wrong_class_name")
    message = sub.errors["GravitationalForce"]
    assert "gravitational_force.py" in message
    assert "no class named GravitationalForce" in message and "GravityForce" in message
    assert len(sub.classes) == 3


def test_missing_file(folder):
    (folder / "drag_damping_force.py").unlink()
    sub = load_submission(folder)
    assert "drag_damping_force.py is missing" in sub.errors["DragDampingForce"]
    assert len(sub.classes) == 3


def test_import_error_names_file_and_line(folder):
    (folder / "spring_force.py").write_text("import numpy as np\nimport scipy_that_is_not_there\n")
    sub = load_submission(folder)
    message = sub.errors["SpringForce"]
    assert "spring_force.py line 2" in message and "ModuleNotFoundError" in message


def test_exception_and_exit_at_import_are_contained(folder):
    (folder / "spring_force.py").write_text("x = 1\n\nraise ValueError('boom')\n")
    (folder / "symplectic_euler.py").write_text("import sys\nsys.exit(3)\n")
    sub = load_submission(folder)
    assert "spring_force.py line 3: ValueError" in sub.errors["SpringForce"]
    assert "boom" in sub.errors["SpringForce"]
    assert "symplectic_euler.py line 2: SystemExit" in sub.errors["SymplecticEuler"]


def test_name_that_is_not_a_class(folder):
    (folder / "spring_force.py").write_text("def SpringForce(endpoints, k, l0, b=0.0):\n    pass\n")
    assert "SpringForce is a function, expected a class" in load_submission(folder).errors["SpringForce"]


def test_import_output_is_captured_and_truncated(folder, capsys):
    (folder / "drag_damping_force.py").write_text(
        "import sys\nprint('y' * 100000)\nprint('err', file=sys.stderr)\n" + (
            SUBMISSIONS / "correct" / "drag_damping_force.py").read_text())
    sub = load_submission(folder)
    out = sub.output["DragDampingForce"]
    assert out.startswith("y" * 100) and len(out) < OUTPUT_LIMIT + 100
    assert "more characters not shown" in out
    assert capsys.readouterr().out == ""
    assert "DragDampingForce" in sub.classes


def test_two_submissions_never_share_modules(folder):
    (folder / "drag_damping_force.py").write_text(
        "class DragDampingForce:\n    WHO = 'copy'\n    def __init__(self, b):\n        self.b = b\n")
    first = load_submission(SUBMISSIONS / "correct")
    second = load_submission(folder)
    again = load_submission(SUBMISSIONS / "correct")
    assert second.classes["DragDampingForce"].WHO == "copy"
    assert not hasattr(first.classes["DragDampingForce"], "WHO")
    modules = {sub.classes["SpringForce"].__module__ for sub in (first, second, again)}
    assert len(modules) == 3 and all(name in sys.modules for name in modules)
    assert "spring_force" not in sys.modules
