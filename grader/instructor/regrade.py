"""Regrade what changed: which rows of a batch's gradebook are stale, and why.

A grade depends on the submission's bytes and on three things besides: the scenes, the weights
and the grader's code. Each results.json records them in ``extra_data`` (``digest`` of the
submission; ``grading``: {"scenes", "weights", "grader"}); OUTDIR/batch.json keeps, for the
scenes digests of recent runs, the digest of each scene file, so a rerun can say which scenes
changed. A row is regraded when any of them differs, or when the grader failed on it last time.
"""
from __future__ import annotations

import hashlib
import json
import os
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from massspring.reference import package

from massspring.grader.instructor import archive, gradebook
from massspring.grader.checks.guard import WALL_CLOCK_MARK
from massspring.grader.status import REGRADED, TIMEOUT

BATCH = "batch.json"
KEPT_RUNS = 8  # scene lists kept in batch.json
NOT_GRADING = ("grader/instructor", "reference/render", "reference/bench", "reference/scripts")  # code no grade depends on
NOT_GRADED_YET = "not graded yet"


def scene_digests(scenes) -> dict[str, str]:
    """Scene name -> digest, for one folder of scenes or several (then named FOLDER/scene)."""
    from massspring.grader.runner import find_scenes
    folders = [scenes] if isinstance(scenes, (str, os.PathLike)) else list(scenes)
    digests = {}
    for folder in folders:
        prefix = "" if len(folders) == 1 else Path(folder).name + "/"
        for p in find_scenes(folder):
            digests[prefix + os.path.relpath(p, folder)] = hashlib.sha256(Path(p).read_bytes()).hexdigest()
    return digests


def combined(digests: dict[str, str]) -> str:
    h = hashlib.sha256()
    for name in sorted(digests):
        h.update(name.encode() + b"\0" + digests[name].encode() + b"\n")
    return h.hexdigest()


def code_digest() -> str:
    """The grading code's fingerprint: every .py of grader/ and reference/ but NOT_GRADING."""
    root = package.root()
    h = hashlib.sha256()
    for part in ("grader", "reference"):
        for path in sorted((root / part).rglob("*.py")):
            rel = path.relative_to(root).as_posix()
            if "__pycache__" not in rel and not rel.startswith(NOT_GRADING):
                h.update(rel.encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


def grader_version() -> str:
    from importlib import metadata
    try:
        version = metadata.version("massspring")
    except metadata.PackageNotFoundError:
        version = "not installed"
    return f"massspring {version}, code {code_digest()[:12]}"


def fingerprint(scenes, digests: dict | None = None) -> dict:
    """What a grade depends on besides the submission (recorded in extra_data["grading"])."""
    from massspring.grader.report.results import load_weights
    weights = hashlib.sha256(json.dumps(load_weights(), sort_keys=True).encode()).hexdigest()
    return {"scenes": combined(digests if digests is not None else scene_digests(scenes)), "weights": weights,
            "grader": grader_version()}


def scene_changes(before: dict[str, str], after: dict[str, str]) -> str:
    """'SpringTests/a.xml changed; Hidden/b.xml added' (at most a few named)."""
    changed = [f"{n} changed" for n in sorted(before.keys() & after.keys()) if before[n] != after[n]]
    changed += [f"{n} added" for n in sorted(after.keys() - before.keys())]
    changed += [f"{n} removed" for n in sorted(before.keys() - after.keys())]
    more = f"; and {len(changed) - 4} more" if len(changed) > 4 else ""
    return "; ".join(changed[:4]) + more


@dataclass
class Plan:
    fingerprint: dict
    scenes: dict[str, str]  # scene -> digest, now
    reasons: dict[str, str | None] = field(default_factory=dict)  # id -> why it is graded (None: up to date)

    def describe(self) -> list[str]:
        """One line per reason: how many rows, why, which."""
        by_reason = defaultdict(list)
        for sid, reason in self.reasons.items():
            if reason:
                by_reason[reason].append(sid)
        lines = []
        for reason, ids in sorted(by_reason.items(), key=lambda kv: (kv[0] == NOT_GRADED_YET, -len(kv[1]), kv[0])):
            shown = ", ".join(ids[:20]) + (f" and {len(ids) - 20} more" if len(ids) > 20 else "")
            lines.append(f"{len(ids)} submission(s) {reason}: {shown}" if reason == NOT_GRADED_YET
                         else f"{len(ids)} stale row(s) to regrade, {reason}: {shown}")
        return lines


def read_batch(outdir) -> dict:
    try:
        data = json.loads((Path(outdir) / BATCH).read_text())
        return data if isinstance(data, dict) else {}
    except (OSError, ValueError):
        return {}


def record(outdir, plan: Plan) -> None:
    """Keep this run's scene list in OUTDIR/batch.json (beside those of a few earlier runs)."""
    from massspring.grader.report.render import write_json_data
    data = read_batch(outdir)
    runs = {k: v for k, v in (data.get("scenes") or {}).items() if k != plan.fingerprint["scenes"]}
    runs[plan.fingerprint["scenes"]] = plan.scenes
    data = {"grading": plan.fingerprint, "scenes": dict(list(runs.items())[-KEPT_RUNS:])}
    write_json_data(data, Path(outdir) / BATCH)


def why(entry: archive.Entry, row: dict | None, outdir: Path, plan: Plan, earlier: dict) -> str | None:
    """Why ``entry`` must be graded (None: its row is up to date)."""
    if row is None:
        return NOT_GRADED_YET
    if row.get("status") in REGRADED or row.get("reason", "").startswith("internal grader error"):
        return "because the grader failed on it last time"
    if row.get("status") == TIMEOUT and WALL_CLOCK_MARK in row.get("reason", ""):
        return "because the wall-clock backstop stopped it (the machine's load or a sleep, not its CPU time)"
    try:
        extra = json.loads((gradebook.student_folder(outdir, entry.id) / gradebook.RESULTS).read_text()).get("extra_data") or {}
    except (OSError, ValueError, AttributeError):
        return NOT_GRADED_YET
    if extra.get("digest") != archive.content_digest(entry):
        return "because the submission changed"
    was = extra.get("grading")
    if not isinstance(was, dict):
        return "because it was graded before batch recorded its scenes, weights and grader"
    now = plan.fingerprint
    found = []
    if was.get("scenes") != now["scenes"]:
        before = earlier.get(was.get("scenes"))
        found.append(f"the scenes changed ({scene_changes(before, plan.scenes)})" if before else "the scenes changed")
    if was.get("weights") != now["weights"]:
        found.append("the weights changed")
    if was.get("grader") != now["grader"]:
        found.append(f"the grader changed ({was.get('grader')} -> {now['grader']})")
    return "because " + " and ".join(found) if found else None


def plan(entries, rows: dict, outdir, scenes) -> Plan:
    """Why each entry is graded in this run (None: up to date)."""
    digests = scene_digests(scenes)
    result = Plan(fingerprint(scenes, digests), digests)
    earlier = read_batch(outdir).get("scenes") or {}
    for entry in entries:
        result.reasons[entry.id] = why(entry, rows.get(entry.id), Path(outdir), result, earlier)
    return result


__all__ = ["Plan", "plan", "record", "fingerprint", "grader_version", "scene_changes", "NOT_GRADED_YET"]
