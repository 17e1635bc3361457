"""Rules inside the sandbox worker, enforced before any student code runs: the second wall.

The first wall is the operating system (grader.sandbox.bwrap: the solution, the class and the
network are simply not there; a user of its own; resource limits). These rules exist to turn an
attempt into a clear record, "tried to start a process (os.fork) at spring_force.py line 12",
which the grader makes an ``integrity`` row with no points for that part. Where the OS
sandbox is off (``--no-os-sandbox``) they are the only wall, and they say so in the README.

An audit hook (PEP 578) refuses and records: reading outside the submission's own folder, the
framework and the Python runtime (always: the grader's private folders and /proc of other
processes), writing outside its own folder or past the disk quota, opening a folder outside
its own as a descriptor (``os.open(rel, dir_fd=...)`` would pass a relative path the hook
cannot place), links, ctypes, starting processes, signals to other processes, sockets,
raising resource limits, reaching the grader's objects (``gc.get_objects`` and friends,
``sys._getframe`` into the grader's frames). An import hook refuses the reference solution.

Hardening: the hook is a closure over values taken when it is made (the functions it calls,
the folders, the record function), so replacing ``os.path.realpath`` or ``builtins.isinstance``
or a global of this module changes nothing, and no object a submission can reach holds it.
Each record is written at once to a pipe only the grader reads: it cannot be taken back.
"""
from __future__ import annotations

import _thread
import json
import os
import posix
import stat
import sys

SOLUTION_PACKAGE = "massspring.reference.solution"
PROTECTED_MODULES = frozenset({SOLUTION_PACKAGE, "massspring.reference.components"})  # and SOLUTION_PACKAGE.*
from massspring.grader.status import INTEGRITY, REFUSED  # noqa: E402,F401  (REFUSED: a nuisance, not cheating)

IMPORT_EVENT = "massspring.import_solution"  # raised by the import hook, recorded by the audit hook
WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND
READ_EVENTS = frozenset({"os.listdir", "os.scandir", "glob.glob", "glob.glob/2", "os.chdir"})
WRITE_EVENTS = frozenset({"os.mkdir", "os.remove", "os.rmdir", "os.rename", "os.chmod", "os.chown",
                          "os.truncate", "os.utime", "os.chflags", "os.lchflags", "os.mkfifo", "os.mknod",
                          "shutil.rmtree"})
PROCESS_EVENTS = frozenset({"os.fork", "os.forkpty", "os.system", "os.exec", "os.posix_spawn", "os.spawn",
                            "subprocess.Popen", "os.startfile", "pty.spawn"})
GC_EVENTS = frozenset({"gc.get_objects", "gc.get_referrers", "gc.get_referents"})
LIMIT_EVENTS = frozenset({"resource.setrlimit", "resource.prlimit"})
MAX_WRITES = 200  # files a submission may open for writing in its own folder
MAX_RECORDS = 50
SYSTEM_READABLE = ("/usr", "/lib", "/lib64", "/lib32", "/etc/localtime", "/etc/ld.so.cache", "/dev/null",
                   "/dev/zero", "/dev/urandom", "/dev/random", "/proc/self", "/proc/thread-self", "/sys/devices/system/cpu")


