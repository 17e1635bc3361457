"""Grading one submission: property checks and scene checks, each attributed to one component.

Each scene is run once per student component it exercises, with that component swapped in
and the reference for the rest, so a wrong SpringForce costs points only in SpringForce.
A component whose file is missing or broken scores zero through one "load" result, and
is never replaced by the reference; the other components are graded in full.
"""
from __future__ import annotations

import glob
import multiprocessing
import os
import time

from massspring.reference.components import REFERENCE, force_kinds
from massspring.reference import package
from massspring.reference.contract import COMPONENT_NAMES
from massspring.reference.scene_file import SceneError, load_scene

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.guard import Outcome, guarded
from massspring.grader.status import FAILED, TIMED_OUT
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.report.results import CheckResult, GradeReport, assign_points, load_weights
from massspring.grader.oracle.scene_checks import ReferenceRun, compare_steps, free_run_divergence, scene_name
from massspring.grader.oracle.scene_steps import STEP_RULES, LocalEvaluator, candidate_steps
from massspring.grader.oracle.step_trace import StepTrace
from massspring.grader.worker.submission import Submission, load_submission

PROPERTY_CHECKS = {**FORCE_CHECKS, **INTEGRATOR_CHECKS}
PROPERTY_LIMIT = 5.0  # seconds per property check (a correct one takes about 0.1 s)
SCENE_LIMIT_PER_STEP = 0.01  # seconds per graded step, on top of SCENE_LIMIT_BASE
SCENE_LIMIT_BASE = 20.0


def components_exercised(run: ReferenceRun) -> list[str]:
    """The student components a scene grades: its forces (with the explicit or symplectic Euler
    step; the implicit integrators would need Jacobians students do not write) and its integrator."""
    kinds = [k for k in force_kinds(run.spec) if k in COMPONENT_NAMES] if run.spec.integrator in STEP_RULES else []
    if run.spec.integrator == "symplectic-euler":
        kinds.append("SymplecticEuler")
    return kinds


def find_scenes(folder: str | os.PathLike) -> list[str]:
    """Test scenes under ``folder``: every testNN*.xml, in a stable order."""
    return sorted(glob.glob(os.path.join(os.fspath(folder), "**", "test*.xml"), recursive=True))


def reference_runs(folder, names_root=None, hidden=False) -> tuple[list[ReferenceRun], list[str]]:
    """Reference runs of the scenes in ``folder``: simulated with the reference, or in a handout
    (no reference solution) loaded from the stored data beside each scene (grader.stored).
    Unreadable scenes are reported, not fatal. ``hidden``: True, False, or a function of the
    scene's path saying whether it is hidden."""
    from massspring.grader.oracle.stored import load_or_compute

    runs, problems = [], []
    root = names_root or folder
    for path in find_scenes(folder):
        try:
            spec = load_scene(path)
            run = load_or_compute(path, scene_name(path, root), spec)
        except SceneError as exc:
            problems.append(f"scene skipped: {exc}")
            continue
        run.hidden = bool(hidden(path) if callable(hidden) else hidden)
        runs.append(run)
    return runs, problems


def reference_submission() -> Submission:
    return Submission(folder=package.solution(),
                      classes={c: getattr(REFERENCE, c) for c in COMPONENT_NAMES})


