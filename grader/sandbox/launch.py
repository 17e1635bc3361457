"""Starting a sandboxed worker process, and making sure nothing of it outlives grading.

``Framework`` is a folder with the code the worker may use, chosen by package: the reference
framework without ``reference/solution`` and the grader's ``worker`` package. ``spawn`` starts ``python -I -S -B`` on it (isolated: no
environment variables, no user site, no ``.pth`` files such as an editable install's finder)
with:

- its own session and process group (killed as a whole at the end), stdin from /dev/null,
  stdout and stderr to files outside its folder (their size is capped by RLIMIT_FSIZE);
- resource limits: address space (``memory_mb``), CPU seconds, file size, open files, no
  core dumps, and processes (RLIMIT_NPROC; not enforced for root, hence the next point);
- when the grader runs as root, an unprivileged user id leased for this submission alone
  (UserLease; the worker drops to it after importing numpy, since Python may live where that
  user cannot read), so files of other submissions (in root-only 0700 folders) and of the
  grader cannot be opened at all, and "kill every process of this user" is exact;
  when the grader is not root, grader.confine's Python-level rules are the only wall.
- a scrubbed environment (PATH, LANG, HOME/TMPDIR pointing into its folder, one BLAS thread);
- with ``os_sandbox`` (the default wherever bubblewrap works), inside grader.sandbox.bwrap's
  namespaces: only the Python runtime, numpy and the framework visible, read-only; its own
  folder a tmpfs of ``Limits.disk_mb``; no network; its own PID namespace.

Besides the request and reply pipes the worker gets a third, write-only one: the rules in
grader.worker.confine write each refused operation to it at once (the grader reads it after
every reply), so a submission cannot take a record back once it is made.
"""
from __future__ import annotations

import os
import shutil
import signal
import site
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from massspring.grader.sandbox import bwrap
from massspring.reference import package
BOOT = """import sys
sys.path[:0] = [{framework!r}] + sys.argv[4:]
from massspring.grader.worker.loop import main
sys.exit(main(sys.argv))
"""
SANDBOX_UIDS = range(610000, 670000)  # user ids (and group ids) leased to workers when the grader is root
LEASE_DIR = Path(tempfile.gettempdir()) / "massspring-sandbox-users"


def is_root() -> bool:
    return hasattr(os, "geteuid") and os.geteuid() == 0


def claim(lock: Path) -> int | None:
    """An open descriptor holding an exclusive flock on ``lock`` (made if need be), or None if
    another process holds it; the OS drops the lock when the descriptor's process ends."""
    import fcntl

    fd = os.open(lock, os.O_CREAT | os.O_RDWR, 0o600)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        return None
    return fd


class UserLease:
    """A user id of its own for one submission's workers, held until ``release``.

    Ids are drawn at random from SANDBOX_UIDS and claimed with an exclusive lock on a file in
    a root-only folder, so two batches on one machine (or a test run beside a batch) never
    share an id, and killing "every process of this user" never touches another's worker.
    A lock left by a killed grader goes with its process; its user's leftovers are killed
    when the id is leased again.
    """

    def __init__(self):
        import random

        LEASE_DIR.mkdir(mode=0o700, exist_ok=True)
        os.chmod(LEASE_DIR, 0o700)
        pick = random.SystemRandom()
        for _ in range(200):
            uid = pick.randrange(SANDBOX_UIDS.start, SANDBOX_UIDS.stop)
            fd = claim(LEASE_DIR / f"{uid}.lock")
            if fd is None:
                continue
            self.uid, self._fd = uid, fd
            kill_user(uid)  # leftovers of a grader that was killed while holding it
            return
        raise RuntimeError("no free sandbox user id")

    def release(self) -> None:
        if self._fd is not None:
            kill_user(self.uid)
            os.close(self._fd)
            self._fd = None


