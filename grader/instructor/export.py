"""``massspring export OUTDIR --format canvas|moodle|csv``: the gradebook in a course system's import layout.

- canvas: Canvas LMS's Gradebook CSV import (Instructure's guide "How do I import grades in the
  Gradebook?"; the header of Canvas's own Gradebook export): Student, ID, SIS User ID, SIS Login ID,
  Section, then one column per assignment, and a "Points Possible" row under the header. Canvas
  matches a row by ID, SIS User ID or SIS Login ID: the roster id goes to SIS User ID, its email
  to SIS Login ID; ID (Canvas's own number) is left empty. An assignment column whose name is
  not in the course creates a new assignment.
- moodle: Moodle 4.x's "Import grades: CSV file" (docs.moodle.org Grade import; gradeimport_csv):
  any header; on upload one maps "Identify user by" (ID number or Email address) and the grade
  column to a grade item. "-" is Moodle's "no grade". A row whose user is not found aborts the
  whole import, so with a roster, submissions not on it are left out (and named).
- csv: id, name, email, total, one column per part, status, reason.

A missing student (on the roster, no submission) and an error row (the grader failed: never a
grade) get no grade (empty, or "-" for Moodle), not a zero.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.instructor import gradebook
from massspring.grader.status import ERROR, MISSING

FORMATS = ("canvas", "moodle", "csv")
CANVAS_COLUMNS = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")
MOODLE_COLUMNS = ("ID number", "Email address", "Full name")
PLAIN_COLUMNS = ("id", "name", "email", "total", *COMPONENT_NAMES, "status", "reason")
NO_GRADE = (MISSING, ERROR)


@dataclass
class Export:
    text: str
    rows: int
    left_out: list[str]  # submissions not on the roster (moodle, canvas with a roster)


def export(outdir, fmt: str, roster=None, assignment: str = "Mass-spring milestone", out_of: float = 100.0) -> Export:
    """The grade file of ``outdir``'s gradebook in layout ``fmt`` (one of FORMATS)."""
    if fmt not in FORMATS:
        raise ValueError(f"--format {fmt}: expected one of {', '.join(FORMATS)}")
    rows = gradebook.read(Path(outdir) / gradebook.NAME)
    entries = roster.students if roster is not None else {}
    for sid in entries:
        rows.setdefault(sid, gradebook.missing_row(sid))
    left_out = sorted(sid for sid in rows if roster is not None and sid not in entries) if fmt != "csv" else []
    kept = [rows[sid] for sid in sorted(rows) if sid not in left_out]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n")  # RFC 4180, as both systems' own exports

    def who(row):
        entry = entries.get(row["id"])
        return (gradebook.cell(entry.name) if entry and entry.name else "", entry.email if entry else "")

    def grade(row, blank=""):
        return blank if row["status"] in NO_GRADE else row["total"]

    if fmt == "canvas":
        writer.writerow((*CANVAS_COLUMNS, assignment))
        writer.writerow(("Points Possible", "", "", "", "", f"{out_of:g}"))
        for row in kept:
            name, email = who(row)
            writer.writerow((name or row["id"], "", row["id"], email, "", grade(row)))
    elif fmt == "moodle":
        writer.writerow((*MOODLE_COLUMNS, assignment))
        for row in kept:
            name, email = who(row)
            writer.writerow((row["id"], email, name, grade(row, "-")))
    else:
        writer.writerow(PLAIN_COLUMNS)
        for row in kept:
            name, email = who(row)
            parts = ["" if row["status"] in NO_GRADE else row.get(c, "") for c in COMPONENT_NAMES]
            writer.writerow((row["id"], name, email, grade(row), *parts, row["status"], row["reason"]))
    return Export(out.getvalue(), len(kept), left_out)


__all__ = ["Export", "export", "FORMATS", "CANVAS_COLUMNS", "MOODLE_COLUMNS", "PLAIN_COLUMNS"]
