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
from dataclasses import dataclass

from massspring.reference.components import REFERENCE, Components, force_kinds
from massspring.reference import package
from massspring.reference.contract import COMPONENT_NAMES
from massspring.reference.scene_file import SceneError, load_scene

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.guard import Outcome, guarded
from massspring.grader.status import FAILED, TIMED_OUT
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.parallel import can_fork, run_tasks
from massspring.grader.report.results import CheckResult, GradeReport, assign_points, load_weights
from massspring.grader.oracle.scene_checks import ReferenceRun, compare_steps, free_run_divergence, scene_name
from massspring.grader.oracle.scene_steps import STEP_RULES, LocalEvaluator, candidate_steps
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


def reference_runs(folder, names_root=None, hidden=False, cache: bool = True) -> tuple[list[ReferenceRun], list[str]]:
    """Reference runs of the scenes in ``folder``: simulated with the reference (``cache``: read
    from and written to the user's cache folder, grader.oracle.stored), or in a handout (no
    reference solution) loaded from the stored data beside each scene.
    Unreadable scenes are reported, not fatal. ``hidden``: True, False, or a function of the
    scene's path saying whether it is hidden."""
    from massspring.grader.oracle.stored import load_or_compute

    runs, problems = [], []
    root = names_root or folder
    for path in find_scenes(folder):
        try:
            spec = load_scene(path)
            run = load_or_compute(path, scene_name(path, root), spec, cache=cache)
        except SceneError as exc:
            problems.append(f"scene skipped: {exc}")
            continue
        run.hidden = bool(hidden(path) if callable(hidden) else hidden)
        runs.append(run)
    return runs, problems


def reference_submission() -> Submission:
    return Submission(folder=package.solution(),
                      classes={c: getattr(REFERENCE, c) for c in COMPONENT_NAMES})


@dataclass
class Task:
    """One scored check: a property check or one scene for one component."""
    component: str
    name: str  # as in CheckResult
    kind: str  # "property" or "scene"
    check: object = None  # the property check
    run: ReferenceRun | None = None  # the scene
    secret: bool = False  # a hidden scene
    first: int = 0  # index of the component's first task (the flags of its earlier tasks start there)
    index: int = 0

    @property
    def limit(self) -> float:
        return PROPERTY_LIMIT if self.kind == "property" else SCENE_LIMIT_BASE + SCENE_LIMIT_PER_STEP * self.run.graded_steps

    @property
    def cost(self) -> float:
        """Rough calls into student code, to hand the longest tasks out first."""
        if self.kind == "property":
            return 3000.0
        objects = len(self.run.spec.spring_k) if self.component == "SpringForce" else \
            len(self.run.spec.gravitation_G) if self.component == "GravitationalForce" else 1
        return float(self.run.graded_steps * (objects + 2))


def plan(submission: Submission, runs: list[ReferenceRun], hidden: bool, components) -> list[Task]:
    """The scored checks of the loaded ``components``, in report order."""
    tasks: list[Task] = []
    for component in components:
        if component not in submission.classes:
            continue
        first = len(tasks)
        for check in PROPERTY_CHECKS[component]:
            tasks.append(Task(component, check.__name__, "property", check=check, first=first))
        for run in runs:
            if component in components_exercised(run):
                tasks.append(Task(component, f"scene {run.name}", "scene", run=run, secret=hidden or run.hidden,
                                  first=first))
    for i, task in enumerate(tasks):
        task.index = i
    return tasks


def execute(task: Task, cls, evaluator, folder) -> tuple[Outcome, dict]:
    """Run one check, guarded: student code running here is limited in CPU time (load-proof)."""
    cpu = isinstance(evaluator, LocalEvaluator)
    if task.kind == "property":
        return guarded(lambda: task.check(cls, task.component), task.limit, folder, cpu=cpu), {}
    info: dict = {}
    run, component = task.run, task.component

    def check():
        who = f"{component} in {run.name}"
        info.update(compare_steps(run, candidate_steps(run, component, evaluator, who), who, task.secret))
    outcome = guarded(check, task.limit, folder, quiet=task.secret, cpu=cpu)
    if outcome.passed and info.get("note"):
        outcome.message = info["note"]
    return outcome, info


def stops(outcome: Outcome) -> bool:
    """After this outcome (a time-out, or the student's process failing) a component's other
    checks are not run."""
    return outcome.status == TIMED_OUT or outcome.stop


def not_run(component: str, first: str, why: Outcome) -> Outcome:
    what = "timed out" if why.status == TIMED_OUT else "failed as a whole"
    return Outcome(why.status, f"not run: {component} already {what} in {first}")