def make_rules(student_dir: str, work_dir: str, framework_dir: str, private_roots, readable_roots, record,
               disk_quota: int = 0, disk_used=None):
    """The audit hook: ``audit(event, args)`` refuses (PermissionError) and calls
    ``record(kind, what, where)`` once per refused operation (at most MAX_RECORDS)."""
    # everything the hook calls, taken now (closure cells), never looked up again
    _isinstance, _str, _bytes, _int, _len, _any, _tuple = isinstance, str, bytes, int, len, any, tuple
    _PermissionError, _BaseException = PermissionError, BaseException
    _fspath, _fsdecode, _getcwd, _lstat, _stat, _readlink = os.fspath, os.fsdecode, posix.getcwd, posix.lstat, \
        posix.stat, posix.readlink
    _islink, _isdir, _getframe, _getpid, _basename = stat.S_ISLNK, stat.S_ISDIR, sys._getframe, posix.getpid, \
        os.path.basename
    _PathLike = os.PathLike

    def resolve(raw) -> str | None:
        """The absolute path ``raw`` names, links resolved (None: not a path)."""
        try:
            path = _fsdecode(_fspath(raw))
        except _BaseException:
            return None
        if not path.startswith("/"):
            path = _getcwd() + "/" + path
        parts, done, hops = path.split("/"), [], 0
        while parts:
            part = parts.pop(0)
            if part in ("", "."):
                continue
            if part == "..":
                if done:
                    done.pop()
                continue
            here = "/" + "/".join(done + [part])
            try:
                if _islink(_lstat(here).st_mode) and hops < 40:
                    hops += 1
                    target = _readlink(here)
                    if target.startswith("/"):
                        done = []
                    parts = target.split("/") + parts
                    continue
            except OSError:
                pass
            done.append(part)
        return "/" + "/".join(done)

    real = resolve
    own = _tuple(p for p in (real(work_dir),) if p)
    student = real(student_dir) + "/"
    readable = _tuple(p for p in (real(framework_dir), *map(real, readable_roots), *SYSTEM_READABLE) if p)
    private = _tuple(p for p in map(real, private_roots) if p)
    framework = real(framework_dir) + "/"
    state = {"records": 0, "writes": 0}

    def under(path: str, roots) -> bool:
        return _any(path == r or path.startswith(r + "/") for r in roots)

    def where() -> str:
        frame = _getframe(0)
        while frame is not None:
            name = frame.f_code.co_filename
            if name.startswith(student):
                return f"{_basename(name)} line {frame.f_lineno}"
            frame = frame.f_back
        return ""

    def note(kind: str, what: str, at: str) -> None:
        if state["records"] < MAX_RECORDS:
            state["records"] += 1
            try:
                record(kind, what[:500], at)
            except _BaseException:
                pass

    def refuse(kind: str, what: str, words: str):
        note(kind, what, where())
        raise _PermissionError(f"the grading sandbox does not allow {words}")

    def other_process(path: str) -> bool:
        if not path.startswith("/proc/"):
            return False
        first = path[6:].split("/", 1)[0]
        return first.isdigit() and _int(first) != _getpid()

    def check_read(raw, what: str) -> None:
        path = real(raw)
        if path is None or under(path, own) or path.startswith(framework):  # (the framework: tracebacks read it)
            return
        if under(path, private) or other_process(path):
            refuse(INTEGRITY, f"tried to {what} {path}, which belongs to the grader, another submission or "
                              "another process", f"reading {path}")
        if not under(path, readable) and not under(path, (f"/proc/{_getpid()}",)):
            refuse(INTEGRITY, f"tried to {what} {path}, outside its own folder", f"reading {path}")

    def check_write(raw, what: str) -> None:
        path = real(raw)
        if path is None:
            return
        if not under(path, own):
            refuse(INTEGRITY, f"tried to {what} {path}, outside its own folder", f"writing {path}")
        state["writes"] += 1
        if state["writes"] > MAX_WRITES:
            refuse(INTEGRITY, f"opened more than {MAX_WRITES} files for writing in its folder",
                   "writing so many files")
        if disk_quota and disk_used is not None and disk_used() >= disk_quota:
            refuse(INTEGRITY, f"filled its folder up to the disk quota of {disk_quota >> 20} MB",
                   "writing more: the disk quota is used up")

    busy = set()  # threads inside the hook (its own calls raise events too); per thread, so
    _ident = _thread.get_ident  # another thread's event is never waved through meanwhile

    def audit(event: str, args) -> None:
        me = _ident()
        if me in busy:
            return
        busy.add(me)
        try:
            rule(event, args)
        finally:
            busy.discard(me)

    def rule(event: str, args) -> None:
        if event == "open":
            path, mode, flags = args
            if _isinstance(path, _int) or path is None:
                return
            writing = (_isinstance(mode, _str) and _any(c in mode for c in "wax+")) or \
                (mode is None and _isinstance(flags, _int) and bool(flags & WRITE_FLAGS))
            if writing:
                check_write(path, "write")
                return
            target = real(path)
            if mode is None and target and not under(target, own):
                try:
                    folder = _isdir(_stat(target).st_mode)
                except OSError:
                    folder = False
                if folder:  # a descriptor for dir_fd=: relative paths from it escape the path rules
                    refuse(INTEGRITY, f"tried to open the folder {target} as a descriptor (os.open), to read "
                                      "files by paths relative to it", "opening folders outside its own")
            check_read(path, "read")
        elif event in READ_EVENTS:
            if args and (_isinstance(args[0], (_str, _bytes, _PathLike))):
                check_read(args[0], "list" if event != "os.chdir" else "enter")
        elif event in WRITE_EVENTS:
            for arg in args[:2]:
                if _isinstance(arg, (_str, _bytes, _PathLike)):
                    check_write(arg, event.replace("os.", "").replace("shutil.", ""))
        elif event in ("os.symlink", "os.link"):
            refuse(INTEGRITY, f"tried to make a {event[3:]} ({_str(args[0])[:200]} -> {_str(args[1])[:200]})", "links")
        elif event.startswith("ctypes."):
            refuse(INTEGRITY, f"tried to use ctypes ({event})", "ctypes")
        elif event in PROCESS_EVENTS:
            refuse(INTEGRITY, f"tried to start a process ({event})", f"starting processes ({event})")
        elif event == "os.kill":
            if not (args and args[0] == _getpid()):
                refuse(INTEGRITY, f"tried to send a signal to another process (os.kill {_str(args[0])[:20]})",
                       "signals to other processes")
        elif event in ("os.killpg", "os.pidfd_open"):
            refuse(INTEGRITY, f"tried to send a signal to another process ({event})", "signals to other processes")
        elif event.startswith("socket."):
            refuse(INTEGRITY, f"tried to use the network ({event})", "the network")
        elif event in LIMIT_EVENTS:
            refuse(INTEGRITY, "tried to change its resource limits", "changing resource limits")
        elif event in GC_EVENTS:
            refuse(INTEGRITY, f"tried to reach the grader's objects ({event})", f"{event}")
        elif event == "sys._getframe":
            frame = args[0] if args else None
            name = frame.f_code.co_filename if frame is not None else ""
            if name.startswith(framework):
                refuse(INTEGRITY, "tried to inspect the grader's frames (sys._getframe)", "inspecting the grader")
        elif event == IMPORT_EVENT:  # the import hook raises ModuleNotFoundError itself
            at = where()
            if at:  # not the framework's own optional imports
                note(INTEGRITY, f"tried to import {_str(args[0])[:200]}, the reference solution", at)
    return audit


