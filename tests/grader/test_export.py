"""grader.instructor.export: each layout parses with the csv module into its documented columns."""
import csv
import io

import pytest

from massspring.grader.instructor.export import CANVAS_COLUMNS, MOODLE_COLUMNS, PLAIN_COLUMNS, export
from massspring.grader.instructor.roster import read_roster
from massspring.reference.contract import COMPONENT_NAMES

from .synthetic_class import OVER_L, Synthetic, write_class


@pytest.fixture
def out(tmp_path):
    students = [Synthetic("alice"), Synthetic("carol", [OVER_L]),
                Synthetic("dan", scores={}, status="error", reason="internal grader error: boom"),
                Synthetic("zed")]  # zed is not on the roster
    roster = [("alice", "Smith, Alice", "alice@uni.edu"), ("carol", "=cmd()", "carol@uni.edu"), ("dan", "", ""),
              ("gwen", "Gwen", "gwen@uni.edu")]  # gwen did not submit
    return write_class(tmp_path / "out", students, roster)


def rows_of(text):
    return list(csv.reader(io.StringIO(text, newline="")))


def test_canvas(out):
    done = export(out, "canvas", read_roster(out / "roster.csv"), assignment="Milestone 2")
    rows = rows_of(done.text)
    assert rows[0] == [*CANVAS_COLUMNS, "Milestone 2"]
    assert rows[1] == ["Points Possible", "", "", "", "", "100"]
    assert rows[2:] == [["Smith, Alice", "", "alice", "alice@uni.edu", "", "100.00"],
                        ["'=cmd()", "", "carol", "carol@uni.edu", "", "75.00"],  # never read as a formula
                        ["dan", "", "dan", "", "", ""],  # the grader failed: no grade, not a zero
                        ["Gwen", "", "gwen", "gwen@uni.edu", "", ""]]  # missing: no grade
    assert done.left_out == ["zed"] and done.rows == 4


def test_moodle(out):
    done = export(out, "moodle", read_roster(out / "roster.csv"))
    rows = rows_of(done.text)
    assert rows[0] == [*MOODLE_COLUMNS, "Mass-spring milestone"]
    assert [r[0] for r in rows[1:]] == ["alice", "carol", "dan", "gwen"]
    assert {r[0]: r[3] for r in rows[1:]} == {"alice": "100.00", "carol": "75.00", "dan": "-", "gwen": "-"}
    assert rows[1][1:3] == ["alice@uni.edu", "Smith, Alice"]
    assert done.left_out == ["zed"]


def test_plain_csv_has_the_parts(out):
    done = export(out, "csv", read_roster(out / "roster.csv"))
    rows = list(csv.DictReader(io.StringIO(done.text, newline="")))
    assert list(rows[0]) == list(PLAIN_COLUMNS) and list(PLAIN_COLUMNS[4:8]) == list(COMPONENT_NAMES)
    by_id = {r["id"]: r for r in rows}
    assert set(by_id) == {"alice", "carol", "dan", "gwen", "zed"}  # nobody left out of the plain file
    assert by_id["carol"]["GravitationalForce"] == "0.00" and by_id["carol"]["SpringForce"] == "35.00"
    assert by_id["carol"]["total"] == "75.00" and by_id["gwen"]["status"] == "missing" and by_id["gwen"]["total"] == ""


def test_without_a_roster_every_submission_is_exported(out):
    rows = rows_of(export(out, "moodle").text)
    assert [r[0] for r in rows[1:]] == ["alice", "carol", "dan", "zed"] and rows[1][1] == ""


def test_unknown_format(out):
    with pytest.raises(ValueError, match="--format xls"):
        export(out, "xls")


def massspring(*args):
    import subprocess
    import sys
    from tests.grader.conftest import REPO
    return subprocess.run([sys.executable, "-m", "massspring.reference.cli", *map(str, args)], capture_output=True,
                          text=True, cwd=REPO, timeout=60)


def test_the_commands_write_files_and_refuse_a_folder_without_a_gradebook(out, tmp_path):
    done = massspring("export", out, "--format", "csv")
    assert done.returncode == 0 and "5 rows written" in done.stdout  # alice carol dan zed, and gwen from OUTDIR/roster.csv
    assert (out / "grades-csv.csv").is_file()
    done = massspring("export", out, "--format", "moodle")
    assert done.returncode == 0 and "left out 1 submission(s) not on the roster" in done.stderr and "zed" in done.stderr
    done = massspring("report", out)
    assert done.returncode == 0 and (out / "class-report.html").is_file()
    (tmp_path / "empty").mkdir()
    for command in (("report",), ("export", "--format", "csv")):
        done = massspring(command[0], tmp_path / "empty", *command[1:])
        assert done.returncode == 2 and "no gradebook.csv" in done.stderr and "Traceback" not in done.stderr
    done = massspring("export", out, "--format", "xls")
    assert done.returncode == 2 and "invalid choice" in done.stderr
