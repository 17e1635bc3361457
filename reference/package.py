"""Where the installed package's own files are, found through the package, never the current folder.

The bundled scenes (``assets``), the student template and the package root ship inside the
wheel as package data; everything that copies them (handout, Gradescope zip, sandbox) asks here.
"""
from __future__ import annotations

from pathlib import Path


def _folder(package: str) -> Path:
    # an installed wheel (or a checkout) is a real folder; a zipped install is not supported
    from importlib import resources  # here, not at the top: it imports zipfile, tempfile and shutil
    # (about 10 ms), and the command line imports this module before any command runs

    return Path(str(resources.files(package)))


def root() -> Path:
    """The ``massspring`` folder: reference/, grader/, assets/, student_template/."""
    return _folder("massspring.reference").parent


def assets() -> Path:
    """The bundled public scenes."""
    return root() / "assets"


COURSE_FAMILIES = ("InertiaTests", "SimpleGravityTests", "SpringTests", "SpringDampingTests", "LinearDragTests",
                   "GravityTests", "AccuracyTests", "SystemTests")  # the course's eight test families


def course_scenes() -> list[Path]:
    """The folders of the 48 public test scenes (what ``massspring grade`` grades by default)."""
    return [assets() / family for family in COURSE_FAMILIES]


def student_template() -> Path:
    """The four stub files a student starts from."""
    return root() / "student_template"


def solution() -> Path:
    """The reference solution's four files (massspring.reference.solution)."""
    return root() / "reference" / "solution"
