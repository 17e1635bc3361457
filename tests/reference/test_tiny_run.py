"""reference.tiny_run: ``massspring simulate`` of a tiny scene without numpy says and writes what the full path does.

The full path with ``--engine floats`` is the same written step inside the numpy process (what
``auto`` ran there before); a tiny run must print the same summary (but for its wall time), the
same warnings and errors, the same exit status and the same .bin bytes, and decline only runs
the full path has something to say about.
"""
from __future__ import annotations

import subprocess
import sys

import pytest

from massspring.reference import scripting
from massspring.reference.cli import build_parser, main
from massspring.reference.engines.select import EXPLICIT
from massspring.reference.tiny_run import run_tiny
from massspring.reference.tiny_scene import read_tiny

from ._helpers import ASSETS, particle, scene_text

SUN_EARTH = ASSETS / "GravityTests" / "test00symplectic.xml"
TINY = {p: t for p in sorted(ASSETS.rglob("*.xml")) if (t := read_tiny(str(p))) is not None and t.integrator in EXPLICIT}
# each tiny scene, with no output and with a .bin (but long_run's 10^6 frames: the full path writes them for 15 s)
RUNS = [(p, None) for p in TINY] + [(p, "run.bin") for p, t in TINY.items() if t.duration / t.dt <= 10 ** 5]


def without_wall_time(out: str) -> str:
    return "\n".join(line for line in out.splitlines() if not line.startswith("wall time"))


def simulate(capsys, argv: list) -> tuple[int, str, str]:
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, without_wall_time(out), err


def test_the_course_scenes_are_tiny():
    assert len(TINY) >= 50


@pytest.mark.parametrize("path, output", RUNS, ids=[f"{p.relative_to(ASSETS)}-{o or 'no output'}" for p, o in RUNS])
def test_a_tiny_run_says_and_writes_what_the_full_path_does(capsys, tmp_path, monkeypatch, path, output):
    argv = ["simulate", path, "--no-progress", *(["-o", output] if output else [])]
    (tmp_path / "tiny").mkdir()
    (tmp_path / "full").mkdir()
    monkeypatch.chdir(tmp_path / "tiny")
    status = run_tiny(build_parser().parse_args([str(a) for a in argv]))
    tiny = capsys.readouterr()
    monkeypatch.chdir(tmp_path / "full")
    full = simulate(capsys, [*argv, "--engine", "floats"])
    if status is None:  # declined: only a run the full path warns or fails about
        assert tiny.out == tiny.err == ""
        assert full[2] != ""
    else:
        assert (status, without_wall_time(tiny.out), tiny.err) == full
        assert "engine      floats" in tiny.out
        if output:
            tiny_bytes = (tmp_path / "tiny" / output).read_bytes()
            assert len(tiny_bytes) > 0 and tiny_bytes == (tmp_path / "full" / output).read_bytes()
    monkeypatch.chdir(tmp_path / "tiny")
    assert simulate(capsys, argv) == full  # the command, declined or not


def test_a_tiny_run_never_imports_numpy_or_lxml(tmp_path):
    code = ("import sys; from massspring.reference.cli import main; status = main(sys.argv[1:]); "
            "print('numpy' in sys.modules, 'lxml' in sys.modules, status)")

    def run(*argv) -> str:
        done = subprocess.run([sys.executable, "-c", code, "simulate", *map(str, argv), "--no-progress"],
                              cwd=tmp_path, capture_output=True, text=True, timeout=60)
        return done.stdout.splitlines()[-1]

    assert run(SUN_EARTH) == "False False 0"
    assert run(SUN_EARTH, "-o", "run.bin") == "False False 0"
    assert (tmp_path / "run.bin").stat().st_size == 4001 * 8 * 8  # 4001 frames of x (4) and v (4)
    assert run(SUN_EARTH, "-o", "run.npz") == "True True 0"  # the full path writes .npz
    assert run(ASSETS / "HardCases" / "coincident_particles.xml") == "True True 3"  # and reports a blow-up


@pytest.mark.parametrize("extra", [["--engine", "numpy"], ["--integrator", "implicit-euler"], ["--every", "0"],
                                   ["-o", "run.npz"], ["-o", "run.bin", "--every", "2"], ["--max-steps", "10"]])
def test_what_only_the_full_path_does_is_declined(extra, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert run_tiny(build_parser().parse_args(["simulate", str(SUN_EARTH), *extra])) is None
    assert capsys.readouterr() == ("", "")
    assert list(tmp_path.iterdir()) == []


def test_a_scripted_scene_is_declined(write_scene, script_tag):
    path = write_scene(scene_text(f'<scenetag tag="{script_tag}"/>', '<integrator type="explicit-euler" dt="0.1"/>',
                                  '<duration time="1"/>', particle(vx=1)))
    args = build_parser().parse_args(["simulate", str(path), "--no-progress"])
    assert run_tiny(args) == 0
    scripting.script(script_tag)(lambda scene, t, rng: None)
    assert run_tiny(args) is None


def test_the_bundled_script_tags_are_known_without_importing_the_scripts():
    scripting.script_for("any")  # loads the bundled scripts
    bundled = {tag for tag, fn in scripting._SCRIPTS.items() if fn.__module__.startswith("massspring.reference.scripts")}
    assert bundled == set(scripting.BUNDLED_TAGS)
    assert all(scripting.may_have_script(tag) for tag in bundled)


@pytest.mark.parametrize("declaration, status, says", [
    ('<?xml version="2.0"?>', 2, "Unsupported version '2.0'"),
    ('<?xml version="1.0" encoding="bogus"?>', 2, "Unsupported encoding: bogus"),
    ('<?xml version="1.0" encoding="shift_jis"?>', 0, "")])
def test_a_declaration_expat_reads_otherwise_gets_the_full_paths_answer(capsys, tmp_path, declaration, status, says):
    """expat raised on these encodings (a traceback) and took version 2.0, which scene_file rejects."""
    path = tmp_path / "declared.xml"
    path.write_bytes(declaration.encode() + b"\n" + SUN_EARTH.read_bytes())
    got, out, err = simulate(capsys, ["simulate", path, "--no-progress"])
    assert got == status and says in err and "Traceback" not in err
    if status == 0:
        assert "engine      floats" in out
