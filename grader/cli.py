"""``massspring grade``: grade a submission folder or zip (or the reference) against test scenes."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from massspring.reference import package
from massspring.reference.contract import BY_NAME, COMPONENTS


def add_parsers(sub) -> None:
    p = sub.add_parser("grade", help="grade a submission against the test scenes",
                       description="Grade a student submission (a folder with spring_force.py, gravitational_force.py, "
                                   "drag_damping_force.py, symplectic_euler.py): property checks on each class and, for "
                                   "every test scene, the course oracle's step-by-step comparison with the reference. "
                                   "Exit status 0 once grading is done (whatever the score; see --fail-under), 2 for a usage error.")
    p.add_argument("submission", nargs="?", help="submission folder or .zip (default: student_template/)")
    p.add_argument("--reference", action="store_true", help="grade the reference implementation itself")
    p.add_argument("--scenes", metavar="DIR", action="append",
                   help="folder of scenes: every .xml in it is graded; give it several times to add folders "
                        "(public plus hidden; default: the 48 public scenes of the course's eight test families)")
    p.add_argument("--cpu-limit", type=float, default=None, metavar="S",
                   help="CPU seconds the student's code may use per property check (default 5; scene checks "
                        "get it scaled by their steps); machine load does not count")
    p.add_argument("--wall-limit", type=float, default=None, metavar="S",
                   help="wall-clock backstop per property check against sleeping or blocking code (default 300)")
    p.add_argument("--hidden", action="store_true", help="treat the scenes as hidden (Gradescope visibility)")
    p.add_argument("--json", metavar="OUT.json", help="also write Gradescope's results.json")
    p.add_argument("--html", metavar="OUT.html", help="also write a report with plots of each failing scene "
                                                     "(self-contained; the plots need the plot extra)")
    p.add_argument("--verbose", "-v", action="store_true", help="list passing checks too")
    p.add_argument("--no-free-run", action="store_true", help="skip the informative free-running comparison")
    p.add_argument("--sandbox", action="store_true",
                   help="run the submission's code in the OS sandbox (bubblewrap), as batch does: for a folder "
                        "that is not your own")
    p.add_argument("--watch", action="store_true", help="grade again whenever a file of the folder changes and "
                                                        "say what changed since the last run; Ctrl-C stops")
    p.add_argument("--fail-under", type=float, metavar="SCORE",
                   help="exit with status 1 when the total is below SCORE (for a course's CI)")
    p.add_argument("--part", action="append", metavar="PART", type=part_name,
                   help="grade only this part: " + ", ".join(f"{c.name} ({c.short})" for c in COMPONENTS)
                        + "; may be given more than once (no free runs then)")
    p.add_argument("--jobs", "-j", type=int, metavar="N",
                   help="processes to grade with (default: one per core; 1 grades in this process, one check after another)")
    p.add_argument("--no-cache", action="store_true",
                   help="recompute the reference data of the scenes instead of reading the user's cache folder")
    p.set_defaults(run=run_grade)
    from massspring.grader.student.pack import add_parser as add_pack_parser
    add_pack_parser(sub)


def run_grade(args) -> int:
    from massspring.reference.scene_file import SceneError

    from massspring.grader.oracle.stored import stored_only
    from massspring.grader.unpack import NotGradable, unpacked

    if args.reference and stored_only():
        raise SceneError("--reference: this build has no reference solution to grade (it grades against stored data)")
    target = None if args.reference else args.submission or str(package.student_template())
    is_zip = target is not None and target.lower().endswith(".zip")
    if is_zip and not os.path.isfile(target):
        raise SceneError(f"{target}: no such zip")
    if target is not None and not is_zip and not os.path.isdir(target):
        raise SceneError(f"{target}: no such submission folder (expected a folder with the four .py files, or a .zip)")
    if args.sandbox and target is None:
        raise SceneError("--sandbox grades a submission, not --reference")
    limit = time_limit(args)
    if args.watch:
        if target is None or is_zip:
            raise SceneError("--watch watches a submission folder (not --reference or a .zip)")
        from massspring.grader.student.watch import watch
        return watch(target, lambda: grade_runs(args), lambda runs: grade_once(args, target, runs, limit))
    runs = grade_runs(args)
    if not is_zip:
        report = grade_once(args, target, runs, limit)
    else:
        try:
            with unpacked(target) as folder:
                report = grade_once(args, str(folder), runs, limit, shown_as=target)
        except NotGradable as exc:
            raise SceneError(f"{target}: {exc}") from None
    if args.fail_under is not None and report.score < args.fail_under - 1e-9:
        return 1
    return 0


def time_limit(args):
    from massspring.reference.scene_file import SceneError

    from massspring.grader.checks.guard import TimeLimit
    from massspring.grader.runner import PROPERTY_LIMIT

    cpu = PROPERTY_LIMIT.cpu if args.cpu_limit is None else args.cpu_limit
    wall = PROPERTY_LIMIT.wall if args.wall_limit is None else args.wall_limit
    if not (cpu > 0 and wall > 0):
        raise SceneError("--cpu-limit and --wall-limit must be > 0 seconds")
    return TimeLimit(cpu, wall)


def grade_runs(args):
    """(reference runs, notes on skipped scenes) of the scene folders ``args`` names."""
    from massspring.reference.scene_file import SceneError

    from massspring.grader.runner import reference_runs

    folders = args.scenes or [str(p) for p in package.course_scenes()]
    for scenes in folders:
        if not os.path.isdir(scenes):
            raise SceneError(f"{scenes}: no such folder of scenes")
    # the default folders are named as parts of assets/ (SpringTests/test00symplectic.xml)
    names_root = None if args.scenes else str(package.assets())
    runs, problems = reference_runs(folders, names_root=names_root, cache=not args.no_cache)
    for problem in problems:  # loudly: a scene the instructor meant to grade is not graded
        print(f"warning: {problem}", file=sys.stderr)
    if not runs:
        raise SceneError(f"{', '.join(folders)}: no gradable scenes (.xml) found")
    return runs, problems, folders


def grade_once(args, folder, runs, limit, shown_as=None):
    """Grade ``folder`` (None: the reference) on ``runs``; print the report and write what was asked."""
    from massspring.grader.report.render import render_text, use_colour, write_json
    from massspring.grader.runner import grade, reference_submission
    from massspring.grader.worker.submission import load_submission

    runs, problems, folders = runs
    if args.sandbox:
        report = _grade_sandboxed(folder, runs, folders, args.hidden, parse_parts(args.part), limit)
    else:
        from massspring.grader.parallel import available_cores

        submission = reference_submission() if folder is None else load_submission(folder)
        jobs = args.jobs if args.jobs is not None else available_cores()
        report = grade(submission, runs, hidden=args.hidden, free_run=not (args.no_free_run or args.part),
                       components=parse_parts(args.part), limit=limit, jobs=max(1, jobs))
    report.notes[:0] = problems
    if shown_as:
        report.submission = shown_as
    if args.json:
        write_json(report, args.json)
    if args.html:
        from massspring.grader.report.html import write_html
        write_html(report, args.html)
    print(render_text(report, colour=use_colour(sys.stdout), verbose=args.verbose), flush=True)
    return report


def _grade_sandboxed(folder, runs, scene_folders, hidden: bool, components, limit):
    """``--sandbox``: the submission's code in its own bubblewrap sandbox (no free runs there)."""
    from massspring.reference.scene_file import SceneError

    from massspring.grader.runner import grade
    from massspring.grader.sandbox import bwrap
    from massspring.grader.sandbox.integrity import void_tainted
    from massspring.grader.sandbox.launch import Framework, Limits
    from massspring.grader.sandbox.remote import RemoteEvaluator, RemoteSubmission

    if bwrap.available() is None:
        raise SceneError(f"--sandbox needs bubblewrap, which cannot start a sandbox here: {bwrap.INSTALL_HINT}")
    framework = Framework()
    try:
        session = RemoteSubmission(Path(folder).resolve(), framework, Limits(), budget=600.0, slot=0,
                                   private_roots=[str(package.root()), *(str(Path(s).resolve()) for s in scene_folders)],
                                   os_sandbox=True)
        try:
            report = grade(session.start(), runs, hidden=hidden, free_run=False, components=components, limit=limit,
                           evaluator=RemoteEvaluator(session), cpu_clock=session.cpu_clock)  # the worker's CPU counts
        finally:
            session.close()
        void_tainted(report, session.tainted)
        report.notes += [f"{status}: {reason}" for status, reason in session.incidents]
        return report
    finally:
        framework.close()


def part_name(name: str) -> str:
    """The component a ``--part`` value names: a class name or a short name, any case."""
    known = {key.lower(): c.name for c in COMPONENTS for key in (c.name, c.short)}
    if name.lower() not in known:
        raise argparse.ArgumentTypeError(f"no part named {name!r}; expected one of "
                                         + ", ".join(f"{c.name} ({c.short})" for c in COMPONENTS))
    return known[name.lower()]


def parse_parts(names) -> tuple[str, ...]:
    """The components chosen with ``--part`` (all four without it), in grading order."""
    return tuple(c for c in BY_NAME if not names or c in names)
