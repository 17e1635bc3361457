"""Throughput of ``massspring batch``: a class of 200 submissions on all public scenes.

The class mixes correct submissions (40 %), the broken-submission corpus of tests/submissions
(50 %, cycled) and the adversarial corpus of tests/adversarial (10 %: endless loops, memory
and fork bombs, exits, integrity violations, bad archives), as folders and zips. It is graded
by the real command in a child process, with --jobs 2 unless told. Target: under 15 minutes
on 2 cores. Prints submissions per minute and the batch's own summary.

    python benchmarks/batch_throughput.py                 # 200 submissions, 2 jobs
    python benchmarks/batch_throughput.py -n 40 --jobs 2  # a quicker estimate
    python benchmarks/batch_throughput.py -n 40 --compare-pinning  # also the old way, in turns

``--compare-pinning`` grades the class twice more, the old way (grader and worker on any core,
MASSSPRING_NO_CPU_PIN=1) and the default (one core per grading), and prints the ratio.
"""
from __future__ import annotations

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

TARGET_SECONDS = 15 * 60


def build(folder: Path, count: int) -> Counter:
    from tests.adversarial.build import add_adversarial, add_corpus, corpus

    adversarial = sorted(corpus())
    broken = sorted(p.name for p in (REPO / "tests" / "submissions").iterdir()
                    if (p / "expected.json").is_file())
    kinds = Counter()
    n_adv = max(1, round(0.10 * count)) if count >= 10 else 0
    n_broken = round(0.50 * count)
    for i in range(n_adv):
        name = adversarial[i % len(adversarial)]
        staging = folder / f".adv{i}"
        staging.mkdir()
        add_adversarial(name, staging)
        for item in staging.iterdir():  # a unique id per copy
            target = folder / (f"adv{i:03d}_{item.name}")
            item.rename(target)
        staging.rmdir()
        kinds["adversarial"] += 1
    for i in range(n_broken):
        name = broken[i % len(broken)]
        staging = folder / f".bro{i}"
        staging.mkdir()
        add_corpus(name, staging, zipped=i % 3 == 0)
        for item in staging.iterdir():
            item.rename(folder / f"broken{i:03d}_{item.name}")
        staging.rmdir()
        kinds["broken"] += 1
    for i in range(count - n_adv - n_broken):
        staging = folder / f".ok{i}"
        staging.mkdir()
        add_corpus("correct", staging, zipped=i % 2 == 0)
        for item in staging.iterdir():
            item.rename(folder / f"correct{i:03d}_{item.name}")
        staging.rmdir()
        kinds["correct"] += 1
    return kinds


def grade_class(klass: Path, out: Path, args, env=None) -> tuple[float, subprocess.CompletedProcess]:
    """(wall seconds, the finished process) of one ``massspring batch`` of the class."""
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "batch", str(klass), "-o", str(out),
                           "--scenes", args.scenes, "--jobs", str(args.jobs), "--no-progress"],
                          cwd=REPO, capture_output=True, text=True, env={**os.environ, **(env or {})})
    return time.monotonic() - started, done


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", "--submissions", type=int, default=200)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--scenes", default=str(REPO / "assets"))
    parser.add_argument("--keep", metavar="DIR", help="build and grade in DIR and keep it")
    parser.add_argument("--compare-pinning", action="store_true",
                        help="time the old way (any core) beside the default (one core per grading)")
    args = parser.parse_args(argv)
    root = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="massspring-throughput-"))
    try:
        klass, out = root / "class", root / "out"
        shutil.rmtree(klass, ignore_errors=True)
        shutil.rmtree(out, ignore_errors=True)
        klass.mkdir(parents=True)
        kinds = build(klass, args.submissions)
        print(f"batch throughput: {args.submissions} submissions ({', '.join(f'{n} {k}' for k, n in kinds.items())}), "
              f"--jobs {args.jobs}, scenes {args.scenes}")
        seconds, done = grade_class(klass, out, args)
        if done.returncode != 0:
            print(done.stderr[-3000:])
            return 1
        print(done.stdout)
        with open(out / "gradebook.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == args.submissions, f"{len(rows)} rows for {args.submissions} submissions"
        rate = args.submissions / (seconds / 60)
        projected = 200 / rate * 60
        print(f"wall time {seconds:.1f} s: {rate:.1f} submissions per minute "
              f"(200 submissions: {projected / 60:.1f} min; target < {TARGET_SECONDS // 60} min: "
              f"{'PASS' if projected < TARGET_SECONDS else 'MISS'})")
        if args.compare_pinning:
            times = {}
            for way, env in (("any core (old)", {"MASSSPRING_NO_CPU_PIN": "1"}), ("one core (default)", {})):
                shutil.rmtree(out, ignore_errors=True)
                times[way], _ = grade_class(klass, out, args, env)
                print(f"{way}: {times[way]:.1f} s")
            old, new = times.values()
            print(f"one core / any core: {new / old:.2f}")
        return 0
    finally:
        if not args.keep:
            shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