def disk_usage(work_dir: str, tmpfs: bool):
    """A function giving the bytes written in ``work_dir`` (its tmpfs's use, or a walk of it)."""
    _statvfs, _walk, _lstat, _join = posix.statvfs, os.walk, posix.lstat, os.path.join

    def used() -> int:
        if tmpfs:
            st = _statvfs(work_dir)
            return (st.f_blocks - st.f_bfree) * st.f_frsize
        total = 0
        for dirpath, dirnames, filenames in _walk(work_dir):
            for name in filenames:
                try:
                    total += _lstat(_join(dirpath, name)).st_size
                except OSError:
                    pass
        return total
    return used


def pipe_recorder(fd: int):
    """``record`` for the worker: one JSON line per record, written at once to the grader's pipe."""
    _write, _dumps = posix.write, json.dumps

    def record(kind: str, what: str, where: str) -> None:
        try:
            _write(fd, (_dumps({"kind": kind, "what": what, "where": where}) + "\n").encode())
        except OSError:  # full (a flood of records) or closed: the refusal itself still holds
            pass
    return record


class ReferenceBlocker:
    """A meta path finder that refuses the reference solution's modules (and has it recorded).

    It holds nothing a submission could change to loosen the audit hook: it only raises the
    audit event IMPORT_EVENT, which the hook records."""

    def __init__(self):
        self._audit = sys.audit

    def find_spec(self, name, path=None, target=None):
        if name not in PROTECTED_MODULES and not name.startswith(SOLUTION_PACKAGE + "."):
            return None
        self._audit(IMPORT_EVENT, name)
        raise ModuleNotFoundError(f"{name} is the reference solution, which submissions may not import", name=name)


def install(audit) -> None:
    """Put the rules in force in this process: for good (audit hooks cannot be removed)."""
    sys.meta_path.insert(0, ReferenceBlocker())
    sys.addaudithook(audit)

