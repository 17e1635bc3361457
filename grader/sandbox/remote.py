"""The grader's side of a sandboxed submission: its worker, proxy classes, a remote evaluator.

``RemoteSubmission`` starts the worker (grader.sandbox), loads the submission there and gives
back a Submission whose classes are *proxies*: named like the student's classes, each method
call is sent to the worker and the answer comes back as plain data (grader.protocol), so the
property checks run here, in the trusted process, unchanged. ``RemoteEvaluator`` does the
same for the scene checks' frame-by-frame evaluation (grader.scene_steps).

What goes wrong in the worker becomes an exception here that the checks already understand:
the student's exceptions are re-raised with their type name, text and file/line; the worker
ending, hanging past its budget or sending garbage becomes guard.SubmissionProcessError (a
crashed or timed-out check, after which the component's other checks are not run), and the
worker is restarted for the next component. Each incident (integrity, out-of-memory,
timeout, crashed) is recorded for the gradebook's status column.

Time is CPU time: the submission's ``budget`` is CPU seconds of its workers together (each
worker's RLIMIT_CPU is what is left of it), and ``cpu_clock`` (the grader's own CPU time plus
its worker's, read from /proc) is what the per-check limits of guard.guarded measure. Only a
generous wall-clock backstop (``wall_budget``) guards against a worker that sleeps or blocks;
a submission stopped by it is marked (guard.WALL_CLOCK_MARK) so that the batch grades it again.

Everything the worker sends is checked for shape (``valid_reply``) before it is used: a message
that is not what the protocol says is the submission's ``crashed`` ("sent malformed data"),
never the student's exception or a grader error. The worker's refusals arrive on their own
pipe (grader.worker.confine); each makes an ``integrity`` incident and *taints* the part it
came from (the file named in its file:line, else the part being graded), which gets no points
(grader.sandbox.integrity).
"""
from __future__ import annotations

import errno
import json
import os
import select
import signal
import sys
import time
import weakref
from pathlib import Path

import numpy as np

from massspring.grader.worker.check_scene import CheckScene
from massspring.grader.worker.evaluate import OFF_FRAME, RAISED, STATE, Failure
from massspring.grader.checks.guard import WALL_CLOCK_MARK, StudentBaseException, SubmissionProcessError
from massspring.grader.worker.protocol import ProtocolError, pack, unpack_from
from massspring.grader.sandbox import bwrap
from massspring.grader.sandbox.launch import Framework, Limits, UserLease, is_root, kill, pin_to_one_cpu, prepare_work_dir, \
    read_capped, remove_tree, spawn, unpin
from massspring.grader.worker.submission import CappedText, Submission
from massspring.reference.contract import BY_NAME, FILES

from massspring.grader.status import CRASHED, INTEGRITY, OUT_OF_MEMORY, TIMED_OUT, TIMEOUT, InternalError

LOAD_LIMIT = 10.0  # seconds to import one file
START_LIMIT = 30.0  # seconds for the worker to start (numpy import) before loading files
MAX_STARTS = 12  # worker (re)starts per submission before the rest is not run
RECORDS_LIMIT = 256 << 10  # bytes of refusal records read per submission
FAMILIES = frozenset({"notimplemented", "recursion", "memory", "exit", "interrupt", "offframe", "exception", "base", ""})
COMPONENT_OF_FILE = {filename: component for component, filename in FILES.items()}


class _Deadline(Exception):
    pass


def wall_backstop(cpu_budget: float) -> float:
    """The default wall-clock backstop for a CPU budget: room for a machine loaded several times over."""
    return max(4.0 * cpu_budget, cpu_budget + 600.0)


def process_tree_cpu(pid: int) -> float:
    """CPU seconds (user + system, with reaped children's) of process ``pid`` and its descendants,
    from /proc; 0 where /proc cannot be read (then only the wall-clock backstop applies)."""
    total, stack, seen = 0, [pid], set()
    while stack:
        p = stack.pop()
        if p in seen:
            continue
        seen.add(p)
        try:
            with open(f"/proc/{p}/stat", "rb") as f:
                stat = f.read()
            fields = stat[stat.rindex(b")") + 2:].split()
            total += sum(int(t) for t in fields[11:15])  # utime, stime, cutime, cstime
            for task in os.listdir(f"/proc/{p}/task"):
                with open(f"/proc/{p}/task/{task}/children", "rb") as f:
                    stack.extend(int(c) for c in f.read().split())
        except (OSError, ValueError):
            continue
    return total / _CLOCK_TICKS


