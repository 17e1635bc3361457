"""The grader's property checks as parametrised pytest tests, for a course's CI.

    pytest tests/grader/test_submission_checks.py --submission path/to/student

Each test id names the component and the check, e.g. ``SpringForce-check_newtons_third_law``.
Without --submission the checks run against tests/submissions/correct, which must pass all.
"""
import pytest

from massspring.grader.runner import PROPERTY_CHECKS
from massspring.grader.worker.submission import load_submission
from tests.conftest import SUBMISSIONS

CASES = [(component, check) for component, checks in PROPERTY_CHECKS.items() for check in checks]


@pytest.fixture(scope="module")
def submission(request):
    return load_submission(request.config.getoption("--submission") or SUBMISSIONS / "correct")


@pytest.mark.parametrize("component,check", CASES, ids=[f"{c}-{k.__name__}" for c, k in CASES])
def test_property(submission, component, check):
    if component in submission.errors:
        pytest.fail(submission.errors[component])
    check(submission.classes[component], component)
