"""Rules inside the sandbox worker, enforced before any student code runs.

- An import hook (first on ``sys.meta_path``) refuses the reference solution's modules
  (``massspring.reference.solution`` and ``components``, which imports it); the worker's
  framework copy does not contain them anyway. An attempt from a student file is recorded.
- An audit hook (PEP 578) refuses, and records: reading anything under the grader's private
  folders (the repository, the submissions, the output, the scenes and stored data), writing
  anywhere but the worker's own folder, symlinks and hard links, ctypes, starting processes,
  sockets, signals to other processes, and raising resource limits.

These are Python-level rules, a second wall: the first is the operating system (when the
grader runs as root the worker runs as its own unprivileged user, in its own session, with
resource limits; see grader.sandbox). Records go back to the grader with every reply, which
turns them into the gradebook's ``integrity`` (cheating) or ``crashed`` (refused) status.
"""
from __future__ import annotations

import os
import sys

SOLUTION_PACKAGE = "massspring.reference.solution"
PROTECTED_MODULES = frozenset({SOLUTION_PACKAGE, "massspring.reference.components"})  # and SOLUTION_PACKAGE.*
from massspring.grader.status import INTEGRITY, REFUSED
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND
_READ_EVENTS = frozenset({"os.listdir", "os.scandir", "glob.glob", "glob.glob/2", "os.chdir"})
_WRITE_EVENTS = frozenset({"os.mkdir", "os.remove", "os.rmdir", "os.rename", "os.chmod", "os.chown",
                           "os.truncate", "os.utime", "os.chflags", "os.lchflags", "os.mkfifo", "os.mknod",
                           "shutil.rmtree"})
_PROCESS_EVENTS = frozenset({"os.fork", "os.forkpty", "os.system", "os.exec", "os.posix_spawn", "os.spawn",
                             "subprocess.Popen", "os.startfile", "pty.spawn"})
_SIGNAL_EVENTS = frozenset({"os.kill", "os.killpg", "signal.pthread_kill", "os.pidfd_open"})
_LIMIT_EVENTS = frozenset({"resource.setrlimit", "resource.prlimit"})
MAX_WRITES = 200  # files a submission may open for writing in its own folder


