"""``massspring pack [DIR] -o submission.zip``: the four files, checked, in the zip a grader expects.

Before writing, every file of the contract (reference.contract.COMPONENTS) must be there,
import, define its class and the methods the grader calls; otherwise nothing is written and
each problem is named. The zip holds exactly the four files at its root, which is what
Gradescope's autograder and ``massspring batch`` look for, with fixed timestamps so packing
the same files twice gives the same bytes.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from massspring.reference import package
from massspring.reference.atomic import atomic_write
from massspring.reference.contract import COMPONENTS

# zipfile and the submission loader are imported where they are used: `massspring` imports this
# module to build its parser, so every command, `simulate` too, would pay for them at start-up


EXIT_NOT_PACKED = 2  # the status of a usage error, as for every massspring command
ZIP_DATE = (1980, 1, 1, 0, 0, 0)  # the earliest date a zip can hold: the same files give the same bytes


@dataclass
class PackCheck:
    problems: list[str] = field(default_factory=list)  # any of these: nothing is written
    notes: list[str] = field(default_factory=list)  # worth knowing, not a reason to refuse

    @property
    def ok(self) -> bool:
        return not self.problems


def check_folder(folder) -> PackCheck:
    """What stops ``folder`` from being handed in (problems) and what is worth a word (notes)."""
    folder = Path(folder)
    result = PackCheck()
    if not folder.is_dir():
        result.problems.append(f"{folder}: no such folder (expected a folder with the four .py files)")
        return result
    from massspring.grader.worker.submission import load_submission

    submission = load_submission(folder)
    template = package.student_template()
    for c in COMPONENTS:
        if c.name in submission.errors:
            result.problems.append(submission.errors[c.name])
            continue
        cls = submission.classes[c.name]
        missing = [m for m in c.methods if not callable(getattr(cls, m, None))]
        if missing:
            result.problems.append(f"{c.file}: class {c.name} has no method {', '.join(missing)} "
                                   f"(the grader calls {', '.join(c.methods)})")
        if (template / c.file).is_file() and (folder / c.file).read_bytes() == (template / c.file).read_bytes():
            result.notes.append(f"{c.file} is unchanged from the template ({c.name} scores 0 until you write it)")
        if submission.output.get(c.name):
            result.notes.append(f"{c.file} prints while it is imported (the grader shows that output)")
    others = sorted(p.name for p in folder.glob("*.py") if p.name not in {c.file for c in COMPONENTS})
    if others:
        result.notes.append(f"left out: {', '.join(others)} (each graded file is loaded on its own and "
                            "cannot import its neighbours)")
    return result


def write_zip(folder, out) -> Path:
    """The four files of ``folder`` at the root of the zip ``out``, written atomically."""
    import zipfile

    folder, out = Path(folder), Path(out)
    with atomic_write(out, "wb") as f, zipfile.ZipFile(f, "w", zipfile.ZIP_DEFLATED) as z:
        for c in COMPONENTS:
            info = zipfile.ZipInfo(c.file, date_time=ZIP_DATE)
            info.external_attr = 0o100644 << 16  # a regular file, readable by the grader
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, (folder / c.file).read_bytes())
    return out


def add_parser(sub) -> None:
    p = sub.add_parser("pack", help="check the four files and zip them for hand-in",
                       description="Check that spring_force.py, gravitational_force.py, drag_damping_force.py and "
                                   "symplectic_euler.py are in DIR, import, and define their classes and methods, then "
                                   "write them (and nothing else) at the root of a zip, as Gradescope and "
                                   "`massspring batch` expect. Exit status 0 when written, 2 when a file is missing "
                                   "or broken (nothing is written then).")
    p.add_argument("folder", nargs="?", default=".", metavar="DIR", help="your submission folder (default: .)")
    p.add_argument("-o", "--output", default="submission.zip", metavar="OUT.zip",
                   help="the zip to write (default: submission.zip)")
    p.set_defaults(run=run_pack)


def run_pack(args) -> int:
    import sys

    out = Path(args.output)
    if out.suffix.lower() != ".zip":
        print(f"error: {out}: the output must be a .zip", file=sys.stderr)
        return EXIT_NOT_PACKED
    result = check_folder(args.folder)
    for note in result.notes:
        print(f"note: {note}", file=sys.stderr)
    if not result.ok:
        for problem in result.problems:
            print(f"error: {problem}", file=sys.stderr)
        print(f"nothing written: fix the {'problem' if len(result.problems) == 1 else 'problems'} above and pack again",
              file=sys.stderr)
        return EXIT_NOT_PACKED
    try:
        write_zip(args.folder, out)
    except OSError as exc:
        print(f"error: {out}: cannot write the zip ({exc.strerror or exc})", file=sys.stderr)
        return EXIT_NOT_PACKED
    print(f"wrote {out}: {', '.join(c.file for c in COMPONENTS)} ({out.stat().st_size} bytes)")
    return 0
