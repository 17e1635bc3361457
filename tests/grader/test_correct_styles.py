"""Correct submissions written in other styles (tests/submissions_correct_styles/) get full marks
and not one warning: no failed check, no message, no printed output, no free-run note."""
from pathlib import Path

import pytest

from massspring.grader.runner import grade
from massspring.grader.worker.submission import load_submission

STYLES = Path(__file__).resolve().parents[1] / "submissions_correct_styles"
NAMES = sorted(p.name for p in STYLES.iterdir() if p.is_dir())


def test_the_corpus_has_several_styles():
    assert len(NAMES) >= 3


@pytest.mark.parametrize("name", NAMES)
def test_a_correct_style_scores_100_with_no_warnings(name, small_runs):
    submission = load_submission(STYLES / name)
    assert submission.errors == {}
    report = grade(submission, small_runs)
    assert [(r.component, r.name, r.outcome.message) for r in report.results if not r.outcome.passed] == []
    assert [(r.name, r.outcome.message) for r in report.results if r.outcome.message] == []
    assert [(r.name, r.outcome.output) for r in report.results if r.outcome.output] == []
    assert report.score == pytest.approx(100.0)
    # the one note allowed is the summary that every free run stayed within round-off
    assert [n for n in report.notes if "as close to the reference as round-off allows" not in n] == []
