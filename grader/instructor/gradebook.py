"""The gradebook: one CSV row per submission, rewritten atomically after each one finishes.

Columns: id, total, one per component, status, seconds, reason. ``status`` is one of
STATUSES (massspring.grader.status says what each means); an ``error`` row (the grader failed) and a
``missing`` row (on the roster, no submission) have empty scores. ``reason`` says why in one line. Rows are
sorted by id, so an interrupted-and-resumed batch writes the same file as an uninterrupted one
(apart from the seconds).

Any id round-trips (``id_cell`` / ``id_of``): one that a spreadsheet would read as a formula
(starting with = + - @, a tab or a carriage return) or that starts with the quote used to defuse
those is written with one more leading quote, which ``read`` takes off; commas, quotes and line
breaks are the csv module's to quote; names that are not valid UTF-8 keep their bytes.
"""
from __future__ import annotations

import csv
import io
from pathlib import Path

from massspring.reference.atomic import atomic_write
from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.status import ERROR, GRADED, MISSING, PRECEDENCE, STATUSES
NAME = "gradebook.csv"
RESULTS = "results.json"  # OUTDIR/students/<id>/results.json
STUDENTS = "students"  # one folder per submission, apart from the batch's own files: no id can collide


def student_folder(outdir, sid: str) -> Path:
    """Where one submission's results.json and feedback files go."""
    return Path(outdir) / STUDENTS / sid
COLUMNS = ("id", "total", *COMPONENT_NAMES, "status", "seconds", "reason")
REASON_LIMIT = 300


def status_of(incidents) -> tuple[str, str]:
    """(status, reason) from a list of (status, reason) incidents, by PRECEDENCE."""
    for status in PRECEDENCE:
        reasons = [r for s, r in incidents if s == status]
        if reasons:
            more = f" (and {len(reasons) - 1} more)" if len(reasons) > 1 else ""
            return status, reasons[0] + more
    return GRADED, ""


def cell(text: str) -> str:
    """One line, bounded, and never read as a formula by a spreadsheet."""
    text = " ".join(str(text).split())[:REASON_LIMIT]
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def id_cell(sid: str) -> str:
    """An id as written in the CSV: never a formula, and ``id_of`` gives it back exactly."""
    return "'" + sid if sid[:1] in (*FORMULA_START, "'") else sid


def id_of(text: str) -> str:
    return text[1:] if text[:1] == "'" else text


def make_row(sid: str, scores: dict, status: str, reason: str, seconds: float) -> dict:
    """A gradebook row; an ``error`` row (the grader failed) and a ``missing`` one have no score at all, not a zero."""
    graded = status not in (ERROR, MISSING)
    row = {"id": sid, "total": f"{sum(scores.values()):.2f}" if graded else "", "status": status,
           "seconds": f"{seconds:.1f}", "reason": cell(reason)}
    for c in COMPONENT_NAMES:
        row[c] = f"{scores.get(c, 0.0):.2f}" if graded else ""
    return row


def missing_row(sid: str) -> dict:
    """The row of a roster student without a submission: no score."""
    return make_row(sid, {}, MISSING, "no submission", 0.0)


def read(path) -> dict[str, dict]:
    """id -> row of an existing gradebook (empty if there is none or it is unreadable)."""
    try:
        with open(path, encoding="utf-8", errors="surrogateescape", newline="") as f:
            text = f.read()
    except OSError:
        return {}
    rows = {}
    try:
        for row in csv.DictReader(io.StringIO(text, newline="")):
            if row.get("id") and row.get("status") in STATUSES:
                rows[id_of(row["id"])] = {c: row.get(c, "") or "" for c in COLUMNS} | {"id": id_of(row["id"])}
    except csv.Error:
        return {}
    return rows


def write(path, rows: dict[str, dict]) -> None:
    """Write all rows, sorted by id, atomically (a reader never sees half a file)."""
    path = Path(path)
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for sid in sorted(rows):
        writer.writerow({c: rows[sid].get(c, "") for c in COLUMNS} | {"id": id_cell(sid)})
    with atomic_write(path, encoding="utf-8", errors="surrogateescape", newline="") as f:
        f.write(out.getvalue())