_CLOCK_TICKS = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


class _Pipe:
    """Reading and writing a worker's pipes with a deadline (select, so nothing blocks forever)."""

    def __init__(self, read_fd: int, write_fd: int):
        self.read_fd, self.write_fd = read_fd, write_fd
        self.buffer = bytearray()
        self.deadline = float("inf")

    def _wait(self, fds_read, fds_write) -> None:
        while True:
            remaining = self.deadline - time.monotonic()
            if remaining <= 0:
                raise _Deadline()
            r, w, _ = select.select(fds_read, fds_write, [], min(remaining, 3600))
            if r or w:
                return

    def read(self, n: int) -> bytes:
        if not self.buffer:
            self._wait([self.read_fd], [])
            chunk = os.read(self.read_fd, max(n, 1 << 16))
            if not chunk:
                return b""
            self.buffer += chunk
        out = bytes(self.buffer[:n])
        del self.buffer[:n]
        return out

    def write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            self._wait([], [self.write_fd])
            written = os.write(self.write_fd, view[:1 << 16])
            view = view[written:]


_EXCEPTION_TYPES: dict = {}


def remote_exception(info: dict) -> BaseException:
    """A stand-in for the student's exception: same type name, text and file/line, but none of
    its effects (a SystemExit from the sandbox does not end the grader)."""
    family = info.get("family", "exception")
    name = str(info.get("type", "Exception"))
    name = name if name.isidentifier() else "Exception"
    base = {"notimplemented": NotImplementedError, "recursion": RecursionError, "memory": MemoryError,
            "exit": StudentBaseException, "interrupt": StudentBaseException,
            "base": StudentBaseException}.get(family, Exception)
    cls = _EXCEPTION_TYPES.get((name, base))
    if cls is None:
        cls = _EXCEPTION_TYPES[(name, base)] = type(name, (base,), {"__module__": "submission"})
    exc = cls(str(info.get("message", "")))
    exc.student_where = str(info.get("where", ""))
    return exc


