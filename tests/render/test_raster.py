"""reference.render.raster: discs, edges, background, paths and the time readout, by their pixels."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("PIL")

from massspring.reference.render.raster import Painter, readout_color  # noqa: E402
from massspring.reference.render.recording import frame_times, record  # noqa: E402
from massspring.reference.render.viewport import Viewport  # noqa: E402

from ._helpers import BACKGROUND, BLUE, GREEN, RED, STILL_PAIR, close, particle, settings_of, spec_of  # noqa: E402

VIEW = Viewport(-2, 2, -1, 1)  # 50 px per world unit at 200 x 100
SIZE = (200, 100)


def still_pair_frame(**options):
    spec = spec_of(*STILL_PAIR, duration=0.1)
    rec = record(spec, settings_of(spec), frame_times(0.1, 10))
    return Painter(rec, VIEW, SIZE, **options).frame(0)


def test_a_particle_is_a_disc_of_its_colour_and_radius():
    image = still_pair_frame(show_time=False)
    assert image.size == SIZE and image.mode == "RGB"
    # red: centre (50, 50), radius 0.3 world = 15 px; green: (150, 50), radius 10 px
    assert close(image.getpixel((50, 50)), RED)
    assert close(image.getpixel((50 - 12, 50)), RED) and close(image.getpixel((50, 50 + 12)), RED)
    assert close(image.getpixel((50, 50 - 19)), BACKGROUND)
    assert close(image.getpixel((150, 50)), GREEN)
    assert close(image.getpixel((150 + 8, 50)), GREEN)
    assert close(image.getpixel((150 + 13, 50)), BACKGROUND)


def test_an_edge_is_a_thick_line_of_its_colour_between_its_ends():
    image = still_pair_frame(show_time=False)
    # edge radius 0.1 world: a line 10 px wide along y = 50 from x = 50 to x = 150
    for x in (80, 100, 130):
        assert close(image.getpixel((x, 50)), BLUE)
        assert close(image.getpixel((x, 53)), BLUE)
        assert close(image.getpixel((x, 58)), BACKGROUND)


def test_the_background_colour_fills_the_rest():
    image = still_pair_frame(show_time=False)
    for xy in [(2, 2), (197, 97), (100, 20), (100, 85), (5, 50)]:
        assert close(image.getpixel(xy), BACKGROUND)


def test_discs_are_anti_aliased():
    image = still_pair_frame(show_time=False)
    pixels = np.asarray(image, dtype=int)
    diagonal = [pixels[50 - d, 50 + d, 0] for d in range(8, 14)]  # red channel across the rim at 45 degrees
    assert any(60 < value < 230 for value in diagonal)  # partly covered pixels: neither red nor background


def test_the_time_readout_is_drawn_in_the_top_left_corner():
    with_time = np.asarray(still_pair_frame(), dtype=int)
    without = np.asarray(still_pair_frame(show_time=False), dtype=int)
    corner = np.abs(with_time[:25, :80] - without[:25, :80]).sum(axis=2)
    assert (corner > 60).sum() > 20  # text pixels
    assert (np.abs(with_time[30:] - without[30:]) == 0).all()  # nothing else changes
    assert readout_color((1, 1, 1)) == (20, 20, 20) and readout_color((0, 0, 0)) == (230, 230, 230)


def test_a_particle_path_trails_behind_in_its_colour_for_its_duration():
    # a particle gliding right at 1 unit/s from x = -1.5 with a 1 s magenta path; at t = 2 it is at x = 0.5,
    # so the path covers x from -0.5 to 0.5, and nothing is drawn at x = -1.2 (older than 1 s)
    spec = spec_of(particle(px=-1.5, py=0, vx=1, radius=0.05), '<particlepath i="0" duration="1" r="1" g="0" b="1"/>',
                   '<backgroundcolor r="1" g="1" b="1"/>', duration=2.0, dt=0.001)
    rec = record(spec, settings_of(spec), frame_times(2.0, 10))
    image = Painter(rec, VIEW, SIZE, show_time=False).frame(rec.frames - 1)
    magenta = (255, 0, 255)
    pixels = np.asarray(image, dtype=int)
    def near_magenta(x):  # the 1.5 px line covers at least one pixel of the column, partly
        column = pixels[47:54, x]
        return (np.abs(column - magenta).sum(axis=1) < 200).any()
    assert near_magenta(100 - 20) and near_magenta(100)  # x = -0.4 and x = 0.0 (pixels 80, 100)
    assert not near_magenta(100 - 40)  # x = -0.8: more than 1 s ago
    assert not near_magenta(100 + 40)  # x = 0.8: not yet


def test_colours_follow_the_recording_frame_by_frame():
    spec = spec_of(*STILL_PAIR, duration=0.1)
    rec = record(spec, settings_of(spec), frame_times(0.1, 10))
    recoloured = rec.particle_color[0].copy()
    recoloured[0] = (1.0, 1.0, 0.0)
    rec.particle_color[-1] = recoloured
    painter = Painter(rec, VIEW, SIZE, show_time=False)
    assert close(painter.frame(0).getpixel((50, 50)), RED)
    assert close(painter.frame(rec.frames - 1).getpixel((50, 50)), (255, 255, 0))


def test_tiny_particles_stay_visible():
    spec = spec_of(particle(px=0, py=0, radius=1e-6), '<particlecolor i="0" r="0" g="0" b="0"/>', duration=0.1)
    rec = record(spec, settings_of(spec), frame_times(0.1, 10))
    pixels = np.asarray(Painter(rec, VIEW, SIZE, show_time=False).frame(0), dtype=int)
    assert pixels[48:53, 98:103].sum(axis=2).min() < 400  # clearly darker than the white background (765)
