"""Running a student's code without letting it take the grader down.

``guarded(fn, limit)`` runs ``fn`` with a time limit, with the student's printing captured
(and truncated), and turns whatever goes wrong into an :class:`Outcome`: passed, failed (a
broken contract), not implemented yet, crashed (an exception, with the line of the student's
file), or timed out.

The limit (:class:`TimeLimit`) measures the student's work, not the machine's load: CPU time
(by default this process's, ``time.process_time``; a sandboxed submission passes a clock that
adds its worker's CPU time), with a generous wall-clock backstop that only catches code that
sleeps or blocks. The same code gets the same grade on an idle machine and on one whose cores
are all busy. The clocks are read by a SIGALRM ticker every ``TICK`` seconds, so it needs the
main thread on a POSIX system; elsewhere checks simply run without a limit. A grading run that
must survive hostile code (``os._exit``, memory bombs) runs each submission in its own process
instead (RLIMIT_CPU there); see the instructor tools.
"""
from __future__ import annotations

import contextlib
import signal
import threading
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.worker.submission import CappedText

from massspring.grader.status import CRASHED, FAILED, NOT_IMPLEMENTED, PASSED, TIMED_OUT


CPU, WALL = "cpu", "wall"  # which limit ended a check
WALL_CLOCK_MARK = "wall-clock backstop"  # in a time-out's words: the machine's doing, so graded again
TICK = 0.25  # seconds between looks at the clocks
WALL_FACTOR = 12.0  # a limit given as a number of CPU seconds gets this many times as much wall-clock time


@dataclass(frozen=True)
class TimeLimit:
    """CPU seconds for the student's work, and wall-clock seconds as a backstop against sleeping."""

    cpu: float
    wall: float

    @classmethod
    def of(cls, limit) -> "TimeLimit | None":
        if limit is None or isinstance(limit, TimeLimit):
            return limit
        return cls(float(limit), WALL_FACTOR * float(limit))

    def words(self, kind: str) -> str:
        if kind == CPU:
            return f"did not finish within its CPU time limit of {self.cpu:g} s"
        return (f"did not finish within the {WALL_CLOCK_MARK} of {self.wall:g} s of real time (its CPU time "
                f"stayed under {self.cpu:g} s: the code sleeps or waits, or the machine was overloaded)")


class CheckTimeout(BaseException):
    """Raised inside a check when its time is up (a BaseException: ``except Exception`` in
    student code does not swallow it); ``kind`` is CPU or WALL."""

    def __init__(self, kind: str = CPU):
        super().__init__(kind)
        self.kind = kind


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
    timeout: str | None = None  # CPU or WALL: which time limit ended it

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


@contextlib.contextmanager
def _limited(limit: TimeLimit | None, cpu_clock):
    """Raise CheckTimeout in the main thread once ``cpu_clock`` has advanced by ``limit.cpu``
    or the wall clock by ``limit.wall``, whichever comes first."""
    usable = limit and hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if not usable:
        yield
        return
    cpu0, wall0 = cpu_clock(), time.monotonic()

    def tick(signum, frame):
        if cpu_clock() - cpu0 > limit.cpu:
            raise CheckTimeout(CPU)
        if time.monotonic() - wall0 > limit.wall:
            raise CheckTimeout(WALL)

    previous = signal.signal(signal.SIGALRM, tick)
    signal.setitimer(signal.ITIMER_REAL, TICK, TICK)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def guarded(fn, limit: TimeLimit | float | None = 10.0, folder: Path | None = None, quiet: bool = False,
            cpu_clock=time.process_time) -> Outcome:
    """Run ``fn()`` (which raises CheckFailed on a broken property) and report how it went.

    ``limit``: a TimeLimit, or CPU seconds (with WALL_FACTOR times that of wall-clock time).
    ``cpu_clock``: the CPU seconds of what runs the student's code (this process by default).
    ``quiet`` (hidden scenes): what the student's code printed and the text of its exceptions
    are left out, since either could carry the hidden scene's states.
    """
    limit = TimeLimit.of(limit)
    out = CappedText()
    started = time.perf_counter()
    stop = False
    timeout = None
    try:
        with _limited(limit, cpu_clock), contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            fn()
        status, message = PASSED, ""
    except SubmissionProcessError as exc:
        status, message, stop = exc.status, exc.message, True
    except CheckTimeout as exc:
        timeout = exc.kind
        status, message = TIMED_OUT, (f"{limit.words(exc.kind)}; look for an endless loop "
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
    return Outcome(status, message, output, time.perf_counter() - started, stop, timeout)
