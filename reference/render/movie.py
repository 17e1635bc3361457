"""Writing frames: MP4 through imageio-ffmpeg's bundled ffmpeg, GIF and PNG through Pillow.

The output's kind comes from its name: ``.mp4``, ``.gif``, ``.png`` (one picture), ``.html``
(the browser player, see ``html_player``) or a folder (a name ending in ``/`` or an existing
folder), which receives numbered PNGs ``frame_00000.png``, ... . Without imageio-ffmpeg an
``.mp4`` request writes a GIF beside it instead, and says so.
"""
from __future__ import annotations

import os
import sys
from typing import Iterable

import numpy as np

from massspring.reference.render.extras import available, require
from massspring.reference.render.errors import RenderError

KINDS = {".mp4": "mp4", ".gif": "gif", ".png": "png", ".html": "html", ".htm": "html"}
MP4_QUALITY = 7  # imageio-ffmpeg's 1..10 scale; 7 is x264's crf 15, crisp for flat colours


def output_kind(path: str) -> str:
    """'mp4', 'gif', 'png', 'html' or 'folder'; a RenderError for anything else."""
    if path.endswith(("/", os.sep)) or os.path.isdir(path):
        return "folder"
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in KINDS:
        raise RenderError(f"{path}: cannot tell what to write from {suffix or 'a name without a suffix'!r}; "
                          "expected OUT.mp4, OUT.gif, OUT.png, OUT.html or a folder ending in /")
    return KINDS[suffix]


def check_writable(path: str, kind: str) -> None:
    """Fail before a long render, not after it, when the output cannot be written."""
    folder = path if kind == "folder" else (os.path.dirname(os.path.abspath(path)) or ".")
    if kind == "folder":
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as exc:
            raise RenderError(f"{path}: cannot create the folder ({exc.strerror})") from None
    if not os.path.isdir(folder):
        raise RenderError(f"{path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise RenderError(f"{path}: the folder {folder} is not writable")


def mp4_or_fallback(path: str) -> tuple[str, str]:
    """(kind, path) to write for an .mp4 request: the GIF fallback without imageio-ffmpeg."""
    if available("imageio_ffmpeg"):
        return "mp4", path
    gif = os.path.splitext(path)[0] + ".gif"
    print(f"warning: imageio-ffmpeg is not installed, so {path} cannot be written; writing {gif} instead "
          '(pip install ".[plot]" for MP4)', file=sys.stderr)
    return "gif", gif


def write_mp4(frames: Iterable, path: str, fps: float, size: tuple[int, int]) -> None:
    ffmpeg = require("imageio_ffmpeg", "writing MP4")
    writer = ffmpeg.write_frames(path, size, fps=fps, codec="libx264", pix_fmt_in="rgb24", pix_fmt_out="yuv420p",
                                 quality=MP4_QUALITY, macro_block_size=2, ffmpeg_log_level="error",
                                 output_params=["-movflags", "+faststart"])
    try:
        writer.send(None)  # start ffmpeg
        for image in frames:
            writer.send(image.tobytes())
    except (OSError, RuntimeError) as exc:
        raise RenderError(f"{path}: ffmpeg could not write the movie ({exc})") from None
    finally:
        writer.close()


def gif_durations(count: int, fps: float) -> list[int]:
    """Per-frame delays in ms. GIF counts in hundredths of a second, so 30 fps alternates 30
    and 40 ms to keep the right pace on average (and never under 20 ms, which viewers slow down)."""
    ticks = np.rint(np.arange(count + 1) * 100.0 / fps)
    return [int(10 * max(d, 2)) for d in np.diff(ticks)]


def write_gif(frames: Iterable, path: str, fps: float) -> None:
    Image = require("PIL.Image", "writing GIF")
    quantize = getattr(Image, "Quantize", Image)
    dither = getattr(Image, "Dither", Image)
    paletted = [image.quantize(colors=256, method=quantize.FASTOCTREE, dither=dither.NONE) for image in frames]
    if not paletted:
        raise RenderError(f"{path}: no frames to write")
    try:
        paletted[0].save(path, save_all=True, append_images=paletted[1:], duration=gif_durations(len(paletted), fps),
                         loop=0, optimize=False)
    except OSError as exc:
        raise RenderError(f"{path}: cannot write the GIF ({exc})") from None


def write_png(image, path: str) -> None:
    try:
        image.save(path)
    except OSError as exc:
        raise RenderError(f"{path}: cannot write the picture ({exc})") from None


def write_folder(frames: Iterable, folder: str) -> int:
    """Numbered PNGs frame_00000.png, ...; returns how many."""
    count = 0
    for count, image in enumerate(frames, start=1):
        write_png(image, os.path.join(folder, f"frame_{count - 1:05d}.png"))
    return count