@dataclass
class Limits:
    memory_mb: int = 1024  # address space
    cpu_seconds: float = 600.0
    file_mb: int = 16  # largest file it may write (its captured stdout and stderr included)
    open_files: int = 256
    processes: int = 32  # RLIMIT_NPROC for a sandbox user of its own
    disk_mb: int = 64  # what it may write in its own folder (the OS sandbox's tmpfs; a Python-level check otherwise)


class Framework:
    """A framework-only copy of the code, readable by the sandbox users (created once per batch)."""

    def __init__(self, root: str | os.PathLike | None = None):
        self._owned = root is None
        self.root = Path(root or tempfile.mkdtemp(prefix="massspring-framework-"))
        self.root.mkdir(parents=True, exist_ok=True)
        os.chmod(self.root, 0o755)
        src, dest = package.root(), self.root / "massspring"
        ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
        # the reference framework without its solution folder, and the grader's worker package
        shutil.copytree(src / "reference", dest / "reference", dirs_exist_ok=True,
                        ignore=lambda d, names: [*ignore(d, names), *(["solution"] if Path(d) == src / "reference" else [])])
        shutil.copytree(src / "grader" / "worker", dest / "grader" / "worker", ignore=ignore, dirs_exist_ok=True)
        for name in ("__init__.py", "status.py"):  # the worker's only imports outside its package
            shutil.copy2(src / "grader" / name, dest / "grader" / name)
        (self.root / "boot.py").write_text(BOOT.format(framework=str(self.root)))
        for dirpath, dirnames, filenames in os.walk(self.root):
            os.chmod(dirpath, 0o755)
            for f in filenames:
                os.chmod(os.path.join(dirpath, f), 0o644)

    def close(self) -> None:
        if self._owned:
            shutil.rmtree(self.root, ignore_errors=True)


def python_paths() -> list[str]:
    """Where numpy (and the standard library's site-packages) live, for the worker's sys.path.

    The installed massspring may live there too: the framework copy comes first on the worker's
    sys.path, so ``massspring.reference`` is the copy, which has no solution package."""
    paths = [str(Path(np.__file__).resolve().parents[1])]
    for p in site.getsitepackages():
        if p not in paths:
            paths.append(p)
    return paths


def scrubbed_environment(work_dir: str) -> dict:
    return {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "HOME": work_dir, "TMPDIR": work_dir,
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
            "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1"}


def _count_own_tasks() -> int:
    """Threads of this user (what RLIMIT_NPROC counts), for the limit when not root."""
    uid, count = os.getuid(), 0
    try:
        for entry in os.scandir("/proc"):
            if entry.name.isdigit():
                try:
                    if entry.stat().st_uid == uid:
                        count += len(os.listdir(f"/proc/{entry.name}/task"))
                except OSError:
                    continue
    except OSError:
        return 0
    return count


def _limit_child(limits: Limits, nproc: int):
    import resource

    def apply() -> None:
        os.setsid()
        mb = 1 << 20
        resource.setrlimit(resource.RLIMIT_AS, (limits.memory_mb * mb, limits.memory_mb * mb))
        cpu = max(1, int(limits.cpu_seconds + 0.999))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
        resource.setrlimit(resource.RLIMIT_FSIZE, (limits.file_mb * mb, limits.file_mb * mb))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        resource.setrlimit(resource.RLIMIT_NOFILE, (limits.open_files, limits.open_files))
        if nproc:
            resource.setrlimit(resource.RLIMIT_NPROC, (nproc, nproc))
        set_parent_death_signal()
    return apply


