"""A batch output folder written directly (no grading): gradebook.csv and each results.json.

Each results.json is made the way batch makes it (report.render.to_gradescope of a GradeReport),
with the failures asked for and every other check passing; the gradebook row carries the scores
given, so a test knows every number the report should show without running the grader.
"""
from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

from massspring.grader.checks.guard import Outcome
from massspring.grader.instructor import gradebook
from massspring.grader.report.render import to_gradescope
from massspring.grader.report.results import CheckResult, GradeReport
from massspring.grader.status import FAILED, PASSED
from massspring.reference.contract import COMPONENT_NAMES

CHECKS = {"SpringForce": ("check_hookes_law", "check_newtons_third_law", "check_gradient_matches_energy"),
          "GravitationalForce": ("check_attracts_with_inverse_square", "check_gradient_matches_energy"),
          "DragDampingForce": ("check_drag_opposes_velocity",),
          "SymplecticEuler": ("check_matches_update_rule", "check_fixed_particles_stay")}
SCENES = {"SpringForce": "SpringTests/test00symplectic", "GravitationalForce": "SimpleGravityTests/test00symplectic",
          "DragDampingForce": "LinearDragTests/test00symplectic", "SymplecticEuler": "InertiaTests/test00symplectic"}
FULL = {"SpringForce": 35.0, "GravitationalForce": 25.0, "DragDampingForce": 10.0, "SymplecticEuler": 30.0}

# messages in the checks' own words (see grader/checks): a diagnosis, or none
WRONG_SIGN = ("SpringForce", "check_hookes_law", "SpringForce.add_gradient gives particle 0 the force (-3, -0), "
              "expected -k (l - l0) n = (3, -0) (k = 3, l0 = 1). It looks like the force has the wrong sign. With "
              "n = (x_i - x_j) / l, grad gets +k (l - l0) n at particle i.")
HOOKE_OTHER = ("SpringForce", "check_hookes_law", "SpringForce.add_gradient gives particle 0 the force (7, 1), "
               "expected -k (l - l0) n = (3, -0) (k = 3, l0 = 1). With n = (x_i - x_j) / l, grad gets +k (l - l0) n.")
OVER_L = ("GravitationalForce", "check_attracts_with_inverse_square", "GravitationalForce.add_gradient gives particle 0 "
          "a force of size 10, expected G m_i m_j / l^2 = 5 (G = 2). It looks like you divided by l instead of l^2. "
          "The attraction grows with both masses.")
NO_MASS = ("SymplecticEuler", "check_matches_update_rule", "SymplecticEuler.step gives particle 1 the new velocity "
           "(-1, 0), expected v + dt F / m = (-0.2, 0). It looks like the mass is left out (v + dt F).")
CRASH = ("DragDampingForce", "check_drag_opposes_velocity", "raised ZeroDivisionError: division by zero "
         "(drag_damping_force.py line 9: return 1 / 0)")


@dataclass
class Synthetic:
    id: str
    failures: list = field(default_factory=list)  # (component, check, message); scenes fail with them
    scores: dict | None = None  # component -> points (default: FULL, less the failing components')
    status: str = "graded"
    reason: str = ""
    seconds: float = 10.0
    finished: float | None = None  # wall clock; started = finished - seconds
    results: bool = True  # write a results.json
    results_status: str | None = None  # extra_data's status, if not the row's


def report_of(student: Synthetic, checks=CHECKS, scenes=None) -> GradeReport:
    """Every check of ``checks`` (component -> names) and a scene per component (or each of
    ``scenes``: component -> scene names), failing where the student's failures say."""
    failing = {(c, check): message for c, check, message in student.failures}
    results = []
    for component in COMPONENT_NAMES:
        for check in checks[component]:
            message = failing.get((component, check))
            results.append(CheckResult(component, check, "property", Outcome(FAILED if message else PASSED,
                                                                           message or ""), 1.0))
        broken = any(c == component for c, _ in failing)
        for scene in (scenes or {}).get(component, [SCENES[component]]):
            results.append(CheckResult(component, f"scene {scene}", "scene",
                                       Outcome(FAILED if broken else PASSED, f"{component} in {scene}: step 1 "
                                               "(from t = 0 s) is wrong at particle 1." if broken else ""), 1.0))
    return GradeReport(student.id, results, seconds=student.seconds)


def write_class(outdir: Path, students: list[Synthetic], roster_rows: list[tuple] | None = None,
                checks=CHECKS, scenes=None) -> Path:
    outdir.mkdir(parents=True, exist_ok=True)
    rows = {}
    for s in students:
        if s.status == gradebook.MISSING:
            rows[s.id] = gradebook.missing_row(s.id)
            continue
        broken = {c for c, _, _ in s.failures}
        scores = s.scores if s.scores is not None else {c: 0.0 if c in broken else FULL[c] for c in COMPONENT_NAMES}
        rows[s.id] = gradebook.make_row(s.id, scores, s.status, s.reason, s.seconds)
        if s.results:
            data = to_gradescope(report_of(s, checks, scenes))
            data["extra_data"] = {"status": s.results_status or s.status, "reason": s.reason, "digest": "x",
                                  "grading": {}}
            if s.finished is not None:
                data["extra_data"].update(started=s.finished - s.seconds, finished=s.finished)
            gradebook.student_folder(outdir, s.id).mkdir(parents=True, exist_ok=True)
            (gradebook.student_folder(outdir, s.id) / "results.json").write_text(json.dumps(data))
    gradebook.write(outdir / gradebook.NAME, rows)
    if roster_rows is not None:
        with open(outdir / "roster.csv", "w", newline="") as f:
            csv.writer(f).writerows([("id", "name", "email"), *roster_rows])
    return outdir
