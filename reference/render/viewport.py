"""The rectangle of the world a picture shows, and the mapping from world to pixels.

World y points up, pixel y points down. The scale is the same along x and y, so discs stay
round: a viewport whose shape differs from the picture's is widened (or heightened) about
its centre until it has the picture's aspect ratio.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from massspring.reference.render.errors import RenderError

MARGIN = 0.04  # fraction of the fitted size added on every side
MIN_EXTENT = 1e-6  # a viewport is at least this wide (world units), so a lone particle still shows


class ViewportError(RenderError):
    """A viewport that cannot be shown; the message says why."""


@dataclass(frozen=True)
class Viewport:
    xmin: float
    xmax: float
    ymin: float
    ymax: float

    def __post_init__(self):
        values = (self.xmin, self.xmax, self.ymin, self.ymax)
        if not all(np.isfinite(values)):
            raise ViewportError(f"viewport {values} has a non-finite bound")
        if not (self.xmin < self.xmax and self.ymin < self.ymax):
            raise ViewportError(f"viewport x {self.xmin:g}..{self.xmax:g}, y {self.ymin:g}..{self.ymax:g} is empty; "
                                "expected xmin < xmax and ymin < ymax")

    @property
    def width(self) -> float:
        return self.xmax - self.xmin

    @property
    def height(self) -> float:
        return self.ymax - self.ymin

    def with_aspect(self, width_px: int, height_px: int) -> "Viewport":
        """This viewport grown about its centre to the picture's aspect ratio."""
        aspect = width_px / height_px
        cx, cy = (self.xmin + self.xmax) / 2, (self.ymin + self.ymax) / 2
        w, h = self.width, self.height
        if w / h < aspect:
            w = h * aspect
        else:
            h = w / aspect
        return Viewport(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2)

    def scale(self, width_px: int) -> float:
        """Pixels per world unit (the viewport must already have the picture's aspect)."""
        return width_px / self.width

    def to_pixels(self, xy: np.ndarray, width_px: int) -> np.ndarray:
        """World points (..., 2) to pixel coordinates (..., 2), origin at the top-left corner."""
        s = self.scale(width_px)
        out = np.empty(np.shape(xy), dtype=np.float64)
        out[..., 0] = (xy[..., 0] - self.xmin) * s
        out[..., 1] = (self.ymax - xy[..., 1]) * s
        return out


def fit(recording, margin: float = MARGIN) -> Viewport:
    """The smallest rectangle holding every particle disc and trail of the whole run, plus a margin."""
    spec = recording.spec
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    if recording.frames and spec.num_particles:
        r = spec.particle_radius[None, :, None]
        lo = np.minimum(lo, (recording.x - r).min(axis=(0, 1)))
        hi = np.maximum(hi, (recording.x + r).max(axis=(0, 1)))
    if recording.trail_x.size:
        lo = np.minimum(lo, recording.trail_x.min(axis=(0, 1)))
        hi = np.maximum(hi, recording.trail_x.max(axis=(0, 1)))
    if not np.isfinite(lo).all():  # nothing to show
        lo, hi = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    size = np.maximum(hi - lo, MIN_EXTENT)
    centre = (lo + hi) / 2
    half = size * (0.5 + margin)
    return Viewport(centre[0] - half[0], centre[0] + half[0], centre[1] - half[1], centre[1] + half[1])