class RemoteSubmission:
    """One submission graded through a sandboxed worker (restarted when it fails)."""

    def __init__(self, folder, framework: Framework, limits: Limits | None = None, budget: float = 300.0,
                 slot: int | None = None, private_roots=(), parent_dir=None, wall_budget: float | None = None,
                 os_sandbox: bool = False, cpu_slot: int | None = None):
        """``budget``: CPU seconds for all of this submission's workers; ``wall_budget``: the wall-clock
        backstop (default wall_backstop(budget)); ``os_sandbox``: run each worker in bubblewrap;
        ``cpu_slot``: which CPU grader and worker share (launch.pin_to_one_cpu; None: the current one)."""
        self.folder = Path(folder)
        self.framework = framework
        self.limits = limits or Limits()
        self.budget = budget
        self.wall_budget = wall_backstop(budget) if wall_budget is None else wall_budget
        self.deadline = time.monotonic() + self.wall_budget
        self.cpu_spent = 0.0  # CPU seconds of the workers that have ended
        self._seen_cpu = 0.0  # the current worker's, as last read
        self._cpu_limit = 0.0  # the current worker's RLIMIT_CPU
        # slot: None keeps the grader's own user (Python-level rules only); otherwise, as root,
        # the workers run as a user id leased for this submission alone
        self.lease = UserLease() if (slot is not None and is_root()) else None
        self.uid = self.lease.uid if self.lease else None
        self.private_roots = [str(p) for p in private_roots]
        self.incidents: list[tuple[str, str]] = []
        self.os_sandbox = os_sandbox
        self.tainted: dict[str, str] = {}  # component -> the first refused operation in it
        self.current = ""  # the component whose code runs now (a refusal without file:line is its)
        self._records = bytearray()
        self._records_read = 0
        self.generation = 0
        self.starts = 0
        self.worker = None
        self.pipe: _Pipe | None = None
        self.skip: set[str] = set()
        self.loaded: dict[str, dict] = {}
        self._next_ref = 0
        self._free: list[int] = []
        self._free_scenes: list[int] = []
        self._closed_sessions: list[int] = []
        self._scene_ids: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
        self.work_dir, self.student_dir, self.capture_dir = prepare_work_dir(self.folder, self.uid,
                                                                             Path(parent_dir) if parent_dir else None)
        self.out_of_budget = False
        self.cpu_slot = cpu_slot
        self._pinned: set[int] | None = None

    # -- incidents ------------------------------------------------------------------
    def incident(self, status: str, reason: str) -> None:
        if (status, reason) not in self.incidents and len(self.incidents) < 100:
            self.incidents.append((status, reason))

    def drain_records(self) -> None:
        """Read the worker's refusal records (one JSON line each); each is an integrity incident."""
        fd = self.worker.events if self.worker is not None else -1
        while fd >= 0 and self._records_read < RECORDS_LIMIT:
            try:
                chunk = os.read(fd, 1 << 16)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                break
            if not chunk:
                break
            self._records_read += len(chunk)
            self._records += chunk
        *lines, rest = bytes(self._records).split(b"\n")
        self._records = bytearray(rest[:4096])
        for line in lines:
            self._record(line)

    def _record(self, line: bytes) -> None:
        try:
            e = json.loads(line.decode("utf-8"))
            what, where = str(e["what"])[:500], str(e.get("where", ""))[:200]
        except (ValueError, KeyError, TypeError, UnicodeDecodeError, RecursionError, AttributeError):
            what, where = "wrote something else than the grader's records to the grader's record pipe", ""
        component = COMPONENT_OF_FILE.get(where.split(" line ")[0], self.current)
        reason = f"{component + ': ' if component else ''}{what}{f' ({where})' if where else ''}"
        self.incident(INTEGRITY, reason)
        for c in ([component] if component else list(FILES)):
            self.tainted.setdefault(c, reason)

    # -- worker lifecycle -----------------------------------------------------------
    def start(self) -> Submission:
        """Start the worker and load the four files; a Submission of proxies and load errors."""
        if self._pinned is None:
            self._pinned = pin_to_one_cpu(self.cpu_slot)  # until close(): this thread and its workers
        self._boot()
        sub = Submission(folder=Path(self.student_dir))
        for component, filename in FILES.items():
            result = self.loaded.get(component)
            if result and result["ok"]:
                sub.classes[component] = proxy_class(self, component)
            else:
                sub.errors[component] = result["error"] if result else f"{filename} was not loaded"
            if result and result.get("output"):
                sub.output[component] = result["output"]
        return sub

    def _boot(self) -> None:
        while True:
            if self.out_of_budget or time.monotonic() >= self.deadline:
                self._over_budget()
            if self.cpu_spent >= self.budget:
                self._over_budget(cpu=True)
            if self.starts >= MAX_STARTS:
                raise SubmissionProcessError(CRASHED, f"not run: the submission's process ended {self.starts} times")
            self.starts += 1
            self.generation += 1
            self._cpu_limit = max(1.0, self.budget - self.cpu_spent) + 2
            limits = Limits(**{**self.limits.__dict__, "cpu_seconds": self._cpu_limit})
            self.worker = spawn(self.framework, self.work_dir, self.capture_dir, limits, self.uid, self.os_sandbox)
            self.pipe = _Pipe(self.worker.from_worker, self.worker.to_worker)
            loading, student_ran = None, False
            try:
                self._send({"op": "hello", "student_dir": self.student_dir, "work_dir": self.work_dir,
                            "framework_dir": str(self.framework.root), "uid": self.uid, "gid": self.uid,
                            "private": self.private_roots, "skip": sorted(self.skip), "disk_mb": self.limits.disk_mb,
                            "copy_from": bwrap.ORIGINAL if self.os_sandbox else None}, START_LIMIT)
                limit = START_LIMIT
                while True:
                    message = self._receive(limit)
                    self.drain_records()
                    op = message.get("op")
                    if op == "loading" and message.get("component") in FILES:
                        loading, limit, student_ran = message["component"], LOAD_LIMIT, True
                        self.current = loading
                    elif op == "loaded" and valid_loaded(message):
                        self._loaded(message)
                        loading, limit = None, START_LIMIT
                    elif op == "ready":
                        self.current = ""
                        return
                    else:
                        raise ProtocolError("unexpected message while loading")
            except (_Deadline, EOFError, OSError, ProtocolError) as exc:
                self.drain_records()
                timed_out = isinstance(exc, _Deadline)
                reason = self._ended_reason() if not timed_out else ""
                detail = read_capped(self.worker.stderr_path, 1500)
                self._kill()
                if loading in FILES and loading not in self.loaded:
                    filename = FILES[loading]
                    if timed_out:
                        error, status = f"{filename}: importing it did not finish within {LOAD_LIMIT:g} s", TIMEOUT
                    elif isinstance(exc, ProtocolError):
                        error, status = f"{filename}: while importing it, the process sent malformed data", CRASHED
                    else:
                        status, text = reason
                        error = f"{filename}: the process ended while importing it ({text})"
                    self.loaded[loading] = {"ok": False, "error": error, "output": ""}
                    self.incident(status, error)
                    self.skip.add(loading)
                    continue
                if loading in FILES:  # it loaded the first time and not this time
                    self.skip.add(loading)
                    continue
                if timed_out and time.monotonic() >= self.deadline:
                    self._over_budget()
                if student_ran:
                    raise SubmissionProcessError(CRASHED, "the process ended after importing the submission"
                                                 + (f": {detail}" if detail else "")) from None
                # no student code has run in this process yet: the grader's own worker failed
                raise InternalError("the sandbox worker could not start" + (f": {detail}" if detail else "")) from None
            except BaseException:
                self._kill()
                raise

    def _loaded(self, message: dict) -> None:
        component = str(message.get("component"))
        if component not in FILES or component in self.loaded:
            return
        self.loaded[component] = {"ok": bool(message.get("ok")), "error": str(message.get("error", ""))[:4000],
                                  "output": str(message.get("output", ""))[:8000]}
        family = message.get("family")
        if family == "memory":
            self.incident(OUT_OF_MEMORY, f"{FILES[component]} ran out of memory while importing "
                                         f"(the limit is {self.limits.memory_mb} MB)")
        elif family in ("exit", "interrupt", "base"):
            self.incident(CRASHED, self.loaded[component]["error"][:300])

    def _ended_reason(self) -> tuple[str, str]:
        """(status, words) for a worker that closed its pipe."""
        process = self.worker.process
        try:
            code = process.wait(timeout=2)
        except Exception:
            return CRASHED, "it stopped answering"
        stderr = read_capped(self.worker.stderr_path, 20000)
        memory = "MemoryError" in stderr or "bad_alloc" in stderr or "Cannot allocate memory" in stderr
        if code < 0:
            sig = -code
            try:
                name = signal.Signals(sig).name
            except ValueError:
                name = f"signal {sig}"
            if sig == signal.SIGXCPU:
                self._seen_cpu = max(self._seen_cpu, self._cpu_limit)  # reaped: /proc no longer says
                return TIMEOUT, f"it used up its CPU time ({name}; what was left of the budget, {self._cpu_limit:g} s)"
            if memory or sig == signal.SIGKILL:
                return OUT_OF_MEMORY, f"it was killed by {name}, probably for using too much memory " \
                                      f"(the limit is {self.limits.memory_mb} MB)"
            return CRASHED, f"it was killed by {name} (a crash in native code)"
        if memory:
            return OUT_OF_MEMORY, f"it ran out of memory (the limit is {self.limits.memory_mb} MB)"
        return CRASHED, f"it exited with status {code}: os._exit, or exiting from native code or a thread"

    def worker_cpu(self) -> float:
        """CPU seconds the current worker (and anything it started) has used so far."""
        if self.worker is None:
            return 0.0
        self._seen_cpu = max(self._seen_cpu, process_tree_cpu(self.worker.process.pid))  # 0 once reaped
        return self._seen_cpu

    def cpu_clock(self) -> float:
        """CPU seconds of everything that runs this submission's checks: the grader's own process
        and the workers, past and present (what guard.guarded's limits measure)."""
        return time.process_time() + self.cpu_spent + self.worker_cpu()

    def _kill(self) -> None:
        if self.worker is not None:
            self.drain_records()
            self.cpu_spent += self.worker_cpu()
            self._seen_cpu = 0.0
            kill(self.worker)
            self.worker = None
            self.pipe = None

    def _over_budget(self, cpu: bool = False):
        self.out_of_budget = True
        self._kill()
        if cpu:
            reason = f"the submission used up its CPU time budget of {self.budget:g} s"
        else:
            reason = (f"the submission ran past the {WALL_CLOCK_MARK} of {self.wall_budget:g} s of real time "
                      f"(having used {self.cpu_spent:.3g} s of its {self.budget:g} s CPU time budget): it sleeps "
                      "or blocks, or the machine was overloaded; the next run grades it again")
        self.incident(TIMEOUT, reason)
        raise SubmissionProcessError(TIMED_OUT, f"not run: {reason}")

    def close(self) -> None:
        if self.worker is not None:
            try:
                self._send({"op": "bye"}, 1.0)
            except BaseException:
                pass
            self.drain_records()
        self._kill()
        unpin(self._pinned)
        self._pinned = None
        if self.lease is not None:
            self.lease.release()
        remove_tree(self.work_dir)
        remove_tree(self.capture_dir)

    def stray_output(self) -> str:
        """What the worker wrote to its real stdout/stderr (not through print), capped."""
        parts = [read_capped(Path(self.capture_dir) / name, 2000) for name in ("stdout.txt", "stderr.txt")]
        return "\n".join(p for p in parts if p.strip())

    # -- messages -------------------------------------------------------------------
    def _send(self, message: dict, limit: float) -> None:
        self.pipe.deadline = min(self.deadline, time.monotonic() + limit)
        self.pipe.write(pack(message))

    def _receive(self, limit: float, size: int = 64 << 20) -> dict:
        self.pipe.deadline = min(self.deadline, time.monotonic() + limit)
        return unpack_from(self.pipe.read, size)

    def request(self, message: dict, who: str = "the submission", size: int = 64 << 20) -> dict:
        """Send one request and return the worker's reply (the worker started if needed)."""
        if self.out_of_budget:
            self._over_budget()
        if self.worker is None or not self.worker.alive():
            if self.worker is not None:
                self._kill()
            self._boot()
        message["free"], self._free = self._free, []
        message["free_scenes"], self._free_scenes = self._free_scenes, []
        message["close"], self._closed_sessions = self._closed_sessions, []
        self.current = who.split(".")[0].split(" ")[0]
        try:
            self._send(message, float("inf"))
            reply = self._receive(float("inf"), size)
            self.drain_records()
            if not valid_reply(reply):
                raise ProtocolError("a reply of the wrong shape")
        except _Deadline:
            self._over_budget()
        except (EOFError, OSError) as exc:
            if isinstance(exc, OSError) and exc.errno not in (errno.EPIPE, errno.EBADF, None):
                raise
            self.drain_records()
            status, text = self._ended_reason()
            self._kill()
            reason = f"{who}: the grading process ended ({text}); it was restarted for the other parts"
            self.incident(status, reason)
            raise SubmissionProcessError(TIMED_OUT if status == TIMEOUT else CRASHED, reason) from None
        except ProtocolError as exc:
            self.drain_records()
            self._kill()
            reason = f"{who}: the grading process sent malformed data ({exc})"
            self.incident(CRASHED, reason)
            raise SubmissionProcessError(CRASHED, reason) from None
        except BaseException:  # a check's time limit (guard.CheckTimeout): the worker is mid-call
            self._kill()
            raise
        self._print(reply)
        if reply.get("internal"):
            self._kill()
            reason = f"{who}: the grading process failed ({str(reply['internal'])[:300]})"
            self.incident(CRASHED, reason)
            raise SubmissionProcessError(CRASHED, reason)
        return reply

    @staticmethod
    def _print(reply: dict) -> None:
        text = reply.get("output")
        if isinstance(text, str) and text:
            sys.stdout.write(text)
        dropped = reply.get("dropped")
        if isinstance(dropped, int) and dropped > 0 and isinstance(sys.stdout, CappedText):
            sys.stdout.dropped += dropped

    def raise_student(self, info, who: str):
        info = info if isinstance(info, dict) else {}
        exc = remote_exception(info)
        where = info.get("where", "")
        if info.get("family") == "memory":
            self.incident(OUT_OF_MEMORY, f"{who} ran out of memory{where} (the limit is {self.limits.memory_mb} MB)")
        elif info.get("family") in ("exit", "interrupt", "base"):
            self.incident(CRASHED, f"{who} raised {type(exc).__name__}{where}, which would end the grading process")
        raise exc

    # -- references -----------------------------------------------------------------
    def new_ref(self) -> int:
        self._next_ref += 1
        return self._next_ref

    def free(self, ref: int, generation: int) -> None:
        if generation == self.generation:
            self._free.append(ref)

    def scene_ref(self, scene) -> int:
        ref = self._scene_ids.get(scene)
        if ref is None:
            ref = self._scene_ids[scene] = self.new_ref()
            weakref.finalize(scene, self._free_scenes.append, ref)
        return ref

    def encode_arg(self, a):
        if isinstance(a, CheckScene):
            return {"scene": self.scene_ref(a), "x": a.x, "v": a.v, "m": a.m, "fixed": a.fixed,
                    "springs": [list(s) for s in a.springs], "drag": a.drag}
        return a


