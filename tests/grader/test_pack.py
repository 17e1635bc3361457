"""grader.student.pack and ``massspring grade x.zip``: a packed zip grades exactly like its folder."""
import json
import shutil
import zipfile

import pytest

from massspring.reference.cli import main
from massspring.reference.contract import FILES

from tests.conftest import SUBMISSIONS
from tests.grader.test_archive import zip_of

FOUR = sorted(FILES.values())


def graded(capsys, target, scenes, out):
    assert main(["grade", str(target), "--scenes", str(scenes), "--no-free-run", "--json", str(out)]) == 0
    capsys.readouterr()
    tests = json.loads(out.read_text())["tests"]
    return [(t["name"], t["status"], t["score"], t["max_score"], t["output"]) for t in tests]


@pytest.mark.parametrize("name", ["correct", "spring_sign_flipped", "syntax_error"])
def test_a_packed_zip_grades_identically_to_the_folder(name, small_scenes, tmp_path, capsys):
    folder = SUBMISSIONS / name
    packed = tmp_path / "submission.zip"
    assert main(["pack", str(folder), "-o", str(packed)]) == (2 if name == "syntax_error" else 0)
    if name == "syntax_error":  # a file that does not import is refused, and nothing is written
        err = capsys.readouterr().err
        assert "SyntaxError" in err and "nothing written" in err and not packed.exists()
        zip_of(packed, {f: (folder / f).read_text() for f in FOUR if (folder / f).exists()})  # zipped by hand
    with zipfile.ZipFile(packed) as z:
        assert sorted(z.namelist()) == [f for f in FOUR if (folder / f).exists()]  # the four, at the root
    from_folder = graded(capsys, folder, small_scenes, tmp_path / "folder.json")
    from_zip = graded(capsys, packed, small_scenes, tmp_path / "zip.json")
    assert from_zip == from_folder
    assert any(status == "failed" for _, status, *_ in from_folder) == (name != "correct")


def test_packing_twice_gives_the_same_bytes_and_leaves_other_files_out(tmp_path, capsys):
    folder = tmp_path / "mine"
    shutil.copytree(SUBMISSIONS / "correct", folder)
    (folder / "scratch.py").write_text("print('experiments')\n")
    assert main(["pack", str(folder), "-o", str(tmp_path / "a.zip")]) == 0
    assert main(["pack", str(folder), "-o", str(tmp_path / "b.zip")]) == 0
    captured = capsys.readouterr()
    assert "left out: scratch.py" in captured.err and "wrote" in captured.out
    assert (tmp_path / "a.zip").read_bytes() == (tmp_path / "b.zip").read_bytes()


def test_missing_files_classes_and_methods_are_named_and_nothing_is_written(tmp_path, capsys):
    folder = tmp_path / "mine"
    shutil.copytree(SUBMISSIONS / "correct", folder)
    (folder / "drag_damping_force.py").unlink()
    spring = folder / "spring_force.py"
    spring.write_text(spring.read_text().replace("def add_gradient(", "def add_gradiant("))
    shutil.copy(SUBMISSIONS / "wrong_class_name" / "gravitational_force.py", folder)
    out = tmp_path / "submission.zip"
    assert main(["pack", str(folder), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert not out.exists() and "Traceback" not in err
    assert "drag_damping_force.py is missing" in err
    assert "spring_force.py: class SpringForce has no method add_gradient" in err
    assert "gravitational_force.py defines no class named GravitationalForce (it defines GravityForce)" in err


def test_the_template_packs_with_a_note_per_unchanged_file(tmp_path, capsys):
    from massspring.reference import package
    assert main(["pack", str(package.student_template()), "-o", str(tmp_path / "t.zip")]) == 0
    assert capsys.readouterr().err.count("unchanged from the template") == 4


def test_a_refused_zip_is_a_clear_usage_error(small_scenes, tmp_path, capsys):
    bad = zip_of(tmp_path / "bad.zip", {"spring_force.py": "", "../escape.py": "boom"})
    assert main(["grade", str(bad), "--scenes", str(small_scenes)]) == 2
    err = capsys.readouterr().err
    assert "bad.zip" in err and "outside its folder" in err and "Traceback" not in err
    assert not (tmp_path / "escape.py").exists()
    assert main(["grade", str(tmp_path / "none.zip"), "--scenes", str(small_scenes)]) == 2
    assert "no such zip" in capsys.readouterr().err
