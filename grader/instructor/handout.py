"""``massspring handout OUTDIR``: the folder students receive.

It holds the simulator framework (the reference package, with the four solution components
replaced by stand-ins that load the student's own classes), the student template, the public
scenes each with its stored reference data (grader.stored), and the grader without the
instructor tools. Its ``grader/mode.json`` makes the grader load the stored runs instead of
simulating the reference, so it grades exactly as the full grader does: same runs, same
checks, same scores. No source of SpringForce, GravitationalForce, DragDampingForce or
SymplecticEuler is in it.
"""
from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from massspring.reference import package
from massspring.reference.contract import COMPONENTS
from massspring.grader.instructor import project

INSTRUCTOR_ONLY = ("instructor", "sandbox")  # grader subpackages a student handout leaves out

STAND_IN = '''"""{name}: not part of the handout (the reference solution is not handed out).

The simulator uses YOUR {name} instead, from ``{filename}`` in the folder named by the
MASSSPRING_STUDENT environment variable (default: ./student_template). The grader never uses
this module: it grades against stored reference data.
"""
from .loader import student_class

{name} = student_class("{name}", "{filename}")
'''

STUDENT_LOADER = '''"""Stand-ins for the solution components in a handout: they build the student's classes.

``student_class(name, filename)`` is a class whose construction loads ``filename`` from the
folder in $MASSSPRING_STUDENT (default ./student_template) and builds the student's class
instead, so ``massspring simulate`` runs the student's code.
"""
from __future__ import annotations

import importlib.util
import os
from pathlib import Path

_loaded: dict = {}


def _load(name: str, filename: str):
    folder = Path(os.environ.get("MASSSPRING_STUDENT", "student_template"))
    path = folder / filename
    key = (str(path.resolve()), name)
    if key not in _loaded:
        if not path.is_file():
            raise NotImplementedError(f"this handout has no reference {name}; the simulator uses yours, but "
                                      f"{path} does not exist (set MASSSPRING_STUDENT to your folder)")
        spec = importlib.util.spec_from_file_location(f"massspring_student_{path.stem}", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        _loaded[key] = getattr(module, name)
    return _loaded[key]


def student_class(name: str, filename: str) -> type:
    def __new__(cls, *args, **kwargs):
        return _load(name, filename)(*args, **kwargs)
    return type(name, (), {"__new__": __new__, "__doc__": f"Builds the student's {name} (see _load)."})
'''

README = """# Mass-spring milestone: handout

What is here:

- `student_template/`: the four files you write (see its README).
- `assets/`: the public test scenes, each with `*.ref.npz`, the stored reference data the
  grader compares your steps with.
- `reference/`: the simulator framework. The four parts you write are not in it: the
  simulator uses yours (from `student_template/`, or the folder in `MASSSPRING_STUDENT`).
- `grader/`: the grader. It gives exactly the scores of the course's own grader on these scenes.

Install and grade yourself:

    python -m pip install .
    massspring grade student_template/          # or your folder; -v lists passing checks
    massspring grade my_folder --json results.json

Simulate a scene with your classes:

    MASSSPRING_STUDENT=my_folder massspring simulate assets/SpringTests/test00symplectic.xml
"""


def copy_framework(dest: Path) -> None:
    """reference/ with its solution folder replaced by stand-ins."""
    shutil.copytree(package.root() / "reference", dest / "reference", ignore=_ignore_solution)
    solution = dest / "reference" / "solution"
    solution.mkdir()
    (solution / "__init__.py").write_text('"""Stand-ins: this copy has no reference solution."""\n')
    for c in COMPONENTS:
        (solution / c.file).write_text(STAND_IN.format(name=c.name, filename=c.file))
    (solution / "loader.py").write_text(STUDENT_LOADER)


def _ignore_solution(folder: str, names: list) -> list:
    skip = [n for n in names if n == "__pycache__" or n.endswith(".pyc")]
    return skip + (["solution"] if Path(folder) == package.root() / "reference" else [])


def copy_grader(dest: Path, leave_out=INSTRUCTOR_ONLY) -> None:
    """grader/ without the subpackages in ``leave_out``, set to grade from stored reference data."""
    src = package.root() / "grader"
    shutil.copytree(src, dest / "grader", ignore=lambda d, names: [
        n for n in names if n in ("__pycache__", "mode.json") or n.endswith(".pyc")
        or (Path(d) == src and n in leave_out)])
    (dest / "grader" / "mode.json").write_text(json.dumps({"reference": "stored"}) + "\n")


def store_scenes(scenes: Path, dest: Path) -> int:
    """Copy the folder of scenes to ``dest`` and write each test scene's stored reference data."""
    from massspring.reference.scene_file import SceneError

    from massspring.grader.runner import find_scenes, graded_spec
    from massspring.grader.oracle.scene_checks import reference_run, scene_name
    from massspring.grader.oracle.stored import save_run

    shutil.copytree(scenes, dest, ignore=shutil.ignore_patterns("__pycache__", "*.ref.npz", "*.partial"),
                    dirs_exist_ok=True)
    count = 0
    for path in find_scenes(dest):
        try:
            spec = graded_spec(path)
        except SceneError as exc:  # the grader skips it too (and says so): no stored data
            print(f"warning: not graded, no stored data: {exc}", file=sys.stderr)
            continue
        save_run(reference_run(scene_name(path, dest), spec), path)
        count += 1
    return count


def build_handout(outdir: Path, scenes: Path) -> Path:
    """Write the handout to ``outdir`` (new or empty); on any failure nothing is left behind."""
    outdir = Path(outdir).resolve()
    if outdir.exists() and (not outdir.is_dir() or any(outdir.iterdir())):
        raise FileExistsError(f"{outdir} exists and is not empty (or is not a folder)")
    outdir.parent.mkdir(parents=True, exist_ok=True)
    building = Path(tempfile.mkdtemp(prefix=f".{outdir.name}.", dir=outdir.parent))
    try:
        copy_framework(building)
        copy_grader(building)
        shutil.copytree(package.student_template(), building / "student_template",
                        ignore=shutil.ignore_patterns("__pycache__"))
        store_scenes(Path(scenes), building / "assets")
        (building / "pyproject.toml").write_text(project.pyproject(
            building, "Mass-spring milestone handout: framework, template, public scenes and grader"))
        (building / "README.md").write_text(README)
        leaked = [p for p in building.rglob("*.py") if _is_solution(p)]
        if leaked:  # a last look: the stand-ins are the only files with these names
            raise RuntimeError(f"handout would contain solution code: {leaked}")
        os.chmod(building, 0o755)
        if outdir.exists():
            outdir.rmdir()
        os.replace(building, outdir)
    except BaseException:
        shutil.rmtree(building, ignore_errors=True)
        raise
    return outdir


def _is_solution(path: Path) -> bool:
    """A copy of one of the reference's solution modules (compared by content)."""
    data = path.read_bytes()
    return any(data == (package.solution() / c.file).read_bytes() for c in COMPONENTS)
