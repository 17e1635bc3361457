"""A fresh venv with one project installed (not editable), for tests of what users install.

The venv gets this interpreter's dependencies (numpy, lxml, ...) through a path file naming the
running environment's site-packages (not system_site_packages, which would give the base
interpreter's, not this venv's). A plain path line runs no .pth of that folder, so an editable
massspring there is not seen; the project installed into the venv comes first on sys.path. A
massspring installed normally there (as CI's `pip install .` does) is seen by pip, so the install
ignores what is installed: otherwise pip says "already satisfied" and installs nothing.
"""
import importlib.util
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path


def fresh_venv(where: Path, project: Path) -> Path:
    """Create a venv at ``where``, install ``project`` (a folder or a wheel) into it; its python."""
    venv.EnvBuilder(with_pip=False).create(where)
    python = where / "bin" / "python"
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    ours = {sysconfig.get_paths()[k] for k in ("purelib", "platlib")}
    (Path(site) / "_massspring_test_deps.pth").write_text("".join(f"{p}\n" for p in sorted(ours)))
    done = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--ignore-installed",
                           "-q", *_isolation(), str(project)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return python


def build_wheel(project: Path, dest: Path) -> Path:
    """The wheel of ``project`` (a folder), built into ``dest``."""
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", *_isolation(), "-w", str(dest),
                           str(project)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return next(dest.glob("*.whl"))


def _isolation() -> list[str]:
    """Build with this environment's tools where it has pyproject's (no download), else pip's isolated build."""
    from importlib.metadata import version

    if not all(importlib.util.find_spec(m) for m in ("setuptools", "wheel", "Cython")):
        return []
    major, minor = (int(p) for p in version("setuptools").split(".")[:2])
    return ["--no-build-isolation"] if (major, minor) >= (74, 1) else []
