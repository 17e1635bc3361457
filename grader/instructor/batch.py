"""``massspring batch``: grade a whole class, each submission sandboxed, resumable.

The main process computes (or loads) the reference runs once, then forks one trusted
grading process per submission, ``jobs`` at a time. Each grades it (grader.instructor.one_submission:
staged into a private folder, a sandboxed worker, the same checks as ``massspring grade``); it writes
OUTDIR/students/<id>/results.json, feedback.md and feedback.html (plots, grader.report.html)
atomically (a folder of their own, so no id can collide with the gradebook) and hands its
gradebook row back. The main process rewrites
OUTDIR/gradebook.csv atomically after every row, so killing the batch loses no finished
 result, and running the same command again grades only what is missing or stale, and says why
(grader.instructor.regrade; ``--force``: all; ``--only ID``: that one), and what the wall-clock
backstop stopped (the machine's doing, not the submission's: its row says so). Time limits are CPU
time (``timeout`` per submission, PROPERTY_LIMIT per check), so machine load changes no grade.
``--roster`` adds a missing row per student without a submission (grader.instructor.roster). At the
end it writes OUTDIR/class-report.html and .md (grader.instructor.class_report). Scenes not
byte-identical to a public (bundled) scene are hidden:
their feedback never shows a reference state.
"""
from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import signal
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from massspring.grader.instructor import archive, one_submission
from massspring.grader.instructor import class_report, gradebook, regrade, roster as rosters
from massspring.grader.checks.guard import WALL_CLOCK_MARK, TimeLimit
from massspring.grader.status import ERROR, MISSING, NOT_GRADABLE, STATUSES, TIMEOUT, internal_reason
from massspring.grader.report.html import prepare_plotting
from massspring.grader.sandbox import bwrap
from massspring.grader.sandbox.launch import set_parent_death_signal, remove_tree

NO_OS_SANDBOX = ("without the OS sandbox (--no-os-sandbox) the only walls are resource limits, a user id of its "
                 "own when run as root, and Python-level rules inside the submission's own interpreter: the "
                 "solution, the class folder and the network stay on its file system, and code that gets past "
                 "the Python rules can read what its user can read, connect out, and fill the disk")
PARENT_MARGIN = 120.0  # seconds past --timeout before a stuck grading process is killed


@dataclass
class BatchOptions:
    submissions: Path
    outdir: Path
    scenes: Path
    jobs: int = field(default_factory=lambda: os.cpu_count() or 1)
    timeout: float = 300.0  # CPU seconds per submission (its sandboxed workers together)
    memory_mb: int = 1024
    force: bool = False
    only: tuple[str, ...] = ()
    progress: bool | None = None  # None: a bar on a terminal, a line per submission otherwise
    public_scenes: Path | None = None  # scenes identical to one of these are not hidden
    cluster: str | None = None  # a dask.distributed scheduler's address: grade there (grader.cluster)
    roster: Path | None = None  # roster.csv: who should have submitted (default: OUTDIR/roster.csv if any)
    more_scenes: tuple[Path, ...] = ()  # further folders of scenes, graded besides ``scenes`` (--scenes again)
    wall_timeout: float | None = None  # wall-clock backstop per submission (None: remote.wall_backstop(timeout))
    check_limit: TimeLimit | None = None  # per property check (None: runner.PROPERTY_LIMIT)
    os_sandbox: bool = True  # every submission inside bubblewrap (grader.sandbox.bwrap); False: --no-os-sandbox

    @property
    def scene_folders(self) -> list[Path]:
        return [Path(self.scenes), *map(Path, self.more_scenes)]

    @property
    def wall_budget(self) -> float:
        from massspring.grader.sandbox.remote import wall_backstop
        return wall_backstop(self.timeout) if self.wall_timeout is None else self.wall_timeout


class _Terminated(BaseException):
    """SIGTERM in a grading process (a BaseException: no check swallows it)."""


EXIT_GRADER_ERROR = 4  # some rows are status error (the grader failed); the rest is graded


