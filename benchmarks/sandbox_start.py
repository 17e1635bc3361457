"""What the OS sandbox costs: starting a worker and loading a submission, with bubblewrap and without.

Runs ``RemoteSubmission.start`` (spawn, numpy import, privilege drop, the four files loaded) on
the correct submission, alternating the two ways ROUNDS times so machine load hits both alike,
and prints the median of each and their ratio. ``python benchmarks/sandbox_start.py [ROUNDS]``
"""
from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from massspring.grader.sandbox import bwrap
from massspring.grader.sandbox.launch import Framework, Limits
from massspring.grader.sandbox.remote import RemoteSubmission

CORRECT = Path(__file__).resolve().parents[1] / "tests" / "submissions" / "correct"


def start_once(framework: Framework, os_sandbox: bool) -> float:
    started = time.perf_counter()
    session = RemoteSubmission(CORRECT, framework, Limits(), budget=120.0, slot=0, os_sandbox=os_sandbox)
    try:
        submission = session.start()
        assert len(submission.classes) == 4, submission.errors
        return time.perf_counter() - started
    finally:
        session.close()


def main(rounds: int = 7) -> None:
    if bwrap.available() is None:
        sys.exit(f"bubblewrap cannot start a sandbox here: {bwrap.INSTALL_HINT}")
    framework = Framework()
    try:
        times = {False: [], True: []}
        for _ in range(rounds):
            for os_sandbox in (False, True):
                times[os_sandbox].append(start_once(framework, os_sandbox))
    finally:
        framework.close()
    plain, boxed = statistics.median(times[False]), statistics.median(times[True])
    print(f"worker start + load, median of {rounds}: without bwrap {plain:.3f} s, with bwrap {boxed:.3f} s, "
          f"ratio {boxed / plain:.2f}, overhead {boxed - plain:+.3f} s per start")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 7)
