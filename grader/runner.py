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
from pathlib import Path

import numpy as np

from massspring.reference.components import REFERENCE, Components, build_scene, force_kinds
from massspring.reference import package
from massspring.reference.contract import COMPONENT_NAMES
from massspring.reference.scene_file import SceneError, SceneSpec, load_scene
from massspring.reference.simulation import make_integrator, settings_for

from massspring.grader.checks.force_checks import FORCE_CHECKS
from massspring.grader.checks.guard import CPU, Outcome, TimeLimit, guarded
from massspring.grader.status import FAILED, TIMED_OUT
from massspring.grader.checks.integrator_checks import INTEGRATOR_CHECKS
from massspring.grader.report.results import CheckResult, GradeReport, assign_points, load_weights
from massspring.grader.oracle.scene_checks import ReferenceRun, compare_steps, free_run_divergence, scene_name
from massspring.grader.oracle.scene_steps import STEP_RULES, LocalEvaluator, candidate_steps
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


def reference_runs(folder, names_root=None, hidden=False) -> tuple[list[ReferenceRun], list[str]]:
    """Reference runs of the scenes in ``folder`` (one folder or several; every .xml file): simulated
    with the reference, or in a handout (no reference solution) loaded from the stored data beside
    each scene (grader.stored). A scene that cannot be graded is reported ("scene skipped: ..."),
    not fatal. Names are relative to their folder; when two folders hold the same name, the later
    one's gets its folder's name in front. ``hidden``: True, False, or a function of the scene's
    path saying whether it is hidden."""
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
                run = load_or_compute(path, name, spec)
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


def grade(submission: Submission, runs: list[ReferenceRun], hidden: bool = False,
          free_run: bool = True, components: tuple[str, ...] = COMPONENT_NAMES, evaluator=None,
          limit: TimeLimit | float | None = None, cpu_clock=time.process_time) -> GradeReport:
    """Grade ``components`` of ``submission`` (all four unless told) on ``runs``.

    ``hidden`` makes every scene hidden (otherwise each run's own ``hidden`` counts).
    ``evaluator`` runs the student's part of the scene checks (grader.scene_steps); by default
    the submission's classes run here. A sandboxed submission (grader.remote) passes proxy
    classes and its own evaluator, no free runs, and a ``cpu_clock`` that adds its worker's CPU
    time. ``limit``: a property check's time limit (PROPERTY_LIMIT); scene checks get it scaled
    by their steps (scene_limit). After STRIKES time-outs (or its process failing) a component's
    other checks are not run; one slow check alone does not cost the others.
    """
    started = time.perf_counter()
    limit = TimeLimit.of(PROPERTY_LIMIT if limit is None else limit)
    evaluator = evaluator or LocalEvaluator(submission.classes)
    weights = load_weights()
    visibility = weights["visibility"]
    results: list[CheckResult] = []
    folder = submission.folder
    free_runs = _start_free_runs(submission, runs, folder, limit) if free_run else None
    for component in components:
        if component not in submission.classes:
            message = submission.errors.get(component, f"{component} was not loaded")
            results.append(CheckResult(component, "load", "load", Outcome(FAILED, message + "; this part scores 0",
                                                                           submission.output.get(component, ""))))
            continue
        cls = submission.classes[component]
        timed_out: list[str] = []  # checks of this component that ran out of time
        stopped: list[tuple[str, Outcome]] = []  # its process failed as a whole, or too many time-outs

        def run_guarded(name: str, fn, check_limit: TimeLimit, quiet: bool = False) -> Outcome:
            if stopped:
                first, why = stopped[0]
                what = (f"timed out in {' and '.join(timed_out)}" if why.status == TIMED_OUT and not why.stop
                        else f"failed as a whole in {first}")
                return Outcome(why.status, f"not run: {component} already {what}")
            outcome = guarded(fn, check_limit, folder, quiet, cpu_clock)
            if outcome.status == TIMED_OUT and not outcome.stop:
                timed_out.append(name)
            if outcome.stop or len(timed_out) >= STRIKES:
                stopped.append((name, outcome))
            return outcome

        for check in PROPERTY_CHECKS[component]:
            outcome = run_guarded(check.__name__, lambda: check(cls, component), limit)
            results.append(CheckResult(component, check.__name__, "property", outcome,
                                       visibility=visibility["properties"]))
        for run in runs:
            if component not in components_exercised(run):
                continue
            info: dict = {}
            secret = hidden or run.hidden

            def check(run=run, info=info, secret=secret):
                who = f"{component} in {run.name}"
                info.update(compare_steps(run, candidate_steps(run, component, evaluator, who), who, secret))
            outcome = run_guarded(f"scene {run.name}", check, scene_limit(run, limit), quiet=secret)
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


def _free_runs(submission: Submission, runs: list[ReferenceRun], folder, limit: TimeLimit) -> list[str]:
    """All of the student's components together, free-running (informative, not scored). A scene is
    noted only where the distance to the reference is beyond what round-off explains there."""
    close, notes = 0, []
    for run in runs:
        needed = components_exercised(run)
        if not needed or any(c not in submission.classes for c in needed):
            continue
        together = REFERENCE.with_(**{c: submission.classes[c] for c in needed})
        value: list[float] = []
        outcome = guarded(lambda: value.append(free_run_divergence(run, together)), scene_limit(run, limit), folder)
        if not outcome.passed:
            continue  # the scored checks already say what is wrong
        size = float(np.abs(run.x).max(initial=0.0)) or 1.0
        explained = max(ROUND_OFF_MARGIN * round_off_envelope(run), ROUND_OFF_FLOOR * size)
        if value[0] <= explained:
            close += 1
        else:
            notes.append(f"{run.name}: running freely with your {', '.join(needed)}, the largest distance "
                         f"to the reference is {value[0]:.3g}, beyond the {explained:.3g} that round-off explains "
                         "on this scene (every step is still graded from the reference's state)")
    if close:
        notes.insert(0, f"free-running: {close} scene(s) stay as close to the reference as round-off allows")
    return notes


_PENDING = None  # what a forked free-run worker reads (inherited, not pickled)


def _pending_free_runs() -> list[str]:
    return _free_runs(*_PENDING)


def _start_free_runs(submission: Submission, runs: list[ReferenceRun], folder, limit: TimeLimit):
    """Start the free runs on the second core (a forked process); returns a function giving
    their notes. Without fork they run when asked, here."""
    global _PENDING
    if "fork" not in multiprocessing.get_all_start_methods():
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


def grade_folder(folder, scenes_folder, hidden: bool = False) -> GradeReport:
    runs, problems = reference_runs(scenes_folder)
    report = grade(load_submission(folder), runs, hidden)
    report.notes[:0] = problems
    return report