def _info_ok(info) -> bool:
    return (isinstance(info, dict) and all(isinstance(info.get(k, ""), str) for k in ("type", "message", "where"))
            and info.get("family", "") in FAMILIES)


def valid_loaded(m: dict) -> bool:
    return (m.get("component") in FILES and isinstance(m.get("ok"), bool)
            and all(isinstance(m.get(k, ""), str) for k in ("error", "output", "family")))


def valid_reply(r: dict) -> bool:
    """A reply as the worker sends it: the right types where the grader reads them."""
    if not isinstance(r.get("ok"), bool) or not isinstance(r.get("output", ""), str):
        return False
    if not isinstance(r.get("dropped", 0), int) or not isinstance(r.get("internal", ""), str):
        return False
    if not r["ok"] and not r.get("internal") and not _info_ok(r.get("error")):
        return False
    if "session" in r and not (isinstance(r["session"], int) and not isinstance(r["session"], bool)):
        return False
    if not isinstance(r.get("after", []), (list, type(None))) or not isinstance(r.get("scene", {}), (dict, type(None))):
        return False
    value_is_arg = r.get("value_is_arg")
    failure = r.get("failure")
    if failure is not None and not (isinstance(failure, dict) and (failure.get("exc") is None or _info_ok(failure["exc"]))):
        return False
    return value_is_arg is None or (isinstance(value_is_arg, int) and not isinstance(value_is_arg, bool))


