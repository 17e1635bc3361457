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
from pathlib import Path

import numpy as np

from massspring.reference.components import REFERENCE, build_scene, force_kinds
from massspring.reference import package
from massspring.reference.contract import COMPONENT_NAMES
from massspring.reference.scene_file import SceneError, SceneSpec, load_scene
from massspring.reference.simulation import make_integrator, settings_for

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.guard import Outcome, TimeLimit, guarded
from massspring.grader.status import FAILED, TIMED_OUT
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.parallel import can_fork, run_tasks
from massspring.grader.report.results import CheckResult, GradeReport, assign_points, load_weights
from massspring.grader.oracle.scene_checks import ReferenceRun, compare_steps, free_run_divergence, scene_name
from massspring.grader.oracle.scene_steps import STEP_RULES, LocalEvaluator, candidate_steps
from massspring.grader.oracle.step_trace import StepTrace
from massspring.grader.worker.submission import Submission, load_submission

PROPERTY_CHECKS = {**FORCE_CHECKS, **INTEGRATOR_CHECKS}
# CPU seconds of the student's work per check (a correct property check takes about 0.1 s), and a
# wall-clock backstop only against sleeping or blocking code: a busy machine changes no grade
DEFAULT_CHECK_CPU = 5.0  # 50 times what a correct property check takes; an endless loop costs STRIKES times this
PROPERTY_LIMIT = TimeLimit(cpu=DEFAULT_CHECK_CPU, wall=300.0)
SCENE_LIMIT_PER_STEP = 0.01  # a scene check's CPU seconds with the default limits: BASE + PER_STEP * steps
SCENE_LIMIT_BASE = 20.0
STRIKES = 2  # time-outs in one component before its remaining checks are not run (an endless loop)


def scene_limit(run, limit: TimeLimit) -> TimeLimit:
    """A scene check's limit: ``limit`` (a property check's) scaled with the scene's graded steps;
    with the defaults 20 + 0.01 per step CPU seconds and 60 times that of wall-clock time."""
    factor = (SCENE_LIMIT_BASE + SCENE_LIMIT_PER_STEP * run.graded_steps) / DEFAULT_CHECK_CPU
    return TimeLimit(limit.cpu * factor, limit.wall * factor)


def components_exercised(run: ReferenceRun) -> list[str]:
    """The student components a scene grades: its forces (with the explicit or symplectic Euler
    step; the implicit integrators would need Jacobians students do not write) and its integrator."""
    kinds = [k for k in force_kinds(run.spec) if k in COMPONENT_NAMES] if run.spec.integrator in STEP_RULES else []
    if run.spec.integrator == "symplectic-euler":
        kinds.append("SymplecticEuler")
    return kinds


def find_scenes(folder: str | os.PathLike) -> list[str]:
    """The scenes under ``folder``: every .xml file at any depth (an instructor's hidden00.xml as much
    as the course's testNN*.xml), in a stable order."""
    return sorted(glob.glob(os.path.join(os.fspath(folder), "**", "*.xml"), recursive=True))


GRADE_MAX_STEPS = 200_000  # a scene of more steps is skipped, loudly (HardCases/long_run is a demo of 1e6)


def graded_spec(path: str) -> SceneSpec:
    """The scene at ``path`` if the grader grades it; a SceneError saying why not otherwise."""
    spec = load_scene(path)
    settings_for(spec, max_steps=GRADE_MAX_STEPS)  # no integrator, no duration or too many steps: why, in words
    return spec


