"""Every status name the grader uses, defined once: a check's outcome and a submission's status.

A check's outcome (``Outcome.status``) is one of CHECK_OUTCOMES. A submission's status (the
gradebook's ``status`` column, the sandbox's incidents) is one of STATUSES:

- graded: everything ran; the score may still be low;
- timeout, out-of-memory: the submission hit a limit;
- crashed: it ended (or tried to end) its process, or broke the protocol;
- integrity: it tried something the sandbox refuses (the solution, other files, processes, ...);
- not-gradable: the archive itself was unusable;
- error: the grader itself failed. Never a grade: no score, and the next run grades it again;
- missing: on the roster (``batch --roster``), but no submission was found. No score.

The worker (inside the sandbox) imports this module too: it depends on nothing.
"""

# a check's outcome
PASSED, FAILED, NOT_IMPLEMENTED, CRASHED, TIMED_OUT = "passed", "failed", "not implemented", "crashed", "timed out"
CHECK_OUTCOMES = (PASSED, FAILED, NOT_IMPLEMENTED, CRASHED, TIMED_OUT)

# a submission's status
GRADED, TIMEOUT, OUT_OF_MEMORY, INTEGRITY, NOT_GRADABLE, ERROR, MISSING = (
    "graded", "timeout", "out-of-memory", "integrity", "not-gradable", "error", "missing")
STATUSES = (GRADED, TIMEOUT, OUT_OF_MEMORY, CRASHED, INTEGRITY, NOT_GRADABLE, ERROR, MISSING)
PRECEDENCE = (ERROR, INTEGRITY, OUT_OF_MEMORY, TIMEOUT, CRASHED)  # the status of a submission with several incidents
REGRADED = (ERROR,)  # statuses the next run grades again without --force



class InternalError(Exception):
    """The grader itself failed (not the submission): the row gets status ``error`` and no score."""


def internal_reason(exc: BaseException) -> str:
    return f"internal grader error: {type(exc).__name__}: {exc}"


# what the worker's confinement records (a refused operation, or one that means cheating)
REFUSED = "refused"
