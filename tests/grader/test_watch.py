"""grader.student.watch: ``massspring grade --watch`` regrades after a file write and says what changed."""
import shutil
import signal
import subprocess
import sys
import threading
import time

import pytest

from massspring.grader.status import FAILED, PASSED
from massspring.grader.student.watch import changes, fingerprint, wait_for_change

from tests.conftest import SUBMISSIONS
from tests.grader.conftest import copy_scenes

WAIT = 240  # seconds: a bound for one grading run on a loaded 2-core machine, never a measurement


class Lines:
    """The output of a process, read on a thread, waited on with a bound."""

    def __init__(self, stream):
        self.lines, self.stream = [], stream
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.stream:
            self.lines.append(line.rstrip("\n"))

    def wait_for(self, text: str, after: int = 0) -> int:
        deadline = time.monotonic() + WAIT
        while time.monotonic() < deadline:
            for i, line in enumerate(self.lines[after:], after):
                if text in line:
                    return i
            time.sleep(0.1)
        raise AssertionError(f"no line with {text!r} within {WAIT} s; output so far:\n" + "\n".join(self.lines[-40:]))


def start_watch(folder, scenes, *prefix):
    code = ("import sys\n" + "".join(prefix) + "from massspring.reference.cli import main\n"
            f"sys.exit(main(['grade', {str(folder)!r}, '--watch', '--scenes', {str(scenes)!r}, '--no-free-run']))\n")
    return subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


@pytest.mark.parametrize("how", ["installed", "polling"])
def test_watch_regrades_after_a_write_and_says_what_now_passes(tmp_path, how):
    if how == "installed":
        pytest.importorskip("watchfiles", reason="the watch extra is not installed")
    scenes = copy_scenes(tmp_path / "scenes", ["SpringTests/test00symplectic.xml"])
    folder = tmp_path / "sub"
    shutil.copytree(SUBMISSIONS / "spring_sign_flipped", folder)
    # without watchfiles importable the fallback polls the files' contents
    process = start_watch(folder, scenes, *(["sys.modules['watchfiles'] = None\n"] if how == "polling" else []))
    out = Lines(process.stdout)
    try:
        first = out.wait_for("first run:")
        assert "FAIL  SpringForce" in "\n".join(out.lines[:first])
        watching = out.wait_for("Ctrl-C stops", first)
        assert ("watchfiles" if how == "installed" else "polling") in out.lines[watching]
        shutil.copy(SUBMISSIONS / "correct" / "spring_force.py", folder / "spring_force.py")
        second = out.wait_for("since the last run:", watching)
        assert "spring_force.py changed" in "\n".join(out.lines[watching:second])
        assert "PASS  SpringForce" in "\n".join(out.lines[watching:second])
        passing = out.wait_for("now passing", second)
        for check in ("SpringForce check_hookes_law", "SpringForce SpringTests/test00symplectic"):
            assert check in out.lines[passing]
        assert "newly failing" not in "\n".join(out.lines[second:passing + 1])
        assert out.lines[second].endswith("-> 100.00")

        # half-way through an edit: a syntax error is a load failure, and watching goes on
        watching = out.wait_for("Ctrl-C stops", second)
        (folder / "spring_force.py").write_text("class SpringForce(:\n")
        third = out.wait_for("since the last run:", watching)
        report = "\n".join(out.lines[watching:third])
        assert "SyntaxError" in report and "FAIL  SpringForce" in report
        out.wait_for("SpringForce did not load this time", third)
        out.wait_for("Ctrl-C stops", third)
        process.send_signal(signal.SIGINT)
        assert process.wait(timeout=60) == 0
        out.wait_for("stopped watching", third)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def test_wait_for_change_polls_until_the_bytes_differ(tmp_path):
    shutil.copytree(SUBMISSIONS / "correct", tmp_path / "sub")
    folder = tmp_path / "sub"
    before = fingerprint(folder)

    def edit():
        time.sleep(0.3)
        (folder / "notes.txt").write_text("not a graded file")  # ignored
        target = folder / "drag_damping_force.py"
        target.write_bytes(target.read_bytes())  # saved unchanged: ignored
        time.sleep(0.5)
        target.write_text(target.read_text() + "\n# edited\n")
    thread = threading.Thread(target=edit)
    thread.start()
    started = time.monotonic()
    after = wait_for_change(folder, before, use_watchfiles=False)
    thread.join()
    assert time.monotonic() - started >= 0.8  # not before the real edit
    assert [name for name in after if after[name] != before[name]] == ["drag_damping_force.py"]


def test_changes_name_checks_now_passing_and_newly_failing():
    before = {("SpringForce", "check_a"): FAILED, ("SpringForce", "scene S/t0"): PASSED,
              ("SymplecticEuler", "check_b"): PASSED}
    after = {("SpringForce", "check_a"): PASSED, ("SpringForce", "scene S/t0"): FAILED,
             ("SymplecticEuler", "check_b"): PASSED}
    lines = changes(before, after, 50.0, 60.0)
    assert lines == ["since the last run: score 50.00 -> 60.00", "  now passing (1): SpringForce check_a",
                     "  newly failing (1): SpringForce S/t0"]
    unloaded = changes(before, {("SpringForce", "load"): FAILED, ("SymplecticEuler", "check_b"): PASSED}, 60.0, 30.0)
    assert unloaded[1:] == ["  newly failing (1): SpringForce load",
                            "  SpringForce did not load this time: its 2 checks were not run"]
    assert changes(before, before, 50.0, 50.0)[1:] == ["  no check changed"]
    assert changes(None, after, None, 60.0) == ["first run: 2 of 3 checks pass, score 60.00"]
