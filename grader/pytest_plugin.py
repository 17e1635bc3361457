"""The grader as pytest tests: ``pytest --massspring DIR`` (installed with massspring, entry point
``pytest11``; no conftest needed).

One test per property check and per scene check of each part, with the ids the grader's report
uses: ``SpringForce::check_newtons_third_law``, ``SpringForce::SpringTests/test00symplectic``.
A part that is not implemented yet is SKIPPED with the reason; a failing check shows the
grader's message (with the shrunk example) and nothing else, never a traceback into the
student's files. ``-k`` selects by part (``-k spring``, ``-k SpringForce``), check name or scene
file name. The folder can also come from the ini option ``massspring_submission`` (relative
to the ini file); ``massspring_scenes`` / ``--massspring-scenes`` grade other scenes than the
bundled ones.

Checks run as in ``massspring grade --jobs 1``: same limits, same messages, and after a check
times out the part's later checks report "not run".
"""
from __future__ import annotations

from pathlib import Path

import pytest


class MassspringFailure(Exception):
    """A check of the submission did not pass; its message is all the report shows."""


def pytest_addoption(parser):
    group = parser.getgroup("massspring", "grading a mass-spring submission")
    group.addoption("--massspring", metavar="DIR", default=None,
                    help="grade the submission in DIR: one test per property check and scene check")
    group.addoption("--massspring-scenes", metavar="DIR", default=None,
                    help="folder of test scenes (default: the bundled public scenes)")
    parser.addini("massspring_submission", "submission folder to grade (as --massspring), relative to the ini file")
    parser.addini("massspring_scenes", "folder of test scenes (as --massspring-scenes), relative to the ini file")


def _setting(config, option: str, ini: str) -> Path | None:
    value = config.getoption(option)
    if value:
        return Path(value).resolve()
    value = config.getini(ini)
    if value:
        base = Path(config.inipath).parent if config.inipath else Path(config.rootpath)
        return (base / value).resolve()
    return None


@pytest.hookimpl(tryfirst=True)  # before -k and -m deselect, so they apply to these tests too
def pytest_collection_modifyitems(session, config, items):
    folder = _setting(config, "massspring", "massspring_submission")
    if folder is None:
        return
    if not folder.is_dir():
        raise pytest.UsageError(f"--massspring {folder}: no such submission folder "
                                "(expected a folder with the four .py files)")
    grading = Grading(folder, _setting(config, "massspring_scenes", "massspring_scenes"))
    ours = [item for part in grading.parts(session) for item in part.items()]
    keyword = config.getoption("keyword")
    if keyword:
        ours = _by_part_keyword(config, ours, keyword)
    items.extend(ours)


def _by_part_keyword(config, items, keyword: str):
    """-k matched against the part (class or short name), the check and the scene's file name,
    so ``-k spring`` means the SpringForce part, not every scene of SpringTests."""
    try:
        from _pytest.mark.expression import Expression  # pytest's own -k grammar
        expression = Expression.compile(keyword)
    except Exception:  # another pytest: its own -k matching applies as usual
        return items
    kept, dropped = [], []
    for item in items:
        names = [n.lower() for n in item.match_names]

        def match(sub: str, **kwargs) -> bool:
            return any(sub.lower() in n for n in names)
        (kept if expression.evaluate(match) else dropped).append(item)
    if dropped:
        config.hook.pytest_deselected(items=dropped)
    return kept


class Grading:
    """The submission, the scenes' reference runs and each part's tasks, loaded once."""

    def __init__(self, folder: Path, scenes: Path | None):
        from massspring.grader.runner import plan, reference_runs
        from massspring.grader.worker.submission import load_submission
        from massspring.reference import package
        from massspring.reference.contract import COMPONENTS

        scenes = scenes or package.assets()
        if not scenes.is_dir():
            raise pytest.UsageError(f"--massspring-scenes {scenes}: no such folder of scenes")
        self.folder = folder
        self.submission = load_submission(folder)
        runs, self.problems = reference_runs(scenes)
        self.components = COMPONENTS
        self.tasks = {c.name: [] for c in COMPONENTS}
        for task in plan(self.submission, runs, False, [c.name for c in COMPONENTS if c.name in self.submission.classes]):
            self.tasks[task.component].append(task)
        self.unloaded = {c.name: plan(_AllLoaded(self.submission), runs, False, [c.name])
                         for c in COMPONENTS if c.name not in self.submission.classes}
        self.hung: dict = {}  # part -> (check name, outcome) after a time-out

    def parts(self, session):
        for component in self.components:
            yield Part.from_parent(session, name=component.name, nodeid=component.name, grading=self,
                                   short=component.short)


class _AllLoaded:
    """A submission in which every part counts as loaded: to list the checks of a part that did not load."""

    def __init__(self, submission):
        from massspring.reference.contract import COMPONENT_NAMES

        self.classes = dict.fromkeys(COMPONENT_NAMES)
        self.folder = submission.folder


class Part(pytest.Collector):
    """One of the four parts: its property checks, then its scenes."""

    def __init__(self, *, grading: Grading, short: str, **kwargs):
        super().__init__(**kwargs)
        self.grading, self.short = grading, short

    def collect(self):
        return self.items()

    def items(self):
        tasks = self.grading.tasks[self.name] or self.grading.unloaded.get(self.name, [])
        return [Check.from_parent(self, name=t.name.removeprefix("scene "), task=t) for t in tasks]


class Check(pytest.Item):
    def __init__(self, *, task, **kwargs):
        super().__init__(**kwargs)
        self.task = task
        part = self.parent
        leaf = self.name.rsplit("/", 1)[-1]
        self.match_names = [part.name, part.short, leaf, task.kind]

    def runtest(self):
        from massspring.grader.oracle.scene_steps import LocalEvaluator
        from massspring.grader.runner import execute, not_run, stops
        from massspring.grader.status import NOT_IMPLEMENTED, PASSED

        grading, component = self.parent.grading, self.parent.name
        submission = grading.submission
        if component not in submission.classes:
            raise MassspringFailure(submission.errors.get(component, f"{component} was not loaded")
                                    + "; this part scores 0")
        if component in grading.hung:
            outcome = not_run(component, *grading.hung[component])
        else:
            evaluator = LocalEvaluator(submission.classes)
            outcome, _ = execute(self.task, submission.classes[component], evaluator, submission.folder)
            if stops(outcome):
                grading.hung[component] = (self.task.name, outcome)
        if outcome.status == NOT_IMPLEMENTED:
            pytest.skip(outcome.message)
        if outcome.status != PASSED:
            printed = f"\n\nYour code printed:\n{outcome.output}" if outcome.output else ""
            raise MassspringFailure(f"{outcome.status}: {outcome.message}{printed}")

    def repr_failure(self, excinfo, style=None):
        if excinfo.errisinstance(MassspringFailure):
            return str(excinfo.value)
        return super().repr_failure(excinfo, style)

    def reportinfo(self):
        return self.parent.grading.folder, None, self.nodeid
