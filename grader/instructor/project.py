"""The pyproject.toml of a folder we hand out (a handout), and the dependencies to install.

Both come from the installed package (its folders and its metadata), never from a checkout.
"""
from __future__ import annotations

from importlib import metadata
from pathlib import Path

PARTS = ("reference", "grader", "assets", "student_template")  # the design's folders, as massspring.*


def dependencies() -> list[str]:
    """The requirements of the installed massspring, without its extras."""
    return [r for r in metadata.requires("massspring") or [] if "extra ==" not in r]


def packages(folder: Path) -> list[str]:
    """massspring.* package names for the design folders in ``folder`` and their subfolders."""
    names = []
    for part in PARTS:
        base = folder / part
        if base.is_dir():
            names += [".".join(("massspring", part, *d.relative_to(base).parts)) for d in sorted([base, *base.rglob("*")])
                      if d.is_dir() and d.name != "__pycache__" and (part in ("assets", "student_template") and d == base
                                                                    or (d / "__init__.py").is_file())]
    return names


def pyproject(folder: Path, description: str) -> str:
    quoted = lambda items: ", ".join(f'"{i}"' for i in items)  # noqa: E731
    version = metadata.version("massspring")
    mapping = "\n".join(f'"massspring.{p}" = "{p}"' for p in PARTS if (folder / p).is_dir())
    return f'''[build-system]
requires = ["setuptools>=64"]
build-backend = "setuptools.build_meta"

[project]
name = "massspring"
version = "{version}"
description = "{description}"
requires-python = ">=3.10"
dependencies = [{quoted(dependencies())}]

[project.scripts]
massspring = "massspring.reference.cli:main"

[tool.setuptools]
packages = [{quoted(packages(folder))}]

[tool.setuptools.package-dir]
{mapping}

[tool.setuptools.package-data]
"massspring.grader" = ["*.json"]
"massspring.assets" = ["**/*.xml", "**/*.md", "**/*.gif", "**/*.ref.npz"]
"massspring.student_template" = ["*.md"]
'''
