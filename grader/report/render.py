"""Rendering a GradeReport: for a terminal (colour only on a terminal) and Gradescope's JSON."""
from __future__ import annotations

import json
import os
from collections import defaultdict

from massspring.reference.atomic import atomic_write
from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.status import NOT_IMPLEMENTED
from massspring.grader.report.results import GradeReport

_COLOURS = {"ok": "\033[32m", "bad": "\033[31m", "todo": "\033[33m", "dim": "\033[2m", "bold": "\033[1m", "end": "\033[0m"}


def use_colour(stream) -> bool:
    return stream.isatty() and "NO_COLOR" not in os.environ and os.environ.get("TERM") != "dumb"


def render_text(report: GradeReport, colour: bool = False, verbose: bool = False) -> str:
    c = (lambda key, s: f"{_COLOURS[key]}{s}{_COLOURS['end']}") if colour else (lambda key, s: s)
    lines = [c("bold", f"massspring grade: {report.submission}"), ""]
    by_component = defaultdict(list)
    for r in report.results:
        by_component[r.component].append(r)
    for component in COMPONENT_NAMES:
        results = by_component.get(component, [])
        if not results:  # not graded this time (massspring grade --part)
            continue
        got, out_of = report.component_score(component)
        failed = [r for r in results if not r.outcome.passed]
        mark = c("ok", "PASS") if not failed else c("todo", "TODO") if all(
            r.outcome.status == NOT_IMPLEMENTED for r in failed) else c("bad", "FAIL")
        lines.append(f"{mark}  {component:<20} {got:6.2f} / {out_of:g}")
        if failed and all(r.outcome.status == NOT_IMPLEMENTED for r in failed) and len(failed) == len(results):
            lines.append(f"      {failed[0].outcome.message}")
            continue
        passed = len(results) - len(failed)
        lines.append(c("dim", f"      {passed} of {len(results)} checks pass"))
        shown = results if verbose else _worth_showing(failed)
        for r in shown:
            sign = c("ok", "+") if r.outcome.passed else c("bad", "-")
            lines.append(f"      {sign} {r.name} [{r.outcome.status}]")
            if r.outcome.message:
                lines += [f"          {line}" for line in r.outcome.message.splitlines()]
            if r.outcome.output and not r.outcome.passed:
                lines.append(c("dim", "          your code printed: " + r.outcome.output[:300].replace("\n", " | ")))
        rest = [r for r in failed if r not in shown]
        if rest:
            lines.append(f"      - also failing: {', '.join(r.name.removeprefix('scene ') for r in rest)}")
    lines += ["", c("bold", f"Total {report.score:.2f} / {report.max_score:g}") + f"   ({report.seconds:.1f} s)"]
    if report.notes:
        lines += ["", "Notes (not scored):"] + [f"  {n}" for n in report.notes]
    return "\n".join(lines)


SCENE_FAILURES_SHOWN = 2


def _worth_showing(failed: list) -> list:
    """Every failed property check, the first few failed scenes; checks not run after a
    time-out are only counted."""
    scenes = [r for r in failed if r.kind == "scene" and not r.outcome.message.startswith("not run")]
    return [r for r in failed if r.kind != "scene" and not r.outcome.message.startswith("not run")] \
        + scenes[:SCENE_FAILURES_SHOWN]


VISIBLE = "visible"
# Gradescope's results.json, top level: students see the visible tests at once; the grader's own
# log (stdout) is for staff; "output" and each test's "output" are Markdown and plain text.
GRADESCOPE_TOP = {"visibility": VISIBLE, "stdout_visibility": "hidden", "output_format": "md",
                  "test_output_format": "text", "test_name_format": "text"}


