"""The operating-system sandbox around a worker: bubblewrap (``bwrap``, the sandbox behind Flatpak).

``command`` builds the bwrap argument list that runs the worker in:

- a new mount namespace whose root is an empty tmpfs holding only, read-only, ``/usr`` and the
  ``/lib*`` links (the C libraries), the Python runtime (its prefix), numpy's own folders, and
  the framework copy (launch.Framework, which has no solution); every site-packages folder
  that comes along with ``/usr`` or the prefix is covered with an empty tmpfs, so an installed
  ``massspring`` (which holds the reference solution) is not there, and neither is the class
  folder, the output folder, the scenes or another submission's sandbox;
- a tmpfs of ``disk_bytes`` at the worker's own folder (the kernel's quota on what it writes),
  into which the worker copies the submission from a read-only view of the grader's staged copy;
- new PID, network, IPC, UTS and cgroup namespaces (it can signal and reach nothing outside),
  a new session (no terminal injection), killed when its parent dies, no new privileges
  (bwrap sets PR_SET_NO_NEW_PRIVS), all capabilities dropped except, when the grader is root,
  the two the worker needs to become its leased user before any student code runs.

``available`` says whether bwrap is installed *and works here* (a container without user
namespaces or mount rights has the binary but cannot use it).
"""
from __future__ import annotations

import functools
import glob
import os
import shutil
import site
import subprocess
import sys
import sysconfig
from pathlib import Path

ORIGINAL = "/run/massspring/submission"  # the staged copy, read-only, inside the sandbox
INSTALL_HINT = "install bubblewrap (Debian/Ubuntu: apt-get install bubblewrap; Fedora: dnf install bubblewrap)"


@functools.lru_cache(maxsize=1)
def available() -> str | None:
    """The path of a bwrap that can start a sandbox on this machine, or None."""
    path = shutil.which("bwrap")
    if path is None:
        return None
    try:
        done = subprocess.run([path, "--ro-bind", "/", "/", "--unshare-pid", "--unshare-net", "--die-with-parent",
                               "--", "/bin/true"], capture_output=True, timeout=20)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return path if done.returncode == 0 else None


def _site_dirs() -> list[str]:
    """Every folder where Python packages (an installed massspring among them) may live."""
    found = set(site.getsitepackages()) | {site.getusersitepackages()}
    found |= {sysconfig.get_paths().get(k, "") for k in ("purelib", "platlib")}
    found |= {p for p in sys.path if p.endswith(("site-packages", "dist-packages"))}
    for prefix in ("/usr", "/usr/local", sys.base_prefix, sys.base_exec_prefix, sys.prefix):
        found |= set(glob.glob(os.path.join(prefix, "lib*", "python3*", "*-packages")))
    return sorted(os.path.realpath(p) for p in found if p and os.path.isdir(p))


def _under(path: str, roots) -> bool:
    return any(path == r or path.startswith(r.rstrip("/") + "/") for r in roots)


def runtime_roots() -> list[str]:
    """Read-only trees the worker needs: /usr and the Python prefix."""
    roots = ["/usr"]
    for prefix in (sys.base_prefix, sys.base_exec_prefix):
        real = os.path.realpath(prefix)
        if not _under(real, roots):
            roots.append(real)
    return roots


def numpy_dirs() -> list[str]:
    """numpy's package folder and its bundled libraries (``numpy.libs``), nothing else of site-packages."""
    import numpy
    pkg = Path(numpy.__file__).resolve().parent
    return [str(p) for p in (pkg, pkg.parent / "numpy.libs") if p.is_dir()]


def python_executable() -> str:
    """The real interpreter, inside the mounted prefix: a venv's python is a link to it, or (a venv
    made with --copies) a copy outside the sandbox's view; -I -S makes the venv irrelevant."""
    real = os.path.realpath(sys.executable)
    base = os.path.realpath(sys.base_exec_prefix)
    if real.startswith(base + os.sep):
        return real
    beside = os.path.join(base, "bin", "python%d.%d" % sys.version_info[:2])
    return beside if os.path.isfile(beside) else real


class _Args(list):
    """bwrap arguments that create each mount point's missing parents 0755 (bwrap's own are 0700,
    which the worker's user could not pass through once it has dropped root)."""

    def __init__(self, *args):
        super().__init__(args)
        self.folders: set[str] = set()  # made here (--dir, a tmpfs): the folder itself, empty
        self.trees: list[str] = []  # bound from the host: the folder and everything below it

    def exists(self, path: str) -> bool:
        return path in self.folders or _under(path, self.trees)

    def mount(self, *option_and_paths) -> None:
        target = option_and_paths[-1]
        parents = []
        parent = os.path.dirname(target.rstrip("/"))
        while parent != "/" and not self.exists(parent):
            parents.append(parent)
            parent = os.path.dirname(parent)
        for folder in reversed(parents):
            self += ["--perms", "0755", "--dir", folder]
            self.folders.add(folder)
        self += list(option_and_paths)
        if "bind" in option_and_paths[0]:
            self.trees.append(target)
        else:
            self.folders.add(target)


def command(bwrap: str, framework_root: str, work_dir: str, disk_bytes: int, hidden=(), drop_to_user: bool = False) -> list[str]:
    """bwrap's arguments (up to ``--``) for a worker whose own folder is ``work_dir``.

    ``work_dir/submission`` (staged by the grader) is visible read-only at ORIGINAL; ``work_dir``
    itself is a fresh tmpfs of ``disk_bytes``. ``hidden`` are more folders to cover (the
    installed massspring)."""
    args = _Args(bwrap, "--die-with-parent", "--new-session", "--unshare-pid", "--unshare-net", "--unshare-ipc",
                 "--unshare-uts", "--unshare-cgroup-try", "--hostname", "sandbox")
    roots = runtime_roots()
    for root in roots:
        args.mount("--ro-bind", root, root)
    for name in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(name):
            args += ["--symlink", os.readlink(name), name]
        elif os.path.isdir(name):
            args.mount("--ro-bind", name, name)
    args.mount("--dir", "/etc")
    for name in ("/etc/ld.so.cache", "/etc/localtime"):
        args += ["--ro-bind-try", name, name]
    covered = []
    for folder in [*_site_dirs(), *(os.path.realpath(h) for h in hidden)]:
        if _under(folder, roots) and not _under(folder, covered):
            args += ["--tmpfs", folder]  # an empty folder over site-packages and the installed massspring
            covered.append(folder)
    for folder in numpy_dirs():
        args.mount("--ro-bind", folder, folder)
    args += ["--dev", "/dev"]
    args.mount("--ro-bind", framework_root, framework_root)
    args.mount("--ro-bind", os.path.join(work_dir, "submission"), ORIGINAL)
    args.mount("--perms", "0777", "--size", str(int(disk_bytes)), "--tmpfs", work_dir)
    args += ["--chdir", work_dir, "--cap-drop", "ALL"]
    if drop_to_user:
        args += ["--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID"]
    return [*args, "--"]
