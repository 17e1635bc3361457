"""Running a student's code without letting it take the grader down.

``guarded(fn, limit)`` runs ``fn`` with a wall-clock (or CPU-time) limit, with the student's printing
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

from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.worker.submission import CappedText

from massspring.grader.status import CRASHED, FAILED, NOT_IMPLEMENTED, PASSED, TIMED_OUT


class CheckTimeout(BaseException):
    """Raised inside a check when its time is up (a BaseException: ``except Exception`` in
    student code does not swallow it)."""


class StudentBaseException(BaseException):
    """Base of stand-ins for a SystemExit or KeyboardInterrupt that student code raised in the
    sandbox: reported like the real ones, without their effect on the grader."""


class SubmissionProcessError(BaseException):
    """The sandboxed process running the student's code failed as a whole (it ended, broke
    the protocol, or used up its time): the check gets ``status`` and ``message``, and the
    component's other checks are not run. A BaseException, so hypothesis does not shrink on it."""

    def __init__(self, status: str, message: str):
        super().__init__(message)
        self.status, self.message = status, message


@dataclass
class Outcome:
    status: str
    message: str = ""
    output: str = ""  # what the student's code printed (truncated)
    seconds: float = 0.0
    stop: bool = False  # the component's remaining checks are not run (its process failed)

    @property
    def passed(self) -> bool:
        return self.status == PASSED


def _student_frame(exc: BaseException, folder: Path | None) -> str:
    """' (spring_force.py line 12)' for the deepest frame in the student's folder."""
    remote = getattr(exc, "student_where", None)  # an exception re-raised from the sandbox
    if remote is not None:
        return remote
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


WALL_BACKSTOP = 10.0  # with a CPU-time limit, wall time may reach this many times it (sleeping code)


@contextlib.contextmanager
def _alarm(limit: float | None, cpu: bool = False):
    """A CheckTimeout after ``limit`` seconds: of wall time, or with ``cpu`` of this process's CPU
    time (so a busy machine does not time a check out), plus a wall-time backstop."""
    usable = limit and hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if not usable:
        yield
        return

    def expire(signum, frame):
        raise CheckTimeout()

    timers = [(signal.SIGALRM, signal.ITIMER_REAL, limit * (WALL_BACKSTOP if cpu else 1.0))]
    if cpu:
        timers.append((signal.SIGPROF, signal.ITIMER_PROF, limit))
    previous = [signal.signal(sig, expire) for sig, _, _ in timers]
    for _, timer, seconds in timers:
        signal.setitimer(timer, seconds)
    try:
        yield
    finally:
        for (sig, timer, _), handler in zip(timers, previous):
            signal.setitimer(timer, 0)
            signal.signal(sig, handler)


def guarded(fn, limit: float | None = 10.0, folder: Path | None = None, quiet: bool = False,
            cpu: bool = False) -> Outcome:
    """Run ``fn()`` (which raises CheckFailed on a broken property) and report how it went.

    ``cpu``: ``limit`` counts this process's CPU time (student code running here), not wall
    time, so the verdict does not depend on what else the machine runs.

    ``quiet`` (hidden scenes): what the student's code printed and the text of its exceptions
    are left out, since either could carry the hidden scene's states.
    """
    out = CappedText()
    started = time.perf_counter()
    stop = False
    try:
        with _alarm(limit, cpu), contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            fn()
        status, message = PASSED, ""
    except SubmissionProcessError as exc:
        status, message, stop = exc.status, exc.message, True
    except CheckTimeout:
        status, message = TIMED_OUT, (f"did not finish within {limit:g} s; look for an endless loop "
                                      "or work that grows with every call")
    except CheckFailed as exc:
        status, message = FAILED, exc.message
    except NotImplementedError as exc:
        status, message = NOT_IMPLEMENTED, f"not implemented yet: {exc}" if str(exc) and not quiet else "not implemented yet"
    except RecursionError as exc:
        status, message = CRASHED, f"RecursionError{'' if quiet else f': {exc}'}{_student_frame(exc, folder)}"
    except (Exception, SystemExit, KeyboardInterrupt, StudentBaseException) as exc:
        # A KeyboardInterrupt here was raised by student code: a real Ctrl-C goes to the
        # grader's own SIGINT handling (see runner.interruptible).
        status = CRASHED
        message = f"raised {type(exc).__name__}{'' if quiet else f': {exc}'}{_student_frame(exc, folder)}"
    output = "" if quiet else out.getvalue()
    return Outcome(status, message, output, time.perf_counter() - started, stop)