def reference_runs(folder, names_root=None, hidden=False, cache: bool = True) -> tuple[list[ReferenceRun], list[str]]:
    """Reference runs of the scenes in ``folder`` (one folder or several; every .xml file): simulated
    with the reference, or in a handout (no reference solution) loaded from the stored data beside
    each scene (grader.stored). A scene that cannot be graded is reported ("scene skipped: ..."),
    not fatal. Names are relative to their folder; when two folders hold the same name, the later
    one's gets its folder's name in front. ``hidden``: True, False, or a function of the scene's
    path saying whether it is hidden. ``cache``: reference runs are read from and written to the
    user's cache folder (grader.oracle.stored)."""
    from massspring.grader.oracle.stored import load_or_compute

    folders = [folder] if isinstance(folder, (str, os.PathLike)) else list(folder)
    runs, problems, names = [], [], set()
    for one in folders:
        root = names_root or one
        for path in find_scenes(one):
            try:
                spec = graded_spec(path)
                name = scene_name(path, root)
                if name in names:
                    name = f"{Path(one).name}/{name}"
                run = load_or_compute(path, name, spec, cache=cache)
            except SceneError as exc:
                problems.append(f"scene skipped: {exc}")
                continue
            if run.graded_steps == 0:  # a check of no step would pass anything
                problems.append(f"scene skipped: {path}: the reference is not finite (or leaves the gradable "
                                "range) after its first step, so no step can be graded")
                continue
            names.add(run.name)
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
    limit: TimeLimit  # its time limit (a scene's scaled by its steps)
    check: object = None  # the property check
    run: ReferenceRun | None = None  # the scene
    secret: bool = False  # a hidden scene
    first: int = 0  # index of the component's first task (the flags of its earlier tasks start there)
    index: int = 0

    @property
    def cost(self) -> float:
        """Rough calls into student code, to hand the longest tasks out first."""
        if self.kind == "property":
            return 3000.0
        objects = len(self.run.spec.spring_k) if self.component == "SpringForce" else \
            len(self.run.spec.gravitation_G) if self.component == "GravitationalForce" else 1
        return float(self.run.graded_steps * (objects + 2))


def plan(submission: Submission, runs: list[ReferenceRun], hidden: bool, components,
         limit: TimeLimit | float | None = None) -> list[Task]:
    """The scored checks of the loaded ``components``, in report order."""
    limit = TimeLimit.of(PROPERTY_LIMIT if limit is None else limit)
    tasks: list[Task] = []
    for component in components:
        if component not in submission.classes:
            continue
        first = len(tasks)
        for check in PROPERTY_CHECKS[component]:
            tasks.append(Task(component, check.__name__, "property", limit, check=check, first=first))
        for run in runs:
            if component in components_exercised(run):
                tasks.append(Task(component, f"scene {run.name}", "scene", scene_limit(run, limit), run=run,
                                  secret=hidden or run.hidden, first=first))
    for i, task in enumerate(tasks):
        task.index = i
    return tasks


def execute(task: Task, cls, evaluator, folder, cpu_clock=time.process_time) -> tuple[Outcome, dict]:
    """Run one check, guarded: limited in the CPU time of what runs the student's code (load-proof)."""
    if task.kind == "property":
        return guarded(lambda: task.check(cls, task.component), task.limit, folder, cpu_clock=cpu_clock), {}
    info: dict = {}
    run, component = task.run, task.component

    def check():
        who = f"{component} in {run.name}"
        info["trace"] = trace = StepTrace(run, task.secret)  # for reports: residuals, states if public
        info.update(compare_steps(run, candidate_steps(run, component, evaluator, who), who, task.secret,
                                  observe=trace.observe))
    outcome = guarded(check, task.limit, folder, quiet=task.secret, cpu_clock=cpu_clock)
    trace = info.pop("trace", None)
    if trace is not None and not outcome.passed:
        info["trace"] = trace.summary()
    if outcome.passed and info.get("note"):
        outcome.message = info["note"]
    return outcome, info


TIMED, STOPPED = 1, 2  # what a check's outcome means for its component's later checks


def effect(outcome: Outcome) -> int:
    """STOPPED: the student's process failed as a whole; TIMED: a time-out (STRIKES of them stop
    the component: an endless loop); 0: nothing."""
    return STOPPED if outcome.stop else TIMED if outcome.status == TIMED_OUT else 0


def stops(outcome: Outcome) -> bool:
    """After this outcome alone a component's other checks are not run."""
    return effect(outcome) == STOPPED


class _Stopper:
    """Per component: whether its later checks still run, and why not."""

    def __init__(self):
        self.timed_out: dict[str, list[str]] = {}
        self.stopped: dict[str, tuple[str, Outcome]] = {}

    def not_run(self, component: str) -> Outcome | None:
        if component not in self.stopped:
            return None
        first, why = self.stopped[component]
        what = (f"timed out in {' and '.join(self.timed_out[component])}" if effect(why) == TIMED
                else f"failed as a whole in {first}")
        return Outcome(why.status, f"not run: {component} already {what}")

    def saw(self, task: Task, outcome: Outcome) -> None:
        kind = effect(outcome)
        if kind == TIMED:
            self.timed_out.setdefault(task.component, []).append(task.name)
        if kind == STOPPED or len(self.timed_out.get(task.component, ())) >= STRIKES:
            self.stopped.setdefault(task.component, (task.name, outcome))


