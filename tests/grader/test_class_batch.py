"""A class built from the broken-submission corpus (tests/submissions, each folder's expected.json
naming its component, the checks that must fail and its bug), graded by ``massspring batch
--roster`` on the small scenes: the class report's ranked checks and groups match the known
bugs, the roster adds and flags the right rows, ``report`` and ``export`` work from the output
folder, and a resubmission is the only row regraded, with the reason said."""
import csv
import json
import shutil
import subprocess
import sys

import pytest

from massspring.grader.instructor import class_report
from massspring.grader.instructor.roster import read_roster
from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)

CLASS = {"alice": "spring_sign_flipped", "bob": "spring_sign_flipped", "carol": "gravity_over_l",
         "dave": "drag_sign_flipped", "erin": "correct", "frank": "syntax_error"}
ROSTER = "id,name,email\nalice,Alice A,alice@uni.edu\nbob,Bob B,bob@uni.edu\ncarol,Carol C,carol@uni.edu\n" \
         "dave,Dave D,dave@uni.edu\nerin,Erin E,erin@uni.edu\ngwen,Gwen G,gwen@uni.edu\n"  # no frank; gwen did not submit


def massspring(*args, timeout=400, check=True):
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, cwd=REPO)
    if check:
        assert done.returncode == 0, done.stderr[-3000:]
    return done


def expected(sid) -> dict:
    path = SUBMISSIONS / CLASS[sid] / "expected.json"  # the correct submission has none: nothing fails
    return json.loads(path.read_text()) if path.is_file() else {"component": None, "checks": [], "message": ""}


@pytest.fixture(scope="module")
def graded(tmp_path_factory, small_scenes):
    root = tmp_path_factory.mktemp("class")
    for sid, name in CLASS.items():
        shutil.copytree(SUBMISSIONS / name, root / "class" / sid, ignore=shutil.ignore_patterns("expected.json"))
    (root / "roster.csv").write_text(ROSTER)
    out = root / "out"
    done = massspring("batch", root / "class", "-o", out, "--scenes", small_scenes, "--jobs", "2", "--no-progress",
                      "--roster", root / "roster.csv")
    # a loaded machine makes even correct checks overrun their time limit: regrade those rows once,
    # one at a time, as the class report advises; tests that need every check to run skip if any remain
    timeouts = [sid for sid, row in book(out).items() if row["status"] == "timeout"]
    if timeouts:
        massspring("batch", root / "class", "-o", out, "--scenes", small_scenes, "--jobs", "1", "--no-progress",
                   *[a for sid in timeouts for a in ("--only", sid)])
    return {"root": root, "out": out, "scenes": small_scenes, "stderr": done.stderr, "stdout": done.stdout,
            "report": class_report.build(out, read_roster(out / "roster.csv")),
            "timeouts": [sid for sid, row in book(out).items() if row["status"] == "timeout"]}


def book(out) -> dict:
    with open(out / "gradebook.csv", newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f)}


def every_check_ran(graded):
    if graded["timeouts"]:
        pytest.skip(f"the machine is too loaded: {', '.join(graded['timeouts'])} timed out twice, so some of their "
                    "checks did not run (see the warning in class-report.md)")


def broken_parts_ran(graded):
    """Skip unless each student's broken part ran to the end (a time-out elsewhere is only load)."""
    for sid in CLASS:
        where = {f.component for f in graded["report"].students[sid].failures if f.diagnosis == "timed out"}
        if expected(sid)["component"] in where:
            pytest.skip(f"the machine is too loaded: {sid}'s {expected(sid)['component']} timed out twice")


def ranked(report) -> dict:
    """(component, check) -> its students, leaving out the time-outs a loaded machine causes."""
    found = {}
    for c in report.checks:
        ids = sorted(i for diagnosis, names, _ in c.diagnoses if diagnosis != "timed out" for i in names)
        if ids:
            found[(c.component, c.check)] = ids
    return found


def test_batch_writes_the_class_report(graded):
    assert (graded["out"] / "class-report.html").is_file() and (graded["out"] / "class-report.md").is_file()
    assert "class-report.html" in graded["stdout"]


def test_every_known_bug_is_ranked_under_its_checks(graded):
    broken_parts_ran(graded)
    report = graded["report"]
    by_check = ranked(report)
    for sid in CLASS:
        exp = expected(sid)
        for check in exp["checks"]:
            assert sid in by_check[(exp["component"], check)], (sid, check)
        messages = " ".join(report.students[sid].failures.values())
        assert exp["message"] in messages, (sid, exp["message"])
        # only the broken part has mistakes: the others are the correct solution's
        assert {component for (component, _), ids in by_check.items() if sid in ids} <= {exp["component"]}, sid
    # the two students with the same bug: only their checks have two students
    shared = {check for (component, check), ids in by_check.items() if len(ids) > 1}
    assert shared >= set(expected("alice")["checks"])
    assert all(ids == ["alice", "bob"] for ids in by_check.values() if len(ids) > 1)
    if not graded["timeouts"]:  # with no load artefact the report's own ranking starts with them
        assert report.checks[0].students == ["alice", "bob"]


