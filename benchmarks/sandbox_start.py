"""What the OS sandbox costs, and what keeping the grader and its worker on one core saves.

1. Starting a worker and loading a submission (``RemoteSubmission.start``: spawn, numpy
   import, privilege drop, the four files loaded), with bubblewrap and without.
2. Every property check of the correct submission through a sandboxed worker (about 3,900
   round trips), with the grader and its worker on one core (the default) and on any core
   (the old way, ``MASSSPRING_NO_CPU_PIN=1``).

Each pair alternates ROUNDS times so machine load hits both alike; prints medians and ratios.
``python benchmarks/sandbox_start.py [ROUNDS]``
"""
from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.sandbox import bwrap
from massspring.grader.sandbox.launch import NO_PIN_ENV, Framework, Limits
from massspring.grader.sandbox.remote import RemoteSubmission

CORRECT = Path(__file__).resolve().parents[1] / "tests" / "submissions" / "correct"
CHECKS = {**FORCE_CHECKS, **INTEGRATOR_CHECKS}


def start_once(framework: Framework, os_sandbox: bool) -> float:
    started = time.perf_counter()
    session = RemoteSubmission(CORRECT, framework, Limits(), budget=120.0, slot=0, os_sandbox=os_sandbox)
    try:
        submission = session.start()
        assert len(submission.classes) == 4, submission.errors
        return time.perf_counter() - started
    finally:
        session.close()


def checks_once(framework: Framework, pinned: bool) -> tuple[float, float]:
    """(wall seconds, CPU seconds of grader and worker) for every property check, sandboxed."""
    if pinned:
        os.environ.pop(NO_PIN_ENV, None)
    else:
        os.environ[NO_PIN_ENV] = "1"
    session = RemoteSubmission(CORRECT, framework, Limits(), budget=120.0, slot=0, os_sandbox=True)
    try:
        submission = session.start()
        wall, cpu = time.perf_counter(), session.cpu_clock()
        for component, checks in CHECKS.items():
            for check in checks:
                check(submission.classes[component])
        return time.perf_counter() - wall, session.cpu_clock() - cpu
    finally:
        session.close()
        os.environ.pop(NO_PIN_ENV, None)


def main(rounds: int = 7) -> None:
    if bwrap.available() is None:
        sys.exit(f"bubblewrap cannot start a sandbox here: {bwrap.INSTALL_HINT}")
    framework = Framework()
    try:
        times = {False: [], True: []}
        checks = {False: [], True: []}
        for _ in range(rounds):
            for os_sandbox in (False, True):
                times[os_sandbox].append(start_once(framework, os_sandbox))
            for pinned in (False, True):
                checks[pinned].append(checks_once(framework, pinned))
    finally:
        framework.close()
    plain, boxed = statistics.median(times[False]), statistics.median(times[True])
    print(f"worker start + load, median of {rounds}: without bwrap {plain:.3f} s, with bwrap {boxed:.3f} s, "
          f"ratio {boxed / plain:.2f}, overhead {boxed - plain:+.3f} s per start")
    (any_wall, any_cpu), (one_wall, one_cpu) = ([statistics.median(x) for x in zip(*checks[p])] for p in (False, True))
    print(f"all {sum(map(len, CHECKS.values()))} property checks through the sandbox, median of {rounds}: "
          f"any core {any_wall:.2f} s wall ({any_cpu:.2f} s CPU), one core {one_wall:.2f} s wall "
          f"({one_cpu:.2f} s CPU); one core / any core: {one_wall / any_wall:.2f} wall, {one_cpu / any_cpu:.2f} CPU")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 7)
