"""The instructor commands are registered and reject bad input with status 2."""
import subprocess
import sys

import pytest

from massspring.reference.cli import COMMAND_MODULES, build_parser
from tests.grader.conftest import REPO


def massspring(*args):
    return subprocess.run([sys.executable, "-m", "massspring.reference.cli", *map(str, args)], capture_output=True, text=True,
                          cwd=REPO, timeout=60)


def test_the_commands_are_registered():
    assert "massspring.grader.instructor.cli" in COMMAND_MODULES
    choices = build_parser()._subparsers._group_actions[0].choices
    assert {"batch", "handout", "gradescope", "grade", "simulate"} <= set(choices)


@pytest.mark.parametrize("command,words", [("batch", ["--jobs", "--timeout", "--memory", "--force", "--only"]),
                                           ("handout", ["OUTDIR"]), ("gradescope", ["OUTZIP", "AUTOGRADER_ROOT"])])
def test_help_describes_the_options(command, words):
    done = massspring(command, "--help")
    assert done.returncode == 0 and all(w in done.stdout for w in words)


def test_bad_folders_and_values_are_usage_errors(tmp_path):
    done = massspring("batch", tmp_path / "nope", "-o", tmp_path / "out")
    assert done.returncode == 2 and "no such folder" in done.stderr
    done = massspring("batch", tmp_path, "-o", tmp_path / "out", "--jobs", "0")
    assert done.returncode == 2 and "--jobs" in done.stderr
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("")
    done = massspring("handout", tmp_path / "full")
    assert done.returncode == 2 and "not empty" in done.stderr
