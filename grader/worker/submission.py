"""Load a student's folder: each of the four files on its own, under a unique module name.

A file that is missing, does not compile, fails while importing, or lacks its class becomes
an entry in ``Submission.errors`` (a message naming the file and line) instead of an
exception, so one broken file never hides the other three. Import-time output is captured
and truncated. Files are not put on sys.path: a student file cannot import its neighbours.
"""
from __future__ import annotations

import contextlib
import importlib.util
import io
import itertools
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from massspring.reference.contract import FILES

OUTPUT_LIMIT = 4000  # characters of import-time output kept per file
_counter = itertools.count()


@dataclass
class Submission:
    folder: Path
    classes: dict = field(default_factory=dict)  # component -> class
    errors: dict = field(default_factory=dict)  # component -> message
    output: dict = field(default_factory=dict)  # component -> captured stdout + stderr


class CappedText(io.TextIOBase):
    """A text stream that keeps the first ``limit`` characters and counts the rest."""

    def __init__(self, limit: int = OUTPUT_LIMIT):
        self.limit, self.parts, self.kept, self.dropped = limit, [], 0, 0

    def writable(self) -> bool:
        return True

    def write(self, s: str) -> int:
        room = max(self.limit - self.kept, 0)
        self.parts.append(s[:room])
        self.kept += min(len(s), room)
        self.dropped += max(len(s) - room, 0)
        return len(s)

    def getvalue(self) -> str:
        text = "".join(self.parts)
        return text + (f"\n[... {self.dropped} more characters not shown]" if self.dropped else "")


def _where(exc: BaseException, path: Path) -> str:
    """'file.py line N' for the deepest traceback frame inside the student's file."""
    line = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if Path(frame.filename) == path:
            line = frame.lineno
    return f"{path.name} line {line}" if line else path.name


def load_one(path: Path, class_name: str):
    """(class or None, error message or None, captured output)."""
    if not path.is_file():
        return None, f"{path.name} is missing from {path.parent}", ""
    name = f"massspring_submission_{next(_counter)}_{path.stem}"
    out = CappedText()
    try:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # dataclasses and pickling look modules up here
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            spec.loader.exec_module(module)
    except SyntaxError as exc:
        sys.modules.pop(name, None)
        text = f": {exc.text.strip()}" if exc.text else ""
        where = Path(exc.filename).name if exc.filename else path.name
        return None, f"{where} line {exc.lineno}: SyntaxError: {exc.msg}{text}", out.getvalue()
    except (Exception, SystemExit) as exc:
        sys.modules.pop(name, None)
        message = f"{_where(exc, path)}: {type(exc).__name__} while importing: {exc}"
        return None, message, out.getvalue()
    cls = getattr(module, class_name, None)
    if cls is None:
        found = sorted(k for k, val in vars(module).items()
                       if isinstance(val, type) and getattr(val, "__module__", None) == name)
        also = f" (it defines {', '.join(found)})" if found else ""
        return None, f"{path.name} defines no class named {class_name}{also}", out.getvalue()
    if not isinstance(cls, type):
        return None, (f"{path.name}: {class_name} is a {type(cls).__name__}, expected a "
                      "class"), out.getvalue()
    return cls, None, out.getvalue()


def load_submission(folder) -> Submission:
    """Load the four files of ``folder``; never raises for problems in the student's files."""
    folder = Path(folder).resolve()
    sub = Submission(folder=folder)
    for component, filename in FILES.items():
        cls, error, output = load_one(folder / filename, component)
        if cls is not None:
            sub.classes[component] = cls
        if error is not None:
            sub.errors[component] = error
        if output:
            sub.output[component] = output
    return sub
