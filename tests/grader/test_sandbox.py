"""Starting the worker: framework-only code, limits, its own session and user, nothing left over."""
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from massspring.grader.worker.protocol import pack
from massspring.grader.sandbox.launch import (Framework, Limits, UserLease, is_root, kill, orphans, prepare_work_dir, python_paths,
                            remove_tree, spawn)
from tests.conftest import SUBMISSIONS


@pytest.fixture(scope="module")
def framework():
    fw = Framework()
    yield fw
    fw.close()


def test_the_framework_has_no_reference_solution(framework):
    files = {p.relative_to(framework.root).as_posix() for p in framework.root.rglob("*.py")}
    assert not [f for f in files if f.startswith("massspring/reference/solution/")]
    assert {"boot.py", "massspring/grader/worker/loop.py", "massspring/grader/worker/evaluate.py",
            "massspring/reference/scene.py", "massspring/reference/contract.py"} <= files
    assert not [f for f in files if f.startswith("massspring/grader/") and not f.startswith("massspring/grader/worker/")
                and f not in ("massspring/grader/__init__.py", "massspring/grader/status.py")]
    assert all(oct(p.stat().st_mode)[-3:] == "644" for p in framework.root.rglob("*.py"))


def test_the_worker_imports_numpy_and_the_framework_but_not_the_solution(framework):
    # the installed massspring may be on the worker's path (site-packages): the copy comes first
    code = ("import sys; sys.path[:0] = sys.argv[1:]\n"
            "import numpy, massspring.reference.contract\n"
            "try:\n    import massspring.reference.solution.spring_force\nexcept ImportError:\n    print('refused')\n")
    done = subprocess.run([sys.executable, "-I", "-S", "-c", code, str(framework.root), *python_paths()],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == "refused", done.stderr


def _proc(pid: int, name: str) -> str:
    return Path(f"/proc/{pid}/{name}").read_text(errors="replace")


@pytest.mark.skipif(not Path("/proc/self/limits").exists(), reason="needs Linux /proc")
def test_a_worker_has_limits_a_session_and_a_clean_environment(framework):
    lease = UserLease() if is_root() else None
    uid = lease.uid if lease else None
    work, student, capture = prepare_work_dir(SUBMISSIONS / "correct", uid)
    worker = spawn(framework, work, capture, Limits(memory_mb=700, cpu_seconds=30), uid)
    try:
        os.write(worker.to_worker, pack({"op": "hello", "student_dir": student, "work_dir": work,
                                         "framework_dir": str(framework.root), "uid": uid, "gid": uid,
                                         "private": [], "skip": []}))
        time.sleep(1.0)
        pid = worker.process.pid
        assert worker.alive() and os.getsid(pid) == pid
        limits = _proc(pid, "limits")
        assert f"{700 * 2 ** 20}" in next(line for line in limits.splitlines() if line.startswith("Max address space"))
        assert next(line for line in limits.splitlines() if line.startswith("Max core file size")).split()[4] == "0"
        env = dict(item.split("=", 1) for item in _proc(pid, "environ").split("\0") if "=" in item)
        assert env["HOME"] == work and env["OPENBLAS_NUM_THREADS"] == "1" and "PYTHONPATH" not in env
        if uid is not None:
            deadline = time.monotonic() + 30  # it drops to its user after importing numpy and the preloads
            while time.monotonic() < deadline and f"Uid:\t{uid}" not in _proc(pid, "status"):
                time.sleep(0.2)
            status = _proc(pid, "status")
            assert f"Uid:\t{uid}\t{uid}" in status and oct(os.stat(work).st_mode)[-3:] == "700"
            assert os.stat(student + "/spring_force.py").st_uid == uid
    finally:
        kill(worker)
        remove_tree(work)
        remove_tree(capture)
    assert not worker.alive()
    if uid is not None:
        assert not [p for p in os.listdir("/proc") if p.isdigit() and _owner(p) == uid]
        lease.release()
        assert not orphans()


@pytest.mark.skipif(not is_root(), reason="user ids are leased only when the grader is root")
def test_two_leases_never_share_a_user():
    leases = [UserLease() for _ in range(5)]
    try:
        assert len({lease.uid for lease in leases}) == 5
    finally:
        for lease in leases:
            lease.release()


def _owner(pid: str):
    try:
        return os.stat(f"/proc/{pid}").st_uid
    except OSError:
        return None


from massspring.grader.sandbox import bwrap  # noqa: E402

needs_bwrap = pytest.mark.skipif(bwrap.available() is None, reason="bubblewrap cannot start a sandbox here")

PROBE = r"""
import os, socket, sys
from pathlib import Path
solution = sys.argv[1]
found = {}
found["solution"] = os.path.exists(solution)
found["massspring_installed"] = os.path.exists(sys.argv[2])
found["class"] = os.path.exists(sys.argv[3])
found["root_listing"] = sorted(os.listdir("/"))
try:
    socket.create_connection(("1.1.1.1", 53), timeout=2)
    found["network"] = True
except OSError:
    found["network"] = False
found["pid"] = os.getpid()
try:  # the grader's pid (outside its PID namespace: no such process here)
    os.kill(int(sys.argv[4]), 0)
    found["signal_grader"] = True
except OSError:
    found["signal_grader"] = False
with open(os.path.join(os.getcwd(), "big"), "wb") as f:
    try:
        f.write(b"x" * (3 << 20))
        found["quota"] = False
    except OSError:
        found["quota"] = True
print(repr(found))
"""


@needs_bwrap
def test_inside_bubblewrap_only_the_runtime_numpy_and_its_own_folder_exist(tmp_path):
    """The OS layer alone (no Python rules): the solution, the installed package, the class
    folder and the network are not there, and its folder holds its disk quota."""
    from massspring.reference import package
    work = tmp_path / "work"
    (work / "submission").mkdir(parents=True)
    klass = tmp_path / "class"
    klass.mkdir()
    fw = tmp_path / "fw"
    fw.mkdir()
    args = bwrap.command(bwrap.available(), str(fw), str(work), 2 << 20, hidden=(package.root(),))
    done = subprocess.run([*args, bwrap.python_executable(), "-I", "-S", "-c", PROBE,
                           str(package.solution() / "spring_force.py"), str(package.root()), str(klass), str(os.getpid())],
                          capture_output=True, text=True, timeout=60, cwd=work)
    assert done.returncode == 0, done.stderr
    found = eval(done.stdout)
    assert not found["solution"] and not found["class"] and not found["network"] and not found["signal_grader"]
    assert found["quota"] and found["pid"] < 10  # its own PID namespace
    assert "tmp" in found["root_listing"] and "home" not in found["root_listing"]
    assert not (work / "big").exists()  # the tmpfs was its own: nothing reached the grader's folder


@needs_bwrap
@pytest.mark.skipif(not is_root(), reason="user ids are leased only when the grader is root")
def test_a_sandboxed_worker_runs_as_its_user_and_leaves_nothing(framework):
    lease = UserLease()
    work, student, capture = prepare_work_dir(SUBMISSIONS / "correct", lease.uid)
    worker = spawn(framework, work, capture, Limits(cpu_seconds=30), lease.uid, os_sandbox=True)
    try:
        os.write(worker.to_worker, pack({"op": "hello", "student_dir": student, "work_dir": work,
                                         "framework_dir": str(framework.root), "uid": lease.uid, "gid": lease.uid,
                                         "private": [], "skip": [], "disk_mb": 8, "copy_from": bwrap.ORIGINAL}))
        deadline = time.monotonic() + 30
        mine = []
        while time.monotonic() < deadline and not mine:
            mine = [p for p in os.listdir("/proc") if p.isdigit() and _owner(p) == lease.uid]
            time.sleep(0.2)
        assert mine, "the worker never became its leased user"
        status = _proc(int(mine[0]), "status")
        assert "NoNewPrivs:\t1" in status and "CapEff:\t0000000000000000" in status
    finally:
        kill(worker)
        remove_tree(work)
        remove_tree(capture)
    assert not [p for p in os.listdir("/proc") if p.isdigit() and _owner(p) == lease.uid]
    lease.release()
    assert not orphans()


@needs_bwrap
def test_grade_sandbox_runs_a_folder_in_bubblewrap_and_reports_integrity(tmp_path):
    """``massspring grade --sandbox``: a caught os.fork is reported and its part gets no points."""
    from tests.adversarial.build import add_adversarial
    from tests.grader.conftest import REPO, copy_scenes
    add_adversarial("fork_caught", tmp_path)
    scenes = copy_scenes(tmp_path / "scenes", ["LinearDragTests/test00explicit.xml"])
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "grade", str(tmp_path / "fork_caught"),
                           "--sandbox", "--scenes", str(scenes)], capture_output=True, text=True, timeout=600, cwd=REPO)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "integrity: GravitationalForce: tried to start a process (os.fork)" in done.stdout
    assert "gravitational_force.py line 20" in done.stdout and "no points for GravitationalForce" in done.stdout


