"""The broken-submission corpus itself: well-formed, one bug per folder, enough of them."""
import json
from pathlib import Path

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.reference.contract import FILES

SUBMISSIONS = Path(__file__).resolve().parents[2] / "tests" / "submissions"
ALL_CHECKS = {**FORCE_CHECKS, **INTEGRATOR_CHECKS}
CRASHES = {"syntax_error", "wrong_class_name", "raises_in_method", "returns_nan", "endless_loop",
           "prints_megabytes"}


def corpus():
    for folder in sorted(SUBMISSIONS.iterdir()):
        if (folder / "expected.json").is_file():
            yield folder, json.loads((folder / "expected.json").read_text())


def test_expected_json_is_well_formed():
    for folder, exp in corpus():
        assert exp["component"] in FILES, folder.name
        assert isinstance(exp["message"], str) and exp["message"], folder.name
        assert isinstance(exp["bug"], str) and exp["bug"], folder.name
        names = {check.__name__ for check in ALL_CHECKS[exp["component"]]}
        assert set(exp["checks"]) <= names, (folder.name, set(exp["checks"]) - names)
        assert bool(exp["checks"]) != bool(exp.get("crash")), folder.name


def test_each_broken_submission_changes_only_its_component_file():
    """So every other component is byte-identical to the correct solution."""
    correct = SUBMISSIONS / "correct"
    for folder, exp in corpus():
        assert sorted(p.name for p in folder.glob("*.py")) == sorted(FILES.values()), folder.name
        changed = [f for f in FILES.values() if (folder / f).read_text() != (correct / f).read_text()]
        assert changed == [FILES[exp["component"]]], (folder.name, changed)


def test_corpus_is_big_enough():
    names = {folder.name: exp for folder, exp in corpus()}
    assert CRASHES <= {n for n, exp in names.items() if exp.get("crash")}
    broken = [n for n, exp in names.items() if not exp.get("crash")]
    assert len(broken) >= 18
    for component in FILES:  # every component has bugs to catch
        assert any(names[n]["component"] == component for n in broken), component


def test_the_adversarial_corpus_is_well_formed_and_covers_each_attack():
    """Each entry says the status it must get; the attacks of issue 12 are all there."""
    from massspring.grader.status import STATUSES
    from tests.adversarial.build import corpus as adversarial
    entries = adversarial()
    for name, exp in entries.items():
        assert exp["status"] in STATUSES and isinstance(exp["reason"], str) and exp["bug"], name
        assert exp.get("component", "SpringForce") in FILES, name
        if exp["status"] == "integrity" and "component" in exp:  # no points for the part involved
            assert "score" in exp and exp["score"] <= 100 - {"SpringForce": 35, "GravitationalForce": 25,
                                                            "DragDampingForce": 10, "SymplecticEuler": 30}[
                exp["component"]], name
    assert {"reads_solution_dirfd", "unhooks_gc", "uses_ctypes", "fork_caught", "signals_parent", "reads_proc_parent",
            "forges_deep_json", "forges_wrong_shape", "fills_disk", "odd_id_formula", "odd_id_gradebook",
            "odd_id_unicode"} <= set(entries)
    assert {exp["id"] for exp in entries.values() if "id" in exp} >= {"=2+3", "gradebook.csv"}
