"""reference.render.html_player: one self-contained page; played in headless Chromium when there is one."""
from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from massspring.reference.render.html_player import page, player_data
from massspring.reference.render.recording import frame_times, record
from massspring.reference.render.viewport import Viewport

from ._helpers import particle, settings_of, spec_of
from ._png import read_png

VIEW = Viewport(-0.5, 3.5, -1.5, 1.5)  # 80 px per unit at 320 x 240
SIZE = (320, 240)
# a big red disc gliding right at 1 unit/s for 3 s, on white
GLIDER = (particle(px=0, py=0, vx=1, radius=0.3), '<particlecolor i="0" r="1" g="0" b="0"/>',
          '<backgroundcolor r="1" g="1" b="1"/>')


def glider_recording(fps=30.0, duration=3.0, description=None):
    lines = GLIDER + ((f'<description text="{description}"/>',) if description else ())
    spec = spec_of(*lines, duration=duration)
    return record(spec, settings_of(spec), frame_times(duration, fps))


def embedded(text: str) -> dict:
    match = re.search(r'<script id="recording" type="application/json">(.*?)</script>', text, re.S)
    return json.loads(match.group(1))


def test_the_page_is_self_contained():
    text = page(glider_recording(), VIEW, SIZE, 30.0)
    assert text.startswith("<!doctype html>")
    assert not re.search(r"<(script|img|link|iframe)[^>]*\b(src|href)=", text)
    assert "://" not in text  # nothing to fetch: no URL at all
    assert 'id="play"' in text and 'id="step"' in text and 'id="slider"' in text and "<canvas" in text


def test_the_trajectory_is_embedded_as_float32():
    rec = glider_recording()
    data = embedded(page(rec, VIEW, SIZE, 30.0))
    x = np.frombuffer(base64.b64decode(data["x"]), "<f4").reshape(rec.frames, 1, 2)
    np.testing.assert_allclose(x, rec.x, rtol=1e-6, atol=1e-6)
    t = np.frombuffer(base64.b64decode(data["t"]), "<f4")
    np.testing.assert_allclose(t, rec.t, rtol=1e-6)
    assert data["frames"] == rec.frames == 91 and data["fps"] == 30.0 and data["size"] == [320, 240]
    assert data["viewport"] == pytest.approx([-0.5, 3.5, -1.5, 1.5])
    assert data["background"] == "rgb(255,255,255)"


def test_colours_are_embedded_once_unless_a_script_changes_them():
    rec = glider_recording()
    assert len(player_data(rec, VIEW, SIZE, 30.0)["particle_color"]) == 1
    changed = rec.particle_color[0].copy()
    changed[0] = (0, 0, 1)
    rec.particle_color[50:] = [changed] * (rec.frames - 50)
    keys = player_data(rec, VIEW, SIZE, 30.0)["particle_color"]
    assert [k for k, _ in keys] == [0, 50]
    assert list(base64.b64decode(keys[1][1])) == [0, 0, 255]


def test_text_from_the_scene_cannot_end_the_script():
    text = page(glider_recording(description="&lt;/script&gt;&lt;b&gt;"), VIEW, SIZE, 30.0)
    assert text.count("</script>") == 2  # the data block's and the player's own
    assert embedded(text)["description"] == "</script><b>"


def find_chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def screenshot(browser, html, png, tmp_path, budget_ms, fragment="#autoplay"):
    profile = tmp_path / f"profile-{budget_ms}-{fragment.strip('#').replace('=', '')}"
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--hide-scrollbars", "--force-device-scale-factor=1", f"--user-data-dir={profile}",
               f"--screenshot={png}", f"--window-size={SIZE[0]},{SIZE[1] + 120}",
               f"--virtual-time-budget={budget_ms}", html.as_uri() + fragment]
    done = subprocess.run(command, capture_output=True, text=True, timeout=90,
                          env={**os.environ, "HOME": str(tmp_path)})
    assert png.exists(), f"chromium wrote no screenshot (exit {done.returncode}): {done.stderr[-2000:]}"
    return png


def red_centre(png):
    pixels = read_png(png)[:SIZE[1], :SIZE[0], :3].astype(int)  # the canvas only
    red = (pixels[..., 0] > 200) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)
    assert red.sum() > 500, "the red disc is not on the canvas"
    ys, xs = np.nonzero(red)
    return xs.mean(), ys.mean()


def test_the_player_plays_in_headless_chromium(tmp_path):
    browser = find_chromium()
    if browser is None:
        pytest.skip("no chromium on PATH (.ci/install-chromium installs Debian's package)")
    html = tmp_path / "player.html"
    html.write_text(page(glider_recording(), VIEW, SIZE, 30.0), encoding="utf-8")
    early = red_centre(screenshot(browser, html, tmp_path / "early.png", tmp_path, 300))
    late = red_centre(screenshot(browser, html, tmp_path / "late.png", tmp_path, 2300))
    paused = red_centre(screenshot(browser, html, tmp_path / "paused.png", tmp_path, 2300, fragment=""))
    chosen = red_centre(screenshot(browser, html, tmp_path / "frame.png", tmp_path, 300, fragment="#frame=60"))
    # the disc starts at x = 0 world = pixel 40 and moves 80 px per simulated second
    assert paused[0] == pytest.approx(40, abs=3)  # without #autoplay the first frame stays
    assert chosen[0] == pytest.approx(40 + 80 * 2.0, abs=3)  # #frame=60 is t = 2 s
    assert late[0] - early[0] == pytest.approx(80 * 2.0, abs=40)  # about 2 s of play between the shots
    assert abs(late[1] - early[1]) < 2 and early[1] == pytest.approx(120, abs=3)