def grade(submission: Submission, runs: list[ReferenceRun], hidden: bool = False,
          free_run: bool = True, components: tuple[str, ...] = COMPONENT_NAMES, evaluator=None) -> GradeReport:
    """Grade ``components`` of ``submission`` (all four unless told) on ``runs``.

    ``hidden`` makes every scene hidden (otherwise each run's own ``hidden`` counts).
    ``evaluator`` runs the student's part of the scene checks (grader.scene_steps); by default
    the submission's classes run here. A sandboxed submission (grader.remote) passes proxy
    classes and its own evaluator, and no free runs.
    """
    started = time.perf_counter()
    evaluator = evaluator or LocalEvaluator(submission.classes)
    weights = load_weights()
    visibility = weights["visibility"]
    results: list[CheckResult] = []
    folder = submission.folder
    free_runs = _start_free_runs(submission, runs, folder) if free_run else None
    for component in components:
        if component not in submission.classes:
            message = submission.errors.get(component, f"{component} was not loaded")
            results.append(CheckResult(component, "load", "load", Outcome(FAILED, message + "; this part scores 0",
                                                                           submission.output.get(component, ""))))
            continue
        cls = submission.classes[component]
        hung: list[tuple[str, Outcome]] = []  # after a time-out (or its process failing), a component's other checks are not run

        def run_guarded(name: str, fn, limit: float, quiet: bool = False) -> Outcome:
            if hung:
                first, why = hung[0]
                what = "timed out" if why.status == TIMED_OUT else "failed as a whole"
                return Outcome(why.status, f"not run: {component} already {what} in {first}")
            outcome = guarded(fn, limit, folder, quiet)
            if outcome.status == TIMED_OUT or outcome.stop:
                hung.append((name, outcome))
            return outcome

        for check in PROPERTY_CHECKS[component]:
            outcome = run_guarded(check.__name__, lambda: check(cls, component), PROPERTY_LIMIT)
            results.append(CheckResult(component, check.__name__, "property", outcome,
                                       visibility=visibility["properties"]))
        for run in runs:
            if component not in components_exercised(run):
                continue
            info: dict = {}
            limit = SCENE_LIMIT_BASE + SCENE_LIMIT_PER_STEP * run.graded_steps
            secret = hidden or run.hidden

            def check(run=run, info=info, secret=secret):
                who = f"{component} in {run.name}"
                info["trace"] = trace = StepTrace(run, secret)  # for reports: residuals, states if public
                info.update(compare_steps(run, candidate_steps(run, component, evaluator, who), who, secret,
                                          observe=trace.observe))
            outcome = run_guarded(f"scene {run.name}", check, limit, quiet=secret)
            trace = info.pop("trace", None)
            if trace is not None and not outcome.passed:
                info["trace"] = trace.summary()
            if outcome.passed and info.get("note"):
                outcome.message = info["note"]
            results.append(CheckResult(component, f"scene {run.name}", "scene", outcome,
                                       visibility=visibility["hidden_scenes" if secret else "public_scenes"], info=info))
    assign_points(results, weights)
    report = GradeReport(str(folder), results)
    if free_run:
        report.notes += free_runs()
    report.seconds = time.perf_counter() - started
    return report


FREE_RUN_REPORT_ABOVE = 1e-9  # distances below this are round-off and not listed one by one


def _free_runs(submission: Submission, runs: list[ReferenceRun], folder) -> list[str]:
    """All of the student's components together, free-running (informative, not scored)."""
    close, notes = 0, []
    for run in runs:
        needed = components_exercised(run)
        if not needed or any(c not in submission.classes for c in needed):
            continue
        together = REFERENCE.with_(**{c: submission.classes[c] for c in needed})
        value: list[float] = []
        outcome = guarded(lambda: value.append(free_run_divergence(run, together)),
                          SCENE_LIMIT_BASE + SCENE_LIMIT_PER_STEP * run.graded_steps, folder)
        if not outcome.passed:
            continue  # the scored checks already say what is wrong
        if value[0] <= FREE_RUN_REPORT_ABOVE:
            close += 1
        else:
            notes.append(f"{run.name}: running freely with your {', '.join(needed)}, the largest distance "
                         f"to the reference is {value[0]:.3g} (chaotic scenes drift even when every step is right)")
    if close:
        notes.insert(0, f"free-running: {close} scene(s) stay within {FREE_RUN_REPORT_ABOVE:g} of the reference")
    return notes


_PENDING = None  # what a forked free-run worker reads (inherited, not pickled)


def _pending_free_runs() -> list[str]:
    return _free_runs(*_PENDING)


def _start_free_runs(submission: Submission, runs: list[ReferenceRun], folder):
    """Start the free runs on the second core (a forked process); returns a function giving
    their notes. Without fork they run when asked, here."""
    global _PENDING
    if "fork" not in multiprocessing.get_all_start_methods():
        return lambda: _free_runs(submission, runs, folder)
    _PENDING = (submission, runs, folder)
    pool = multiprocessing.get_context("fork").Pool(1)
    pending = pool.apply_async(_pending_free_runs)
    _PENDING = None

    def finish() -> list[str]:
        try:
            return pending.get(timeout=SCENE_LIMIT_BASE * 10)
        except Exception as exc:  # the worker died or hung: informative only, so say so
            return [f"free-running comparison not available ({type(exc).__name__})"]
        finally:
            pool.terminate()
    return finish


def grade_folder(folder, scenes_folder, hidden: bool = False) -> GradeReport:
    runs, problems = reference_runs(scenes_folder)
    report = grade(load_submission(folder), runs, hidden)
    report.notes[:0] = problems
    return report