class RemoteObject:
    """Base of the proxy classes: an instance stands for one object in the worker."""

    _session: RemoteSubmission
    _component: str

    def __init__(self, *args, **kwargs):
        self._new = (args, kwargs)
        self._ref, self._generation = 0, -1

    def _call(self, method: str, *args):
        s = self._session
        new = None
        if self._generation != s.generation:
            self._ref, self._generation = s.new_ref(), s.generation
            weakref.finalize(self, s.free, self._ref, self._generation)
            new = [self._component, self._new[0], self._new[1]]
        who = f"{self._component}.{method}"
        reply = s.request({"op": "call", "obj": self._ref, "new": new, "method": method,
                           "args": [s.encode_arg(a) for a in args]}, who)
        _apply_after(args, reply)
        if not reply.get("ok"):
            if new is not None:
                self._generation = -1  # the constructor may have failed: build it again next time
            s.raise_student(reply.get("error"), who)
        index = reply.get("value_is_arg")
        if isinstance(index, int) and 0 <= index < len(args):
            return args[index]
        return reply.get("value")


def _apply_after(args, reply: dict) -> None:
    """Mirror what the call did to its array arguments and scene (in place, or rebound)."""
    after = reply.get("after")
    if isinstance(after, list) and len(after) == len(args):
        for a, new in zip(args, after):
            if isinstance(a, np.ndarray) and isinstance(new, np.ndarray) and new.shape == a.shape:
                try:
                    a[...] = new
                except (TypeError, ValueError):
                    pass
    scene_state = reply.get("scene")
    scene = next((a for a in args if isinstance(a, CheckScene)), None)
    if isinstance(scene_state, dict) and scene is not None:
        for name in ("x", "v"):
            value, same = scene_state.get(name), scene_state.get(f"{name}_same")
            current = getattr(scene, name)
            if (same and isinstance(current, np.ndarray) and isinstance(value, np.ndarray)
                    and current.shape == value.shape and current.dtype == value.dtype):
                current[...] = value
            else:
                setattr(scene, name, value)


