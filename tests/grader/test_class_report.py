"""grader.instructor.class_report on synthetic output folders: every expected number is worked out
by hand from the class written in each test (see synthetic_class)."""
import pytest

from massspring.grader.instructor import class_report
from massspring.grader.instructor.class_report import Failure, diagnosis_of
from massspring.grader.instructor.roster import read_roster

from .synthetic_class import CRASH, HOOKE_OTHER, NO_MASS, OVER_L, WRONG_SIGN, Synthetic, write_class


@pytest.fixture
def klass(tmp_path):
    students = [Synthetic("a1", [WRONG_SIGN]), Synthetic("a2", [WRONG_SIGN]), Synthetic("a3", [WRONG_SIGN]),
                Synthetic("b1", [HOOKE_OTHER]), Synthetic("c1", [OVER_L]), Synthetic("c2", [OVER_L]),
                Synthetic("d1", [NO_MASS, WRONG_SIGN]),
                Synthetic("e1", [CRASH], status="crashed", reason="ended its process"),
                Synthetic("f1"), Synthetic("f2"),
                Synthetic("z1", scores={}, status="not-gradable", reason="not a zip", results=False)]
    roster = [("a1", "Ada One", "a1@x.org"), ("a2", "", ""), ("a3", "", ""), ("b1", "", ""), ("c1", "", ""),
              ("c2", "", ""), ("d1", "", ""), ("e1", "", ""), ("f1", "", ""), ("z1", "", ""), ("m1", "Mo", "m@x.org")]
    return write_class(tmp_path / "out", students, roster)  # f2 is not on the roster, m1 did not submit


def test_diagnoses_come_from_the_checks_messages():
    assert diagnosis_of(WRONG_SIGN[2]) == "the force has the wrong sign"
    assert diagnosis_of(NO_MASS[2]) == "the mass is left out (v + dt F)"  # a bracket, then the full stop
    assert diagnosis_of(HOOKE_OTHER[2]) == ""
    assert diagnosis_of(CRASH[2]) == "raised ZeroDivisionError"
    assert diagnosis_of("did not finish within 5 s; look for an endless loop") == "timed out"
    assert diagnosis_of("not implemented yet: SpringForce.energy is part 1") == "not implemented yet"
    # a file that does not load (grader/worker/submission.py's messages)
    assert diagnosis_of("symplectic_euler.py line 8: SyntaxError: expected ':': def step(self, scene, dt); this part "
                        "scores 0") == "SyntaxError"
    assert diagnosis_of("spring_force.py line 3: NameError while importing: name 'np' is not defined; this part "
                        "scores 0") == "raised NameError while importing"
    assert diagnosis_of("spring_force.py is missing from /x/alice; this part scores 0") == "the file is missing"
    assert diagnosis_of("spring_force.py defines no class named SpringForce (it defines Spring); this part "
                        "scores 0") == "no class named SpringForce"


def test_score_distributions(klass):
    report = class_report.build(klass)
    total = report.distributions[0]
    # scored: a1-a3, b1 65 (no spring), c1 c2 75 (no gravity), d1 35, e1 90 (no drag), f1 f2 100;
    # z1 (not-gradable) has no grade
    assert total.name == "total" and total.out_of == 100
    assert sorted(total.values) == [35, 65, 65, 65, 65, 75, 75, 90, 100, 100]
    assert total.mean == pytest.approx(73.5) and total.median == pytest.approx(70.0)
    assert (total.full, total.zero) == (2, 0)
    assert total.bins == [0, 0, 0, 1, 0, 0, 4, 2, 0, 3]
    spring = {d.name: d for d in report.distributions}["SpringForce"]
    assert spring.out_of == 35 and (spring.full, spring.zero) == (5, 5) and spring.bins[0] == 5 and spring.bins[9] == 5


def test_failing_checks_are_ranked_by_students_with_their_diagnoses(klass):
    checks = class_report.build(klass).checks
    assert [(c.component, c.check, c.students) for c in checks] == [
        ("SpringForce", "check_hookes_law", ["a1", "a2", "a3", "b1", "d1"]),
        ("GravitationalForce", "check_attracts_with_inverse_square", ["c1", "c2"]),
        ("DragDampingForce", "check_drag_opposes_velocity", ["e1"]),  # ties: in the components' order
        ("SymplecticEuler", "check_matches_update_rule", ["d1"])]
    hooke = checks[0]
    assert [(d, ids) for d, ids, _ in hooke.diagnoses] == [("the force has the wrong sign", ["a1", "a2", "a3", "d1"]),
                                                          ("", ["b1"])]
    assert hooke.diagnoses[1][2] == HOOKE_OTHER[2]  # one student's own message when no diagnosis matched
    assert checks[2].diagnoses[0][0] == "raised ZeroDivisionError"


