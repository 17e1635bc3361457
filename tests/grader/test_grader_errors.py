"""An internal grader error is never a grade: status error, no score, a non-zero exit, and the
next run grades the row again without --force."""
import csv

from massspring.grader.instructor.batch import EXIT_GRADER_ERROR, BatchOptions, run_batch
from massspring.grader.instructor.gradebook import make_row
from massspring.grader.sandbox import bwrap, launch
from massspring.grader.status import ERROR, GRADED
from tests.adversarial.build import add_corpus
from tests.grader.conftest import copy_scenes


def read_book(outdir):
    with open(outdir / "gradebook.csv", newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f)}


def test_an_error_row_has_no_score_at_all():
    row = make_row("alice", {"SpringForce": 35.0}, ERROR, "internal grader error: boom", 1.0)
    assert row["total"] == "" and row["SpringForce"] == "" and row["status"] == ERROR


def test_a_worker_that_cannot_start_is_an_error_row_and_is_regraded(tmp_path, monkeypatch, capsys):
    klass = tmp_path / "class"
    klass.mkdir()
    add_corpus("correct", klass)
    scenes = copy_scenes(tmp_path / "scenes", ["SpringTests/test00symplectic.xml"])
    options = BatchOptions(submissions=klass, outdir=tmp_path / "out", scenes=scenes, jobs=1, timeout=120,
                           memory_mb=1024, progress=False, os_sandbox=bwrap.available() is not None)
    # the grader's own worker dies before any student code runs (as when it cannot import numpy)
    monkeypatch.setattr(launch, "BOOT", "import sys\nsys.stderr.write('grader worker broken\\n')\nsys.exit(3)\n")
    assert run_batch(options) == EXIT_GRADER_ERROR
    row = read_book(options.outdir)["correct"]
    assert row["status"] == ERROR and row["total"] == "" and "grader worker broken" in row["reason"]
    assert "1 submission(s) were not graded because the grader itself failed" in capsys.readouterr().err

    monkeypatch.undo()
    assert run_batch(options) == 0  # no --force: the error row is graded again
    row = read_book(options.outdir)["correct"]
    assert row["status"] == GRADED and float(row["total"]) == 100.0
