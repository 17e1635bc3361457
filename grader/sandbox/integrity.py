"""The integrity policy: a part whose code tried a refused operation gets no points.

A refusal (grader.worker.confine's records, read by grader.sandbox.remote) taints the part it
came from. ``void_tainted`` turns every result of a tainted part into a failure whose message
says, in plain words, what was tried and where, so the feedback and results.json say the same
as the gradebook's reason; the other parts keep their scores.
"""
from __future__ import annotations

from massspring.grader.checks.guard import Outcome
from massspring.grader.status import FAILED


def plain_words(component: str, reason: str) -> str:
    return (f"no points for {component}: the grading sandbox refused an operation that graded code may not do "
            f"({reason}). Submissions may compute with numpy only: no processes, signals, network, ctypes, files "
            "outside their own folder, or the grader's own objects.")


def void_tainted(report, tainted: dict) -> None:
    """Zero the results of each component in ``tainted`` (component -> reason), in place."""
    for r in report.results:
        reason = tainted.get(r.component)
        if reason is not None:
            r.outcome = Outcome(FAILED, plain_words(r.component, reason), r.outcome.output, r.outcome.seconds)