def test_students_are_grouped_by_identical_mistakes_largest_first(klass):
    groups = class_report.build(klass).groups
    assert [g.students for g in groups] == [["a1", "a2", "a3"], ["c1", "c2"], ["b1"], ["d1"], ["e1"]]
    assert groups[0].signature == (Failure("SpringForce", "check_hookes_law", "property", "the force has the wrong sign"),)
    assert len(groups[3].signature) == 2  # d1: two mistakes, a group of its own


def test_failing_scenes_are_ranked_apart(klass):
    scenes = class_report.build(klass).scenes
    assert (scenes[0].check, scenes[0].students) == ("scene SpringTests/test00symplectic", ["a1", "a2", "a3", "b1", "d1"])


def test_status_counts_and_the_roster(klass):
    report = class_report.build(klass, read_roster(klass / "roster.csv"))
    counts = {s: len(ids) for s, ids in report.statuses.items()}
    assert counts == {"graded": 9, "timeout": 0, "out-of-memory": 0, "crashed": 1, "integrity": 0,
                      "not-gradable": 1, "error": 0, "missing": 1}
    assert report.statuses["missing"] == ["m1"] and report.not_on_roster == ["f2"]
    assert report.students["a1"].name == "Ada One"
    without = class_report.build(klass)
    assert without.statuses["missing"] == [] and without.not_on_roster == [] and not without.roster_used


def test_a_results_json_from_another_run_is_not_counted(tmp_path):
    out = write_class(tmp_path / "out", [Synthetic("a1", [WRONG_SIGN], status="timeout", results_status="graded"),
                                         Synthetic("a2", [WRONG_SIGN])])
    report = class_report.build(out)
    assert report.checks[0].students == ["a2"]
    assert any("a1" in note for note in report.notes)


def test_time_outs_that_ran_together_while_little_else_finished_are_a_cluster(tmp_path):
    graded = [Synthetic(f"g{i:02d}", seconds=20, finished=1000 + 50 * i) for i in range(20)]  # up to t = 1950
    # three time-outs while rows kept finishing (7 of the 10 rows finishing in 1000..1320): students' loops
    busy = [Synthetic(f"t{i}", status="timeout", seconds=300, finished=1300 + 10 * i) for i in range(3)]
    # four that ran together at 2000..2400 when nothing else finished: the machine was loaded
    loaded = [Synthetic(f"u{i}", status="timeout", seconds=300, finished=f) for i, f in
              enumerate((2300, 2310, 2320, 2400))]
    untimed = [Synthetic("v0", status="timeout", seconds=300, results=False)]
    report = class_report.build(write_class(tmp_path / "out", graded + busy + loaded + untimed))
    assert [(c.ids, c.start, c.end, c.finished_meanwhile) for c in report.clusters] == [
        (["u0", "u1", "u2", "u3"], 2000, 2400, 4)]
    assert report.untimed_timeouts == ["v0"]
    assert [s.id for s in report.slowest[:3]] == ["t0", "t1", "t2"]  # 300 s each, in id order


def test_written_report_names_the_rows_to_regrade(tmp_path):
    loaded = [Synthetic(f"u{i}", status="timeout", seconds=300, finished=2300 + i) for i in range(3)]
    out = write_class(tmp_path / "out", loaded + [Synthetic("ok", seconds=5, finished=100)])
    class_report.write(out)
    md = (out / "class-report.md").read_text()
    assert "--only u0 --only u1 --only u2" in md and "machine load" in md
    assert "--only u0" in (out / "class-report.html").read_text()


def test_time_outs_back_to_back_in_every_slot_are_one_cluster(tmp_path):
    # two slots, each grading time-out after time-out: the next starts 0.5 s after the last ends
    outs = [Synthetic(f"u{i}", status="timeout", seconds=50, finished=1050 + 50.5 * (i // 2)) for i in range(4)]
    later = [Synthetic(f"g{i}", seconds=20, finished=2000 + 30 * i) for i in range(5)]
    report = class_report.build(write_class(tmp_path / "out", outs + later))
    assert [(c.ids, c.start, c.end) for c in report.clusters] == [(["u0", "u1", "u2", "u3"], 1000, 1100.5)]
