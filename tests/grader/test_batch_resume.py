"""A killed ``massspring batch`` resumes to the gradebook of one that was not killed, keeping the
rows it had finished; a row the wall-clock backstop ended is graded again, a CPU time-out is not."""
import json
import signal
import subprocess
import sys
import time

import pytest

from tests.adversarial.build import add_corpus, build_class
from tests.grader.conftest import REPO, copy_scenes
from tests.grader.test_batch import read_book, run_batch, without_seconds

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)


def test_a_killed_batch_resumes_to_the_same_gradebook(tmp_path, small_scenes):
    klass = tmp_path / "class"
    klass.mkdir()
    for name in ("spring_sign_flipped", "drag_sign_flipped", "syntax_error"):
        add_corpus(name, klass, zipped=name == "drag_sign_flipped")
    run_batch(klass, "-o", tmp_path / "full", "--scenes", small_scenes, "--jobs", "2")
    cmd = [sys.executable, "-m", "massspring.reference.cli", "batch", str(klass), "-o", str(tmp_path / "killed"),
           "--scenes", str(small_scenes), "--jobs", "1", "--no-progress"]
    process = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    book = tmp_path / "killed" / "gradebook.csv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and process.poll() is None:
        if book.is_file() and len(book.read_text().splitlines()) >= 3:  # two rows finished
            break
        time.sleep(0.1)
    assert process.poll() is None, "the batch finished before it could be killed"
    process.send_signal(signal.SIGKILL)
    process.wait()
    partial = read_book(tmp_path / "killed")
    assert len(partial) == 2
    run_batch(klass, "-o", tmp_path / "killed", "--scenes", small_scenes, "--jobs", "2")

    assert without_seconds(read_book(tmp_path / "killed")) == without_seconds(read_book(tmp_path / "full"))
    for sid in partial:  # finished rows were kept, not regraded
        assert read_book(tmp_path / "killed")[sid]["seconds"] == partial[sid]["seconds"]


def test_a_row_ended_by_the_wall_clock_backstop_is_graded_again(tmp_path):
    """CPU time-outs are the submission's doing and stay; the wall-clock backstop's are the
    machine's (or a sleep's), so the next run grades such a row again."""
    from massspring.grader.checks.guard import WALL_CLOCK_MARK
    from massspring.grader.instructor import archive, gradebook, regrade
    from massspring.grader.status import GRADED, TIMEOUT

    klass = tmp_path / "class"
    build_class(klass, adversarial=(), normal=("correct",))
    entries, _ = archive.discover(klass)
    entry = next(e for e in entries if e.id == "correct")
    scenes = copy_scenes(tmp_path / "scenes", ["SpringTests/test00symplectic.xml"])
    out = tmp_path / "out"
    plan = regrade.plan([entry], {}, out, scenes)
    gradebook.student_folder(out, entry.id).mkdir(parents=True)
    (gradebook.student_folder(out, entry.id) / gradebook.RESULTS).write_text(json.dumps(
        {"extra_data": {"digest": archive.content_digest(entry), "grading": plan.fingerprint}}))

    def why(status, reason):
        return regrade.why(entry, gradebook.make_row(entry.id, {}, status, reason, 1.0), out, plan, {})
    assert why(GRADED, "") is None
    assert why(TIMEOUT, "SpringForce: check_hookes_law did not finish within its CPU time limit") is None
    assert "wall-clock" in why(TIMEOUT, f"the submission ran past the {WALL_CLOCK_MARK} of 1200 s")
