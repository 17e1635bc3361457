"""Same code, same grade: a small class graded on an idle machine and again while two CPU-bound
processes load both cores gives the same gradebook, score for score (time limits are CPU time)."""
import csv
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)

CLASS = ("correct", "spring_sign_flipped")  # full marks, and points lost: both must hold under load
HOGS = 2  # the machine's two cores


def grade_class(klass: Path, scenes: Path, out: Path) -> dict:
    cmd = [sys.executable, "-m", "massspring.reference.cli", "batch", str(klass), "-o", str(out),
           "--scenes", str(scenes), "--jobs", "1", "--no-progress"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=1800, cwd=REPO)
    assert done.returncode == 0, done.stderr[-3000:]
    with open(out / "gradebook.csv", newline="") as f:
        return {row["id"]: {k: v for k, v in row.items() if k != "seconds"} for row in csv.DictReader(f)}


def test_a_loaded_machine_gives_the_same_gradebook(tmp_path, small_scenes):
    klass = tmp_path / "class"
    for name in CLASS:
        shutil.copytree(SUBMISSIONS / name, klass / name, ignore=shutil.ignore_patterns("expected.json"))
    idle = grade_class(klass, small_scenes, tmp_path / "idle")
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(HOGS)]
    try:
        loaded = grade_class(klass, small_scenes, tmp_path / "loaded")
    finally:
        for hog in hogs:
            hog.kill()
        for hog in hogs:
            hog.wait()
    assert sorted(idle) == sorted(CLASS)
    assert loaded == idle
    assert idle["correct"]["total"] == "100.00" and all(row["status"] == "graded" for row in idle.values())
    assert float(idle["spring_sign_flipped"]["total"]) < 100
