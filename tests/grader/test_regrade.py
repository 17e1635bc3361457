"""grader.instructor.regrade: which rows are stale, and the reason said for each."""
import json

import pytest

from massspring.grader.instructor import archive, gradebook, regrade
from tests.adversarial.build import add_corpus
from tests.grader.conftest import copy_scenes


@pytest.fixture
def setup(tmp_path):
    klass = tmp_path / "class"
    klass.mkdir()
    for sid in ("alice", "bob"):
        add_corpus("correct", klass)
        (klass / "correct").rename(klass / sid)
    scenes = copy_scenes(tmp_path / "scenes", ["SpringTests/test00symplectic.xml", "InertiaTests/test00symplectic.xml"])
    out = tmp_path / "out"
    entries = archive.discover(klass)[0]
    plan = regrade.plan(entries, {}, out, scenes)
    for e in entries:  # graded now, as batch records it
        gradebook.student_folder(out, e.id).mkdir(parents=True)
        (gradebook.student_folder(out, e.id) / "results.json").write_text(json.dumps(
            {"extra_data": {"status": "graded", "digest": archive.content_digest(e), "grading": plan.fingerprint}}))
    out.mkdir(exist_ok=True)
    regrade.record(out, plan)
    rows = {e.id: {"id": e.id, "status": "graded", "reason": ""} for e in entries}
    return {"class": klass, "scenes": scenes, "out": out, "rows": rows, "plan": plan}


def reasons(setup):
    entries = archive.discover(setup["class"])[0]
    return regrade.plan(entries, setup["rows"], setup["out"], setup["scenes"]).reasons


def test_nothing_changed_nothing_is_stale(setup):
    assert set(setup["plan"].reasons.values()) == {regrade.NOT_GRADED_YET}  # before: nothing graded
    assert reasons(setup) == {"alice": None, "bob": None}


def test_a_resubmission(setup):
    (setup["class"] / "bob" / "spring_force.py").open("a").write("# again\n")
    assert reasons(setup) == {"alice": None, "bob": "because the submission changed"}


def test_changed_added_and_removed_scenes_are_named(setup):
    scene = setup["scenes"] / "SpringTests/test00symplectic.xml"
    scene.write_text(scene.read_text().replace('k="', 'k="2'))
    (setup["scenes"] / "InertiaTests/test00symplectic.xml").rename(setup["scenes"] / "InertiaTests/test01symplectic.xml")
    why = reasons(setup)
    assert why["alice"] == why["bob"] == ("because the scenes changed (SpringTests/test00symplectic.xml changed; "
                                          "InertiaTests/test01symplectic.xml added; "
                                          "InertiaTests/test00symplectic.xml removed)")


def test_weights_and_grader_changes(setup, monkeypatch):
    monkeypatch.setattr(regrade, "grader_version", lambda: "massspring 9.9, code abc")
    assert reasons(setup)["alice"].startswith("because the grader changed (massspring ")
    assert reasons(setup)["alice"].endswith("-> massspring 9.9, code abc)")
    data = json.loads((gradebook.student_folder(setup["out"], "alice") / "results.json").read_text())
    data["extra_data"]["grading"] = {**data["extra_data"]["grading"], "weights": "older", "grader": "massspring 9.9, code abc"}
    (gradebook.student_folder(setup["out"], "alice") / "results.json").write_text(json.dumps(data))
    assert reasons(setup)["alice"] == "because the weights changed"


def test_rows_the_grader_failed_on_and_old_results(setup):
    setup["rows"]["alice"].update(status="error", reason="internal grader error: KeyError")
    data = json.loads((gradebook.student_folder(setup["out"], "bob") / "results.json").read_text())
    data["extra_data"]["grading"] = "0123abcd"  # a batch from before grading was recorded by part
    (gradebook.student_folder(setup["out"], "bob") / "results.json").write_text(json.dumps(data))
    why = reasons(setup)
    assert why["alice"] == "because the grader failed on it last time"
    assert "before batch recorded" in why["bob"]


def test_describe_groups_rows_by_reason(setup):
    plan = regrade.Plan({}, {}, {"a": "because the weights changed", "b": "because the weights changed", "c": None,
                                 "d": regrade.NOT_GRADED_YET})
    assert plan.describe() == ["2 stale row(s) to regrade, because the weights changed: a, b",
                               "1 submission(s) not graded yet: d"]


def test_the_grading_code_digest_leaves_out_what_no_grade_depends_on(tmp_path, monkeypatch):
    from massspring.reference import package
    for rel in ("grader/checks/force_checks.py", "grader/instructor/export.py", "reference/render/plot.py",
                "reference/integrators.py"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text("x = 1\n")
    monkeypatch.setattr(package, "root", lambda: tmp_path)
    first = regrade.code_digest()
    (tmp_path / "grader/instructor/export.py").write_text("x = 2\n")
    (tmp_path / "reference/render/plot.py").write_text("x = 2\n")
    assert regrade.code_digest() == first  # the report, exports and pictures grade nothing
    (tmp_path / "reference/integrators.py").write_text("x = 2\n")
    second = regrade.code_digest()
    assert second != first
    (tmp_path / "grader/checks/force_checks.py").write_text("x = 2\n")
    assert regrade.code_digest() != second
