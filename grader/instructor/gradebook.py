"""The gradebook: one CSV row per submission, rewritten atomically after each one finishes.

Columns: id, total, one per component, status, seconds, reason. ``status`` is one of
STATUSES (massspring.grader.status says what each means); an ``error`` row (the grader failed) and a
``missing`` row (on the roster, no submission) have empty scores. ``reason`` says why in one line. Rows are
sorted by id, so an interrupted-and-resumed batch writes the same file as an uninterrupted one
(apart from the seconds).
"""
from __future__ import annotations

import csv
import io
from pathlib import Path

from massspring.reference.atomic import atomic_write
from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.status import ERROR, GRADED, MISSING, PRECEDENCE, STATUSES
NAME = "gradebook.csv"
RESULTS = "results.json"  # OUTDIR/<id>/results.json, beside the gradebook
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
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return {}
    rows = {}
    for row in csv.DictReader(io.StringIO(text)):
        if row.get("id") and row.get("status") in STATUSES:
            rows[row["id"]] = {c: row.get(c, "") for c in COLUMNS}
    return rows


def write(path, rows: dict[str, dict]) -> None:
    """Write all rows, sorted by id, atomically (a reader never sees half a file)."""
    path = Path(path)
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for sid in sorted(rows):
        writer.writerow({c: rows[sid].get(c, "") for c in COLUMNS})
    with atomic_write(path, encoding="utf-8") as f:
        f.write(out.getvalue())