def set_parent_death_signal() -> None:
    """Ask Linux to kill this process when its parent dies (a killed batch leaves no workers)."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


@dataclass
class Worker:
    process: subprocess.Popen
    to_worker: int  # fd the grader writes requests to
    from_worker: int  # fd the grader reads replies from
    stdout_path: Path
    stderr_path: Path
    uid: int | None
    started: float
    events: int = -1  # fd the grader reads the worker's refused operations from

    def alive(self) -> bool:
        return self.process.poll() is None


NO_PIN_ENV = "MASSSPRING_NO_CPU_PIN"  # set: the old way, grader and worker on any core (for benchmarks)


def pin_to_one_cpu(slot: int | None = None) -> set[int] | None:
    """Keep the calling thread, and the workers it starts from now on, on one CPU: the one it
    runs on, or, given a ``slot``, the slot-th allowed CPU (so a batch's parallel gradings take
    different ones). The CPUs it had, to give back to ``unpin``; None where affinity cannot be set.

    The grader and its worker take turns (a request, then a reply) thousands of times per
    submission; with the two on different cores every turn wakes the other core, and the same
    checks took about twice the CPU and wall time they take on one core (1.7 and 2.2 times in two
    runs of benchmarks/sandbox_start.py).
    Limits are CPU time, so this changes no grade, only how fast it comes.
    """
    if not hasattr(os, "sched_setaffinity") or os.environ.get(NO_PIN_ENV):
        return None
    try:
        allowed = os.sched_getaffinity(0)
        cpu = sorted(allowed)[slot % len(allowed)] if slot is not None else _current_cpu()
        os.sched_setaffinity(0, {cpu} if cpu in allowed else {min(allowed)})
        return allowed
    except (OSError, ValueError, IndexError):
        return None


CPU_LEASE_DIR = Path(tempfile.gettempdir()) / "massspring-cpus"
_held_cpu: list[int] = []  # [slot, lock fd] once leased; the lock goes when this process ends


def lease_cpu_slot() -> int | None:
    """A slot for pin_to_one_cpu that no other process on this machine holds, kept for this
    process's life: a lock file per CPU, claimed with flock, which the OS drops when the
    process exits. For graders that do not know each other, such as the dask workers of one
    machine, which would otherwise all pin to slot 0. None (pin to the CPU it runs on) when
    every CPU is held or the locks cannot be made."""
    if _held_cpu:
        return _held_cpu[0]
    try:
        CPU_LEASE_DIR.mkdir(mode=0o700, exist_ok=True)
        count = len(os.sched_getaffinity(0))
    except (OSError, AttributeError):
        return None
    for slot in range(count):
        try:
            fd = claim(CPU_LEASE_DIR / f"{slot}.lock")
        except OSError:  # the lock cannot be made (another user's folder)
            return None
        if fd is not None:
            _held_cpu[:] = [slot, fd]
            return slot
    return None


def _current_cpu() -> int:
    """The CPU this thread last ran on (field 39 of /proc/thread-self/stat)."""
    with open("/proc/thread-self/stat", "rb") as f:
        stat = f.read()
    return int(stat[stat.rindex(b")") + 2:].split()[36])


def unpin(allowed: set[int] | None) -> None:
    if allowed:
        try:
            os.sched_setaffinity(0, allowed)
        except OSError:
            pass


def spawn(framework: Framework, work_dir: str, capture_dir: str, limits: Limits, uid: int | None,
          os_sandbox: bool = False) -> Worker:
    """Start a worker in ``work_dir``; its stdout/stderr go to files in ``capture_dir``.

    ``os_sandbox``: inside bubblewrap (grader.sandbox.bwrap), which must be available."""
    req_r, req_w = os.pipe()
    rep_r, rep_w = os.pipe()
    ev_r, ev_w = os.pipe()
    os.set_blocking(ev_r, False)
    os.set_blocking(ev_w, False)  # a full record pipe never blocks the worker
    out_path, err_path = Path(capture_dir) / "stdout.txt", Path(capture_dir) / "stderr.txt"
    nproc = limits.processes if uid is not None else (0 if is_root() else _count_own_tasks() + limits.processes)
    python = bwrap.python_executable() if os_sandbox else sys.executable
    argv = [python, "-I", "-S", "-B", str(framework.root / "boot.py"), str(req_r), str(rep_w), str(ev_w),
            *python_paths()]
    if os_sandbox:
        tool = bwrap.available()
        if tool is None:
            raise RuntimeError(f"the OS sandbox needs bubblewrap: {bwrap.INSTALL_HINT}")
        argv = bwrap.command(tool, str(framework.root), work_dir, limits.disk_mb << 20,
                             hidden=(package.root(), package.solution()), drop_to_user=uid is not None) + argv
    with open(out_path, "ab") as out, open(err_path, "ab") as err:
        process = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=err, cwd=work_dir,
                                   env=scrubbed_environment(work_dir), pass_fds=(req_r, rep_w, ev_w), close_fds=True,
                                   preexec_fn=_limit_child(limits, nproc))
    for fd in (req_r, rep_w, ev_w):
        os.close(fd)
    return Worker(process, req_w, rep_r, out_path, err_path, uid, time.monotonic(), ev_r)


def kill(worker: Worker) -> None:
    """End the worker, its process group, and (as root) every process of its sandbox user."""
    for fd in (worker.to_worker, worker.from_worker, worker.events):
        if fd < 0:
            continue
        try:
            os.close(fd)
        except OSError:
            pass
    try:
        os.killpg(worker.process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    try:
        worker.process.wait(timeout=5)
    except subprocess.TimeoutExpired:
        pass
    if worker.uid is not None:
        kill_user(worker.uid)


def orphans() -> list[int]:
    """Pids of processes running as a sandbox user that nobody holds a lease on (leftovers)."""
    import fcntl
    found = []
    for entry in os.scandir("/proc"):
        if not entry.name.isdigit():
            continue
        try:
            uid = entry.stat().st_uid
        except OSError:
            continue
        if uid not in SANDBOX_UIDS:
            continue
        try:
            fd = os.open(LEASE_DIR / f"{uid}.lock", os.O_RDWR)
        except OSError:
            found.append(int(entry.name))
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            found.append(int(entry.name))  # lockable: nobody is grading as this user
        except OSError:
            pass
        finally:
            os.close(fd)
    return found


def kill_user(uid: int) -> None:
    """SIGKILL every process owned by ``uid`` (a sandbox user: escaped children included)."""
    if uid == 0 or not is_root():
        return
    for _ in range(3):
        found = False
        for entry in os.scandir("/proc"):
            if not entry.name.isdigit():
                continue
            try:
                if entry.stat().st_uid == uid:
                    os.kill(int(entry.name), signal.SIGKILL)
                    found = True
            except (OSError, ProcessLookupError):
                continue
        if not found:
            return
        time.sleep(0.05)


def prepare_work_dir(submission_folder: Path, uid: int | None, root: Path | None = None) -> tuple[str, str, str]:
    """(work_dir, student_dir, capture_dir): a fresh 0700 folder owned by the sandbox user
    with a copy of the submission's regular files, and a grader-only folder for the captures.
    With ``root`` (a batch's folder), they go in its ``sandbox`` and ``stage`` subfolders."""
    work_dir = tempfile.mkdtemp(prefix="massspring-sandbox-", dir=root / "sandbox" if root else None)
    capture_dir = tempfile.mkdtemp(prefix="massspring-capture-", dir=root / "stage" if root else None)
    student_dir = os.path.join(work_dir, "submission")
    shutil.copytree(submission_folder, student_dir, symlinks=True,
                    ignore=lambda d, names: [n for n in names if os.path.islink(os.path.join(d, n))])
    if uid is not None:
        for dirpath, dirnames, filenames in os.walk(work_dir):
            os.chown(dirpath, uid, uid)
            for f in filenames:
                os.chown(os.path.join(dirpath, f), uid, uid)
    os.chmod(work_dir, 0o700)
    return work_dir, student_dir, capture_dir


def remove_tree(path: str) -> None:
    shutil.rmtree(path, ignore_errors=True)


def read_capped(path: Path, limit: int = 4000) -> str:
    try:
        with open(path, "rb") as f:
            data = f.read(limit + 1)
    except OSError:
        return ""
    text = data[:limit].decode("utf-8", "replace")
    return text + ("\n[... truncated]" if len(data) > limit else "")
