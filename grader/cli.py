"""``massspring grade``: grade a submission folder (or the reference) against test scenes."""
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
    p.add_argument("submission", nargs="?", help="submission folder (default: student_template/)")
    p.add_argument("--reference", action="store_true", help="grade the reference implementation itself")
    p.add_argument("--scenes", metavar="DIR", help="folder of test scenes (default: assets/)")
    p.add_argument("--hidden", action="store_true", help="treat the scenes as hidden (Gradescope visibility)")
    p.add_argument("--json", metavar="OUT.json", help="also write Gradescope's results.json")
    p.add_argument("--verbose", "-v", action="store_true", help="list passing checks too")
    p.add_argument("--no-free-run", action="store_true", help="skip the informative free-running comparison")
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


def run_grade(args) -> int:
    from massspring.reference.scene_file import SceneError

    from massspring.grader.report.render import render_text, use_colour, write_json
    from massspring.grader.runner import grade, reference_runs, reference_submission
    from massspring.grader.worker.submission import load_submission

    from massspring.grader.oracle.stored import stored_only
    from massspring.grader.parallel import available_cores

    scenes = args.scenes or str(package.assets())
    if not os.path.isdir(scenes):
        raise SceneError(f"{scenes}: no such folder of scenes")
    if args.reference and stored_only():
        raise SceneError("--reference: this build has no reference solution to grade (it grades against stored data)")
    if args.reference:
        submission = reference_submission()
    else:
        folder = args.submission or str(package.student_template())
        if not os.path.isdir(folder):
            raise SceneError(f"{folder}: no such submission folder (expected a folder with the four .py files)")
        submission = load_submission(folder)
    parts = parse_parts(args.part)
    runs, problems = reference_runs(scenes, cache=not args.no_cache)
    if not runs:
        raise SceneError(f"{scenes}: no test scenes (test*.xml) found")
    jobs = args.jobs if args.jobs is not None else available_cores()
    report = grade(submission, runs, hidden=args.hidden, free_run=not (args.no_free_run or args.part),
                   components=parts, jobs=max(1, jobs))
    report.notes[:0] = problems
    if args.json:
        write_json(report, args.json)
    print(render_text(report, colour=use_colour(sys.stdout), verbose=args.verbose))
    if args.fail_under is not None and report.score < args.fail_under - 1e-9:
        return 1
    return 0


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
