"""The sandboxed worker: loads one submission and computes numbers for the grader, nothing else.

Started by grader.sandbox (``python -I -S -B boot.py FD_IN FD_OUT FD_RECORDS SITE_DIR...``) in its own
folder holding a copy of the submission, with resource limits, a scrubbed environment and a
framework-only copy of the code on ``sys.path`` (no reference solution). It reads requests
from FD_IN and writes replies to FD_OUT in grader.protocol's format (JSON and raw arrays,
never pickle):

- hello: where the submission is, what to skip, which user to become, the private folders,
  the disk quota; inside the OS sandbox, where the read-only staged copy is (it copies it into
  its own tmpfs folder, as its user); then the rules (grader.worker.confine) go in force, each
  refusal written to FD_RECORDS at once; then each file is loaded with a "loading" message first, so a file that ends the process
  while importing is known; then "ready".
- call: construct an object of a submitted class if needed and call one method with the
  given arguments (the property checks' proxies); the reply carries the return value, the
  arrays after the call (a method may change them) and what the code printed.
- force_open / force_eval, integrator_open / integrator_eval, close: grader.evaluate's
  frame-by-frame evaluation for the scene checks.

The worker never sees scores, tolerances or comparisons: the grader compares and scores.
"""
from __future__ import annotations

import ctypes
import os
import signal
import sys
import traceback
from pathlib import Path

import numpy as np

from massspring.grader.worker import evaluate
from massspring.grader.worker import protocol
from massspring.grader.worker.check_scene import CheckScene
from massspring.grader.worker import confine
from massspring.reference.contract import FILES
from massspring.grader.worker.submission import CappedText, load_one

# Modules a submission may import, imported while the worker can still read the Python
# installation (it may not after dropping privileges, e.g. when Python lives under /root).
PRELOAD = ("math", "cmath", "itertools", "functools", "collections", "collections.abc", "random", "dataclasses",
           "typing", "numbers", "copy", "decimal", "fractions", "statistics", "abc", "enum", "operator", "warnings",
           "linecache", "contextlib", "time", "string", "re", "traceback", "glob", "fnmatch", "json", "pathlib", "io",
           "struct", "heapq", "bisect", "array", "inspect", "textwrap", "types", "weakref", "pprint", "datetime",
           "errno", "stat", "threading", "queue", "tempfile", "shutil", "gc", "unicodedata", "os.path",
           "numpy.linalg", "numpy.random", "numpy.fft", "numpy.polynomial", "numpy.lib.stride_tricks")
_ndarray, _asarray = np.ndarray, np.asarray  # bound before any submission can replace them


def _preload() -> None:
    import importlib
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:
            pass


def _drop_privileges(uid: int, gid: int) -> None:
    os.setgroups([])
    os.setgid(gid)
    os.setuid(uid)
    if os.getuid() != uid or os.geteuid() != uid:
        raise SystemExit("could not drop privileges")
    try:  # changing user clears the parent-death signal: set it again (Linux)
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def describe_exception(exc: BaseException, student_dir: str) -> dict:
    """What the grader needs to re-raise a student's exception: type, message, where."""
    try:
        message = str(exc)
    except BaseException:
        message = "<exception text could not be shown>"
    where = ""
    prefix = os.path.realpath(student_dir) + os.sep
    try:
        for frame in traceback.extract_tb(exc.__traceback__):
            if os.path.realpath(frame.filename).startswith(prefix):
                where = f" ({os.path.basename(frame.filename)} line {frame.lineno}: {frame.line})"
    except BaseException:
        pass
    if isinstance(exc, NotImplementedError):
        family = "notimplemented"
    elif isinstance(exc, RecursionError):
        family = "recursion"
    elif isinstance(exc, MemoryError):
        family = "memory"
    elif isinstance(exc, SystemExit):
        family = "exit"
    elif isinstance(exc, KeyboardInterrupt):
        family = "interrupt"
    elif isinstance(exc, evaluate.OffFrame):
        family = "offframe"
    else:
        family = "exception" if isinstance(exc, Exception) else "base"
    return {"type": type(exc).__name__[:100], "message": message[:2000], "where": where[:500], "family": family}


def describe_failure(failure, student_dir: str):
    if failure is None:
        return None
    data = {"kind": failure.kind, "name": failure.name, "shape": failure.shape}
    if failure.exc is not None:
        data["exc"] = describe_exception(failure.exc, student_dir)
    return data


