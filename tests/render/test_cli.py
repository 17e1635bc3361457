"""reference.render.cli: ``massspring render`` and ``massspring plot`` end to end, and their errors."""
from __future__ import annotations

import sys

import pytest

from massspring.reference.cli import build_parser, main

from ._helpers import FOUNTAIN, RED, STILL_PAIR, SUN_EARTH, close, scene_text


@pytest.fixture
def still_pair(tmp_path):
    path = tmp_path / "pair.xml"
    path.write_text(scene_text(*STILL_PAIR, duration=0.5))
    return str(path)


def test_both_commands_are_registered():
    help_text = build_parser().format_help()
    assert "render" in help_text and "plot" in help_text


def test_render_png_at_a_time(tmp_path, still_pair, capsys):
    Image = pytest.importorskip("PIL.Image")
    out = tmp_path / "pair.png"
    assert main(["render", still_pair, "-o", str(out), "--frame", "0.25", "--size", "200x100",
                 "--viewport", "-2", "2", "-1", "1", "--no-progress"]) == 0
    assert "wrote" in capsys.readouterr().out
    with Image.open(out) as image:
        assert image.size == (200, 100)
        assert close(image.convert("RGB").getpixel((50, 50)), RED)


def test_render_gif_of_the_fountain(tmp_path):
    Image = pytest.importorskip("PIL.Image")
    out = tmp_path / "fountain.gif"
    assert main(["render", str(FOUNTAIN), "-o", str(out), "--duration", "1", "--fps", "10", "--size", "96x72",
                 "--no-progress"]) == 0
    with Image.open(out) as gif:
        assert gif.n_frames == 11 and gif.size == (96, 72)


def test_render_mp4(tmp_path):
    pytest.importorskip("PIL")
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "orbit.mp4"
    assert main(["render", str(SUN_EARTH), "-o", str(out), "--duration", "1", "--fps", "12", "--size", "64x48",
                 "--no-progress"]) == 0
    assert ffmpeg.count_frames_and_secs(str(out))[0] == 13


def test_render_folder_of_pngs(tmp_path, still_pair):
    pytest.importorskip("PIL")
    folder = tmp_path / "frames"
    assert main(["render", still_pair, "-o", str(folder) + "/", "--fps", "4", "--size", "32x32", "--no-progress"]) == 0
    assert len(list(folder.glob("frame_*.png"))) == 3  # t = 0, 0.25, 0.5


def test_render_html_needs_no_extra(tmp_path, still_pair, monkeypatch):
    monkeypatch.setitem(sys.modules, "PIL", None)
    monkeypatch.setitem(sys.modules, "PIL.Image", None)
    out = tmp_path / "pair.html"
    assert main(["render", still_pair, "-o", str(out), "--no-progress"]) == 0
    assert out.read_text(encoding="utf-8").startswith("<!doctype html>")


@pytest.mark.parametrize("command", [["render", "-o", "out.png"], ["render", "-o", "out.mp4"], ["plot", "-o", "out.png"]])
def test_without_the_extra_the_message_says_what_to_install(tmp_path, still_pair, monkeypatch, capsys, command):
    for name in ("PIL", "PIL.Image", "matplotlib", "imageio_ffmpeg"):
        monkeypatch.setitem(sys.modules, name, None)  # importing any of them now raises ImportError
    name, flag, out = command
    assert main([name, still_pair, flag, str(tmp_path / out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert 'pip install ".[plot]"' in err and "error:" in err
    assert "Traceback" not in err
    assert not (tmp_path / out).exists()


@pytest.mark.parametrize("extra, message", [
    (["-o", "OUT.avi"], "cannot tell what to write"),
    (["-o", "OUT.mp4", "--frame", "0.1"], "--frame 0.1 draws one picture"),
    (["-o", "OUT.png", "--frame", "9"], "outside the run"),
    (["-o", "OUT.png", "--viewport", "1", "0", "0", "1"], "is empty"),
    (["-o", "NOWHERE/OUT.png"], "does not exist"),
])
def test_render_mistakes_get_one_line_and_status_2(tmp_path, still_pair, capsys, extra, message, monkeypatch):
    pytest.importorskip("PIL")
    monkeypatch.chdir(tmp_path)
    assert main(["render", still_pair, *extra, "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert message in err and err.startswith("error: ")


def test_a_bad_size_is_an_argument_error(still_pair, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["render", still_pair, "-o", "x.png", "--size", "big"])
    assert exit_info.value.code == 2
    assert "WIDTHxHEIGHT" in capsys.readouterr().err


def test_a_missing_scene_is_status_2(tmp_path, capsys):
    assert main(["render", str(tmp_path / "none.xml"), "-o", str(tmp_path / "x.html")]) == 2
    assert "no such scene file" in capsys.readouterr().err


def test_a_blow_up_still_writes_what_was_recorded_and_exits_3(tmp_path, capsys):
    scene = tmp_path / "stiff.xml"
    scene.write_text(scene_text('<particle m="1" px="0" py="0" vx="0" vy="0" fixed="0"/>',
                                '<particle m="1" px="1.5" py="0" vx="0" vy="0" fixed="0"/>',
                                '<edge i="0" j="1"/>', '<springforce edge="0" k="1e6" l0="1"/>',
                                integrator="explicit-euler", dt=0.1, duration=100))
    out = tmp_path / "stiff.html"
    assert main(["render", str(scene), "-o", str(out), "--no-progress"]) == 3
    assert out.exists() and "finite" in capsys.readouterr().err


def test_plot_writes_a_png(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / "energy.png"
    assert main(["plot", str(SUN_EARTH), "-o", str(out), "--duration", "0.3", "--no-progress"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert "explicit-euler, symplectic-euler and orbits" in capsys.readouterr().out  # two bodies: orbits by default


def test_plot_several_integrators_without_orbits(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / "energy.svg"
    assert main(["plot", str(FOUNTAIN), "-o", str(out), "--duration", "0.5", "--no-progress",
                 "--integrators", "explicit-euler", "symplectic-euler"]) == 0
    assert out.read_text().lstrip().startswith("<?xml")
    assert capsys.readouterr().out.strip().endswith("explicit-euler, symplectic-euler")