def not_run(component: str, first: str, why: Outcome) -> Outcome:
    what = "timed out" if why.status == TIMED_OUT else "failed as a whole"
    return Outcome(why.status, f"not run: {component} already {what} in {first}")


def grade(submission: Submission, runs: list[ReferenceRun], hidden: bool = False,
          free_run: bool = True, components: tuple[str, ...] = COMPONENT_NAMES, evaluator=None,
          limit: TimeLimit | float | None = None, cpu_clock=time.process_time, jobs: int = 1) -> GradeReport:
    """Grade ``components`` of ``submission`` (all four unless told) on ``runs``.

    ``hidden`` makes every scene hidden (otherwise each run's own ``hidden`` counts).
    ``evaluator`` runs the student's part of the scene checks (grader.scene_steps); by default
    the submission's classes run here. A sandboxed submission (grader.remote) passes proxy
    classes and its own evaluator, no free runs, and a ``cpu_clock`` that adds its worker's CPU
    time. ``limit``: a property check's time limit (PROPERTY_LIMIT); scene checks get it scaled
    by their steps (scene_limit). After STRIKES time-outs (or its process failing) a component's
    other checks are not run; one slow check alone does not cost the others. ``jobs`` > 1 spreads
    the checks over that many forked processes (grader.parallel; local classes only): the same
    report, sooner.
    """
    started = time.perf_counter()
    limit = TimeLimit.of(PROPERTY_LIMIT if limit is None else limit)
    local = evaluator is None
    evaluator = evaluator or LocalEvaluator(submission.classes)
    weights = load_weights()
    visibility = weights["visibility"]
    folder = submission.folder
    tasks = plan(submission, runs, hidden, components, limit)
    jobs = jobs if local and can_fork() else 1
    if jobs > 1:
        outcomes = _run_parallel(submission, tasks, evaluator, folder, runs, free_run, jobs, limit)
        free_notes = outcomes.pop() if free_run else None
    else:
        free_runs = _start_free_runs(submission, runs, folder, limit) if free_run else None
        outcomes = _run_in_order(submission, tasks, evaluator, folder, cpu_clock)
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


def _run_in_order(submission: Submission, tasks: list[Task], evaluator, folder, cpu_clock) -> list:
    """One check after another; after STRIKES time-outs (or a stop) a component's later checks are not run."""
    outcomes, stopper = [], _Stopper()
    for task in tasks:
        skipped = stopper.not_run(task.component)
        if skipped is not None:
            outcomes.append((skipped, {}))
            continue
        outcome, info = execute(task, submission.classes[task.component], evaluator, folder, cpu_clock)
        stopper.saw(task, outcome)
        outcomes.append((outcome, info))
    return outcomes


def _run_parallel(submission: Submission, tasks: list[Task], evaluator, folder, runs, free_run: bool, jobs: int,
                  limit: TimeLimit) -> list:
    """The checks on ``jobs`` processes, giving what _run_in_order gives: the outcomes are read in
    report order with the same rule, and a worker skips a check once earlier ones of its component
    have stopped it (shared flags: TIMED or STOPPED per task)."""
    flags = multiprocessing.get_context("fork").Array("b", max(len(tasks), 1), lock=False)

    def work(item):
        if isinstance(item, ReferenceRun):
            return _free_run_value(submission, item, folder, limit)
        earlier = flags[item.first:item.index]
        if STOPPED in earlier or earlier.count(TIMED) >= STRIKES:
            return None  # its component was stopped before it: not reported
        outcome, info = execute(item, submission.classes[item.component], evaluator, folder)
        flags[item.index] = effect(outcome)
        return outcome, info

    free = [run for run in runs if _free_run_needed(submission, run)] if free_run else []
    items = tasks + free
    costs = [t.cost for t in tasks] + [-1.0] * len(free)  # free runs (informative) last
    values = run_tasks(work, items, jobs, costs)
    outcomes, stopper = [], _Stopper()
    for task, value in zip(tasks, values):
        skipped = stopper.not_run(task.component)
        if skipped is not None:
            outcomes.append((skipped, {}))
            continue
        outcome, info = value
        stopper.saw(task, outcome)
        outcomes.append((outcome, info))
    if free_run:
        outcomes.append(_free_run_notes(list(zip(free, values[len(tasks):]))))
    return outcomes


