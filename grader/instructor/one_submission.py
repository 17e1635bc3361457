"""Grading one submission of a class in its sandbox: batch, cluster workers and Gradescope share it.

grade_entry_data stages the submission (grader.instructor.archive), starts its sandboxed worker
(grader.sandbox.remote), runs the same checks as ``massspring grade`` against it and returns its
gradebook row, results.json data and feedback texts; it writes nothing outside the context's work
root, so a cluster worker runs it unchanged. ``options`` is a batch.BatchOptions.
"""
from __future__ import annotations

import hashlib
import os
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from massspring.grader.checks.guard import WALL, WALL_CLOCK_MARK, SubmissionProcessError
from massspring.grader.instructor import archive, gradebook
from massspring.grader.report.html import html_page, not_gradable_html
from massspring.grader.report.render import not_gradable_gradescope, not_gradable_markdown, render_markdown, \
    to_gradescope, write_json_data, write_text
from massspring.grader.sandbox.integrity import void_tainted
from massspring.grader.sandbox.launch import Framework, Limits, remove_tree
from massspring.grader.status import NOT_GRADABLE, TIMED_OUT, TIMEOUT
from massspring.grader.worker.submission import Submission
from massspring.reference import package
from massspring.reference.contract import COMPONENT_NAMES, FILES

RESULTS, FEEDBACK, FEEDBACK_HTML = gradebook.RESULTS, "feedback.md", "feedback.html"


def public_digests(folder) -> set[str]:
    from massspring.grader.runner import find_scenes
    if folder is None or not Path(folder).is_dir():
        return set()
    return {hashlib.sha256(Path(p).read_bytes()).hexdigest() for p in find_scenes(folder)}


def load_runs(scenes, public_scenes, names_root=None):
    """Reference runs of ``scenes``; a scene is hidden unless identical to a public one.
    ``names_root``: what scene names are relative to (runner.reference_runs)."""
    from massspring.grader.runner import reference_runs
    public = public_digests(public_scenes)
    runs, problems = reference_runs(scenes, names_root=names_root,
                                    hidden=lambda p: hashlib.sha256(Path(p).read_bytes()).hexdigest() not in public)
    return runs, problems


@dataclass
class Context:
    """What grading one submission needs: the reference runs, the framework copy, the options."""
    runs: list
    framework: Framework
    options: object  # a batch.BatchOptions
    private_roots: list
    work_root: Path
    main_pid: int = 0
    grading: dict = field(default_factory=dict)  # regrade.fingerprint of the scenes, weights and grader


def _outcome_incidents(report) -> list[tuple[str, str]]:
    found = []
    for r in report.results:
        if r.outcome.status == TIMED_OUT and not r.outcome.message.startswith("not run"):
            which = (f"did not finish within its {WALL_CLOCK_MARK} (the next run grades it again)"
                     if r.outcome.timeout == WALL else "did not finish within its CPU time limit")
            found.append((TIMEOUT, f"{r.component}: {r.name} {which}"))
    return found


def _by_wall_clock_first(incidents) -> list[tuple[str, str]]:
    """Wall-clock time-outs first, so that the row's reason carries the mark that regrades it."""
    return sorted(incidents, key=lambda i: WALL_CLOCK_MARK not in i[1])


def grade_entry(entry: archive.Entry, slot: int, ctx: Context) -> dict:
    """Grade one submission in the sandbox; write its results.json and feedback.md; its row."""
    row, data, feedback = grade_entry_data(entry, slot, ctx, cpu_slot=slot)
    write_outputs(ctx.options.outdir, entry.id, data, feedback)
    return row


def write_outputs(outdir: Path, sid: str, data: dict, feedback: dict) -> None:
    """results.json, and each feedback file (feedback.md, feedback.html) from its text."""
    out = gradebook.student_folder(outdir, sid)
    out.mkdir(parents=True, exist_ok=True)
    write_json_data(data, out / RESULTS)
    for name, text in feedback.items():
        write_text(text, out / name)