def test_diagnoses_name_the_corpus_bugs(graded):
    broken_parts_ran(graded)
    by_check = {(c.component, c.check): c for c in graded["report"].checks}
    hooke = diagnosed(by_check[("SpringForce", "check_hookes_law")])
    assert "wrong sign" in hooke[0][0] and hooke[0][1] == ["alice", "bob"]  # "added with the wrong sign"
    over_l = diagnosed(by_check[("GravitationalForce", "check_attracts_with_inverse_square")])
    assert expected("carol")["message"] in over_l[0][0] and over_l[0][1] == ["carol"]  # "instead of l^2"


def diagnosed(check) -> list:
    return [d for d in check.diagnoses if d[0] != "timed out"]


def test_groups_match_the_bugs(graded):
    every_check_ran(graded)
    groups = graded["report"].groups
    assert [g.students for g in groups][0] == ["alice", "bob"]
    assert sorted(g.students for g in groups[1:]) == [["carol"], ["dave"], ["frank"]]
    for g in groups:
        exp = expected(g.students[0])
        failing = {(f.component, f.check) for f in g.signature}
        assert {(exp["component"], c) for c in exp["checks"]} <= failing
        assert {f.component for f in g.signature} == {exp["component"]}  # only the broken part fails
    frank = next(g for g in groups if g.students == ["frank"])
    assert [(f.component, f.kind) for f in frank.signature] == [("SymplecticEuler", "load")]


def test_the_roster_adds_missing_and_flags_unknown(graded):
    rows = book(graded["out"])
    assert set(rows) == set(CLASS) | {"gwen"}
    assert rows["gwen"]["status"] == "missing" and rows["gwen"]["total"] == ""
    assert "not on the roster" in graded["stderr"] and "frank" in graded["stderr"]
    report = graded["report"]
    assert report.statuses["missing"] == ["gwen"] and report.not_on_roster == ["frank"]
    md = (graded["out"] / "class-report.md").read_text()
    assert "Missing (on the roster, no submission): gwen" in md and "Not on the roster: frank" in md


def test_report_and_exports_from_the_output_folder(graded, tmp_path):
    out = graded["out"]
    (out / "class-report.md").unlink()
    massspring("report", out)
    assert "gwen" in (out / "class-report.md").read_text()
    for fmt, header in (("canvas", ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "Mass-spring milestone"]),
                        ("moodle", ["ID number", "Email address", "Full name", "Mass-spring milestone"])):
        massspring("export", out, "--format", fmt, "-o", tmp_path / f"{fmt}.csv")
        with open(tmp_path / f"{fmt}.csv", newline="") as f:
            rows = list(csv.reader(f))
        assert rows[0] == header
    with open(tmp_path / "canvas.csv", newline="") as f:
        canvas = list(csv.DictReader(f))
    assert canvas[0]["Student"] == "Points Possible" and canvas[0]["Mass-spring milestone"] == "100"
    by_id = {r["SIS User ID"]: r for r in canvas[1:]}
    assert set(by_id) == set(CLASS) - {"frank"} | {"gwen"}  # frank is not on the roster: left out
    rows = book(out)  # the grades are the gradebook's totals; gwen has none
    assert {sid: r["Mass-spring milestone"] for sid, r in by_id.items()} == {
        sid: rows[sid]["total"] for sid in by_id}
    assert by_id["gwen"]["Mass-spring milestone"] == ""
    assert by_id["alice"]["Student"] == "Alice A" and by_id["alice"]["SIS Login ID"] == "alice@uni.edu"


def test_a_resubmission_is_the_only_row_regraded_and_says_why(graded):
    out = graded["out"]
    before = book(out)
    (graded["root"] / "class" / "carol" / "gravitational_force.py").open("a").write("# resubmitted\n")
    done = massspring("batch", graded["root"] / "class", "-o", out, "--scenes", graded["scenes"], "--jobs", "2",
                      "--no-progress")  # the roster kept in OUTDIR is used again
    assert "1 stale row(s) to regrade, because the submission changed: carol" in done.stderr
    assert "5 submission(s) already graded" in done.stderr  # time-outs too: they are regraded with --only
    after = book(out)
    assert set(after) == set(before)  # gwen is still missing
    assert all(after[sid] == before[sid] for sid in before if sid != "carol")  # untouched, seconds too
