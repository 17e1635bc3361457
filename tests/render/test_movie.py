"""reference.render.movie: output kinds, MP4 through imageio-ffmpeg, GIF, PNG and numbered PNGs."""
from __future__ import annotations

import sys

import numpy as np
import pytest

from massspring.reference.render.errors import RenderError
from massspring.reference.render.movie import check_writable, gif_durations, mp4_or_fallback, output_kind

from ._helpers import RED, close


@pytest.mark.parametrize("name, kind", [("a.mp4", "mp4"), ("A.MP4", "mp4"), ("a.gif", "gif"), ("a.png", "png"),
                                        ("a.html", "html"), ("a.htm", "html"), ("frames/", "folder")])
def test_output_kind_comes_from_the_name(name, kind):
    assert output_kind(name) == kind


def test_an_existing_folder_is_a_folder(tmp_path):
    assert output_kind(str(tmp_path)) == "folder"


@pytest.mark.parametrize("name", ["movie.avi", "movie"])
def test_an_unknown_kind_says_what_is_expected(name):
    with pytest.raises(RenderError, match=r"OUT\.mp4, OUT\.gif, OUT\.png, OUT\.html"):
        output_kind(name)


def test_an_output_in_a_missing_folder_is_refused_before_rendering(tmp_path):
    with pytest.raises(RenderError, match="does not exist"):
        check_writable(str(tmp_path / "nowhere" / "a.mp4"), "mp4")
    check_writable(str(tmp_path / "new" / "frames") + "/", "folder")  # a folder output is created
    assert (tmp_path / "new" / "frames").is_dir()


def test_gif_delays_keep_the_frame_rate_on_average():
    delays = gif_durations(300, 30)
    assert set(delays) == {30, 40} and sum(delays) == 10_000  # 300 frames at 30 fps: 10 s
    assert gif_durations(4, 20) == [50, 50, 50, 50]
    assert min(gif_durations(10, 500)) == 20  # never faster than viewers honour


def frames(count=6, size=(64, 48)):
    from PIL import Image

    out = []
    for k in range(count):
        image = Image.new("RGB", size, (255, 255, 255))
        image.paste(RED, (8 * k, 10, 8 * k + 8, 30))  # a red block moving right
        out.append(image)
    return out


def test_write_gif_keeps_every_frame_and_its_delay(tmp_path):
    Image = pytest.importorskip("PIL.Image")
    from massspring.reference.render.movie import write_gif

    path = tmp_path / "m.gif"
    write_gif(frames(), str(path), fps=20)
    with Image.open(path) as gif:
        assert gif.n_frames == 6 and gif.info["loop"] == 0
        seen = []
        for k in range(6):
            gif.seek(k)
            assert gif.info["duration"] == 50
            seen.append(close(gif.convert("RGB").getpixel((8 * k + 4, 20)), RED, tolerance=8))
        assert all(seen)


def test_write_mp4_uses_the_bundled_ffmpeg(tmp_path):
    ffmpeg = pytest.importorskip("imageio_ffmpeg")
    pytest.importorskip("PIL")
    from massspring.reference.render.movie import write_mp4

    path = tmp_path / "m.mp4"
    write_mp4(frames(12), str(path), fps=12, size=(64, 48))
    count, seconds = ffmpeg.count_frames_and_secs(str(path))
    assert count == 12 and seconds == pytest.approx(1.0, abs=0.1)
    reader = ffmpeg.read_frames(str(path))
    meta = next(reader)
    assert tuple(meta["size"]) == (64, 48)
    first = np.frombuffer(next(reader), np.uint8).reshape(48, 64, 3)
    reader.close()
    assert close(first[20, 4], RED, tolerance=40) and close(first[20, 40], (255, 255, 255), tolerance=40)


def test_write_folder_numbers_the_pngs(tmp_path):
    Image = pytest.importorskip("PIL.Image")
    from massspring.reference.render.movie import write_folder

    assert write_folder(frames(3), str(tmp_path)) == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame_00000.png", "frame_00001.png", "frame_00002.png"]
    with Image.open(tmp_path / "frame_00002.png") as png:
        assert close(png.convert("RGB").getpixel((20, 20)), RED)


def test_mp4_falls_back_to_gif_without_imageio_ffmpeg(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # importing it now raises ImportError
    assert mp4_or_fallback("out/movie.mp4") == ("gif", "out/movie.gif")
    message = capsys.readouterr().err
    assert "imageio-ffmpeg is not installed" in message and 'pip install ".[plot]"' in message
