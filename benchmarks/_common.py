"""Shared helpers for the benchmark scripts: timing, child processes, PASS/MISS lines.

In-process timings are the minimum over several runs (the least disturbed one); whole-process
timings are the median of several runs of a child process. Nothing here asserts: the scripts
print their figures and the verdict next to each target.
"""
from __future__ import annotations

import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:  # run as `python benchmarks/NAME.py` without an install
    sys.path.insert(0, str(REPO))
ASSETS = REPO / "assets"


def header(title: str) -> None:
    import numpy as np

    print(title)
    print("=" * len(title))
    print(f"{time.strftime('%Y-%m-%d %H:%M')}  Python {platform.python_version()}  numpy {np.__version__}  "
          f"{os.cpu_count()} CPUs  {platform.processor() or platform.machine()}")
    print(f"load average {load()}")
    busy = busy_warning()
    if busy:
        print(busy)
    print()


def load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def _busy_seconds() -> float | None:
    """CPU seconds all processes have used since boot (Linux /proc/stat), None elsewhere."""
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()[1:]
    except OSError:
        return None
    user, nice, system, idle, iowait, irq, softirq, steal = (int(x) for x in fields[:8])
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def _own_seconds() -> float:
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


class OtherLoad:
    """How many CPUs other processes kept busy, on average, while a section ran.

        with OtherLoad() as other:
            ...
        print(other.note())

    The machine's busy time (/proc/stat) minus this process's and its children's CPU time,
    divided by the wall time. On a shared machine a figure taken while others ran is slower
    than the code is; this says when that happened.
    """

    def start(self) -> "OtherLoad":
        self._busy, self._own, self._wall = _busy_seconds(), _own_seconds(), time.perf_counter()
        self.cpus = None
        return self

    def stop(self) -> None:
        busy = _busy_seconds()
        wall = time.perf_counter() - self._wall
        if busy is not None and self._busy is not None and wall > 0:
            self.cpus = max(0.0, (busy - self._busy) - (_own_seconds() - self._own)) / wall

    def __enter__(self) -> "OtherLoad":
        return self.start()

    def __exit__(self, *exc) -> bool:
        self.stop()
        return False

    def note(self) -> str:
        if self.cpus is None:
            return ""
        flag = "  <- the figures above are disturbed; run again on a quiet machine" if self.cpus > 0.2 else ""
        return f"      (other processes kept {self.cpus:.2f} of {os.cpu_count()} CPUs busy during this section){flag}"


def busy_warning() -> str:
    """A warning when other work is using the CPUs right now (sampled over half a second)."""
    with OtherLoad() as other:
        time.sleep(0.5)
    if other.cpus is not None and other.cpus > 0.2:
        return (f"WARNING: other processes are using {other.cpus:.1f} of {os.cpu_count()} CPUs; "
                "the figures below will be slower than on a quiet machine")
    return ""


def best_time(fn, repeats: int = 5) -> float:
    """Minimum wall time of ``fn()`` over ``repeats`` calls, in seconds."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def per_call(fn, calls: int, repeats: int = 5) -> float:
    """Seconds per call of ``fn()``: the best of ``repeats`` loops of ``calls`` calls."""
    def loop():
        for _ in range(calls):
            fn()
    return best_time(loop, repeats) / calls


def cli(*args: str) -> list[str]:
    """The ``massspring`` command through this interpreter (no console script needed)."""
    return [sys.executable, "-m", "massspring.reference.cli", *map(str, args)]


class ChildRun:
    def __init__(self, wall: float, maxrss: int | None, returncode: int, stdout: str, stderr: str):
        self.wall, self.maxrss, self.returncode, self.stdout, self.stderr = wall, maxrss, returncode, stdout, stderr


# Runs argv[2:] and writes "status wall maxrss" to argv[1]. A child's ru_maxrss on Linux starts
# at the RSS of the process that forked it (the high-water mark survives exec), so measuring
# from this small launcher, not from a benchmark holding a 10,000-particle scene, keeps the
# figure the simulator's own.
_LAUNCHER = ("import resource, subprocess, sys, time\n"
             "t = time.perf_counter(); rc = subprocess.call(sys.argv[2:]); t = time.perf_counter() - t\n"
             "rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss\n"
             "open(sys.argv[1], 'w').write(f'{rc} {t!r} {rss}')\n")


def run_child(argv: list[str], memory: bool = False) -> ChildRun:
    """Run ``argv`` from the repository root: wall time and, with ``memory``, its peak RSS in bytes.

    With ``memory`` the wall time is taken by the launcher around the child alone. Output goes
    to temporary files, not pipes, so a chatty child cannot block.
    """
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err, \
            tempfile.TemporaryDirectory(prefix="massspring-bench-") as tmp:
        report = os.path.join(tmp, "rusage")
        command = [sys.executable, "-c", _LAUNCHER, report, *argv] if memory else argv
        start = time.perf_counter()
        returncode = subprocess.call(command, cwd=REPO, stdin=subprocess.DEVNULL, stdout=out, stderr=err)
        wall, maxrss = time.perf_counter() - start, None
        if memory and returncode == 0:
            with open(report) as f:
                rc, child_wall, rss = f.read().split()
            returncode, wall = int(rc), float(child_wall)
            maxrss = int(rss) * (1 if sys.platform == "darwin" else 1024)  # bytes on macOS, KiB on Linux
        out.seek(0)
        err.seek(0)
        return ChildRun(wall, maxrss, returncode, out.read().decode(errors="replace"),
                        err.read().decode(errors="replace"))


def checked(run: ChildRun, argv: list[str]) -> ChildRun:
    if run.returncode != 0:
        raise SystemExit(f"command failed with status {run.returncode}: {' '.join(argv)}\n{run.stderr}")
    return run


def median_process(argv: list[str], runs: int = 5, warmup: int = 1) -> tuple[float, list[float]]:
    """Median wall time of ``runs`` runs of ``argv`` after ``warmup`` untimed ones (file cache)."""
    for _ in range(warmup):
        checked(run_child(argv), argv)
    walls = [checked(run_child(argv), argv).wall for _ in range(runs)]
    return statistics.median(walls), walls


def verdict(ok: bool) -> str:
    return "PASS" if ok else "MISS"


def result(label: str, value: str, target: str, ok: bool | None) -> None:
    """One figure next to its target; ``ok`` None for a figure with no target (context only)."""
    mark = "" if ok is None else verdict(ok)
    print(f"  {label:<44} {value:>14}   {target:<34} {mark}".rstrip())


def table(headers: list[str], rows: list[list[str]]) -> None:
    """A plain-text table: the first column left-aligned, the others right-aligned."""
    widths = [max(len(h), *(len(r[c]) for r in rows)) for c, h in enumerate(headers)]

    def line(cells):
        return "  " + "  ".join(v.ljust(w) if i == 0 else v.rjust(w) for i, (v, w) in enumerate(zip(cells, widths)))
    print(line(headers).rstrip())
    print("  " + "  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r).rstrip())


def fmt_s(seconds: float) -> str:
    return f"{seconds:.3f} s"


def fmt_ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3f} ms"


def fmt_us(seconds: float) -> str:
    return f"{seconds * 1e6:.2f} us"


def fmt_mb(nbytes: float) -> str:
    return f"{nbytes / 2**20:.1f} MiB"
