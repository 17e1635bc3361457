"""A grading result is a value: one check's outcome, its points, and how it is shown."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from importlib import resources

from massspring.grader.checks.guard import Outcome


@dataclass
class CheckResult:
    component: str
    name: str  # "check_newtons_third_law", "scene SpringTests/test00symplectic", "load"
    kind: str  # "property", "scene", "load"
    outcome: Outcome
    max_score: float = 0.0
    visibility: str = "visible"
    info: dict = field(default_factory=dict)

    @property
    def score(self) -> float:
        return self.max_score if self.outcome.passed else 0.0


@dataclass
class GradeReport:
    submission: str
    results: list[CheckResult]
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)  # informative, not scored

    def component_score(self, component: str) -> tuple[float, float]:
        mine = [r for r in self.results if r.component == component]
        return sum(r.score for r in mine), sum(r.max_score for r in mine)

    @property
    def score(self) -> float:
        return sum(r.score for r in self.results)

    @property
    def max_score(self) -> float:
        return sum(r.max_score for r in self.results)


def load_weights() -> dict:
    return json.loads(resources.files("massspring.grader").joinpath("weights.json").read_text())


def assign_points(results: list[CheckResult], weights: dict) -> None:
    """Share each component's points among its results, by the weights file."""
    for component, spec in weights["components"].items():
        mine = [r for r in results if r.component == component]
        if not mine:
            continue
        if any(r.kind == "load" for r in mine):
            for r in mine:
                r.max_score = spec["points"] if r.kind == "load" else 0.0
            continue
        scenes = [r for r in mine if r.kind == "scene"]
        props = [r for r in mine if r.kind == "property"]
        scene_points = spec["points"] * spec["scene_share"] if scenes else 0.0
        if not props:
            scene_points = spec["points"]
        for r in scenes:
            r.max_score = scene_points / len(scenes)
        total_weight = sum(weights["check_weights"].get(r.name, 1) for r in props)
        for r in props:
            r.max_score = (spec["points"] - scene_points) * weights["check_weights"].get(r.name, 1) / total_weight