def _child(entry, slot, conn, ctx) -> None:
    """Body of a forked grading process."""
    set_parent_death_signal()
    if ctx.main_pid and os.getppid() != ctx.main_pid:  # the batch died before the line above
        os._exit(1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle

    def terminate(signum, frame):
        raise _Terminated()
    signal.signal(signal.SIGTERM, terminate)
    try:
        row = one_submission.grade_entry(entry, slot, ctx)
    except _Terminated:
        os._exit(1)
    except BaseException as exc:  # a grader bug: say so in the row, and grade it again next time
        row = gradebook.make_row(entry.id, {}, ERROR, internal_reason(exc), 0.0)
    try:
        conn.send(row)
    finally:
        conn.close()
    os._exit(0)


# -- the class -------------------------------------------------------------------------
class _Progress:
    def __init__(self, total: int, enabled: bool | None):
        self.counts = {s: 0 for s in STATUSES}
        self.total, self.done = total, 0
        self.bar = None
        if enabled is None:
            enabled = sys.stderr.isatty()
        if enabled and total:
            from tqdm import tqdm
            tqdm.monitor_interval = 0  # no monitor thread: the batch forks
            self.bar = tqdm(total=total, unit="sub", dynamic_ncols=True, smoothing=0.1)

    def update(self, row: dict) -> None:
        self.done += 1
        self.counts[row["status"]] += 1
        if self.bar is not None:
            self.bar.set_postfix({s: n for s, n in self.counts.items() if n}, refresh=False)
            self.bar.update(1)
        else:
            print(f"[{self.done}/{self.total}] {row['id']}: {row['total']} ({row['status']}, {row['seconds']} s)"
                  + (f": {row['reason']}" if row["reason"] else ""), file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def summary(rows: dict) -> str:
    """Score distribution, submissions per status, the slowest ones."""
    totals = [float(r["total"]) for r in rows.values() if r["status"] not in (NOT_GRADABLE, ERROR, MISSING)]
    lines = [f"{len(rows)} submissions"]
    if totals:
        lines.append(f"score: mean {statistics.mean(totals):.1f}, median {statistics.median(totals):.1f}, "
                     f"min {min(totals):.1f}, max {max(totals):.1f}")
        lines.append("score distribution:")
        bins = [0] * 10
        for t in totals:
            bins[min(int(t // 10), 9)] += 1
        width = max(bins)
        for i, n in enumerate(bins):
            label = f"{10 * i:3d}-{10 * i + 10 if i < 9 else 100:<3d}"
            lines.append(f"  {label} {n:4d} {'#' * round(30 * n / width) if width else ''}")
    lines.append("status: " + ", ".join(f"{s} {n}" for s in STATUSES
                                         if (n := sum(r['status'] == s for r in rows.values()))))
    slow = sorted(rows.values(), key=lambda r: -float(r["seconds"] or 0))[:5]
    if slow:
        lines.append("slowest: " + ", ".join(f"{r['id']} {float(r['seconds']):.1f} s" for r in slow))
    return "\n".join(lines)


def run_batch(options: BatchOptions) -> int:
    entries, notes = archive.discover(options.submissions)
    for note in notes:
        print(f"note: {note}", file=sys.stderr)
    if options.os_sandbox and not options.cluster and bwrap.available() is None:
        raise ValueError(f"refusing to grade untrusted code without the OS sandbox: bubblewrap (bwrap) is not "
                         f"installed or cannot start a sandbox here; {bwrap.INSTALL_HINT}, or pass --no-os-sandbox "
                         f"knowing that {NO_OS_SANDBOX}")
    if not options.os_sandbox:
        print(f"warning: {NO_OS_SANDBOX}", file=sys.stderr)
    ids = {e.id for e in entries}
    unknown = [i for i in options.only if i not in ids]
    if unknown:
        raise ValueError(f"--only {', '.join(unknown)}: no such submission in {options.submissions}")
    roster = _roster(options, ids)
    options.outdir.mkdir(parents=True, exist_ok=True)
    book = options.outdir / gradebook.NAME
    rows = {sid: row for sid, row in gradebook.read(book).items() if sid in ids}
    plan = regrade.plan(entries, rows, options.outdir, options.scene_folders)
    if options.only:
        todo = [e for e in entries if e.id in options.only]
    else:
        todo = [e for e in entries if options.force or plan.reasons[e.id]]
        for line in plan.describe():
            print(line, file=sys.stderr)
    skipped = len(entries) - len(todo)
    if skipped and not options.only:
        print(f"{skipped} submission(s) already graded in {options.outdir} (--force grades them again)",
              file=sys.stderr)
    regrade.record(options.outdir, plan)
    if roster is not None:
        rosters.write_roster(roster, options.outdir / rosters.NAME)
        rows.update({sid: gradebook.missing_row(sid) for sid in roster.students if sid not in ids})
    gradebook.write(book, rows)
    if todo:
        try:
            _grade_all(todo, rows, options)
        except KeyboardInterrupt:
            print(f"interrupted: {len(rows)} of {len(entries)} submissions are in {book}; "
                  "run the same command again to grade the rest", file=sys.stderr)
            raise
    print(summary(rows))
    class_report.write(options.outdir, roster)
    print(f"class report: {options.outdir / class_report.HTML}")
    errors = sorted(sid for sid, r in rows.items() if r["status"] == ERROR)
    if errors:
        print(f"error: {len(errors)} submission(s) were not graded because the grader itself failed "
              f"({', '.join(errors[:10])}{', ...' if len(errors) > 10 else ''}); see the reason column of {book}. "
              "Run the same command again to grade them.", file=sys.stderr)
        return EXIT_GRADER_ERROR
    return 0


def _roster(options: BatchOptions, ids: set):
    """The roster (--roster, or the copy kept in OUTDIR); submissions not on it are named."""
    path = options.roster or options.outdir / rosters.NAME
    if options.roster is None and not path.is_file():
        return None
    roster = rosters.read_roster(path)
    unknown = sorted(ids - set(roster.students))
    if unknown:
        print(f"warning: {len(unknown)} submission(s) not on the roster {path}: {', '.join(unknown)}", file=sys.stderr)
    return roster


def _grade_all(todo: list, rows: dict, options: BatchOptions) -> None:
    runs, problems = one_submission.load_runs(options.scene_folders, options.public_scenes)
    for problem in problems:
        print(f"warning: {problem}", file=sys.stderr)
    if not runs:
        raise ValueError(f"{', '.join(map(str, options.scene_folders))}: no gradable scenes (.xml) found")
    if options.cluster:
        from massspring.grader.instructor.cluster import schedule
        _collect(schedule(todo, runs, options, regrade.fingerprint(options.scene_folders)), rows, options, len(todo))
        return
    prepare_plotting()  # once here, not in every forked grading process (feedback.html)
    work_root, framework = one_submission.make_work_root()
    try:
        ctx = one_submission.Context(runs, framework, options, one_submission.private_roots(options, work_root),
                                     work_root, os.getpid(), regrade.fingerprint(options.scene_folders))
        _collect(_schedule(todo, max(1, options.jobs), ctx), rows, options, len(todo))
    finally:
        remove_tree(str(work_root))


def _collect(results, rows: dict, options: BatchOptions, total: int) -> None:
    """Put each row into the gradebook, rewritten atomically, as it arrives."""
    progress = _Progress(total, options.progress)
    try:
        for row in results:
            rows[row["id"]] = row
            gradebook.write(options.outdir / gradebook.NAME, rows)
            progress.update(row)
    finally:
        progress.close()


def _schedule(todo: list, jobs: int, ctx: one_submission.Context):
    """Run grade_entry for each entry in forked processes, ``jobs`` at a time; yield rows."""
    fork = multiprocessing.get_context("fork")
    pending = list(todo)
    running = {}  # sentinel -> (entry, conn, process, slot, started)
    free = list(range(jobs))
    limit = ctx.options.wall_budget + PARENT_MARGIN
    try:
        while pending or running:
            while pending and free:
                entry, slot = pending.pop(0), free.pop(0)
                reader, writer = fork.Pipe(duplex=False)
                process = fork.Process(target=_child, args=(entry, slot, writer, ctx), daemon=False)
                process.start()
                writer.close()
                running[process.sentinel] = (entry, reader, process, slot, time.monotonic())
            ready = multiprocessing.connection.wait(list(running), timeout=1.0)
            now = time.monotonic()
            for sentinel in list(running):
                entry, reader, process, slot, started = running[sentinel]
                stuck = now - started > limit
                if sentinel not in ready and not stuck:
                    continue
                row = None
                if sentinel in ready:
                    try:
                        row = reader.recv() if reader.poll() else None
                    except (EOFError, OSError):
                        row = None
                if stuck and row is None:
                    process.kill()
                    row = gradebook.make_row(entry.id, {}, TIMEOUT,
                                             f"grading did not finish within the {WALL_CLOCK_MARK} of {limit:g} s; "
                                             "the next run grades it again", now - started)
                process.join(5)
                reader.close()
                del running[sentinel]
                free.append(slot)
                if row is None:
                    row = gradebook.make_row(entry.id, {}, ERROR,
                                             f"internal grader error: the grading process ended with {process.exitcode}",
                                             now - started)
                yield row
    finally:
        for entry, reader, process, slot, started in running.values():
            process.kill()
        for entry, reader, process, slot, started in running.values():
            process.join(5)
