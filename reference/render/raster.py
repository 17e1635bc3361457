"""Draw one frame of a recording with Pillow, the way FOSSSim shows a scene.

Back to front: the background colour, particle paths (the last ``duration`` seconds of a
particle's positions, in the path's colour), edges as lines of width 2 * radius, particles as
discs of their radius, and a time readout. Sizes are world units, so the picture scales with
the viewport; nothing is drawn thinner than about a pixel. Anti-aliasing is by supersampling:
the frame is drawn ``supersample`` times larger and reduced with a box filter.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.render.extras import require
from massspring.reference.render.viewport import Viewport

SUPERSAMPLE = 3
MIN_RADIUS_PX = 1.0  # smallest disc radius drawn, in output pixels
MIN_WIDTH_PX = 1.0  # thinnest edge drawn
TRAIL_WIDTH_PX = 1.5
FONT_SIZE_PX = 15


def _rgb(color) -> tuple[int, int, int]:
    return tuple(int(round(255 * min(max(float(c), 0.0), 1.0))) for c in color)


def _rgb_rows(colors: np.ndarray) -> list[tuple[int, int, int]]:
    rows = np.rint(255 * np.clip(np.asarray(colors, dtype=np.float64), 0.0, 1.0)).astype(int)
    return [tuple(row) for row in rows.tolist()]


def readout_color(background) -> tuple[int, int, int]:
    """Black on a light background, light grey on a dark one."""
    r, g, b = background
    return (20, 20, 20) if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else (230, 230, 230)


class Painter:
    """Draws frames of one recording at one size; reuses what does not change between frames."""

    def __init__(self, recording, viewport: Viewport, size: tuple[int, int], supersample: int = SUPERSAMPLE,
                 show_time: bool = True):
        self.Image = require("PIL.Image", "drawing pictures")
        self.ImageDraw = require("PIL.ImageDraw", "drawing pictures")
        self.rec, self.size, self.ss, self.show_time = recording, size, max(1, int(supersample)), show_time
        self.viewport = viewport.with_aspect(*size)
        spec = recording.spec
        self.big = (size[0] * self.ss, size[1] * self.ss)
        scale = self.viewport.scale(self.big[0])
        self.background = _rgb(spec.background_color)
        self.radius = np.maximum(spec.particle_radius * scale, MIN_RADIUS_PX * self.ss).tolist()
        self.edge_width = np.maximum(np.rint(2 * spec.edge_radius * scale), MIN_WIDTH_PX * self.ss).astype(int).tolist()
        self.edges = spec.edges.tolist()
        self.trail_width = max(1, int(round(TRAIL_WIDTH_PX * self.ss)))
        self.paths = [(list(recording.trail_particles).index(p.particle), p.duration, _rgb(p.color))
                      for p in spec.particle_paths]
        self._colors: dict[int, list] = {}  # id(array) -> RGB rows, for arrays shared by frames
        self.trail_px = self.viewport.to_pixels(recording.trail_x, self.big[0])
        self.font = self._font() if show_time else None

    def _font(self):
        ImageFont = require("PIL.ImageFont", "drawing pictures")
        try:
            return ImageFont.load_default(size=FONT_SIZE_PX)
        except TypeError:  # Pillow < 10.1: the fixed bitmap font
            return ImageFont.load_default()

    def _rows(self, colors: np.ndarray) -> list:
        key = id(colors)  # the recording keeps every array alive, so ids are not reused
        if key not in self._colors:
            self._colors[key] = _rgb_rows(colors)
        return self._colors[key]

    def frame(self, k: int):
        """Frame ``k`` as an RGB PIL image of the painter's size."""
        rec = self.rec
        image = self.Image.new("RGB", self.big, self.background)
        draw = self.ImageDraw.Draw(image)
        to_px = self.viewport.to_pixels
        t = rec.t[k]
        if self.paths:
            trail_px = self.trail_px
            current = to_px(rec.x[k][rec.trail_particles], self.big[0])
            for column, duration, color in self.paths:
                shown = (rec.trail_t >= t - duration - 1e-12) & (rec.trail_t <= t + 1e-12)
                points = [*map(tuple, trail_px[shown, column].tolist()), tuple(current[column].tolist())]
                if len(points) > 1:
                    draw.line(points, fill=color, width=self.trail_width, joint="curve")
        p = to_px(rec.x[k], self.big[0]).tolist()
        line, ellipse = draw.line, draw.ellipse
        for (i, j), width, color in zip(self.edges, self.edge_width, self._rows(rec.edge_color[k])):
            line((*p[i], *p[j]), fill=color, width=width)
        for (px, py), r, color in zip(p, self.radius, self._rows(rec.particle_color[k])):
            ellipse((px - r, py - r, px + r, py + r), fill=color)
        if self.ss > 1:
            image = image.reduce(self.ss)
        if self.show_time:
            self.ImageDraw.Draw(image).text((8, 6), f"t = {t:.2f} s", fill=readout_color(self.rec.spec.background_color),
                                            font=self.font)
        return image


def draw_frame(recording, k: int, viewport: Viewport, size: tuple[int, int], **options):
    """One frame as a PIL image (a convenience for a single picture)."""
    return Painter(recording, viewport, size, **options).frame(k)
