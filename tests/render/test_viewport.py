"""reference.render.viewport: fitting the whole run, keeping discs round, world to pixels."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.render.recording import frame_times, record
from massspring.reference.render.viewport import MARGIN, Viewport, ViewportError, fit

from ._helpers import particle, settings_of, spec_of


def test_fit_holds_every_disc_of_the_whole_run():
    # a particle of radius 0.5 gliding from x = 0 to x = 4 while a fixed one of radius 0.25 sits at (0, 1)
    spec = spec_of(particle(px=0, py=0, vx=1, radius=0.5), particle(px=0, py=1, fixed=1, radius=0.25), duration=4.0)
    view = fit(record(spec, settings_of(spec), frame_times(4.0, 10)))
    width, height = 4 + 2 * 0.5, 0.5 + 1 + 0.25
    assert view.xmin == pytest.approx(-0.5 - MARGIN * width)
    assert view.xmax == pytest.approx(4.5 + MARGIN * width)
    assert view.ymin == pytest.approx(-0.5 - MARGIN * height)
    assert view.ymax == pytest.approx(1.25 + MARGIN * height)


def test_fit_includes_particle_paths():
    spec = spec_of(particle(px=0, py=0, vx=1, radius=0.01), '<particlepath i="0" duration="10" r="0" g="0" b="0"/>',
                   duration=2.0)
    view = fit(record(spec, settings_of(spec), frame_times(2.0, 30)))
    assert view.xmin < 0 and view.xmax > 2


def test_with_aspect_grows_about_the_centre_to_the_picture_shape():
    view = Viewport(0, 2, 0, 1).with_aspect(400, 400)
    assert (view.xmin, view.xmax, view.ymin, view.ymax) == pytest.approx((0, 2, -0.5, 1.5))
    wide = Viewport(0, 1, 0, 1).with_aspect(200, 100)
    assert (wide.xmin, wide.xmax, wide.ymin, wide.ymax) == pytest.approx((-0.5, 1.5, 0, 1))


def test_to_pixels_maps_corners_and_flips_y():
    view = Viewport(-2, 2, -1, 1)
    corners = np.array([[-2, 1], [2, -1], [0, 0]])
    np.testing.assert_allclose(view.to_pixels(corners, 200), [[0, 0], [200, 100], [100, 50]])
    assert view.scale(200) == 50


@pytest.mark.parametrize("bounds", [(1, 1, 0, 1), (0, 1, 2, 0), (0, float("nan"), 0, 1)])
def test_an_empty_or_non_finite_viewport_is_refused(bounds):
    with pytest.raises(ViewportError, match="viewport"):
        Viewport(*bounds)
