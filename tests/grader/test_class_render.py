"""grader.report.class_render: one self-contained page (and its Markdown twin), drawn in headless Chromium."""
import os
import re
import subprocess
from html.parser import HTMLParser

import pytest

from massspring.grader.instructor import class_report
from massspring.grader.report.class_render import markdown, page
from tests.render._png import read_png
from tests.render.test_html_player import find_chromium

from .synthetic_class import CRASH, NO_MASS, OVER_L, WRONG_SIGN, Synthetic, write_class

BAR = (0x2c, 0x7f, 0xb8)  # .bar fill in the page's CSS


@pytest.fixture
def report(tmp_path):
    students = [Synthetic(f"w{i}", [WRONG_SIGN]) for i in range(6)] + [Synthetic(f"g{i}", [OVER_L]) for i in range(3)]
    students += [Synthetic("m0", [NO_MASS]), Synthetic("c0", [CRASH], status="crashed"),
                 Synthetic("<img src=x onerror=alert(1)>", [WRONG_SIGN])] + [Synthetic(f"ok{i}") for i in range(5)]
    return class_report.build(write_class(tmp_path / "out", students))


class Tags(HTMLParser):
    def __init__(self):
        super().__init__()
        self.open, self.seen = [], []

    def handle_starttag(self, tag, attrs):
        self.seen.append((tag, dict(attrs)))
        if tag not in ("meta", "br"):  # <x/> comes as a start and an end
            self.open.append(tag)

    def handle_endtag(self, tag):
        assert self.open and self.open[-1] == tag, f"</{tag}> closes <{self.open[-1] if self.open else None}>"
        self.open.pop()


def test_the_page_is_self_contained_and_well_formed(report):
    text = page(report)
    assert text.startswith("<!doctype html>") and "://" not in text  # nothing to fetch
    tags = Tags()
    tags.feed(text)
    assert tags.open == []
    names = [t for t, _ in tags.seen]
    assert "script" not in names and not any("src" in a or "href" in a for _, a in tags.seen)
    assert names.count("svg") == 5  # a histogram for the total and each part
    assert "&lt;img src=x onerror=alert(1)&gt;" in text and "<img" not in text  # an identifier is text, never markup


def test_markdown_has_the_same_sections(report):
    md = markdown(report)
    for heading in ("## Scores", "## Status", "## Failing checks", "## Failing scenes", "## Students with the same",
                    "## Slowest submissions"):
        assert heading in md
    assert "1. **SpringForce.check_hookes_law**: 7 student(s)" in md
    assert re.search(r"1\. \*\*7 student\(s\)\*\*", md)


def test_the_page_renders_in_headless_chromium(report, tmp_path):
    browser = find_chromium()
    if browser is None:
        pytest.skip("no chromium on PATH (.ci/install-chromium installs Debian's package)")
    html = tmp_path / "class-report.html"
    html.write_text(page(report), encoding="utf-8")
    png = tmp_path / "class-report.png"
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-sync",
               "--disable-background-networking", "--disable-component-update", "--hide-scrollbars",
               "--force-device-scale-factor=1", f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={png}",
               "--window-size=1100,1400", html.as_uri()]
    done = subprocess.run(command, capture_output=True, text=True, timeout=90, env={**os.environ, "HOME": str(tmp_path)})
    assert png.exists(), f"chromium wrote no screenshot (exit {done.returncode}): {done.stderr[-2000:]}"
    pixels = read_png(png)[..., :3].astype(int)
    bars = (abs(pixels - BAR) <= 2).all(axis=-1)
    # the total's histogram: 6 + 1 students at 65, 3 at 75, 1 at 70, 1 at 90, 5 at 100 -> several bars of height
    assert bars.sum() > 2000, "no histogram bars were drawn"
    ys, xs = bars.nonzero()
    assert xs.max() - xs.min() > 250  # bars side by side, not one blob