def to_gradescope(report: GradeReport) -> dict:
    """Gradescope's results.json schema. Each test keeps its visibility from weights.json (hidden
    scenes: after_published), and the overall feedback counts only what students see now, so
    no hidden scene's points show before grades are published."""
    tests = []
    for number, r in enumerate(report.results, 1):
        output = r.outcome.message or "passed"
        if r.outcome.output and not r.outcome.passed:
            output += "\n\nYour code printed:\n" + r.outcome.output
        tests.append({"name": f"{r.component}: {r.name}", "number": str(number), "score": round(r.score, 6),
                      "max_score": round(r.max_score, 6), "status": "passed" if r.outcome.passed else "failed",
                      "output": output, "output_format": "text", "tags": [r.component, r.kind],
                      "visibility": r.visibility})
    return {"score": round(report.score, 6), "execution_time": round(report.seconds, 3), **GRADESCOPE_TOP,
            "output": gradescope_markdown(report), "tests": tests}


def gradescope_markdown(report: GradeReport) -> str:
    """The overall feedback on Gradescope: the score per part over the checks students see now."""
    shown = [r for r in report.results if r.visibility == VISIBLE]
    later = [r for r in report.results if r.visibility != VISIBLE]
    got, out_of = sum(r.score for r in shown), sum(r.max_score for r in shown)
    lines = [f"**{'Visible checks' if later else 'Total'}: {got:.2f} / {out_of:g}**", "",
             "| part | score | checks passing |", "|---|---|---|"]
    for component in COMPONENT_NAMES:
        mine = [r for r in shown if r.component == component]
        passing = sum(r.outcome.passed for r in mine)
        lines.append(f"| {component} | {sum(r.score for r in mine):.2f} / {sum(r.max_score for r in mine):g} "
                     f"| {passing} of {len(mine)} |")
    if later:
        lines += ["", f"{len(later)} hidden scene check(s) worth {sum(r.max_score for r in later):g} points "
                      "are graded too; their results appear when grades are published."]
    if report.notes:
        lines += ["", "Notes (not scored):", ""] + [f"- {markdown_text(n)}" for n in report.notes]
    return "\n".join(lines)


def markdown_text(text: str) -> str:
    """``text`` shown literally in Markdown (names such as scene.x_i would turn italic)."""
    return "".join("\\" + ch if ch in "\\`*_[]<>#|" else ch for ch in text)


def write_json(report: GradeReport, path: str) -> None:
    write_json_data(to_gradescope(report), path)


def render_markdown(report: GradeReport, status: str = "graded", reason: str = "") -> str:
    """feedback.md for one submission of a batch: the score per part, then the text report."""
    lines = [f"# Feedback: {report.submission}", "",
             f"**Total: {report.score:.2f} / {report.max_score:g}**" + (f" (status: {status})" if status != "graded" else ""),
             ""]
    if reason:
        lines += [f"> {reason}", ""]
    lines += ["| part | score |", "|---|---|"]
    for component in COMPONENT_NAMES:
        got, out_of = report.component_score(component)
        lines.append(f"| {component} | {got:.2f} / {out_of:g} |")
    lines += ["", "## Details", "", "```text", render_text(report).replace("```", "'''"), "```", ""]
    return "\n".join(lines)


def not_gradable_markdown(sid: str, reason: str) -> str:
    return "\n".join([f"# Feedback: {sid}", "", "**Total: 0 / 100** (status: not-gradable)", "",
                      f"The submission could not be graded: {reason}.", "",
                      "Submit a folder or a .zip holding spring_force.py, gravitational_force.py, "
                      "drag_damping_force.py and symplectic_euler.py (at the top, or in one folder).", ""])


def not_gradable_gradescope(reason: str) -> dict:
    return {"score": 0.0, "execution_time": 0.0, **GRADESCOPE_TOP, "tests": [],
            "output": f"The submission could not be graded: {markdown_text(reason)}."}


def write_json_data(data: dict, path) -> None:
    """Write JSON atomically (a crash never leaves half a file)."""
    with atomic_write(path) as f:
        json.dump(data, f, indent=2)


def write_text(text: str, path) -> None:
    with atomic_write(path, encoding="utf-8") as f:
        f.write(text)