ROUND_OFF_PER_STEP = 16 * np.finfo(float).eps  # relative change per step a different order of the same sums can make
ROUND_OFF_MARGIN = 100.0  # a free run is noted only beyond this many times what round-off explains
ROUND_OFF_FLOOR = 1e-12  # ... and beyond this, relative to the scene's size


def round_off_envelope(run: ReferenceRun) -> float:
    """How far round-off alone carries a free run of this scene from the reference: the reference
    itself, with every free entry of x and v nudged by up to ROUND_OFF_PER_STEP (relative) after
    each step, as a correct solution that sums in another order would be. Chaotic scenes amplify
    it enormously; a smooth one keeps it near 1e-15 times its size."""
    settings = settings_for(run.spec)
    scene = build_scene(run.spec, REFERENCE)
    integrator = make_integrator(settings.integrator, REFERENCE)
    free = ~np.repeat(run.spec.fixed, 2)
    rng = np.random.default_rng(0)
    worst = 0.0
    with np.errstate(all="ignore"):
        for k in range(1, run.graded_steps + 1):
            integrator.step(scene, settings.dt)
            scene.x[free] *= 1.0 + ROUND_OFF_PER_STEP * rng.uniform(-1.0, 1.0, int(free.sum()))
            scene.v[free] *= 1.0 + ROUND_OFF_PER_STEP * rng.uniform(-1.0, 1.0, int(free.sum()))
            d = scene.x - run.x[k]
            distance = float(np.hypot(d[0::2], d[1::2]).max(initial=0))
            if not distance <= worst:
                worst = distance
    return worst


def _free_run_needed(submission: Submission, run: ReferenceRun) -> bool:
    needed = components_exercised(run)
    return bool(needed) and all(c in submission.classes for c in needed)


def _free_run_value(submission: Submission, run: ReferenceRun, folder, limit: TimeLimit):
    """All of the student's components together, free-running: (the largest distance to the
    reference, what round-off explains there), or None when that failed (the scored checks
    already say what is wrong)."""
    needed = components_exercised(run)
    together = REFERENCE.with_(**{c: submission.classes[c] for c in needed})
    value: list[float] = []
    outcome = guarded(lambda: value.append(free_run_divergence(run, together)), scene_limit(run, limit), folder)
    if not outcome.passed:
        return None
    try:
        envelope = round_off_envelope(run)
    except Exception:  # no reference solution here (a handout): nothing to bound round-off with, no note
        return None
    size = float(np.abs(run.x).max(initial=0.0)) or 1.0
    return value[0], max(ROUND_OFF_MARGIN * envelope, ROUND_OFF_FLOOR * size)


def _free_run_notes(values: list) -> list[str]:
    """The informative notes from (run, value or None) pairs, in scene order: a scene is noted only
    where the distance to the reference is beyond what round-off explains there."""
    close, notes = 0, []
    for run, value in values:
        if value is None:
            continue
        distance, explained = value
        if distance <= explained:
            close += 1
        else:
            notes.append(f"{run.name}: running freely with your {', '.join(components_exercised(run))}, the largest "
                         f"distance to the reference is {distance:.3g}, beyond the {explained:.3g} that round-off "
                         "explains on this scene (every step is still graded from the reference's state)")
    if close:
        notes.insert(0, f"free-running: {close} scene(s) stay as close to the reference as round-off allows")
    return notes


def _free_runs(submission: Submission, runs: list[ReferenceRun], folder, limit: TimeLimit) -> list[str]:
    """All of the student's components together, free-running (informative, not scored)."""
    return _free_run_notes([(run, _free_run_value(submission, run, folder, limit))
                            for run in runs if _free_run_needed(submission, run)])


_PENDING = None  # what a forked free-run worker reads (inherited, not pickled)


def _pending_free_runs() -> list[str]:
    return _free_runs(*_PENDING)


def _start_free_runs(submission: Submission, runs: list[ReferenceRun], folder, limit: TimeLimit):
    """Start the free runs on the second core (a forked process); returns a function giving
    their notes. Without fork they run when asked, here."""
    global _PENDING
    if not can_fork():
        return lambda: _free_runs(submission, runs, folder, limit)
    _PENDING = (submission, runs, folder, limit)
    pool = multiprocessing.get_context("fork").Pool(1)
    pending = pool.apply_async(_pending_free_runs)
    _PENDING = None

    def finish() -> list[str]:
        try:
            return pending.get(timeout=max(limit.wall, sum(scene_limit(r, limit).wall for r in runs)))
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