def grade(submission: Submission, runs: list[ReferenceRun], hidden: bool = False,
          free_run: bool = True, components: tuple[str, ...] = COMPONENT_NAMES, evaluator=None,
          jobs: int = 1) -> GradeReport:
    """Grade ``components`` of ``submission`` (all four unless told) on ``runs``.

    ``hidden`` makes every scene hidden (otherwise each run's own ``hidden`` counts).
    ``evaluator`` runs the student's part of the scene checks (grader.scene_steps); by default
    the submission's classes run here. A sandboxed submission (grader.remote) passes proxy
    classes and its own evaluator, and no free runs. ``jobs`` > 1 spreads the checks over that
    many forked processes (grader.parallel; local classes only): the same report, sooner.
    """
    started = time.perf_counter()
    local = evaluator is None
    evaluator = evaluator or LocalEvaluator(submission.classes)
    weights = load_weights()
    visibility = weights["visibility"]
    folder = submission.folder
    tasks = plan(submission, runs, hidden, components)
    jobs = jobs if local and can_fork() else 1
    if jobs > 1:
        outcomes = _run_parallel(submission, tasks, evaluator, folder, runs, free_run, jobs)
        free_notes = outcomes.pop() if free_run else None
    else:
        free_runs = _start_free_runs(submission, runs, folder) if free_run else None
        outcomes = _run_in_order(submission, tasks, evaluator, folder)
        free_notes = free_runs() if free_run else None
    results: list[CheckResult] = []
    by_component: dict = {}
    for task, (outcome, info) in zip(tasks, outcomes):
        by_component.setdefault(task.component, []).append(CheckResult(
            task.component, task.name, task.kind, outcome, info=info,
            visibility=visibility["properties" if task.kind == "property" else
                                  "hidden_scenes" if task.secret else "public_scenes"]))
    for component in components:
        if component not in submission.classes:
            message = submission.errors.get(component, f"{component} was not loaded")
            results.append(CheckResult(component, "load", "load", Outcome(FAILED, message + "; this part scores 0",
                                                                           submission.output.get(component, ""))))
        results += by_component.get(component, [])
    assign_points(results, weights)
    report = GradeReport(str(folder), results)
    if free_run:
        report.notes += free_notes
    report.seconds = time.perf_counter() - started
    return report


def _run_in_order(submission: Submission, tasks: list[Task], evaluator, folder) -> list:
    """One check after another; after a time-out, a component's later checks are not run."""
    outcomes, hung = [], {}
    for task in tasks:
        if task.component in hung:
            outcomes.append((not_run(task.component, *hung[task.component]), {}))
            continue
        outcome, info = execute(task, submission.classes[task.component], evaluator, folder)
        if stops(outcome):
            hung[task.component] = (task.name, outcome)
        outcomes.append((outcome, info))
    return outcomes


def _run_parallel(submission: Submission, tasks: list[Task], evaluator, folder, runs, free_run: bool, jobs: int) -> list:
    """The checks on ``jobs`` processes, giving what _run_in_order gives: a check after a
    component's first stopping check (in report order) is reported as not run, and a worker
    skips a check once an earlier one of its component has stopped (a shared flag)."""
    flags = multiprocessing.get_context("fork").Array("b", max(len(tasks), 1), lock=False)

    def work(item):
        if isinstance(item, ReferenceRun):
            return _free_run_value(submission, item, folder)
        if any(flags[item.first:item.index]):
            return None  # an earlier check of this component stopped: this one is not reported
        outcome, info = execute(item, submission.classes[item.component], evaluator, folder)
        if stops(outcome):
            flags[item.index] = 1
        return outcome, info

    free = [run for run in runs if _free_run_needed(submission, run)] if free_run else []
    items = tasks + free
    costs = [t.cost for t in tasks] + [-1.0] * len(free)  # free runs (informative) last
    values = run_tasks(work, items, jobs, costs)
    outcomes, hung = [], {}
    for task, value in zip(tasks, values):
        if task.component in hung:
            outcomes.append((not_run(task.component, *hung[task.component]), {}))
            continue
        outcome, info = value
        if stops(outcome):
            hung[task.component] = (task.name, outcome)
        outcomes.append((outcome, info))
    if free_run:
        outcomes.append(_free_run_notes(list(zip(free, values[len(tasks):]))))
    return outcomes


FREE_RUN_REPORT_ABOVE = 1e-9  # distances below this are round-off and not listed one by one


def _free_run_needed(submission: Submission, run: ReferenceRun) -> bool:
    needed = components_exercised(run)
    return bool(needed) and all(c in submission.classes for c in needed)


def _free_run_value(submission: Submission, run: ReferenceRun, folder) -> float | None:
    """All of the student's components together, free-running: the largest distance to the
    reference, or None when that failed (the scored checks already say what is wrong)."""
    needed = components_exercised(run)
    together = REFERENCE.with_(**{c: submission.classes[c] for c in needed})
    value: list[float] = []
    outcome = guarded(lambda: value.append(free_run_divergence(run, together)),
                      SCENE_LIMIT_BASE + SCENE_LIMIT_PER_STEP * run.graded_steps, folder, cpu=True)
    return value[0] if outcome.passed else None


def _free_run_notes(values: list) -> list[str]:
    """The informative notes from (run, distance or None) pairs, in scene order."""
    close, notes = 0, []
    for run, value in values:
        if value is None:
            continue
        if value <= FREE_RUN_REPORT_ABOVE:
            close += 1
        else:
            notes.append(f"{run.name}: running freely with your {', '.join(components_exercised(run))}, the largest "
                         f"distance to the reference is {value:.3g} (chaotic scenes drift even when every step is right)")
    if close:
        notes.insert(0, f"free-running: {close} scene(s) stay within {FREE_RUN_REPORT_ABOVE:g} of the reference")
    return notes


def _free_runs(submission: Submission, runs: list[ReferenceRun], folder) -> list[str]:
    """All of the student's components together, free-running (informative, not scored)."""
    return _free_run_notes([(run, _free_run_value(submission, run, folder))
                            for run in runs if _free_run_needed(submission, run)])


_PENDING = None  # what a forked free-run worker reads (inherited, not pickled)


def _pending_free_runs() -> list[str]:
    return _free_runs(*_PENDING)


def _start_free_runs(submission: Submission, runs: list[ReferenceRun], folder):
    """Start the free runs on the second core (a forked process); returns a function giving
    their notes. Without fork they run when asked, here."""
    global _PENDING
    if not can_fork():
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


def grade_folder(folder, scenes_folder, hidden: bool = False, jobs: int = 1) -> GradeReport:
    runs, problems = reference_runs(scenes_folder)
    report = grade(load_submission(folder), runs, hidden, jobs=jobs)
    report.notes[:0] = problems
    return report