def proxy_class(session: RemoteSubmission, component: str) -> type:
    """A class named ``component`` whose instances forward their methods to the worker."""
    namespace = {"_session": session, "_component": component, "__module__": "submission"}
    for method in BY_NAME[component].methods:
        def forward(self, *args, _method=method):
            return self._call(_method, *args)
        forward.__name__ = method
        namespace[method] = forward
    return type(component, (RemoteObject,), namespace)


class _RemoteFrames:
    def __init__(self, session: RemoteSubmission, ref: int, op: str, dofs: int, who: str):
        self.session, self.ref, self.op, self.dofs, self.who = session, ref, op, dofs, who
        self.generation = session.generation

    def _reply(self, message: dict, n: int, names) -> tuple:
        s = self.session
        if s.generation != self.generation or s.worker is None:
            raise SubmissionProcessError(CRASHED, f"{self.who}: the grading process was restarted during this scene")
        reply = s.request(message, self.who, size=(64 << 20) + 4 * 8 * n * self.dofs)
        if not reply.get("ok"):
            s.raise_student(reply.get("error"), self.who)
        arrays = [reply.get(name) for name in names]
        rows = len(arrays[0]) if isinstance(arrays[0], np.ndarray) else -1
        good = all(isinstance(a, np.ndarray) and a.dtype == np.float64 and a.ndim == 2 and a.shape == (rows, self.dofs)
                   for a in arrays) and 0 <= rows <= n
        failure = _failure(reply.get("failure"), s, self.who)
        if not good or (failure is None and rows != n):
            s._kill()
            reason = f"{self.who}: the grading process sent malformed data"
            s.incident(CRASHED, reason)
            raise SubmissionProcessError(CRASHED, reason)
        return (*arrays, failure)

    def close(self) -> None:
        if self.session.generation == self.generation:
            self.session._closed_sessions.append(self.ref)


