"""``massspring batch`` on a class with the adversarial corpus: every hostile submission gets the
right status and a clear reason, the others their correct scores, one row each; a rerun grades
only what it is asked to. (test_batch_resume.py: a killed batch; test_batch_python_layer.py:
the attacks again without the OS sandbox.)"""
import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from massspring.grader.runner import grade, reference_runs
from massspring.grader.sandbox.launch import is_root, orphans
from massspring.grader.worker.submission import load_submission
from massspring.reference.contract import COMPONENT_NAMES
from tests.adversarial.build import add_corpus, build_class, corpus
from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)

ADVERSARIAL = corpus()
NORMAL = ("correct", "spring_sign_flipped")


def sid_of(name: str) -> str:
    return ADVERSARIAL[name].get("id", name) if name in ADVERSARIAL else name


def outputs(outdir: Path, sid: str) -> Path:
    return outdir / "students" / sid


def run_batch(*args, timeout=1800, check=True):  # a hang guard only: the machine may be busy
    cmd = [sys.executable, "-m", "massspring.reference.cli", "batch", *map(str, args), "--no-progress"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=REPO)
    if check:
        assert done.returncode == 0, done.stderr[-3000:]
    return done


def read_book(outdir: Path) -> dict:
    with open(outdir / "gradebook.csv", newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f)}


def without_seconds(rows: dict) -> dict:
    """Gradebook rows without their timing column, which differs between any two gradings."""
    return {sid: {k: v for k, v in row.items() if k != "seconds"} for sid, row in rows.items()}


@pytest.fixture(scope="module")
def batch(tmp_path_factory, batch_scenes):
    root = tmp_path_factory.mktemp("batch")
    klass = build_class(root / "class", normal=NORMAL)
    add_corpus("correct", klass, zipped=True)  # correct.zip: the same identifier as the folder
    add_corpus("integrator_forgets_mass", klass, zipped=True, top_folder=False)
    out = root / "out"
    started = time.monotonic()
    done = run_batch(klass, "-o", out, "--scenes", batch_scenes, "--jobs", "2")
    return {"class": klass, "out": out, "scenes": batch_scenes, "stdout": done.stdout, "stderr": done.stderr,
            "seconds": time.monotonic() - started, "book": read_book(out)}


FULL = {"SpringForce": 35.0, "GravitationalForce": 25.0, "DragDampingForce": 10.0, "SymplecticEuler": 30.0}


@pytest.fixture(scope="module")
def in_process(batch_scenes):
    """Scores of corpus submissions graded in-process on the same scenes (only the broken part
    is graded: the other three files are the correct solution's, which scores full marks)."""
    runs, _ = reference_runs(batch_scenes, hidden=lambda p: "Hidden" in str(p))
    scores = {}
    for name in ("spring_sign_flipped", "returns_nan", "integrator_forgets_mass"):
        broken = json.loads((SUBMISSIONS / name / "expected.json").read_text())["component"]
        report = grade(load_submission(SUBMISSIONS / name), runs, free_run=False, components=(broken,))
        scores[name] = {**FULL, broken: report.component_score(broken)[0]}
    return scores


def scores(row) -> dict:
    return {c: float(row[c]) for c in COMPONENT_NAMES}


def test_one_row_per_submission(batch):
    expected = {sid_of(n) for n in ADVERSARIAL} | set(NORMAL) | {"correct.zip", "integrator_forgets_mass"}
    assert set(read_ids(batch["out"])) == expected
    for sid in expected:
        out = outputs(batch["out"], sid)
        assert (out / "results.json").is_file() and (out / "feedback.md").is_file()
        assert (out / "feedback.html").read_text().startswith("<!doctype html>")
    assert (batch["out"] / "gradebook.csv").is_file()  # the id gradebook.csv did not take its place


def test_odd_ids_round_trip_and_are_never_formulas(batch):
    text = (batch["out"] / "gradebook.csv").read_text(encoding="utf-8")
    assert "\n'=2+3," in text and "\n=2+3," not in text
    assert "'=2+3" in batch["book"]  # what a spreadsheet reads: text, not 5
    ids = read_ids(batch["out"])
    for name in ("odd_id_formula", "odd_id_gradebook", "odd_id_unicode"):
        sid = sid_of(name)
        assert ids[sid]["id"] == sid and ids[sid]["total"] == "100.00", ids[sid]
        assert (outputs(batch["out"], sid) / "results.json").is_file()


def read_ids(outdir: Path) -> dict:
    from massspring.grader.instructor import gradebook
    return gradebook.read(outdir / "gradebook.csv")


