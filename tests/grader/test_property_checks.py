"""The property checks against the submission corpus in tests/submissions/.

(a) the correct submission passes every check; (b) each broken submission fails one of its
expected checks with the expected message, and no check of another component fails;
(c) the unedited template raises NotImplementedError from every check.
"""
import hashlib
import json
from pathlib import Path

import pytest

from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.reference.contract import FILES
from massspring.grader.worker.submission import load_submission

ROOT = Path(__file__).resolve().parents[2]
SUBMISSIONS = ROOT / "tests" / "submissions"
TEMPLATE = ROOT / "student_template"
ALL_CHECKS = {**FORCE_CHECKS, **INTEGRATOR_CHECKS}
PAIRS = [(component, check) for component, checks in ALL_CHECKS.items() for check in checks]
PAIR_IDS = [f"{component}-{check.__name__}" for component, check in PAIRS]


def expected(name: str) -> dict:
    return json.loads((SUBMISSIONS / name / "expected.json").read_text())


CORPUS = sorted(p.name for p in SUBMISSIONS.iterdir() if (p / "expected.json").is_file())
BROKEN = [name for name in CORPUS if not expected(name).get("crash")]


def failures(cls, component: str) -> dict:
    """check name -> CheckFailed message, for every check of ``component`` that fails."""
    found = {}
    for check in ALL_CHECKS[component]:
        try:
            check(cls)
        except CheckFailed as exc:
            found[check.__name__] = exc.message
    return found


_by_source = {}


def failures_of_file(sub, component: str) -> dict:
    """failures(), remembered per file content: the corpus repeats the correct files a lot."""
    key = (component, hashlib.sha256((sub.folder / FILES[component]).read_bytes()).hexdigest())
    if key not in _by_source:
        _by_source[key] = failures(sub.classes[component], component)
    return _by_source[key]


@pytest.fixture(scope="module")
def correct():
    sub = load_submission(SUBMISSIONS / "correct")
    assert sub.errors == {}
    return sub


@pytest.mark.parametrize("component, check", PAIRS, ids=PAIR_IDS)
def test_correct_submission_passes(correct, component, check):
    check(correct.classes[component])


@pytest.mark.parametrize("name", BROKEN)
def test_broken_submission_is_caught(name):
    exp = expected(name)
    sub = load_submission(SUBMISSIONS / name)
    assert sub.errors == {}
    component = exp["component"]
    failed = failures(sub.classes[component], component)
    hits = [c for c in exp["checks"] if exp["message"] in failed.get(c, "")]
    assert hits, (f"{name}: none of {exp['checks']} failed with {exp['message']!r}; "
                  f"failures were {json.dumps(failed, indent=1)}")


@pytest.mark.parametrize("name", BROKEN)
def test_broken_submission_fails_no_other_component(name):
    exp = expected(name)
    sub = load_submission(SUBMISSIONS / name)
    for component in ALL_CHECKS:
        if component != exp["component"]:
            assert failures_of_file(sub, component) == {}, component


@pytest.mark.parametrize("component, check", PAIRS, ids=PAIR_IDS)
def test_template_is_not_implemented(component, check):
    sub = load_submission(TEMPLATE)
    assert sub.errors == {}
    with pytest.raises(NotImplementedError, match=rf"^{component}\.\w+: part \d of the mass-spring milestone"):
        check(sub.classes[component])


@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")
def test_nan_gradient_is_reported_as_failed_check():
    sub = load_submission(SUBMISSIONS / "returns_nan")
    failed = failures(sub.classes["SpringForce"], "SpringForce")
    assert any("put NaN into grad" in message for message in failed.values()), failed


def test_exception_in_student_method_propagates():
    sub = load_submission(SUBMISSIONS / "raises_in_method")
    with pytest.raises(AttributeError, match="masses"):
        INTEGRATOR_CHECKS["SymplecticEuler"][0](sub.classes["SymplecticEuler"])


def test_printing_submission_passes_every_check(capsys):
    sub = load_submission(SUBMISSIONS / "prints_megabytes")
    assert failures(sub.classes["SpringForce"], "SpringForce") == {}
    assert len(capsys.readouterr().out) >= 5_000_000  # it did print; the runner truncates


# --- the words of a failure: digits, hints, and what counts as "returned a new array" ---------

def test_numbers_are_shown_with_every_digit_that_matters():
    from massspring.grader.checks.strategies import fmt, off_by
    import numpy as np
    assert fmt((-0.2, 0.0)) == "(-0.2, 0)" and fmt(2.0) == "2"
    assert fmt(np.float32(-0.2)) == "-0.20000000298023224"  # a float32 result no longer prints as -0.2
    assert off_by((np.float32(-0.2), 0.0), (-0.2, 0.0)) == " (off by 2.98e-09)"


def test_a_hint_is_given_only_where_the_example_tells_the_mistakes_apart():
    from massspring.grader.checks.calls import diagnose
    # l = 2, l0 = 1: k (l - l0) l and k l are both 2k, so a force of 2k names no mistake
    k, l, l0 = 3.0, 2.0, 1.0
    alternatives = {"n is not normalised": k * (l - l0) * l, "the rest length is left out": k * l}
    assert diagnose(2 * k, alternatives, k) == ""
    l = 3.0  # now they differ
    alternatives = {"n is not normalised": k * (l - l0) * l, "the rest length is left out": k * l}
    assert diagnose(k * l, alternatives, k) == " It looks like the rest length is left out."
    assert diagnose(5.0, {"a mistake that gives the right value": 5.0}, 1.0, expected=5.0) == ""


def test_returning_grad_after_adding_in_place_is_not_a_mistake():
    import numpy as np
    from massspring.grader.checks.calls import call_add_gradient
    from massspring.grader.checks.check_failed import CheckFailed

    class ReturnsGrad:  # adds nothing here (a zero force) and returns the array it was given
        def add_gradient(self, x, v, m, grad):
            grad += 0.0 * v
            return grad

    class ReturnsNew:
        def add_gradient(self, x, v, m, grad):
            return grad + v

    x = v = m = np.ones(4)
    assert np.array_equal(call_add_gradient(ReturnsGrad(), "DragDampingForce", x, np.zeros(4), m), np.zeros(4))
    with pytest.raises(CheckFailed, match="returned a new array and left grad unchanged"):
        call_add_gradient(ReturnsNew(), "DragDampingForce", x, v, m)
