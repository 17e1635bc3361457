"""What a class got wrong, read from a batch's output folder (data only; class_render draws it).

Inputs: OUTDIR/gradebook.csv (one row per student) and each OUTDIR/<id>/results.json (its
tests, and in ``extra_data`` the status and when grading started and finished). A results.json
whose status is not the row's is from an earlier run: its checks are not counted (the row is).

A failing check's *diagnosis* is the known mistake its message names ("It looks like the force
has the wrong sign"), or for a check that did not run to the end, how it ended (raised
ValueError, timed out, not implemented yet). A student's *signature* is the set of (component,
check, diagnosis) of its failing property and load checks (its failing scenes when only scenes
fail): students with the same signature made the same mistake, so one explanation reaches all.
"""
from __future__ import annotations

import json
import re
import statistics
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.instructor import gradebook
from massspring.grader.status import ERROR, MISSING, NOT_GRADABLE, STATUSES, TIMEOUT

BINS = 10
SLOWEST = 10
CLUSTER_MIN = 3  # time-outs running together before they are called a cluster
CLUSTER_SHARE = 0.5  # ... and at least this share of the rows that finished meanwhile
CLUSTER_GAP = 5.0  # seconds: a grading slot starts its next submission this soon after the last one ends
UNSCORED = (MISSING, NOT_GRADABLE, ERROR)  # no grade: left out of the score distribution

_DIAGNOSIS = re.compile(r"It looks like (.+?)\.(?:\s|$)")
_RAISED = re.compile(r"^raised (\w+)")
_LOAD = re.compile(r": (SyntaxError)|: (\w+) while importing| (is missing) from| defines (no class named \w+)")  # submission.py


@dataclass(frozen=True, order=True)
class Failure:
    component: str
    check: str  # "check_hookes_law", "scene SpringTests/test00symplectic", "load"
    kind: str  # "property", "scene", "load"
    diagnosis: str = ""  # "" when no known mistake matched

    def label(self) -> str:
        return f"{self.component}.{self.check}" + (f": {self.diagnosis}" if self.diagnosis else "")


@dataclass
class Student:
    id: str
    row: dict
    failures: dict = field(default_factory=dict)  # Failure -> the message this student got
    started: float | None = None  # wall clock (epoch s) when grading started and finished
    finished: float | None = None
    checks_known: bool = False  # its results.json belongs to its row
    on_roster: bool = True
    name: str = ""
    email: str = ""

    @property
    def status(self) -> str:
        return self.row["status"]

    @property
    def seconds(self) -> float:
        return _number(self.row.get("seconds"))

    def signature(self) -> tuple:
        found = [f for f in self.failures if f.kind != "scene"] or list(self.failures)
        return tuple(sorted(set(found)))


@dataclass
class Distribution:
    name: str  # "total" or a component
    out_of: float
    values: list[float]
    bins: list[int]  # BINS equal bins over [0, out_of]; full marks fall in the last

    @property
    def mean(self) -> float:
        return statistics.fmean(self.values) if self.values else 0.0

    @property
    def median(self) -> float:
        return statistics.median(self.values) if self.values else 0.0

    @property
    def full(self) -> int:
        return sum(v >= self.out_of - 0.005 for v in self.values)

    @property
    def zero(self) -> int:
        return sum(v <= 0.005 for v in self.values)


@dataclass
class RankedCheck:
    component: str
    check: str
    kind: str
    students: list[str]
    diagnoses: list[tuple[str, list[str], str]]  # (diagnosis, its students, one student's message), largest first


@dataclass
class Group:
    signature: tuple  # of Failure
    students: list[str]


@dataclass
class TimeoutCluster:
    ids: list[str]  # the time-outs to regrade
    start: float
    end: float
    finished_meanwhile: int  # rows of any status that finished in [start, end]


@dataclass
class ClassReport:
    outdir: Path
    students: dict[str, Student]
    distributions: list[Distribution]
    checks: list[RankedCheck]  # property and load checks, most students first
    scenes: list[RankedCheck]
    groups: list[Group]
    statuses: dict[str, list[str]]  # every status in STATUSES -> its students
    slowest: list[Student]
    clusters: list[TimeoutCluster]
    untimed_timeouts: list[str]  # time-outs without a finish time (no results.json of this run)
    not_on_roster: list[str]
    roster_used: bool
    notes: list[str]