@needs_bwrap
def test_grade_sandbox_stops_a_busy_loop_by_its_cpu_time(tmp_path):
    """The worker's CPU time counts against --cpu-limit (not only the wall-clock backstop, 12 x longer)."""
    from tests.conftest import SUBMISSIONS
    from tests.grader.conftest import REPO, copy_scenes
    scenes = copy_scenes(tmp_path / "scenes", ["SpringTests/test00symplectic.xml"])
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "grade", str(SUBMISSIONS / "endless_loop"),
                           "--sandbox", "--part", "spring", "--cpu-limit", "1", "--scenes", str(scenes)],
                          capture_output=True, text=True, timeout=600, cwd=REPO)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "did not finish within its CPU time limit of 1 s" in done.stdout, done.stdout[-3000:]
    assert "wall-clock" not in done.stdout


def test_every_missing_parent_of_a_mount_point_is_made_passable():
    """A folder made for one mount (/tmp, for numpy in a venv under /tmp) says nothing of the
    folders below it: /tmp/batch/sandbox must be made 0755 too, not left to bwrap (0700, which
    the worker's user cannot pass once it has dropped root: every row was an error)."""
    from massspring.grader.sandbox.bwrap import _Args
    args = _Args("bwrap")
    args.mount("--ro-bind", "/tmp/venv/site-packages/numpy", "/tmp/venv/site-packages/numpy")
    args.mount("--ro-bind", "/tmp/batch/framework", "/tmp/batch/framework")
    args.mount("--tmpfs", "/tmp/batch/sandbox/one")
    args.mount("--ro-bind", "/tmp/venv/site-packages/numpy/core", "/tmp/venv/site-packages/numpy/core")
    made = [args[i + 1] for i, a in enumerate(args) if a == "--dir"]
    assert made == ["/tmp", "/tmp/venv", "/tmp/venv/site-packages", "/tmp/batch", "/tmp/batch/sandbox"]
    assert all(args[i - 2:i] == ["--perms", "0755"] for i, a in enumerate(args) if a == "--dir")
