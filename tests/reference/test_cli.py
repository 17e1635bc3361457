"""The ``massspring simulate`` command, through ``reference.cli.main`` and once as a real process."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from massspring.reference.cli import main

from ._helpers import ASSETS, BAD_SCENES, particle, scene_text

SPRING = ASSETS / "SpringTests" / "test00symplectic.xml"  # 2 particles (1 fixed), dt 0.01, 5 s: 500 steps


def run_main(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def assert_one_line_error(err, *words):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: ") and "Traceback" not in err
    for word in words:
        assert str(word) in lines[0], f"{word!r} not in {lines[0]!r}"


# --- help -----------------------------------------------------------------------------------

@pytest.mark.parametrize("argv", [["--help"], ["simulate", "--help"]])
def test_help_exits_0(capsys, argv):
    with pytest.raises(SystemExit) as caught:
        main(argv)
    assert caught.value.code == 0
    out = capsys.readouterr().out
    assert "usage:" in out and "simulate" in out


def test_no_command_prints_help_and_fails(capsys):
    status, out, _ = run_main(capsys)
    assert status == 2 and "usage:" in out


# --- simulate -------------------------------------------------------------------------------

def test_simulate_prints_a_summary(capsys):
    status, out, err = run_main(capsys, "simulate", SPRING, "--no-progress")
    assert status == 0 and err == ""
    assert str(SPRING) in out
    assert "2 (1 fixed)" in out
    assert "1 SpringForce" in out
    assert "symplectic-euler" in out and "500 steps" in out
    assert "1.25" in out  # initial total energy: 1/2 * 10 * 0.5^2
    assert "output" not in out


def test_simulate_writes_a_bin(capsys, tmp_path):
    path = tmp_path / "out.bin"
    status, out, _ = run_main(capsys, "simulate", SPRING, "-o", path, "--no-progress")
    assert status == 0
    assert path.stat().st_size == (500 + 1) * 4 * 2 * 8
    assert f"{path} (501 frames)" in out
    # frame 0 is the scene's initial state: anchor at the origin, mass at (1.5, 0), both at rest (from the file)
    first = np.frombuffer(path.read_bytes()[:64], dtype="<f8")
    np.testing.assert_array_equal(first, [0, 0, 1.5, 0, 0, 0, 0, 0])


def test_simulate_writes_a_npz_with_every(capsys, tmp_path):
    full, some = tmp_path / "full.npz", tmp_path / "some.npz"
    assert run_main(capsys, "simulate", SPRING, "-o", full)[0] == 0
    status, out, _ = run_main(capsys, "simulate", SPRING, "-o", some, "--every", "7")
    assert status == 0
    kept = list(range(0, 501, 7)) + [500]  # 0, 7, ..., 497 and the last step
    assert f"({len(kept)} frames)" in out
    with np.load(full) as f, np.load(some) as s:
        assert f["x"].shape == (501, 4) and s["x"].shape == (len(kept), 4)
        for name in ("t", "x", "v", "kinetic", "potential", "total"):
            np.testing.assert_array_equal(s[name], f[name][kept], err_msg=name)


def test_every_is_refused_for_bin(capsys, tmp_path):
    path = tmp_path / "out.bin"
    status, _, err = run_main(capsys, "simulate", SPRING, "-o", path, "--every", "5")
    assert status == 2
    assert_one_line_error(err, path, "--every", ".npz")
    assert not path.exists()


def test_every_1_is_fine_for_bin(capsys, tmp_path):
    assert run_main(capsys, "simulate", SPRING, "-o", tmp_path / "out.bin", "--every", "1")[0] == 0


@pytest.mark.parametrize("every", ["0", "-3"])
def test_every_must_be_positive(capsys, every):
    status, _, err = run_main(capsys, "simulate", SPRING, "--every", every)
    assert status == 2
    assert_one_line_error(err, "--every")


def test_overrides_change_the_run(capsys):
    status, out, _ = run_main(capsys, "simulate", SPRING, "--integrator", "explicit-euler", "--dt", "0.1",
                              "--duration", "1.05")
    assert status == 0
    assert "explicit-euler" in out and "11 steps" in out  # ceil(1.05 / 0.1) = ceil(10.5)


def test_unknown_output_suffix(capsys, tmp_path):
    status, _, err = run_main(capsys, "simulate", SPRING, "-o", tmp_path / "out.csv")
    assert status == 2
    assert_one_line_error(err, "out.csv")


def test_unwritable_output(capsys, tmp_path):
    status, _, err = run_main(capsys, "simulate", SPRING, "-o", tmp_path / "no" / "such" / "out.npz")
    assert status == 2
    assert_one_line_error(err, "cannot write")


def test_warnings_go_to_stderr_and_the_run_goes_on(capsys, write_scene):
    path = write_scene(scene_text('<integrator type="explicit-euler" dt="0.1"/>', '<duration time="1"/>',
                                  particle(), "<gravitee/>"))
    status, out, err = run_main(capsys, "simulate", path)
    assert status == 0 and "10 steps" in out
    assert err.startswith("warning: ") and "<gravitee>" in err


def test_blow_up_exits_3_with_one_line(capsys, write_scene, tmp_path):
    path = write_scene(scene_text('<integrator type="explicit-euler" dt="10"/>', '<duration time="100"/>', particle(),
                                  '<simplegravity fx="0" fy="-1e308"/>'))
    out_path = tmp_path / "boom.bin"
    status, _, err = run_main(capsys, "simulate", path, "-o", out_path)
    assert status == 3
    assert_one_line_error(err, path, "step 1")
    assert out_path.stat().st_size == 1 * 4 * 8  # the finite initial frame is kept


# --- bad scenes -----------------------------------------------------------------------------

@pytest.mark.parametrize("lines, element, attribute", [case[1:4] for case in BAD_SCENES],
                         ids=[case[0] for case in BAD_SCENES])
def test_bad_scene_exits_2_with_one_line(capsys, write_scene, lines, element, attribute):
    path = write_scene(scene_text(*lines), "bad.xml")
    status, out, err = run_main(capsys, "simulate", path)
    assert status == 2 and out == ""
    assert_one_line_error(err, f"{path}:{len(lines) + 1}:", f"<{element}>", f"'{attribute}'")


@pytest.mark.parametrize("text, words", [
    (None, ["no such scene file"]),
    ("", ["empty"]),
    ("<scene>\n<particle m='1'\n</scene>", ["not well-formed"]),
    ("<particles/>", ["<scene>"]),
], ids=["non-existent", "empty", "malformed", "no-scene-root"])
def test_unreadable_scene_exits_2_with_one_line(capsys, tmp_path, text, words):
    path = tmp_path / "scene.xml"
    if text is not None:
        path.write_text(text)
    status, _, err = run_main(capsys, "simulate", path)
    assert status == 2
    assert_one_line_error(err, path, *words)


def test_scene_without_integrator_exits_2(capsys, write_scene):
    path = write_scene(scene_text('<duration time="1"/>', particle()))
    status, _, err = run_main(capsys, "simulate", path)
    assert status == 2
    assert_one_line_error(err, path, "--integrator")


# --- a real process -------------------------------------------------------------------------

def test_python_m_reference_cli(tmp_path):
    path = tmp_path / "out.bin"
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "simulate", str(SPRING), "-o", str(path)],
                          capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "500 steps" in done.stdout and done.stderr == ""
    assert path.stat().st_size == 501 * 4 * 2 * 8

    bad = tmp_path / "bad.xml"
    bad.write_text(scene_text('<integrator type="explicit-euler" dt="0"/>', particle()))
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "simulate", str(bad)],
                          capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert done.returncode == 2 and done.stdout == ""
    assert_one_line_error(done.stderr, f"{bad}:2: <integrator>", "'dt'")


# --- summary and progress -------------------------------------------------------------------

def test_summary_counts_each_force_kind(capsys, write_scene):
    path = write_scene(scene_text(
        '<integrator type="symplectic-euler" dt="0.01"/>', '<duration time="0.1"/>', '<description text="counting"/>',
        particle(fixed=1), particle(px=1), particle(px=2), '<edge i="0" j="1"/>', '<edge i="1" j="2"/>',
        '<edge i="2" j="0"/>', '<springforce edge="0" k="1" l0="1"/>', '<springforce edge="1" k="1" l0="1"/>',
        '<springforce edge="2" k="1" l0="2" b="1"/>', '<gravitationalforce i="0" j="1" G="1"/>',
        '<gravitationalforce i="1" j="2" G="1"/>', '<simplegravity fx="0" fy="-1"/>', '<simplegravity fx="1" fy="0"/>',
        '<dragdamping b="0.1"/>'))
    status, out, _ = run_main(capsys, "simulate", path)
    assert status == 0
    assert f"{path}  (counting)" in out
    assert "3 (1 fixed)" in out
    for count in ("3 SpringForce", "2 GravitationalForce", "2 SimpleGravityForce", "1 DragDampingForce"):
        assert count in out
    assert "10 steps" in out


def test_summary_of_zero_steps(capsys):
    status, out, _ = run_main(capsys, "simulate", SPRING, "--duration", "0")
    assert status == 0 and "0 steps" in out


def test_no_progress_bar_without_a_terminal(capsys):
    from massspring.reference.progress import progress_bar

    with progress_bar(1000) as update:
        assert update is None  # pytest's captured stderr is not a terminal


def test_a_missing_command_module_or_its_package_is_skipped(monkeypatch):
    """A handout may lack whole packages (reference.bench, grader instructor tools)."""
    import massspring.reference.cli as cli

    monkeypatch.setattr(cli, "COMMAND_MODULES", ("no_such_package.cli", "reference.no_such_module"))
    parser = cli.build_parser()
    assert parser.parse_args(["simulate", "x.xml"]).command == "simulate"