def grade_entry_data(entry: archive.Entry, slot: int, ctx: Context, cpu_slot: int | None,
                     digest: str | None = None, stage=None):
    """Grade one submission in the sandbox: (gradebook row, results.json data, {feedback file: text}).
    ``cpu_slot``: the CPU its grading is pinned to (launch.pin_to_one_cpu).

    Writes nothing outside ``ctx.work_root``, so it runs the same on a cluster worker
    (grader.cluster), where ``digest`` is the one computed from the original entry and ``stage``
    may stand in for archive.stage."""
    from massspring.grader.sandbox.remote import RemoteEvaluator, RemoteSubmission
    from massspring.grader.runner import grade

    started, wall = time.monotonic(), time.time()  # wall: when, for the class report's time-out clusters
    digest = digest or archive.content_digest(entry)
    stage_dir = Path(tempfile.mkdtemp(prefix="stage-", dir=ctx.work_root / "stage"))
    try:
        try:
            folder = (stage or archive.stage)(entry, stage_dir / "submission")
        except archive.NotGradable as exc:
            reason = str(exc)
            data = not_gradable_gradescope(reason)
            data["extra_data"] = {"status": NOT_GRADABLE, "reason": reason, "digest": digest,
                                  "grading": ctx.grading, "started": wall, "finished": time.time()}
            return (gradebook.make_row(entry.id, {}, NOT_GRADABLE, reason, time.monotonic() - started),
                    data, {FEEDBACK: not_gradable_markdown(entry.id, reason),
                           FEEDBACK_HTML: not_gradable_html(entry.id, reason)})
        session = RemoteSubmission(folder, ctx.framework, Limits(memory_mb=ctx.options.memory_mb),
                                   budget=ctx.options.timeout, slot=slot, private_roots=ctx.private_roots,
                                   parent_dir=ctx.work_root, wall_budget=ctx.options.wall_budget,
                                   os_sandbox=ctx.options.os_sandbox, cpu_slot=cpu_slot)
        try:
            try:
                submission = session.start()
            except SubmissionProcessError as exc:
                submission = Submission(folder=folder, errors={c: exc.message for c in FILES})
            report = grade(submission, ctx.runs, free_run=False, evaluator=RemoteEvaluator(session),
                           limit=ctx.options.check_limit, cpu_clock=session.cpu_clock)
        finally:
            session.close()
        void_tainted(report, session.tainted)  # no points for a part that tried a refused operation
        report.submission = entry.id
        status, reason = gradebook.status_of(_by_wall_clock_first(session.incidents + _outcome_incidents(report)))
        data = to_gradescope(report)
        data["extra_data"] = {"status": status, "reason": reason, "digest": digest, "grading": ctx.grading,
                              "started": wall, "finished": time.time()}
        scores = {c: report.component_score(c)[0] for c in COMPONENT_NAMES}
        return (gradebook.make_row(entry.id, scores, status, reason, time.monotonic() - started),
                data, {FEEDBACK: render_markdown(report, status, reason), FEEDBACK_HTML: html_page(report)})
    finally:
        remove_tree(stage_dir)


def make_work_root() -> tuple[Path, Framework]:
    """A private folder for staging and sandboxes (with its pid, see _remove_stale_work_roots)."""
    _remove_stale_work_roots()
    work_root = Path(tempfile.mkdtemp(prefix="massspring-batch-"))
    (work_root / "pid").write_text(str(os.getpid()))
    try:
        os.chmod(work_root, 0o711)  # sandbox users may pass through to their own folder only
        for name, mode in (("stage", 0o700), ("sandbox", 0o711)):
            (work_root / name).mkdir()
            os.chmod(work_root / name, mode)
        return work_root, Framework(work_root / "framework")
    except BaseException:
        remove_tree(str(work_root))
        raise


def private_roots(options, work_root: Path) -> list[str]:
    """Folders no submission may read: the grader, the class, the outputs, the scenes, the work root."""
    private = [package.root(), options.submissions, options.outdir, *options.scene_folders, work_root]
    return [str(Path(p).resolve()) for p in private]


def _remove_stale_work_roots() -> None:
    """Remove the private folders of batches that were killed (their process is gone)."""
    for folder in Path(tempfile.gettempdir()).glob("massspring-batch-*"):
        try:
            pid = int((folder / "pid").read_text())
            os.kill(pid, 0)
        except ProcessLookupError:
            remove_tree(str(folder))
        except (OSError, ValueError):
            continue