def _number(text) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        return 0.0


def diagnosis_of(message: str) -> str:
    found = _DIAGNOSIS.search(message)
    if found:
        return found.group(1)
    if message.startswith("not implemented yet"):
        return "not implemented yet"
    if message.startswith("did not finish within"):
        return "timed out"
    raised = _RAISED.match(message)
    if raised:
        return f"raised {raised.group(1)}"
    load = _LOAD.search(message)
    if load:
        syntax, importing, missing, no_class = load.groups()
        return syntax or (f"raised {importing} while importing" if importing else "the file is missing" if missing
                          else no_class)
    return ""


def failures_of(results: dict) -> dict:
    """Failure -> message for each failing test of a results.json (checks not run are left out)."""
    found = {}
    for test in results.get("tests", []):
        if test.get("status") != "failed":
            continue
        output = test.get("output", "")
        if output.startswith("not run"):
            continue
        component, _, check = test.get("name", "").partition(": ")
        tags = test.get("tags") or []
        kind = tags[1] if len(tags) > 1 else ("scene" if check.startswith("scene ") else "property")
        message = output.split("\n\nYour code printed:")[0]
        failure = Failure(component, check, kind, "" if kind == "scene" else diagnosis_of(message))
        found.setdefault(failure, message)
    return found


def load_student(outdir: Path, row: dict) -> Student:
    student = Student(row["id"], row)
    try:
        results = json.loads((gradebook.student_folder(outdir, row["id"]) / gradebook.RESULTS).read_text(encoding="utf-8"))
        extra = results.get("extra_data") or {}
    except (OSError, ValueError, AttributeError):
        return student
    if not isinstance(results, dict) or extra.get("status") != row["status"]:
        return student
    student.checks_known = True
    student.failures = failures_of(results)
    if isinstance(extra.get("finished"), (int, float)):
        student.finished = float(extra["finished"])
        student.started = float(extra.get("started", student.finished - student.seconds))
    return student


def distribution(name: str, out_of: float, values: list[float]) -> Distribution:
    bins = [0] * BINS
    for v in values:
        bins[max(0, min(int(v / out_of * BINS) if out_of else 0, BINS - 1))] += 1
    return Distribution(name, out_of, values, bins)


def rank(students: list[Student], kinds: tuple[str, ...]) -> list[RankedCheck]:
    by_check = defaultdict(lambda: defaultdict(list))  # (component, check, kind) -> diagnosis -> ids
    messages = {}
    for s in students:
        for f, message in s.failures.items():
            if f.kind in kinds:
                by_check[(f.component, f.check, f.kind)][f.diagnosis].append(s.id)
                messages.setdefault((f.component, f.check, f.diagnosis), message)
    ranked = []
    for (component, check, kind), diagnoses in by_check.items():
        ids = sorted({i for group in diagnoses.values() for i in group})
        rows = sorted(((d, sorted(g), messages[(component, check, d)]) for d, g in diagnoses.items()),
                      key=lambda t: (-len(t[1]), t[0]))
        ranked.append(RankedCheck(component, check, kind, ids, rows))
    ranked.sort(key=lambda c: (-len(c.students), COMPONENT_NAMES.index(c.component)
                               if c.component in COMPONENT_NAMES else len(COMPONENT_NAMES), c.check))
    return ranked


def group(students: list[Student]) -> list[Group]:
    by_signature = defaultdict(list)
    for s in students:
        if s.failures:
            by_signature[s.signature()].append(s.id)
    groups = [Group(sig, sorted(ids)) for sig, ids in by_signature.items()]
    groups.sort(key=lambda g: (-len(g.students), g.students[0]))
    return groups


