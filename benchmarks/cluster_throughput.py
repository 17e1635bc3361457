"""Overhead of ``massspring batch --cluster``: the local pool against a dask LocalCluster.

Builds a small class (by default 24 submissions: 18 copies of tests/submissions/correct and 6
broken ones, as folders) and grades it on the small scene set of the instructor-tool tests
(tests/grader/conftest.py SMALL_SCENES), each time by the real command in a child process,
into a fresh output folder:

1. local mode, ``--jobs 2``;
2. ``--cluster ADDRESS`` on a ``distributed.LocalCluster(n_workers=2, processes=True,
   threads_per_worker=1)`` started here, same machine;
3. the same cluster, a class of 1 submission: the cluster's fixed start-up cost (start the
   command, reference runs, connect, version check, scatter, one submission).

Prints a table (seconds, submissions per minute), the per-submission overhead the cluster adds,
and the estimated break-even for classes of 200 and 2000 with the simple model

    local time   = N * t_local / 2                       (t_local: core-seconds per submission)
    cluster time = fixed + N * (t_local + overhead) / cores

The first cluster batch runs on cold workers (each worker makes its work folder once), as a
real cluster's first batch does. The 1-submission batch runs first, so it pays that too.

    python benchmarks/cluster_throughput.py            # about a minute on 2 cores
    python benchmarks/cluster_throughput.py -n 48
"""
from __future__ import annotations

import argparse
import csv
import math
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

SUBMISSIONS = REPO / "tests" / "submissions"
# quickly failing broken submissions (no endless loops: they would only measure --timeout)
BROKEN = ("spring_sign_flipped", "drag_only_x", "gravity_repulsive", "integrator_force_sign",
          "explicit_euler", "damping_ignores_b")
CLASS_SIZES = (200, 2000)


def build_class(folder: Path, count: int) -> None:
    folder.mkdir(parents=True)
    n_broken = min(len(BROKEN), count // 4)
    names = [BROKEN[i] for i in range(n_broken)] + ["correct"] * (count - n_broken)
    for i, name in enumerate(names):
        target = folder / f"s{i:03d}_{name}"
        target.mkdir()
        for f in sorted((SUBMISSIONS / name).glob("*.py")):
            shutil.copy(f, target / f.name)


def batch(klass: Path, out: Path, scenes: Path, expected: int, *extra: str) -> float:
    """Wall seconds of one ``massspring batch`` (fails loudly if it did not grade everything)."""
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "batch", str(klass), "-o", str(out),
                           "--scenes", str(scenes), "--no-progress", "--timeout", "120", *extra],
                          cwd=REPO, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        sys.exit(f"batch {' '.join(extra)} failed ({done.returncode}):\n{done.stderr[-3000:]}")
    with open(out / "gradebook.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != expected:
        sys.exit(f"batch {' '.join(extra)}: {len(rows)} rows for {expected} submissions")
    crashed = [r["id"] for r in rows if r.get("status") == "crashed"]
    if crashed:
        sys.exit(f"batch {' '.join(extra)}: crashed rows {crashed}")
    return seconds


def break_even(n: int, t_local: float, overhead: float, fixed: float) -> float | None:
    """Smallest core count with cluster time < local time (None: never, the fixed cost alone is too much)."""
    local = n * t_local / 2
    if local <= fixed:
        return None
    return n * (t_local + overhead) / (local - fixed)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", "--submissions", type=int, default=24)
    args = parser.parse_args(argv)
    n = args.submissions
    if n < 2:
        parser.error("-n must be at least 2")

    from distributed import LocalCluster

    from tests.grader.conftest import SMALL_SCENES, copy_scenes

    root = Path(tempfile.mkdtemp(prefix="massspring-cluster-bench-"))
    cluster = None
    try:
        scenes = root / "scenes"
        scenes.mkdir()
        copy_scenes(scenes)
        klass, single = root / "class", root / "single"
        build_class(klass, n)
        build_class(single, 1)
        print(f"cluster throughput: {n} submissions ({min(len(BROKEN), n // 4)} broken, the rest correct), "
              f"{len(SMALL_SCENES)} scenes (SMALL_SCENES)")

        local = batch(klass, root / "out-local", scenes, n, "--jobs", "2")

        started = time.perf_counter()
        cluster = LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=":0")
        cluster_start = time.perf_counter() - started
        address = cluster.scheduler_address
        fixed = batch(single, root / "out-single", scenes, 1, "--cluster", address)
        remote = batch(klass, root / "out-cluster", scenes, n, "--cluster", address)
    finally:
        if cluster is not None:
            cluster.close()
        shutil.rmtree(root, ignore_errors=True)

    print(f"(LocalCluster start-up, not counted below: {cluster_start:.1f} s)")
    print()
    print(f"| run                                  | submissions | seconds | submissions/min |")
    print(f"|--------------------------------------|------------:|--------:|----------------:|")
    for label, count, seconds in (("local --jobs 2", n, local),
                                  ("cluster, 2 workers x 1 thread", n, remote),
                                  ("cluster, 1 submission (fixed cost)", 1, fixed)):
        print(f"| {label:<36} | {count:>11} | {seconds:>7.1f} | {count / seconds * 60:>15.1f} |")
    print()

    overhead_wall = (remote - local) / n
    t_local = 2 * local / n  # core-seconds per submission, local
    # the model's overhead: core-seconds per submission the cluster adds once its fixed cost is paid,
    # chosen so that the model with cores = 2 reproduces the measured cluster time
    t_cluster = 2 * max(remote - fixed, 0.0) / n
    overhead = t_cluster - t_local
    print(f"per-submission overhead of the cluster: (cluster - local) / N = {overhead_wall:+.3f} s wall")
    print(f"fixed start-up cost (1-submission cluster batch): {fixed:.1f} s")
    print(f"model: t_local = {t_local:.3f} core-s/submission, overhead = {overhead:+.3f} core-s/submission "
          f"(after the fixed cost), fixed = {fixed:.1f} s")
    for size in CLASS_SIZES:
        cores = break_even(size, t_local, overhead, fixed)
        local_time = size * t_local / 2
        if cores is None:
            print(f"N = {size}: local {local_time:.0f} s; the cluster never beats it (fixed cost {fixed:.1f} s)")
            continue
        needed = max(math.floor(cores) + 1, 1)
        print(f"N = {size}: local {local_time:.0f} s; the cluster beats it with more than {cores:.2f} worker cores, "
              f"i.e. {needed} cores = {needed - 2:+d} over the local 2 "
              f"(cluster time with {needed}: {fixed + size * (t_local + overhead) / needed:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
