"""One self-contained HTML file that plays a recording in a browser (no network, no Pillow).

The trajectory is embedded as base64 little-endian float32 (positions of every frame, and
the finer samples of particle paths); colours as base64 RGB bytes, once, plus a new set for
each frame where a script changed them. The page itself is ``player_template.PAGE``.
"""
from __future__ import annotations

import base64
import html
import json
import os

import numpy as np

from massspring.reference.render.player_template import PAGE
from massspring.reference.render.errors import RenderError
from massspring.reference.render.raster import readout_color
from massspring.reference.render.viewport import Viewport


def _b64(array: np.ndarray, dtype: str) -> str:
    if dtype == "<f4":  # a run that blew up may hold values beyond float32; they are off-screen anyway
        limit = float(np.finfo(np.float32).max)
        array = np.clip(array, -limit, limit)
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def _rgb_bytes(colors: np.ndarray) -> np.ndarray:
    return np.rint(255 * np.clip(colors, 0.0, 1.0)).astype(np.uint8)


def _color_keys(per_frame: list[np.ndarray]) -> list[list]:
    """[[frame, base64 RGB]] for the first frame and each frame whose colours are a new array."""
    keys, previous = [], None
    for k, colors in enumerate(per_frame):
        if colors is not previous:
            keys.append([k, _b64(_rgb_bytes(colors), "u1")])
            previous = colors
    return keys or [[0, ""]]


def _css(color) -> str:
    r, g, b = (int(round(255 * min(max(float(c), 0.0), 1.0))) for c in color)
    return f"rgb({r},{g},{b})"


def player_data(recording, viewport: Viewport, size: tuple[int, int], fps: float) -> dict:
    """What the page needs, as JSON-ready values."""
    spec = recording.spec
    shown = viewport.with_aspect(*size)
    columns = {int(p): c for c, p in enumerate(recording.trail_particles)}
    return {
        "title": os.path.basename(spec.path),
        "description": spec.description,
        "frames": int(recording.frames),
        "particles": int(spec.num_particles),
        "fps": float(fps),
        "size": [int(size[0]), int(size[1])],
        "viewport": [shown.xmin, shown.xmax, shown.ymin, shown.ymax],
        "background": _css(spec.background_color),
        "readout": "rgb({},{},{})".format(*readout_color(spec.background_color)),
        "t": _b64(recording.t, "<f4"),
        "x": _b64(recording.x, "<f4"),
        "radius": [round(float(r), 6) for r in spec.particle_radius],
        "edges": [int(i) for i in spec.edges.ravel()],
        "edge_radius": [round(float(r), 6) for r in spec.edge_radius],
        "particle_color": _color_keys(recording.particle_color),
        "edge_color": _color_keys(recording.edge_color),
        "trail_particles": [int(p) for p in recording.trail_particles],
        "trail_t": _b64(recording.trail_t, "<f4"),
        "trail_x": _b64(recording.trail_x, "<f4"),
        "paths": [{"column": columns[p.particle], "duration": float(p.duration), "color": _css(p.color)}
                  for p in spec.particle_paths],
        "blow_up": recording.blow_up or "",
    }


def page(recording, viewport: Viewport, size: tuple[int, int], fps: float) -> str:
    data = player_data(recording, viewport, size, fps)
    text = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return (PAGE.replace("__TITLE__", html.escape(f"massspring: {data['title']}"))
                .replace("__WIDTH__", str(size[0])).replace("__HEIGHT__", str(size[1]))
                .replace("__DATA__", text))


def write_player(recording, viewport: Viewport, size: tuple[int, int], fps: float, path: str) -> int:
    """Write the page; returns its size in bytes."""
    text = page(recording, viewport, size, fps)
    try:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as exc:
        raise RenderError(f"{path}: cannot write the player ({exc.strerror})") from None
    return len(text.encode("utf-8"))
