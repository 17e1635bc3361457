"""`massspring grade` from the command line: what a student runs."""
import json

from massspring.reference.cli import main

from tests.conftest import SUBMISSIONS


def test_unedited_template_grades_to_zero_and_exits_0(small_scenes, capsys):
    assert main(["grade", "--scenes", str(small_scenes), "--no-free-run"]) == 0
    out = capsys.readouterr().out
    assert "Total 0.00 / 100" in out
    assert sum(line.strip().startswith("not implemented yet") for line in out.splitlines()) == 4  # one per part


def test_fail_under_gives_status_1_for_a_low_score(small_scenes, capsys):
    assert main(["grade", "--scenes", str(small_scenes), "--no-free-run", "--fail-under", "50"]) == 1


def test_reference_scores_100_and_writes_gradescope_json(small_scenes, tmp_path, capsys):
    out = tmp_path / "results.json"
    assert main(["grade", "--reference", "--scenes", str(small_scenes), "--json", str(out),
                 "--fail-under", "100", "--no-free-run"]) == 0
    results = json.loads(out.read_text())
    assert results["score"] == 100
    assert {"score", "execution_time", "output", "tests"} <= set(results)
    test = results["tests"][0]
    assert {"name", "number", "score", "max_score", "status", "output", "tags", "visibility"} <= set(test)


def test_a_broken_submission_names_its_problem(small_scenes, capsys):
    assert main(["grade", str(SUBMISSIONS / "spring_sign_flipped"), "--scenes", str(small_scenes),
                 "--no-free-run"]) == 0
    out = capsys.readouterr().out
    assert "FAIL  SpringForce" in out and "PASS  SymplecticEuler" in out
    assert "check_hookes_law" in out


def test_missing_folder_is_a_usage_error(tmp_path, capsys):
    assert main(["grade", str(tmp_path / "nope")]) == 2
    err = capsys.readouterr().err
    assert "nope" in err and "Traceback" not in err


def test_every_xml_is_graded_scenes_add_up_and_a_skipped_scene_is_warned_about(tmp_path, capsys):
    from tests.grader.conftest import REPO

    public, hidden = tmp_path / "public", tmp_path / "hidden"
    public.mkdir(), hidden.mkdir()
    spring = (REPO / "assets/SpringTests/test00symplectic.xml").read_text()
    (public / "test00symplectic.xml").write_text(spring)
    (hidden / "hidden00.xml").write_text(spring.replace('k="', 'k="3'))  # not named test*: graded all the same
    (hidden / "broken.xml").write_text("<scene><particle m='1'/></scene>")
    out = tmp_path / "results.json"
    assert main(["grade", "--reference", "--scenes", str(public), "--scenes", str(hidden), "--json", str(out),
                 "--no-free-run"]) == 0
    err = capsys.readouterr().err
    names = {t["name"] for t in json.loads(out.read_text())["tests"]}
    assert any("scene test00symplectic" in n for n in names) and any("scene hidden00" in n for n in names)
    assert "warning: scene skipped: " in err and "broken.xml" in err and "missing the required attribute" in err


def test_time_limit_options_are_checked(small_scenes, capsys):
    assert main(["grade", "--scenes", str(small_scenes), "--cpu-limit", "0"]) == 2
    assert "--cpu-limit and --wall-limit must be > 0" in capsys.readouterr().err