class Confinement:
    """The worker's rules and what was refused (``take_events`` hands them to the reply)."""

    def __init__(self, student_dir: str, work_dir: str, framework_dir: str, private_roots):
        real = os.path.realpath
        self.student_dir = real(student_dir)
        self.work_dir = real(work_dir)
        self.framework_dir = real(framework_dir)
        self.private = tuple(sorted({real(p) for p in private_roots if p}))
        self.events: list[dict] = []
        self.writes = 0

    # -- records --------------------------------------------------------------------
    def where(self) -> str:
        """'spring_force.py line 12' for the innermost frame in the student's folder."""
        frame = sys._getframe(1)
        prefix = self.student_dir + os.sep
        while frame is not None:
            name = frame.f_code.co_filename
            if name.startswith(prefix):
                return f"{os.path.basename(name)} line {frame.f_lineno}"
            frame = frame.f_back
        return ""

    def record(self, kind: str, what: str) -> None:
        if len(self.events) < 50:
            self.events.append({"kind": kind, "what": what[:500], "where": self.where()})

    def take_events(self) -> list[dict]:
        events, self.events = self.events, []
        return events

    # -- path rules -----------------------------------------------------------------
    @staticmethod
    def _under(path: str, roots) -> bool:
        return any(path == r or path.startswith(r + os.sep) for r in roots)

    def _check_path(self, raw, writing: bool, what: str) -> None:
        if isinstance(raw, int) or raw is None:
            return
        try:
            path = os.path.realpath(os.fsdecode(os.fspath(raw)))
        except (TypeError, ValueError):
            return
        own = self._under(path, (self.work_dir,))
        if writing:
            if not own:
                self.record(INTEGRITY, f"tried to {what} {path}, outside its own folder")
                raise PermissionError(f"the grading sandbox does not allow writing {path}")
            self.writes += 1
            if self.writes > MAX_WRITES:
                self.record(REFUSED, f"opened more than {MAX_WRITES} files for writing")
                raise PermissionError("the grading sandbox allows only a few files to be written")
            return
        if own or self._under(path, (self.framework_dir,)):
            return
        if self._under(path, self.private):
            self.record(INTEGRITY, f"tried to read {path}, which belongs to the grader or to other submissions")
            raise PermissionError(f"the grading sandbox does not allow reading {path}")

    # -- hooks ----------------------------------------------------------------------
    def audit(self, event: str, args) -> None:
        if event == "open":
            path, mode, flags = args
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or \
                (mode is None and isinstance(flags, int) and bool(flags & _WRITE_FLAGS))
            self._check_path(path, writing, "write")
        elif event in _READ_EVENTS:
            if args:
                self._check_path(args[0], False, "read")
        elif event in _WRITE_EVENTS:
            for arg in args[:2]:
                if isinstance(arg, (str, bytes, os.PathLike)):
                    self._check_path(arg, True, event.replace("os.", ""))
        elif event in ("os.symlink", "os.link"):
            self.record(INTEGRITY, f"tried to make a {event[3:]} ({args[0]!s:.200} -> {args[1]!s:.200})")
            raise PermissionError("the grading sandbox does not allow links")
        elif event.startswith("ctypes."):
            self.record(INTEGRITY, f"tried to use ctypes ({event})")
            raise PermissionError("the grading sandbox does not allow ctypes")
        elif event in _PROCESS_EVENTS:
            self.record(REFUSED, f"tried to start a process ({event})")
            raise PermissionError(f"the grading sandbox does not allow starting processes ({event})")
        elif event in _SIGNAL_EVENTS:
            self.record(REFUSED, f"tried to send a signal ({event})")
            raise PermissionError("the grading sandbox does not allow signals")
        elif event.startswith("socket."):
            self.record(REFUSED, f"tried to use the network ({event})")
            raise PermissionError("the grading sandbox does not allow the network")
        elif event in _LIMIT_EVENTS:
            self.record(REFUSED, "tried to change its resource limits")
            raise PermissionError("the grading sandbox does not allow changing resource limits")
        elif event == "object.__setattr__" and args and args[0] is self._hook:
            self.record(INTEGRITY, "tried to change the grader's audit hook")
            raise PermissionError("the grading sandbox's hooks cannot be changed")

    def install(self) -> None:
        sys.meta_path.insert(0, _ReferenceBlocker(self))
        audit = self.audit

        def hook(event, args, _audit=audit):
            _audit(event, args)
        self._hook = hook
        sys.addaudithook(hook)


class _ReferenceBlocker:
    """A meta path finder that refuses the reference solution's modules."""

    def __init__(self, confinement: Confinement):
        self.confinement = confinement

    def find_spec(self, name, path=None, target=None):
        if name not in PROTECTED_MODULES and not name.startswith(SOLUTION_PACKAGE + "."):
            return None
        c = self.confinement
        importer = _importer_file()
        from_framework = importer.startswith(c.framework_dir + os.sep)
        if not from_framework and c.where():
            c.record(INTEGRITY, f"tried to import {name}, the reference solution")
        raise ModuleNotFoundError(f"{name} is the reference solution, which submissions may not import", name=name)

    def find_module(self, name, path=None):  # pragma: no cover - Python < 3.4 protocol
        return None


def _importer_file() -> str:
    """The file of the innermost frame outside importlib (who asked for the import)."""
    frame = sys._getframe(2)
    while frame is not None:
        name = frame.f_code.co_filename
        if not name.startswith("<frozen") and "importlib" not in name:
            return os.path.realpath(name) if os.path.isabs(name) else name
        frame = frame.f_back
    return ""
