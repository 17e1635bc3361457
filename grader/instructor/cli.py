"""``massspring batch``, ``report``, ``export``, ``handout``, ``gradescope``: the instructor tools.

Registered through reference.cli.COMMAND_MODULES; a student handout leaves this module out,
so its ``massspring`` has ``simulate`` and ``grade`` only. The work is imported when a
command runs, not when the parser is built.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from massspring.reference.scene_xml import SceneError

from massspring.reference import package

NO_OS_SANDBOX_ENV = "MASSSPRING_NO_OS_SANDBOX"  # =1: as --no-os-sandbox (a test machine without bubblewrap)


def add_parsers(sub) -> None:
    p = sub.add_parser(
        "batch", help="grade a whole class, each submission in a sandbox",
        description="Grade every submission in SUBMISSIONS (one folder or one .zip per student; the identifier is "
                    "the folder or zip name) in its own sandboxed process. Writes OUTDIR/gradebook.csv (one row per "
                    "submission: id, total, a column per part, status, seconds, reason), OUTDIR/students/<id>/results.json "
                    "(Gradescope's schema) and OUTDIR/students/<id>/feedback.md, each as soon as it is finished. Running the "
                    "same command again grades only what is missing. Scenes that are not byte-identical to a public "
                    "scene are hidden: their feedback never shows a reference state.")
    p.add_argument("submissions", metavar="SUBMISSIONS", help="folder of submissions (folders and/or .zip files)")
    p.add_argument("-o", "--output", metavar="OUTDIR", required=True, help="where the gradebook and feedback go")
    p.add_argument("--scenes", metavar="DIR", action="append",
                   help="folder of scenes: every .xml in it is graded; give it several times to add folders "
                        "(public plus hidden; default: assets/)")
    p.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1, metavar="N",
                   help="submissions graded at once (default: the number of cores, %(default)s here)")
    p.add_argument("--timeout", type=float, default=300.0, metavar="S",
                   help="CPU seconds per submission, its sandboxed processes together (default: %(default)g); "
                        "machine load does not count")
    p.add_argument("--wall-timeout", type=float, default=None, metavar="S",
                   help="wall-clock backstop per submission against sleeping or blocking code (default: "
                        "4 x --timeout, at least --timeout + 600); a row it ends is graded again by the next run")
    p.add_argument("--cpu-limit", type=float, default=None, metavar="S",
                   help="CPU seconds per property check (default 5; scene checks get it scaled by their steps)")
    p.add_argument("--wall-limit", type=float, default=None, metavar="S",
                   help="wall-clock backstop per property check (default 300)")
    p.add_argument("--memory", type=int, default=1024, metavar="MB",
                   help="address-space limit of a submission's process in MB (default: %(default)s)")
    p.add_argument("--force", action="store_true", help="grade again submissions already in the gradebook")
    p.add_argument("--only", action="append", default=[], metavar="ID",
                   help="grade only this submission, even if already graded (repeatable)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar: one line per submission")
    p.add_argument("--no-os-sandbox", action="store_true",
                   help="grade without bubblewrap (which batch otherwise requires): the submission's code then "
                        "sees the machine's files and network, held back only by resource limits, its own user "
                        "id (as root) and Python-level rules it runs beside; for trusted code only")
    p.add_argument("--cluster", metavar="ADDRESS",
                   help="grade on the dask.distributed cluster whose scheduler is at ADDRESS (e.g. tcp://host:8786; "
                        "needs the extra: pip install \".[cluster]\"); --jobs is then ignored")
    p.add_argument("--roster", metavar="ROSTER.csv",
                   help="the class list (columns id and, optionally, name and email): a 'missing' row for each "
                        "student without a submission, submissions not on it named; kept as OUTDIR/roster.csv")
    p.set_defaults(run=run_batch)

    r = sub.add_parser(
        "report", help="write the class report of a batch's output folder",
        description="Write OUTDIR/class-report.html and OUTDIR/class-report.md from OUTDIR/gradebook.csv and each "
                    "OUTDIR/<id>/results.json (batch writes them too): score distributions, the failing checks ranked "
                    "by how many students fail them with their diagnoses, students grouped by identical mistakes, "
                    "status counts, the slowest submissions, time-outs that cluster in time, and the roster's "
                    "missing and unknown students.")
    r.add_argument("outdir", metavar="OUTDIR", help="a batch's output folder")
    r.add_argument("--roster", metavar="ROSTER.csv", help="the class list (default: OUTDIR/roster.csv if there is one)")
    r.set_defaults(run=run_report)

    e = sub.add_parser(
        "export", help="write the grades in a course system's import layout",
        description="Write the gradebook of OUTDIR as a CSV file to import: canvas (Canvas's Gradebook import: "
                    "Student, ID, SIS User ID, SIS Login ID, Section, the assignment, and a Points Possible row), "
                    "moodle (Moodle's CSV grade import: ID number, Email address, Full name, the assignment) or csv "
                    "(id, name, email, total, a column per part, status, reason). Missing students and error rows "
                    "get no grade, not a zero.")
    e.add_argument("outdir", metavar="OUTDIR", help="a batch's output folder")
    e.add_argument("--format", required=True, choices=("canvas", "moodle", "csv"), help="the layout")
    e.add_argument("-o", "--output", metavar="FILE", help="where to write (default: OUTDIR/grades-FORMAT.csv)")
    e.add_argument("--roster", metavar="ROSTER.csv", help="names and emails (default: OUTDIR/roster.csv if any)")
    e.add_argument("--assignment", default="Mass-spring milestone", metavar="NAME",
                   help="the assignment's column name in Canvas or Moodle (default: %(default)s)")
    e.set_defaults(run=run_export)

    c = sub.add_parser(
        "cluster-check", help="check a dask cluster's workers before a batch",
        description="Ask each worker of the dask.distributed cluster at ADDRESS for its massspring (version and code "
                    "fingerprint), numpy and Python versions and say whether they match this machine's. Exit "
                    "status 2 if one does not, or the cluster cannot be reached or has no workers.")
    c.add_argument("address", metavar="ADDRESS", help="the scheduler's address, e.g. tcp://host:8786")
    c.set_defaults(run=run_cluster_check)

    h = sub.add_parser(
        "handout", help="build the folder students receive",
        description="Build OUTDIR: the simulator framework, the student template, the public scenes with their "
                    "stored reference data, and the grader (which grades against the stored data and gives the "
                    "same scores as the full grader), but no source of the four solution components. "
                    "Install it with `pip install OUTDIR`.")
    h.add_argument("outdir", metavar="OUTDIR", help="folder to create (must not exist, or be empty)")
    h.add_argument("--scenes", metavar="DIR", help="the public scenes (default: assets/)")
    h.set_defaults(run=run_handout)

    g = sub.add_parser(
        "gradescope", help="build a Gradescope autograder zip",
        description="Build OUTZIP for Gradescope: setup.sh, run_autograder, the grader without the solution "
                    "components, the public scenes (assets/) and the scenes of --scenes (hidden unless identical to "
                    "a public one), all with stored reference data. run_autograder grades "
                    "$AUTOGRADER_ROOT/submission (default root /autograder) in a sandbox and writes "
                    "$AUTOGRADER_ROOT/results/results.json.")
    g.add_argument("outzip", metavar="OUTZIP", help="the .zip to write")
    g.add_argument("--scenes", metavar="DIR", help="scenes to grade with besides the public ones, e.g. the "
                                                   "hidden ones (default: none)")
    g.add_argument("--public-scenes", metavar="DIR", help="the public scenes (default: assets/)")
    g.add_argument("--timeout", type=float, default=600.0, metavar="S", help="seconds for the submission "
                                                                            "(default: %(default)g)")
    g.add_argument("--memory", type=int, default=1024, metavar="MB", help="its memory limit (default: %(default)s)")
    g.set_defaults(run=run_gradescope)


def _folder(path, what: str) -> Path:
    if not os.path.isdir(path):
        raise SceneError(f"{path}: no such folder of {what}")
    return Path(path).resolve()


def run_batch(args) -> int:
    from massspring.grader.instructor.batch import BatchOptions, run_batch as batch

    from massspring.grader.checks.guard import TimeLimit
    from massspring.grader.runner import PROPERTY_LIMIT

    if args.jobs < 1 or args.timeout <= 0 or args.memory < 64:
        raise SceneError("--jobs must be >= 1, --timeout > 0 and --memory >= 64")
    if any(t is not None and not t > 0 for t in (args.wall_timeout, args.cpu_limit, args.wall_limit)):
        raise SceneError("--wall-timeout, --cpu-limit and --wall-limit must be > 0 seconds")
    public = Path(str(package.assets()))
    folders = [_folder(f, "scenes") for f in (args.scenes or [str(public)])]
    check_limit = None
    if args.cpu_limit is not None or args.wall_limit is not None:
        check_limit = TimeLimit(args.cpu_limit or PROPERTY_LIMIT.cpu, args.wall_limit or PROPERTY_LIMIT.wall)
    options = BatchOptions(submissions=_folder(args.submissions, "submissions"),
                           outdir=Path(args.output).resolve(),
                           scenes=folders[0], more_scenes=tuple(folders[1:]), wall_timeout=args.wall_timeout,
                           check_limit=check_limit, jobs=args.jobs,
                           timeout=args.timeout, memory_mb=args.memory, force=args.force, only=tuple(args.only),
                           progress=False if args.no_progress else None,
                           public_scenes=public if public.is_dir() else None, cluster=args.cluster,
                           roster=Path(args.roster).resolve() if args.roster else None,
                           os_sandbox=not (args.no_os_sandbox or os.environ.get(NO_OS_SANDBOX_ENV) == "1"))
    try:
        return batch(options)
    except ValueError as exc:
        raise SceneError(str(exc)) from None


def _output_roster(outdir: Path, given):
    from massspring.grader.instructor.roster import NAME, RosterError, read_roster
    path = Path(given) if given else outdir / NAME
    if given is None and not path.is_file():
        return None
    try:
        return read_roster(path)
    except RosterError as exc:
        raise SceneError(str(exc)) from None


def _batch_output(path) -> Path:
    from massspring.grader.instructor.gradebook import NAME
    outdir = _folder(path, "batch output")
    if not (outdir / NAME).is_file():
        raise SceneError(f"{outdir}: no {NAME} (is it the -o folder of a massspring batch?)")
    return outdir


def run_report(args) -> int:
    from massspring.grader.instructor import class_report

    outdir = _batch_output(args.outdir)
    report = class_report.write(outdir, _output_roster(outdir, args.roster))
    print(f"class report of {len(report.students)} students: {outdir / class_report.HTML} "
          f"and {outdir / class_report.MARKDOWN}")
    return 0


def run_export(args) -> int:
    from massspring.grader.instructor.export import export
    from massspring.grader.report.render import write_text

    outdir = _batch_output(args.outdir)
    done = export(outdir, args.format, _output_roster(outdir, args.roster), assignment=args.assignment)
    out = Path(args.output) if args.output else outdir / f"grades-{args.format}.csv"
    write_text(done.text, out)
    if done.left_out:
        print(f"left out {len(done.left_out)} submission(s) not on the roster (the import would not find them): "
              f"{', '.join(done.left_out)}", file=sys.stderr)
    print(f"{done.rows} rows written to {out} ({args.format})")
    return 0


def run_cluster_check(args) -> int:
    from massspring.grader.instructor.cluster import cluster_check
    return cluster_check(args.address)


def run_handout(args) -> int:
    from massspring.grader.instructor.handout import build_handout

    scenes = _folder(args.scenes or str(package.assets()), "scenes")
    try:
        out = build_handout(Path(args.outdir), scenes)
    except FileExistsError as exc:
        raise SceneError(str(exc)) from None
    print(f"handout written to {out}; students install it with: python -m pip install {out}")
    return 0


def run_gradescope(args) -> int:
    from massspring.grader.instructor.gradescope import build_autograder

    hidden = _folder(args.scenes, "scenes") if args.scenes else None
    public = _folder(args.public_scenes or str(package.assets()), "scenes")
    out = build_autograder(Path(args.outzip), public, hidden,
                           timeout=args.timeout, memory_mb=args.memory)
    print(f"Gradescope autograder written to {out}")
    return 0


if __name__ == "__main__":
    from massspring.reference.cli import main
    sys.exit(main())