class Worker:
    def __init__(self, channel: protocol.Channel):
        self.channel = channel
        self.classes: dict = {}
        self.objects: dict = {}  # id -> instance of a submitted class (property-check proxies)
        self.scenes: dict = {}  # id -> CheckScene mirror of the grader's
        self.sessions: dict = {}  # id -> evaluate.ForceFrames / IntegratorFrames
        self.next_session = 0
        self.student_dir = ""
        self.check_disk = None

    def send(self, message: dict) -> None:
        self.channel.send(message)

    # -- start ----------------------------------------------------------------------
    def hello(self, config: dict, records_fd: int) -> None:
        self.student_dir = config["student_dir"]
        _preload()
        if config.get("uid") is not None:
            _drop_privileges(int(config["uid"]), int(config["gid"]))
        if config.get("copy_from"):  # the OS sandbox: the staged copy into this tmpfs, owned by this user
            import shutil
            shutil.copytree(config["copy_from"], self.student_dir, symlinks=True)
        record = confine.pipe_recorder(records_fd)
        quota = int(config.get("disk_mb", 0)) << 20
        used = confine.disk_usage(config["work_dir"], bool(config.get("copy_from")))
        readable = [p for p in {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix, *sys.path[1:]} if p]
        confine.install(confine.make_rules(self.student_dir, config["work_dir"], config["framework_dir"],
                                           config.get("private", []), readable, record, quota, used))
        self.check_disk = _disk_check(used, quota, record)
        skip = set(config.get("skip", []))
        for component, filename in FILES.items():
            if component in skip:
                continue
            self.send({"op": "loading", "component": component})
            out = CappedText()
            saved = sys.stdout, sys.stderr
            sys.stdout = sys.stderr = out
            try:
                cls, error, output = load_one(Path(config["student_dir"]) / filename, component)
                family = ""
            except BaseException as exc:  # KeyboardInterrupt, MemoryError in odd places
                cls, output = None, out.getvalue()
                info = describe_exception(exc, self.student_dir)
                error, family = f"{filename}{info['where']}: {info['type']} while importing: {info['message']}", info["family"]
            finally:
                sys.stdout, sys.stderr = saved
            if cls is not None:
                self.classes[component] = cls
            if error and not family:
                family = ("memory" if ": MemoryError while importing" in error
                          else "exit" if ": SystemExit while importing" in error else "")
            self.check_disk()  # before "loaded": a quota it filled while importing is this file's
            self.send({"op": "loaded", "component": component, "ok": cls is not None, "error": error or "",
                       "output": output or "", "family": family})
        self.send({"op": "ready", "pid": os.getpid()})

    # -- requests -------------------------------------------------------------------
    def run(self) -> int:
        while True:
            try:
                request = self.channel.receive()
            except EOFError:
                return 0
            op = request.get("op")
            if op == "bye":
                return 0
            for ref in request.get("free", []) or []:
                self.objects.pop(ref, None)
            for ref in request.get("free_scenes", []) or []:
                self.scenes.pop(ref, None)
            for ref in request.get("close", []) or []:
                self.sessions.pop(ref, None)
            out = CappedText()
            saved = sys.stdout, sys.stderr
            sys.stdout = sys.stderr = out
            try:
                reply = getattr(self, "op_" + str(op))(request)
            except _StudentError as err:
                reply = {"ok": False, "error": err.info, **err.extra}
            except BaseException as exc:  # a harness failure (or a submission breaking the harness)
                reply = {"ok": False, "internal": f"{type(exc).__name__}: {exc}"[:2000]}
            finally:
                sys.stdout, sys.stderr = saved
            reply["output"], reply["dropped"] = "".join(out.parts), out.dropped
            if self.check_disk is not None:
                self.check_disk()
            self.send(reply)

    def _student(self, fn, extra=None):
        try:
            return fn()
        except BaseException as exc:
            raise _StudentError(describe_exception(exc, self.student_dir), extra() if extra else {}) from None

    def op_call(self, request: dict) -> dict:
        ref = request["obj"]
        if request.get("new") is not None:
            component, args, kwargs = request["new"]
            cls = self.classes[component]
            self.objects[ref] = self._student(lambda: cls(*args, **kwargs))
        target = self.objects[ref]
        args = [self._scene(a) if isinstance(a, dict) and "scene" in a else a for a in request["args"]]
        scenes = {i: (a, a.x, a.v) for i, a in enumerate(args) if isinstance(a, CheckScene)}
        before = [a.copy() if isinstance(a, _ndarray) else None for a in args]

        def after():  # arrays the call changed (the grader mirrors the change), None for the others
            data = {"after": [a if b is not None and not _same(a, b) else None for a, b in zip(args, before)]}
            for i, (scene, x, v) in scenes.items():
                data["scene"] = {"x": scene.x, "x_same": scene.x is x, "v": scene.v, "v_same": scene.v is v}
            return data
        method = getattr(target, request["method"])
        value = self._student(lambda: method(*args), after)
        same = next((i for i, a in enumerate(args) if value is a and isinstance(a, _ndarray)), None)
        return {"ok": True, "value": None if same is not None else value, "value_is_arg": same, **after()}

    def _scene(self, data: dict) -> CheckScene:
        ref = data["scene"]
        scene = self.scenes.get(ref)
        if scene is None:
            scene = self.scenes[ref] = CheckScene(data["x"], data["v"], data["m"], data["fixed"],
                                                  [tuple(s) for s in data["springs"]], data["drag"])
            return scene
        for name in ("x", "v", "m", "fixed"):
            mine, theirs = getattr(scene, name), data[name]
            if isinstance(mine, _ndarray) and mine.shape == theirs.shape and mine.dtype == theirs.dtype:
                mine[...] = theirs
            else:
                setattr(scene, name, theirs)
        scene.springs, scene.drag = tuple(tuple(s) for s in data["springs"]), float(data["drag"])
        return scene

    def _new_session(self, frames) -> dict:
        self.next_session += 1
        self.sessions[self.next_session] = frames
        return {"ok": True, "session": self.next_session}

    def op_force_open(self, request: dict) -> dict:
        component = request["component"]
        cls = self.classes[component]
        params = {k: _asarray(v) for k, v in request["params"].items()}
        objects = self._student(lambda: evaluate.student_forces(cls, component, params))
        return self._new_session(evaluate.ForceFrames(objects, request["m"]))

    def op_integrator_open(self, request: dict) -> dict:
        cls = self.classes["SymplecticEuler"]
        integrator = self._student(lambda: cls())
        scene = evaluate.ReplayScene(request["m"], request["fixed"])
        return self._new_session(evaluate.IntegratorFrames(integrator, scene, request["dt"]))

    def op_force_eval(self, request: dict) -> dict:
        frames = self.sessions[request["session"]]
        grad, x, v, failure = frames.evaluate(request["X"], request["V"], request.get("prior"))
        return {"ok": True, "grad": grad, "x": x, "v": v, "failure": describe_failure(failure, self.student_dir)}

    def op_integrator_eval(self, request: dict) -> dict:
        frames = self.sessions[request["session"]]
        x, v, failure = frames.evaluate(request["X"], request["V"], request["G"])
        return {"ok": True, "x": x, "v": v, "failure": describe_failure(failure, self.student_dir)}

    def op_close(self, request: dict) -> dict:
        self.sessions.pop(request["session"], None)
        return {"ok": True}

    def op_ping(self, request: dict) -> dict:
        return {"ok": True}


def _disk_check(used, quota: int, record):
    """Record when the submission's folder reaches its disk quota (the kernel refuses the rest):
    once, when it crosses it, so the part being graded then is the one that wrote."""
    full = quota - (256 << 10)
    was = [used() >= full]

    def check() -> None:
        now = used() >= full
        if quota and now and not was[0]:
            record(confine.INTEGRITY, f"filled its folder up to the disk quota of {quota >> 20} MB", "")
        was[0] = now
    return check


def _same(a, b) -> bool:
    """Bit-for-bit equal (NaN included), same shape and dtype."""
    return (isinstance(a, _ndarray) and a.shape == b.shape and a.dtype == b.dtype
            and a.tobytes() == b.tobytes())


class _StudentError(Exception):
    def __init__(self, info: dict, extra: dict):
        self.info, self.extra = info, extra


def main(argv: list[str]) -> int:
    fd_in, fd_out, fd_records = int(argv[1]), int(argv[2]), int(argv[3])
    channel = protocol.Channel(os.fdopen(fd_in, "rb"), os.fdopen(fd_out, "wb"))
    worker = Worker(channel)
    try:
        hello = channel.receive()
    except EOFError:
        return 0
    worker.hello(hello, fd_records)
    return worker.run()
