"""What users get: the built wheel installed (not editable) into a fresh venv, run from an empty folder.

grade, batch (correct, broken and hostile submissions), a handout installed into a second fresh
venv, and the Gradescope run_autograder must give the same per-component scores; simulate,
render, plot and bench must run without the checkout.
"""
import csv
import importlib.util
import json
import os
import shutil
import subprocess
import zipfile
from collections import defaultdict
from pathlib import Path

import pytest

from massspring.grader.runner import PROPERTY_CHECKS
from massspring.reference.contract import COMPONENT_NAMES
from tests.adversarial.build import add_adversarial, add_corpus
from tests.conftest import SUBMISSIONS
from tests.grader.conftest import copy_scenes
from tests.grader.test_pytest_plugin import pytest_run  # pytest with the ini file of its own folder
from tests.venvs import build_wheel, fresh_venv

REPO = Path(__file__).resolve().parents[1]
SCENES = ["SpringTests/test00symplectic.xml", "SpringDampingTests/test00explicit.xml", "GravityTests/test02symplectic.xml",
          "LinearDragTests/test00symplectic.xml", "SimpleGravityTests/test00explicit.xml"]
STUDENTS = ("correct", "spring_sign_flipped")  # full marks, and points lost in one part only
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python, bin folder, an empty working folder, scenes) of a fresh venv with the wheel installed."""
    root = tmp_path_factory.mktemp("installed")
    source = root / "source"  # build from a copy: nothing of the checkout can leak in through the cwd
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(".git", "build", "*.egg-info", "__pycache__", ".venv", "*.so", "_native.c"))
    python = fresh_venv(root / "venv", build_wheel(source, root / "wheels"))
    work = root / "empty"
    work.mkdir()
    scenes = copy_scenes(root / "scenes", SCENES)
    return python, python.parent, work, scenes


def run(installed, *args, cwd=None, env=None, timeout=600):
    python, bin_dir, work, _ = installed
    done = subprocess.run([str(bin_dir / "massspring"), *map(str, args)], cwd=cwd or work, capture_output=True,
                          text=True, timeout=timeout, env={**os.environ, **(env or {})})
    return done


def json_scores(path: Path) -> dict:
    """Per-component points from a Gradescope-style results.json (test names start 'Component: ')."""
    totals = defaultdict(float)
    for test in json.loads(path.read_text())["tests"]:
        totals[test["name"].split(":", 1)[0]] += test["score"]
    return {c: round(totals[c], 2) for c in COMPONENT_NAMES}  # the gradebook keeps 2 decimals


def test_the_installed_package_is_the_one_imported(installed):
    python, _, work, _ = installed
    done = subprocess.run([str(python), "-c", "import massspring.grader.runner as r, massspring.reference.package as p;"
                                              "print(r.__file__); print(p.assets())"],
                          cwd=work, capture_output=True, text=True)
    runner_file, assets = done.stdout.split()
    assert str(python.parents[1]) in runner_file and str(REPO) not in runner_file
    assert (Path(assets) / "SpringTests" / "test00symplectic.xml").is_file()


def test_grade_with_no_arguments_grades_the_bundled_template(installed):
    done = run(installed, "grade", "--json", "template.json")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "not implemented yet" in done.stdout
    assert json.loads((installed[2] / "template.json").read_text())["score"] == 0


def test_grade_reference_and_a_students_own_folder(installed, tmp_path):
    scenes = installed[3]
    done = run(installed, "grade", "--reference", "--scenes", scenes, "--json", tmp_path / "ref.json")
    assert done.returncode == 0, done.stderr[-2000:]
    assert json.loads((tmp_path / "ref.json").read_text())["score"] == pytest.approx(100.0)
    mine = tmp_path / "me"
    shutil.copytree(SUBMISSIONS / "correct", mine)
    done = run(installed, "grade", ".", "--scenes", scenes, "--json", tmp_path / "me.json", cwd=mine)
    assert done.returncode == 0, done.stderr[-2000:]
    assert json.loads((tmp_path / "me.json").read_text())["score"] == pytest.approx(100.0)


@pytest.fixture(scope="module")
def local_scores(installed, tmp_path_factory):
    """Per-component scores of each student from `massspring grade` of the installed package."""
    out = tmp_path_factory.mktemp("local")
    scores = {}
    for name in STUDENTS:
        done = run(installed, "grade", SUBMISSIONS / name, "--scenes", installed[3], "--no-free-run",
                   "--json", out / f"{name}.json")
        assert done.returncode == 0, done.stderr[-2000:]
        scores[name] = json_scores(out / f"{name}.json")
    assert scores["correct"] == {"SpringForce": 35.0, "GravitationalForce": 25.0, "DragDampingForce": 10.0,
                                 "SymplecticEuler": 30.0}
    assert scores["spring_sign_flipped"]["SpringForce"] < 35
    assert {c: v for c, v in scores["spring_sign_flipped"].items() if c != "SpringForce"} == {
        "GravitationalForce": 25.0, "DragDampingForce": 10.0, "SymplecticEuler": 30.0}
    return scores


def test_batch_gives_the_scores_of_grade(installed, local_scores, tmp_path):
    klass = tmp_path / "class"
    klass.mkdir()
    for name in STUDENTS:
        add_corpus(name, klass)
    add_adversarial("imports_reference", klass)
    done = run(installed, "batch", klass, "-o", tmp_path / "out", "--scenes", installed[3], "--jobs", "2",
               "--no-progress")
    assert done.returncode == 0, done.stderr[-3000:]
    with open(tmp_path / "out" / "gradebook.csv", newline="") as f:
        book = {row["id"]: row for row in csv.DictReader(f)}
    for name in STUDENTS:
        assert book[name]["status"] == "graded", book[name]
        assert {c: float(book[name][c]) for c in COMPONENT_NAMES} == local_scores[name]
    hostile = book["imports_reference"]
    assert hostile["status"] == "integrity" and float(hostile["SpringForce"]) == 0


def test_a_handout_in_another_fresh_venv_gives_the_same_scores(installed, local_scores, tmp_path):
    done = run(installed, "handout", tmp_path / "handout", "--scenes", installed[3])
    assert done.returncode == 0, done.stderr[-2000:]
    python = fresh_venv(tmp_path / "student-venv", tmp_path / "handout")
    work = tmp_path / "student"
    work.mkdir()
    for name in STUDENTS:
        done = subprocess.run([str(python.parent / "massspring"), "grade", str(SUBMISSIONS / name), "--scenes",
                               str(tmp_path / "handout" / "assets"), "--no-free-run", "--json", f"{name}.json"],
                              cwd=work, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-2000:]
        assert json_scores(work / f"{name}.json") == local_scores[name], name


def test_the_gradescope_autograder_gives_the_same_scores(installed, local_scores, tmp_path):
    done = run(installed, "gradescope", tmp_path / "ag.zip", "--public-scenes", installed[3])
    assert done.returncode == 0, done.stderr[-2000:]
    for name in STUDENTS:
        root = tmp_path / name
        (root / "source").mkdir(parents=True)
        with zipfile.ZipFile(tmp_path / "ag.zip") as z:
            z.extractall(root / "source")
        shutil.copytree(SUBMISSIONS / name, root / "submission")
        done = subprocess.run(["bash", str(root / "source" / "run_autograder")], capture_output=True, text=True,
                              timeout=600, cwd=installed[2],
                              env={**os.environ, "AUTOGRADER_ROOT": str(root), "MASSSPRING_PYTHON": str(installed[0])})
        assert done.returncode == 0, done.stderr[-3000:]
        assert json_scores(root / "results" / "results.json") == local_scores[name], name


def test_simulate_render_plot_and_bench_run_without_the_checkout(installed, tmp_path):
    scene = installed[3] / "SpringTests" / "test00symplectic.xml"
    done = run(installed, "simulate", scene, "-o", tmp_path / "run.npz")
    assert done.returncode == 0 and (tmp_path / "run.npz").stat().st_size > 0, done.stderr[-2000:]
    done = run(installed, "bench", "accuracy", "--quick", "--repeats", "1", "--output-dir", tmp_path / "bench")
    assert done.returncode == 0, done.stderr[-2000:]
    if importlib.util.find_spec("matplotlib"):
        done = run(installed, "plot", scene, "-o", tmp_path / "energy.png")
        assert done.returncode == 0 and (tmp_path / "energy.png").stat().st_size > 0, done.stderr[-2000:]
    if importlib.util.find_spec("PIL"):
        done = run(installed, "render", scene, "-o", tmp_path / "still.png", "--frame", "0.5")
        assert done.returncode == 0 and (tmp_path / "still.png").stat().st_size > 0, done.stderr[-2000:]


def test_a_cloth_runs_on_the_native_engine_the_install_built(installed, tmp_path):
    from massspring.reference.cloth import cloth_xml

    scene = tmp_path / "cloth.xml"
    scene.write_text(cloth_xml(12, steps=20))  # 264 springs: above floats' size
    done = run(installed, "simulate", scene, "--no-progress")
    assert done.returncode == 0, done.stderr[-2000:]
    engine = next(line.split()[1] for line in done.stdout.splitlines() if line.startswith("engine"))
    if shutil.which("cc") or shutil.which("gcc"):  # pip install . compiled it
        assert engine == "native", done.stdout
    else:
        assert engine in ("fused", "lattice"), done.stdout


def test_a_tiny_scene_runs_without_importing_numpy_or_lxml(installed, tmp_path):
    """The installed `massspring simulate` of a two-body orbit (reference.tiny_run) imports neither."""
    scene = installed[3] / "GravityTests" / "test02symplectic.xml"  # dt 0.01, 13 s: 1300 steps
    done = run(installed, "simulate", scene, "--no-progress", "-o", tmp_path / "orbit.bin",
               env={"PYTHONPROFILEIMPORTTIME": "1"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert "engine      floats" in done.stdout and "1301 frames" in done.stdout
    imported = {line.split("|")[-1].strip() for line in done.stderr.splitlines() if line.startswith("import time:")}
    assert "massspring.reference.tiny_run" in imported  # the check below can see what was imported
    assert not {"numpy", "lxml", "lxml.etree"} & imported
    # nor the other commands' modules: simulate builds its own parser alone
    assert not {name for name in imported if name.startswith(("massspring.grader", "massspring.reference.render",
                                                                "massspring.reference.bench"))}


def test_the_pytest_plugin_is_found_through_its_entry_point(installed):
    """No conftest and no checkout: ``pytest --massspring DIR`` in the fresh venv, from the empty folder."""
    python, _, work, scenes = installed
    counts, out = pytest_run(python, work, "-q", "--massspring", REPO / "student_template", "--massspring-scenes", scenes)
    assert set(counts) == {"skipped"} and counts["skipped"] > sum(map(len, PROPERTY_CHECKS.values())), out
    counts, out = pytest_run(python, work, "-q", "--massspring", SUBMISSIONS / "correct", "--massspring-scenes", scenes,
                             "-k", "drag")
    assert set(counts) == {"passed", "deselected"} and counts["passed"] > len(PROPERTY_CHECKS["DragDampingForce"]), out
    counts, out = pytest_run(python, work, "-q", "--massspring", SUBMISSIONS / "spring_sign_flipped",
                             "--massspring-scenes", scenes, "-k", "spring")
    assert counts.get("failed", 0) > 0 and counts.get("passed", 0) > 0 and "Traceback" not in out, out
