"""grader.report.html and grader.oracle.step_trace: one offline page, plots of failing scenes, hidden ones residuals only."""
import base64
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from massspring.reference.cli import main
from massspring.grader.report.html import html_page, write_html
from massspring.grader.runner import grade, reference_runs
from massspring.grader.worker.submission import load_submission

from tests.conftest import SUBMISSIONS
from tests.grader.conftest import REPO
from tests.render._png import read_png
from tests.render.test_html_player import find_chromium


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """spring_sign_flipped's SpringForce on SpringTests/test00symplectic, once public and once
    as a hidden copy (same bytes, so the same states: the page must show them only once)."""
    scenes = tmp_path_factory.mktemp("html-scenes")
    text = (REPO / "assets/SpringTests/test00symplectic.xml").read_text()
    for name in ("SpringTests/test00symplectic.xml", "Hidden/test90symplectic.xml"):
        (scenes / name).parent.mkdir(parents=True, exist_ok=True)
        (scenes / name).write_text(text)
    runs, _ = reference_runs(scenes, hidden=lambda p: "Hidden" in str(p))
    return grade(load_submission(SUBMISSIONS / "spring_sign_flipped"), runs, free_run=False,
                 components=("SpringForce",))


def scene(report, name):
    return next(r for r in report.results if r.name == f"scene {name}")


def sections(page: str) -> dict:
    return {s.split(" <span")[0]: s for s in page.split("<div class='scene'><h3>")[1:]}


def test_the_trace_holds_the_first_wrong_step_worked_out_by_hand(report):
    # particle 1 (m = 1) at x = 1.5 on a spring k = 10, l0 = 1 to a fixed anchor at 0: the
    # force is -k (l - l0) = -5, so after one symplectic step of dt = 0.01 v = -0.05 and
    # x = 1.5 - 0.0005. The flipped sign gives v = +0.05: residuals 0.1 and dt * 0.1 = 0.001.
    trace = scene(report, "SpringTests/test00symplectic").info["trace"]
    assert trace["first_wrong"] == 1 and trace["particle"] == 1 and not trace["hidden"]
    assert trace["res_v"][0] == pytest.approx(0.1) and trace["res_x"][0] == pytest.approx(0.001)
    state = trace["state"]
    np.testing.assert_allclose(state["start_x"], [1.5, 0])
    np.testing.assert_allclose(state["expected_v"], [-0.05, 0], atol=1e-15)
    np.testing.assert_allclose(state["got_v"], [0.05, 0], atol=1e-15)
    np.testing.assert_allclose(state["expected_x"], [1.4995, 0], atol=1e-15)
    assert trace["frames"][0] == 0 and trace["reference_path"][0] == pytest.approx([1.5, 0])


def test_a_hidden_scene_keeps_residuals_only(report):
    trace = scene(report, "Hidden/test90symplectic").info["trace"]
    assert trace["hidden"] and trace["first_wrong"] == 1 and trace["res_v"][0] == pytest.approx(0.1)
    assert not {"state", "reference_path", "candidate_steps", "particle"} & set(trace)
    assert all("trace" not in r.info for r in report.results if r.outcome.passed)


def test_the_page_is_self_contained_with_plots_for_public_and_residuals_for_hidden(report):
    pytest.importorskip("matplotlib")
    page = html_page(report)
    assert page.startswith("<!doctype html>") and "://" not in page  # nothing to fetch
    assert not re.search(r"<(script|link|iframe)\b", page)
    images = re.findall(r"<img alt='([^']*)' src='data:image/png;base64,([^']*)'>", page)
    assert all(base64.b64decode(data).startswith(b"\x89PNG\r\n\x1a\n") for _, data in images)
    by_scene = sections(page)
    public, hidden = by_scene["SpringTests/test00symplectic"], by_scene["Hidden/test90symplectic"]
    assert "alt='residual per step, and the trajectory around the first wrong step'" in public
    assert "1.4995" in public and "expected after it" in public
    assert "alt='residual per step'" in hidden and "trajectory" not in hidden
    assert "1.4995" not in hidden and "1.5005" not in hidden and "only its residuals" in hidden
    assert "<td>SpringForce</td>" in page and "check_hookes_law" in page
    assert page.count("not graded") == 3  # only SpringForce was graded here


def test_without_matplotlib_the_page_is_text_only_and_says_so(report, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib now fails
    page = html_page(report)
    assert "Text only: the plots need matplotlib" in page and "<img" not in page
    assert "expected after it" in sections(page)["SpringTests/test00symplectic"]  # the state table stays


def test_grade_html_writes_the_page(tmp_path, capsys):
    scenes = tmp_path / "scenes" / "SpringTests"
    scenes.mkdir(parents=True)
    (scenes / "test00symplectic.xml").write_text((REPO / "assets/SpringTests/test00symplectic.xml").read_text())
    out = tmp_path / "report.html"
    assert main(["grade", str(SUBMISSIONS / "spring_sign_flipped"), "--scenes", str(scenes.parent),
                 "--no-free-run", "--html", str(out)]) == 0
    assert "SpringTests/test00symplectic" in out.read_text() and "Total 74.62 / 100" in capsys.readouterr().out


def test_the_page_renders_in_headless_chromium(report, tmp_path):
    pytest.importorskip("matplotlib")
    browser = find_chromium()
    if browser is None:
        pytest.skip("no chromium on PATH (.ci/install-chromium installs Debian's package)")
    page = tmp_path / "report.html"
    write_html(report, page)
    png = tmp_path / "report.png"
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--hide-scrollbars", "--force-device-scale-factor=1", f"--user-data-dir={tmp_path / 'profile'}",
               f"--screenshot={png}", "--window-size=900,2600", page.as_uri()]
    done = subprocess.run(command, capture_output=True, text=True, timeout=90, env={**os.environ, "HOME": str(tmp_path)})
    assert png.exists(), f"chromium wrote no screenshot (exit {done.returncode}): {done.stderr[-2000:]}"
    pixels = read_png(png)[..., :3].astype(int)
    # the red FAIL marks and the plots' red tolerance lines are drawn, the plots' blue reference path too
    red = (pixels[..., 0] > 140) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)
    blue = (pixels[..., 2] > 130) & (pixels[..., 0] < 80)
    assert red.sum() > 200 and blue.sum() > 200
    rows = np.flatnonzero((pixels < 200).any(axis=(1, 2)))
    assert rows.max() > 1000  # the page goes on past the table: the scene sections are laid out
