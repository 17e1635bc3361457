"""Running a student's code without letting it take the grader down.

``guarded(fn, limit)`` runs ``fn`` with a wall-clock limit, with the student's printing
captured (and truncated), and turns whatever goes wrong into an :class:`Outcome`: passed,
failed (a broken contract), not implemented yet, crashed (an exception, with the line of the
student's file), or timed out. The time limit is a SIGALRM timer, so it needs the main
thread on a POSIX system; elsewhere checks simply run without a limit. A grading run that
must survive hostile code (``os._exit``, memory bombs) runs each submission in its own
process instead; see the instructor tools.
"""
from __future__ import annotations

import contextlib
import signal
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from .check_failed import CheckFailed
from .submission import CappedText

PASSED, FAILED, NOT_IMPLEMENTED, CRASHED, TIMED_OUT = "passed", "failed", "not implemented", "crashed", "timed out"


class CheckTimeout(BaseException):
    """Raised inside a check when its time is up (a BaseException: ``except Exception`` in
    student code does not swallow it)."""


@dataclass
class Outcome:
    status: str
    message: str = ""
    output: str = ""  # what the student's code printed (truncated)
    seconds: float = 0.0

    @property
    def passed(self) -> bool:
        return self.status == PASSED


def _student_frame(exc: BaseException, folder: Path | None) -> str:
    """' (spring_force.py line 12)' for the deepest frame in the student's folder."""
    if folder is None:
        return ""
    where = ""
    for frame in traceback.extract_tb(exc.__traceback__):
        try:
            if Path(frame.filename).resolve().is_relative_to(folder):
                where = f" ({Path(frame.filename).name} line {frame.lineno}: {frame.line})"
        except (OSError, ValueError):
            continue
    return where


@contextlib.contextmanager
def _alarm(limit: float | None):
    usable = limit and hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if not usable:
        yield
        return

    def expire(signum, frame):
        raise CheckTimeout()

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def guarded(fn, limit: float | None = 10.0, folder: Path | None = None) -> Outcome:
    """Run ``fn()`` (which raises CheckFailed on a broken property) and report how it went."""
    out = CappedText()
    started = time.perf_counter()
    try:
        with _alarm(limit), contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            fn()
        status, message = PASSED, ""
    except CheckTimeout:
        status, message = TIMED_OUT, (f"did not finish within {limit:g} s; look for an endless loop "
                                      "or work that grows with every call")
    except CheckFailed as exc:
        status, message = FAILED, exc.message
    except NotImplementedError as exc:
        status, message = NOT_IMPLEMENTED, f"not implemented yet: {exc}" if str(exc) else "not implemented yet"
    except RecursionError as exc:
        status, message = CRASHED, f"RecursionError: {exc}{_student_frame(exc, folder)}"
    except (Exception, SystemExit, KeyboardInterrupt) as exc:
        # A KeyboardInterrupt here was raised by student code: a real Ctrl-C goes to the
        # grader's own SIGINT handling (see runner.interruptible).
        status = CRASHED
        message = f"raised {type(exc).__name__}: {exc}{_student_frame(exc, folder)}"
    return Outcome(status, message, out.getvalue(), time.perf_counter() - started)