class _RemoteForceFrames(_RemoteFrames):
    def evaluate(self, X, V, prior):
        return self._reply({"op": "force_eval", "session": self.ref, "X": X, "V": V, "prior": prior}, len(X),
                           ("grad", "x", "v"))


class _RemoteIntegratorFrames(_RemoteFrames):
    def evaluate(self, X, V, G):
        return self._reply({"op": "integrator_eval", "session": self.ref, "X": X, "V": V, "G": G}, len(X), ("x", "v"))


def _failure(data, session: RemoteSubmission, who: str):
    if data is None:
        return None
    if not isinstance(data, dict):
        raise ProtocolError("bad failure")
    kind = data.get("kind")
    if kind == RAISED:
        info = data.get("exc") if isinstance(data.get("exc"), dict) else {}
        try:
            session.raise_student(info, who)
        except BaseException as exc:  # built and recorded; the comparison raises it in order
            return Failure(RAISED, exc)
    if kind == STATE:
        return Failure(STATE, name="x" if data.get("name") == "x" else "v", shape=str(data.get("shape", ""))[:100])
    if kind == OFF_FRAME:
        return Failure(OFF_FRAME)
    raise ProtocolError("bad failure kind")


class RemoteEvaluator:
    """grader.scene_steps' evaluator, with the student's part computed in the worker."""

    def __init__(self, session: RemoteSubmission):
        self.session = session

    def force(self, component: str, run):
        from massspring.grader.oracle.scene_steps import force_params, masses
        who = f"{component} in {run.name}"
        reply = self.session.request({"op": "force_open", "component": component,
                                      "params": force_params(run.spec, component), "m": masses(run.spec)[0]}, who)
        if not reply.get("ok"):
            self.session.raise_student(reply.get("error"), who)
        return _RemoteForceFrames(self.session, self.session_of(reply, who), "force", run.x.shape[1], who)

    def integrator(self, run):
        from massspring.reference.simulation import settings_for

        from massspring.grader.oracle.scene_steps import masses
        who = f"SymplecticEuler in {run.name}"
        reply = self.session.request({"op": "integrator_open", "m": masses(run.spec)[0], "fixed": run.spec.fixed,
                                      "dt": settings_for(run.spec).dt}, who)
        if not reply.get("ok"):
            self.session.raise_student(reply.get("error"), who)
        return _RemoteIntegratorFrames(self.session, self.session_of(reply, who), "integrator", run.x.shape[1], who)

    def session_of(self, reply: dict, who: str) -> int:
        ref = reply.get("session")
        if isinstance(ref, int) and not isinstance(ref, bool):
            return ref
        s = self.session
        s._kill()
        reason = f"{who}: the grading process sent malformed data (no session)"
        s.incident(CRASHED, reason)
        raise SubmissionProcessError(CRASHED, reason)
