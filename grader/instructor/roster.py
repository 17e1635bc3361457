"""A class roster: who should have submitted (``batch --roster`` and ``report --roster``).

A CSV file with a header row naming an ``id`` column (the submission's identifier: its folder
or zip name) and, optionally, ``name`` and ``email``; header names are case-insensitive and
other columns are ignored. UTF-8, with or without the byte-order mark spreadsheets add.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

from massspring.grader.report.render import write_text

COLUMNS = ("id", "name", "email")
NAME = "roster.csv"  # the copy a batch keeps in its output folder


class RosterError(ValueError):
    """The roster file is unusable; the message names the file and the line."""


@dataclass(frozen=True)
class RosterEntry:
    id: str
    name: str = ""
    email: str = ""


@dataclass
class Roster:
    path: Path
    students: dict[str, RosterEntry]  # id -> entry, in file order


def read_roster(path) -> Roster:
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise RosterError(f"{path}: cannot read the roster ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        line = path.read_bytes()[:exc.start].count(b"\n") + 1
        raise RosterError(f"{path} line {line}: not UTF-8 text (save the roster as UTF-8 CSV)") from None
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(reader, None)
        if header is None:
            raise RosterError(f"{path}: the roster is empty; expected a header row with an 'id' column")
        names = [h.strip().lower() for h in header]
        if "id" not in names:
            raise RosterError(f"{path} line 1: no 'id' column in the header (found: {', '.join(header) or 'nothing'}); "
                              "expected id and, optionally, name and email")
        where = {c: names.index(c) for c in COLUMNS if c in names}
        students, lines = {}, {}
        for fields in reader:
            line = reader.line_num
            if not any(f.strip() for f in fields):
                continue
            value = {c: (fields[i].strip() if i < len(fields) else "") for c, i in where.items()}
            sid = value["id"]
            if not sid:
                raise RosterError(f"{path} line {line}: the id is empty")
            if sid in students:
                raise RosterError(f"{path} line {line}: id {sid!r} is already on line {lines[sid]}")
            students[sid], lines[sid] = RosterEntry(sid, value.get("name", ""), value.get("email", "")), line
    except csv.Error as exc:
        raise RosterError(f"{path} line {reader.line_num}: not valid CSV ({exc})") from None
    if not students:
        raise RosterError(f"{path}: the roster has a header but no students")
    return Roster(path, students)


def write_roster(roster: Roster, path) -> None:
    """The roster's columns id, name, email (the copy kept beside a gradebook)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for entry in roster.students.values():
        writer.writerow((entry.id, entry.name, entry.email))
    write_text(out.getvalue(), path)


__all__ = ["Roster", "RosterEntry", "RosterError", "read_roster", "write_roster", "NAME", "COLUMNS"]
