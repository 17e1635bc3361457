"""Time to write the class report (OUTDIR/class-report.html and .md) of a 200-submission class.

The output folder is synthetic (tests/grader/synthetic_class.py: gradebook.csv and one
results.json per student, made by the grader's own to_gradescope), each results.json as large
as a real one graded on every public scene: all property checks and every public scene for each
of the four parts (about 230 tests). A third of the class is correct; the rest carry the known
mistakes of the corpus, some crash and some time out. Target: under 2 s after grading ends.

    python benchmarks/class_report.py           # 200 submissions
    python benchmarks/class_report.py -n 1000
"""
from __future__ import annotations

import argparse
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ASSETS, best_time, header

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.instructor import class_report
from massspring.grader.runner import find_scenes
from tests.grader.synthetic_class import CRASH, HOOKE_OTHER, NO_MASS, OVER_L, WRONG_SIGN, Synthetic, write_class

TARGET = 2.0


def synthetic_class(outdir: Path, n: int) -> Path:
    rng = random.Random(14)
    checks = {c: [f.__name__ for f in fns] for c, fns in {**FORCE_CHECKS, **INTEGRATOR_CHECKS}.items()}
    names = [str(Path(p).relative_to(ASSETS).with_suffix("")) for p in find_scenes(ASSETS)]
    scenes = {c: names for c in checks}
    mistakes = [[WRONG_SIGN], [OVER_L], [NO_MASS], [HOOKE_OTHER], [WRONG_SIGN, OVER_L]]
    students = []
    for i in range(n):
        kind = rng.random()
        finished = 1000.0 + 20 * i
        if kind < 0.33:
            students.append(Synthetic(f"s{i:04d}", seconds=rng.uniform(30, 60), finished=finished))
        elif kind < 0.92:
            students.append(Synthetic(f"s{i:04d}", rng.choice(mistakes), seconds=rng.uniform(30, 60), finished=finished))
        elif kind < 0.96:
            students.append(Synthetic(f"s{i:04d}", [CRASH], status="crashed", seconds=5, finished=finished))
        else:
            students.append(Synthetic(f"s{i:04d}", [WRONG_SIGN], status="timeout", seconds=300, finished=finished))
    return write_class(outdir, students, checks=checks, scenes=scenes)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=200, help="submissions (default: %(default)s)")
    args = parser.parse_args()
    header(f"class report of {args.n} submissions")
    with tempfile.TemporaryDirectory() as tmp:
        out = synthetic_class(Path(tmp) / "out", args.n)
        size = sum(p.stat().st_size for p in out.rglob("results.json"))
        print(f"output folder: {args.n} results.json, {size / 1e6:.1f} MB in all")
        inside = best_time(lambda: class_report.write(out), repeats=5)
        report = class_report.build(out)
        print(f"in the process (class_report.write, best of 5): {inside:.3f} s   "
              f"[{'PASS' if inside < TARGET else 'MISS'}: target < {TARGET:g} s]")
        walls, cpus = [], []
        for _ in range(3):
            before, started = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
            subprocess.run([sys.executable, "-m", "massspring.reference.cli", "report", str(out)], check=True,
                           capture_output=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            walls.append(time.perf_counter() - started)
            cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        wall, cpu = statistics.median(walls), statistics.median(cpus)
        print(f"`massspring report OUT` as a whole process (median of 3): {wall:.3f} s wall, {cpu:.3f} s CPU "
              f"(the wall time on an idle machine)   [{'PASS' if wall < TARGET else 'MISS'}: target < {TARGET:g} s]")
        print(f"report: {len(report.checks)} failing checks, {len(report.scenes)} failing scenes, "
              f"{len(report.groups)} groups; page {(out / class_report.HTML).stat().st_size / 1e3:.0f} kB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