def timeout_clusters(students: list[Student]) -> list[TimeoutCluster]:
    """Time-outs that ran at the same time while few other rows finished: a sign of machine load.

    Time-outs are chained while each started before the chain's last one finished, or within
    CLUSTER_GAP seconds after (they ran together, or one after the other in the same slots); a chain of CLUSTER_MIN or more in which time-outs are at least CLUSTER_SHARE of
    all rows finishing between its first start and its last finish is a cluster. A student's
    endless loop times out on its own, whenever its turn comes, amid rows that finish normally.
    """
    timed = [s for s in students if s.finished is not None]
    outs = sorted((s for s in timed if s.status == TIMEOUT), key=lambda s: s.started)
    chains = []
    for s in outs:
        if chains and s.started <= max(t.finished for t in chains[-1]) + CLUSTER_GAP:
            chains[-1].append(s)
        else:
            chains.append([s])
    clusters = []
    for chain in chains:
        if len(chain) < CLUSTER_MIN:
            continue
        start, stop = min(s.started for s in chain), max(s.finished for s in chain)
        meanwhile = sum(start <= s.finished <= stop for s in timed)
        if len(chain) >= CLUSTER_SHARE * meanwhile:
            clusters.append(TimeoutCluster(sorted(s.id for s in chain), start, stop, meanwhile))
    return clusters


def build(outdir, roster=None) -> ClassReport:
    """The class report of ``outdir``; ``roster`` (roster.Roster) adds the roster's findings."""
    from massspring.grader.report.results import load_weights

    outdir = Path(outdir)
    rows = gradebook.read(outdir / gradebook.NAME)
    notes = []
    if not rows:
        notes.append(f"{outdir / gradebook.NAME}: no gradebook rows")
    students = {sid: load_student(outdir, row) for sid, row in rows.items()}
    for sid in sorted(set(roster.students) - set(students)) if roster is not None else ():
        students[sid] = Student(sid, gradebook.missing_row(sid))
    stale = [s.id for s in students.values() if not s.checks_known and s.status not in UNSCORED]
    if stale:
        notes.append(f"{len(stale)} row(s) have no results.json of their own grading, so their checks are not "
                     f"counted: {', '.join(stale)}")
    not_on_roster = []
    if roster is not None:
        for s in students.values():
            entry = roster.students.get(s.id)
            s.on_roster = entry is not None
            if entry is not None:
                s.name, s.email = entry.name, entry.email
        not_on_roster = sorted(s.id for s in students.values() if not s.on_roster)
    scored = [s for s in students.values() if s.status not in UNSCORED]
    points = {c: float(spec["points"]) for c, spec in load_weights()["components"].items()}
    distributions = [distribution("total", sum(points.values()), [_number(s.row["total"]) for s in scored])]
    distributions += [distribution(c, points.get(c, 0.0), [_number(s.row.get(c)) for s in scored])
                      for c in COMPONENT_NAMES]
    ordered = sorted(students.values(), key=lambda s: s.id)
    statuses = {status: [s.id for s in ordered if s.status == status] for status in STATUSES}
    slowest = sorted((s for s in ordered if s.status != MISSING), key=lambda s: -s.seconds)[:SLOWEST]
    untimed = [s.id for s in ordered if s.status == TIMEOUT and s.finished is None]
    return ClassReport(outdir, students, distributions, rank(ordered, ("property", "load")), rank(ordered, ("scene",)),
                       group(ordered), statuses, slowest, timeout_clusters(ordered), untimed, not_on_roster,
                       roster is not None, notes)


HTML, MARKDOWN = "class-report.html", "class-report.md"


def write(outdir, roster=None) -> ClassReport:
    """Build the report of ``outdir`` and write OUTDIR/class-report.html and class-report.md."""
    from massspring.grader.report.class_render import markdown, page
    from massspring.grader.report.render import write_text

    report = build(outdir, roster)
    write_text(page(report), Path(outdir) / HTML)
    write_text(markdown(report), Path(outdir) / MARKDOWN)
    return report


__all__ = ["ClassReport", "Student", "Failure", "Distribution", "RankedCheck", "Group", "TimeoutCluster", "build",
           "diagnosis_of", "failures_of", "timeout_clusters", "write", "HTML", "MARKDOWN"]