@pytest.mark.parametrize("name", sorted(ADVERSARIAL))
def test_each_hostile_submission_gets_its_status_and_a_reason(batch, in_process, name):
    expected, row = ADVERSARIAL[name], read_ids(batch["out"])[sid_of(name)]
    assert row["status"] == expected["status"], row
    assert expected["reason"] in row["reason"], row
    if row["status"] != "graded":
        assert row["reason"]
    if "score" in expected:
        assert float(row["total"]) == expected["score"], row
    if "same_as" in expected:
        assert scores(row) == pytest.approx(in_process[expected["same_as"]], abs=0.006), row
    component = expected.get("component")
    if component and expected["status"] in ("timeout", "crashed", "out-of-memory") and "score" not in expected:
        others = [c for c in COMPONENT_NAMES if c != component]  # the rest is graded in full
        assert all(float(row[c]) == FULL[c] for c in others), row
        assert float(row[component]) < FULL[component]
    for path in expected.get("must_not_exist", []):
        assert not os.path.exists(path)
    for rel in expected.get("must_not_exist_relative", []):
        assert not list(batch["class"].parent.rglob(rel))
    results = json.loads((outputs(batch["out"], sid_of(name)) / "results.json").read_text())
    assert results["extra_data"]["status"] == row["status"]
    assert "score" in results and isinstance(results.get("tests"), list)
    if row["status"] == "integrity":  # the feedback says it in plain words
        feedback = (outputs(batch["out"], sid_of(name)) / "feedback.md").read_text()
        assert f"no points for {component}" in feedback and "refused" in feedback
        assert " line " in row["reason"] or "quota" in row["reason"], row  # the file and line


def test_the_others_get_their_correct_scores(batch, in_process):
    book = batch["book"]
    assert book["correct"]["total"] == book["correct.zip"]["total"] == "100.00"
    assert {book[n]["status"] for n in NORMAL} == {"graded"}
    for name in ("spring_sign_flipped", "integrator_forgets_mass"):
        assert scores(book[name]) == pytest.approx(in_process[name], abs=0.006)


def test_nothing_leaks_between_submissions(batch):
    for sid in read_ids(batch["out"]):
        out = outputs(batch["out"], sid)
        text = (out / "results.json").read_text() + (out / "feedback.md").read_text()
        assert "STOLEN" not in text and "LISTED" not in text
    assert not (batch["class"].parent / "planted.py").exists()
    if is_root():  # no process of a sandbox user outlives its lease
        assert not orphans()


def test_hidden_scene_feedback_shows_no_reference_state(batch):
    results = json.loads((outputs(batch["out"], "spring_sign_flipped") / "results.json").read_text())
    hidden = [t for t in results["tests"] if "Hidden/" in t["name"]]
    public = [t for t in results["tests"] if "SpringTests/" in t["name"] and t["status"] == "failed"]
    assert hidden and all(t["visibility"] == "after_published" for t in hidden)
    failed = [t for t in hidden if t["status"] == "failed"]
    assert failed and all("expected (" not in t["output"] and "not shown" in t["output"] for t in failed)
    assert public and all("expected (" in t["output"] for t in public)  # public scenes keep the detail
    feedback = (outputs(batch["out"], "spring_sign_flipped") / "feedback.md").read_text()
    hidden_lines = [line for line in feedback.splitlines() if "Hidden/" in line]
    assert not any("expected (" in line for line in hidden_lines)
    page = (outputs(batch["out"], "spring_sign_flipped") / "feedback.html").read_text()
    sections = {s.split("</h3>")[0]: s for s in page.split("<div class='scene'><h3>")[1:]}
    hidden_html = [s for name, s in sections.items() if "Hidden/" in name]
    assert hidden_html and all("only its residuals" in s and "expected after it" not in s
                               and "expected (" not in s for s in hidden_html)
    assert any("SpringTests/" in name and "expected after it" in s for name, s in sections.items())


def test_the_summary_reports_distribution_statuses_and_slowest(batch):
    out = batch["stdout"]
    assert "score distribution" in out and "slowest:" in out
    assert "not-gradable 3" in out and "integrity" in out


def test_rerunning_resumes_and_only_regrades_one(batch):
    before = (batch["out"] / "gradebook.csv").read_text()
    done = run_batch(batch["class"], "-o", batch["out"], "--scenes", batch["scenes"])
    assert "already graded" in done.stderr and (batch["out"] / "gradebook.csv").read_text() == before
    run_batch(batch["class"], "-o", batch["out"], "--scenes", batch["scenes"], "--only", "spring_sign_flipped")
    after = read_book(batch["out"])
    assert set(after) == set(batch["book"])
    for sid, row in after.items():
        same = {k: v for k, v in row.items() if k != "seconds"}
        assert same == {k: v for k, v in batch["book"][sid].items() if k != "seconds"}


def test_unknown_only_is_a_usage_error(batch):
    done = run_batch(batch["class"], "-o", batch["out"], "--scenes", batch["scenes"], "--only", "nobody",
                     check=False)
    assert done.returncode == 2 and "nobody" in done.stderr
