"""What no scheduling can beat: the student's own code in a grading, counted and timed per part.

A scene check calls the student's objects at every reference frame (one call per spring or
pair per frame, or one ``step`` per frame), and a verdict needs every frame. This script grades
the correct corpus submission in this process, one check after another, and reports per part:
how many calls the scene checks make into the student's code, the seconds spent inside them
(the ``evaluate`` loops of grader/worker/evaluate.py, which run nothing but the student's
methods), the seconds of the whole part (property checks, reference bookkeeping, comparison),
and the floor those imply on this machine's cores: the student's scene-check seconds shared
perfectly over the cores, plus a bare ``massspring grade --help`` process (interpreter and
imports). A target below the floor cannot be met without calling the student less often.

    python benchmarks/grading_floor.py
"""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ASSETS, REPO, OtherLoad, header  # noqa: E402

from massspring.grader import runner  # noqa: E402
from massspring.grader.oracle.scene_steps import LocalEvaluator  # noqa: E402
from massspring.grader.parallel import available_cores  # noqa: E402
from massspring.grader.worker.submission import load_submission  # noqa: E402

CORRECT = REPO / "tests" / "submissions" / "correct"
TARGETS = {"SpringForce": 1.5, "GravitationalForce": 1.5, "DragDampingForce": 1.5, "SymplecticEuler": 1.5,
           "all four": 3.0}


class TimedEvaluator(LocalEvaluator):
    """The local evaluator, adding up the seconds its frame loops (the student's calls) take."""

    def __init__(self, classes):
        super().__init__(classes)
        self.seconds = 0.0

    def _timed(self, frames):
        evaluate = frames.evaluate

        def timed(*args):
            start = time.perf_counter()
            try:
                return evaluate(*args)
            finally:
                self.seconds += time.perf_counter() - start
        frames.evaluate = timed
        return frames

    def force(self, component, run):
        return self._timed(super().force(component, run))

    def integrator(self, run):
        return self._timed(super().integrator(run))


def calls(task) -> int:
    """Calls into the student's code of one scene check that passes: one per object per frame."""
    spec = task.run.spec
    objects = {"SpringForce": len(spec.spring_k), "GravitationalForce": len(spec.gravitation_G),
               "DragDampingForce": len(spec.drag)}.get(task.component, 1)
    return objects * task.run.graded_steps


def start_up_seconds(rounds: int = 3) -> float:
    best = float("inf")
    for _ in range(rounds):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "massspring.reference.cli", "grade", "--help"], capture_output=True,
                       check=True)
        best = min(best, time.perf_counter() - start)
    return best


def main() -> int:
    header("Grading floor: the student's own code per part (correct submission, 48 public scenes)")
    cores = available_cores()
    submission = load_submission(CORRECT)
    runs, _ = runner.reference_runs(ASSETS)
    start_up = start_up_seconds()
    print(f"  {cores} cores; a bare `massspring grade --help` process takes {start_up:.2f} s\n")
    print(f"  {'part':<20} {'student calls':>13} {'in student':>10} {'whole part':>10} {'floor':>7}   target")
    totals = [0, 0.0, 0.0]
    with OtherLoad() as other:
        for part in [*runner.COMPONENT_NAMES, "all four"]:
            if part == "all four":
                count, student, whole = totals
            else:
                evaluator = TimedEvaluator(submission.classes)
                tasks = runner.plan(submission, runs, False, (part,))
                start = time.perf_counter()
                for task in tasks:
                    runner.execute(task, submission.classes[part], evaluator, submission.folder)
                whole = time.perf_counter() - start
                count = sum(calls(t) for t in tasks if t.kind == "scene")
                student = evaluator.seconds
                totals = [totals[0] + count, totals[1] + student, totals[2] + whole]
            floor = student / cores + start_up
            target = TARGETS[part]
            print(f"  {part:<20} {count:>13,} {student:>9.2f}s {whole:>9.2f}s {floor:>6.2f}s   <= {target:g} s "
                  f"{'reachable' if floor <= target else 'BELOW THE FLOOR'}")
    print(other.note())
    print("  floor = student seconds / cores + start-up; 'whole part' is one process, checks one after another")
    return 0


if __name__ == "__main__":
    sys.exit(main())
