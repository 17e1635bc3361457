"""``massspring grade``: grade a submission folder (or the reference) against test scenes."""
from __future__ import annotations

import os
import sys
from pathlib import Path

from massspring.reference import package


def add_parsers(sub) -> None:
    p = sub.add_parser("grade", help="grade a submission against the test scenes",
                       description="Grade a student submission (a folder with spring_force.py, gravitational_force.py, "
                                   "drag_damping_force.py, symplectic_euler.py): property checks on each class and, for "
                                   "every test scene, the course oracle's step-by-step comparison with the reference. "
                                   "Exit status 0 once grading is done (whatever the score; see --fail-under), 2 for a usage error.")
    p.add_argument("submission", nargs="?", help="submission folder (default: student_template/)")
    p.add_argument("--reference", action="store_true", help="grade the reference implementation itself")
    p.add_argument("--scenes", metavar="DIR", action="append",
                   help="folder of scenes: every .xml in it is graded; give it several times to add folders "
                        "(public plus hidden; default: assets/)")
    p.add_argument("--cpu-limit", type=float, default=None, metavar="S",
                   help="CPU seconds the student's code may use per property check (default 5; scene checks "
                        "get it scaled by their steps); machine load does not count")
    p.add_argument("--wall-limit", type=float, default=None, metavar="S",
                   help="wall-clock backstop per property check against sleeping or blocking code (default 300)")
    p.add_argument("--hidden", action="store_true", help="treat the scenes as hidden (Gradescope visibility)")
    p.add_argument("--json", metavar="OUT.json", help="also write Gradescope's results.json")
    p.add_argument("--verbose", "-v", action="store_true", help="list passing checks too")
    p.add_argument("--no-free-run", action="store_true", help="skip the informative free-running comparison")
    p.add_argument("--fail-under", type=float, metavar="SCORE",
                   help="exit with status 1 when the total is below SCORE (for a course's CI)")
    p.set_defaults(run=run_grade)


def run_grade(args) -> int:
    from massspring.reference.scene_file import SceneError

    from massspring.grader.report.render import render_text, use_colour, write_json
    from massspring.grader.runner import grade, reference_runs, reference_submission
    from massspring.grader.worker.submission import load_submission

    from massspring.grader.oracle.stored import stored_only

    from massspring.grader.runner import PROPERTY_LIMIT
    from massspring.grader.checks.guard import TimeLimit

    folders = args.scenes or [str(package.assets())]
    for scenes in folders:
        if not os.path.isdir(scenes):
            raise SceneError(f"{scenes}: no such folder of scenes")
    cpu = PROPERTY_LIMIT.cpu if args.cpu_limit is None else args.cpu_limit
    wall = PROPERTY_LIMIT.wall if args.wall_limit is None else args.wall_limit
    if not (cpu > 0 and wall > 0):
        raise SceneError("--cpu-limit and --wall-limit must be > 0 seconds")
    if args.reference and stored_only():
        raise SceneError("--reference: this build has no reference solution to grade (it grades against stored data)")
    if args.reference:
        submission = reference_submission()
    else:
        folder = args.submission or str(package.student_template())
        if not os.path.isdir(folder):
            raise SceneError(f"{folder}: no such submission folder (expected a folder with the four .py files)")
        submission = load_submission(folder)
    runs, problems = reference_runs(folders)
    for problem in problems:  # loudly: a scene the instructor meant to grade is not graded
        print(f"warning: {problem}", file=sys.stderr)
    if not runs:
        raise SceneError(f"{', '.join(folders)}: no gradable scenes (.xml) found")
    report = grade(submission, runs, hidden=args.hidden, free_run=not args.no_free_run,
                   limit=TimeLimit(cpu, wall))
    report.notes[:0] = problems
    if args.json:
        write_json(report, args.json)
    print(render_text(report, colour=use_colour(sys.stdout), verbose=args.verbose))
    if args.fail_under is not None and report.score < args.fail_under - 1e-9:
        return 1
    return 0
