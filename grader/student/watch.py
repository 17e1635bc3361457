"""``massspring grade --watch DIR``: grade again whenever one of the four files changes.

After each run it says what changed since the one before: the score, the checks now passing
and the ones newly failing. A file that does not even import (a syntax error half-way through
an edit) is a load failure in the report like any other, and watching goes on. Changes are
noticed with watchfiles (the ``watch`` extra) when it is installed and by polling the files'
contents otherwise; either way a file is regraded only when its bytes changed. Ctrl-C stops
with status 0.
"""
from __future__ import annotations

import hashlib
import signal
import sys
import time
from pathlib import Path

from massspring.reference.contract import COMPONENT_NAMES, FILES

from massspring.grader.status import PASSED

POLL_SECONDS = 0.3  # how often the polling fallback looks at the files
SETTLE_SECONDS = 0.2  # an editor's save can take several writes: wait until the files stay the same
NAMES_LISTED = 8  # checks named one by one in a change summary; the rest are counted


class StopWatching(BaseException):
    """Ctrl-C while watching (a BaseException of our own: the guard that runs student code
    reports a KeyboardInterrupt as the student's, and must let this one through)."""


def fingerprint(folder: Path) -> dict:
    """The four files' contents, by name (None for a file that is missing or unreadable)."""
    found = {}
    for name in FILES.values():
        try:
            found[name] = hashlib.sha256((folder / name).read_bytes()).hexdigest()
        except OSError:
            found[name] = None
    return found


def outcomes(report) -> dict:
    """(component, check name) -> status, for comparing two runs."""
    return {(r.component, r.name): r.outcome.status for r in report.results}


def _listed(keys) -> str:
    names = [f"{component} {name.removeprefix('scene ')}" for component, name in keys]
    shown = ", ".join(names[:NAMES_LISTED])
    return shown + (f" and {len(names) - NAMES_LISTED} more" if len(names) > NAMES_LISTED else "")


def changes(before: dict | None, after: dict, score_before: float | None, score: float) -> list[str]:
    """Lines saying what changed between two runs' outcomes (``before`` None: the first run)."""
    if before is None:
        passing = sum(s == PASSED for s in after.values())
        return [f"first run: {passing} of {len(after)} checks pass, score {score:.2f}"]
    lines = [f"since the last run: score {score_before:.2f} -> {score:.2f}"]
    now_passing = [k for k, s in after.items() if s == PASSED and before.get(k) != PASSED]
    newly_failing = [k for k, s in after.items() if s != PASSED and before.get(k, PASSED) == PASSED]
    if now_passing:
        lines.append(f"  now passing ({len(now_passing)}): {_listed(now_passing)}")
    if newly_failing:
        lines.append(f"  newly failing ({len(newly_failing)}): {_listed(newly_failing)}")
    unloaded = {c for c, name in after if name == "load"} - {c for c, name in before if name == "load"}
    for component in sorted(unloaded, key=COMPONENT_NAMES.index):
        gone = sum(1 for c, name in before if c == component)
        lines.append(f"  {component} did not load this time: its {gone} checks were not run")
    if not now_passing and not newly_failing and not unloaded:
        lines.append("  no check changed")
    return lines


def _wait_polling(folder: Path, last: dict) -> None:
    while fingerprint(folder) == last:
        time.sleep(POLL_SECONDS)


def _wait_watchfiles(folder: Path, last: dict) -> None:
    import watchfiles

    names = set(FILES.values())
    # a change made while grading sends no event now: look first, and again at every timeout
    if fingerprint(folder) != last:
        return
    try:
        for _ in watchfiles.watch(folder, watch_filter=lambda change, path: Path(path).name in names,
                                  debounce=400, step=50, rust_timeout=1000, yield_on_timeout=True, recursive=False):
            if fingerprint(folder) != last:  # saved, but not always changed
                return
    except KeyboardInterrupt:  # watchfiles turns our SIGINT handler's exception into this
        raise StopWatching() from None


def wait_for_change(folder: Path, last: dict, use_watchfiles: bool) -> dict:
    """Block until the four files' contents differ from ``last`` and stay put; their new fingerprint."""
    (_wait_watchfiles if use_watchfiles else _wait_polling)(folder, last)
    current = fingerprint(folder)
    while True:
        time.sleep(SETTLE_SECONDS)
        settled = fingerprint(folder)
        if settled == current:
            return current
        current = settled


def watchfiles_available() -> bool:
    try:
        import watchfiles  # noqa: F401
    except ImportError:
        return False
    return True


def watch(folder, load_runs, grade_once, use_watchfiles: bool | None = None) -> int:
    """Grade ``folder`` with ``grade_once(runs)`` (which prints the report and returns it), then
    again after every change, until Ctrl-C. ``load_runs()`` gives the runs, once."""
    folder = Path(folder)
    if use_watchfiles is None:
        use_watchfiles = watchfiles_available()
    sys.dont_write_bytecode = True  # no __pycache__ in the watched folder, and never a stale one

    def stop(signum, frame):
        raise StopWatching()
    previous_handler = signal.signal(signal.SIGINT, stop)
    how = "watchfiles" if use_watchfiles else f"polling every {POLL_SECONDS:g} s (pip install 'massspring[watch]' for watchfiles)"
    try:
        runs = load_runs()
        before = score_before = None
        current = fingerprint(folder)
        while True:
            try:
                report = grade_once(runs)
            except Exception as exc:  # the grader's own failure: say so, keep watching
                print(f"grading failed ({type(exc).__name__}: {exc}); waiting for the next change", flush=True)
            else:
                after = outcomes(report)
                print("\n".join(changes(before, after, score_before, report.score)), flush=True)
                before, score_before = after, report.score
            print(f"watching {folder} for changes to {', '.join(FILES.values())} ({how}); Ctrl-C stops",
                  flush=True)
            old, current = current, wait_for_change(folder, current, use_watchfiles)
            changed = ", ".join(name for name in current if current[name] != old[name])
            print(f"\n--- {changed} changed; grading again ---", flush=True)
    except StopWatching:
        print("\nstopped watching", flush=True)
        return 0
    finally:
        signal.signal(signal.SIGINT, previous_handler)
