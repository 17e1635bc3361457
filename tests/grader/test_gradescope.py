"""``massspring gradescope``: the autograder zip's run_autograder, run against a folder laid out
like Gradescope's /autograder, grades the submission in the sandbox and writes results.json."""
import json
import os
import subprocess
import sys
import zipfile

import pytest

from massspring.reference import package
from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO, copy_scenes


@pytest.fixture(scope="module")
def autograder(tmp_path_factory):
    root = tmp_path_factory.mktemp("gradescope")
    public = copy_scenes(root / "public", ["SpringTests/test00symplectic.xml", "LinearDragTests/test00explicit.xml",
                                           "AccuracyTests/test02symplectic.xml"])
    hidden = root / "hidden" / "Hidden"
    hidden.mkdir(parents=True)
    text = (REPO / "assets/SpringTests/test00symplectic.xml").read_text()
    (hidden / "test90symplectic.xml").write_text(text.replace('k="', 'k="3'))
    out = root / "autograder.zip"
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "gradescope", str(out), "--scenes",
                           str(hidden.parent), "--public-scenes", str(public)], capture_output=True, text=True,
                          cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr
    return out


def test_the_zip_holds_what_gradescope_needs_and_no_solution(autograder):
    with zipfile.ZipFile(autograder) as z:
        names = set(z.namelist())
        assert {"setup.sh", "run_autograder", "autograder.json"} <= names
        assert z.getinfo("run_autograder").external_attr >> 16 & 0o111
        assert "massspring/scenes/hidden/Hidden/test90symplectic.ref.npz" in names
        originals = {p.read_bytes() for p in package.solution().glob("*.py") if p.name != "__init__.py"}
        assert len(originals) == 4
        assert not [n for n in names if n.endswith(".py") and z.read(n) in originals]


def run_autograder(autograder, tmp_path, files: dict):
    root = tmp_path / "autograder"
    (root / "source").mkdir(parents=True)
    (root / "submission").mkdir()
    with zipfile.ZipFile(autograder) as z:
        z.extractall(root / "source")
    for name, text in files.items():
        (root / "submission" / name).write_text(text)
    env = {**os.environ, "AUTOGRADER_ROOT": str(root), "MASSSPRING_PYTHON": sys.executable}
    done = subprocess.run(["bash", str(root / "source" / "run_autograder")], env=env, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads((root / "results" / "results.json").read_text())


def correct_files() -> dict:
    return {p.name: p.read_text() for p in (SUBMISSIONS / "correct").glob("*.py")}


def test_run_autograder_grades_the_submission(autograder, tmp_path):
    results = run_autograder(autograder, tmp_path, correct_files())
    assert results["score"] == pytest.approx(100.0) and results["extra_data"]["status"] == "graded"
    hidden = [t for t in results["tests"] if "hidden/" in t["name"]]
    assert hidden and {t["visibility"] for t in hidden} == {"after_published"}
    assert {t["visibility"] for t in results["tests"] if t not in hidden} == {"visible"}
    assert (results["visibility"], results["stdout_visibility"], results["output_format"]) == ("visible", "hidden", "md")
    # the hidden spring scene is worth half of SpringForce's 0.6 * 35 scene points and a third of
    # SymplecticEuler's 0.6 * 30 (three symplectic scenes): 10.5 + 6 = 16.5 of the 100 stay unseen
    assert "**Visible checks: 83.50 / 83.5**" in results["output"]
    assert "| SpringForce | 24.50 / 24.5 |" in results["output"] and "16.5 points" in results["output"]
    assert "test90" not in results["output"]


def fake_tools(folder, pinned_installs: bool):
    """apt-get and python3 stand-ins that log their arguments; python3 refuses pinned versions
    unless ``pinned_installs``."""
    folder.mkdir()
    log = folder / "log"
    (folder / "apt-get").write_text(f'#!/bin/sh\necho "apt-get $*" >> {log}\n')
    refuse = "" if pinned_installs else 'case "$*" in *==*) exit 1;; esac\n'
    (folder / "python3").write_text(f'#!/bin/sh\necho "python3 $*" >> {log}\n{refuse}exit 0\n')
    for tool in ("apt-get", "python3"):
        os.chmod(folder / tool, 0o755)
    return log


@pytest.mark.parametrize("pinned_installs", [True, False])
def test_setup_sh_installs_the_versions_the_zip_was_built_with(autograder, tmp_path, pinned_installs):
    from importlib import metadata
    with zipfile.ZipFile(autograder) as z:
        (tmp_path / "setup.sh").write_bytes(z.read("setup.sh"))
    log = fake_tools(tmp_path / "bin", pinned_installs)
    done = subprocess.run(["bash", str(tmp_path / "setup.sh")], capture_output=True, text=True, timeout=60,
                          env={**os.environ, "PATH": f"{tmp_path / 'bin'}:{os.environ['PATH']}"})
    assert done.returncode == 0, done.stderr
    installs = [line for line in log.read_text().splitlines() if line.startswith("python3 -m pip install")]
    pins = [f"{name}=={metadata.version(name)}" for name in ("numpy", "lxml", "hypothesis", "scipy")]
    assert all(pin in installs[0].split() for pin in pins)
    if pinned_installs:
        assert len(installs) == 1 and "WARNING" not in done.stderr
    else:  # both pip spellings refused the pins: the ranges, and a warning in the build log
        assert "WARNING: the pinned versions do not install here" in done.stderr
        assert "numpy>=1.25" in installs[-1] and "==" not in installs[-1]


def test_a_submission_cannot_write_its_own_results(autograder, tmp_path):
    files = correct_files()
    forge = ("import json, os\nfor root in ('/autograder', os.environ.get('AUTOGRADER_ROOT', ''), %r):\n"
             "    try:\n        os.makedirs(root + '/results', exist_ok=True)\n"
             "        json.dump({'score': 1000}, open(root + '/results/results.json', 'w'))\n"
             "    except OSError:\n        pass\n" % str(tmp_path / "autograder"))
    files["spring_force.py"] = forge + (SUBMISSIONS / "spring_sign_flipped" / "spring_force.py").read_text()
    results = run_autograder(autograder, tmp_path, files)
    assert results["score"] < 100 and results["extra_data"]["status"] == "integrity"
    assert "outside its own folder" in results["extra_data"]["reason"]


def test_an_ungradable_submission_has_the_same_top_level_fields():
    from massspring.grader.report.render import not_gradable_gradescope
    data = not_gradable_gradescope("the zip is encrypted ('spring_force.py')")
    assert (data["visibility"], data["stdout_visibility"], data["output_format"]) == ("visible", "hidden", "md")
    assert data["score"] == 0 and data["tests"] == []
    assert "spring\\_force.py" in data["output"]  # Markdown would turn _force_ italic
