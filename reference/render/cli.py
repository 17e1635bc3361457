"""``massspring render`` (pictures, movies, the browser player) and ``massspring plot`` (energies, orbits).

Heavy imports (Pillow, imageio-ffmpeg, matplotlib, the simulator) happen only when a command
runs. A missing optional dependency, a bad option or an unwritable output ends with one
message and exit status 2; a run that blows up still writes what it recorded, then exits 3.
"""
from __future__ import annotations

import argparse
import sys
import time

from massspring.reference.scene_xml import INTEGRATORS

EXIT_USER_ERROR = 2
EXIT_BLOW_UP = 3
DEFAULT_SIZE = (640, 480)


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a size; expected WIDTHxHEIGHT in pixels, e.g. 640x480") from None
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be between 16 and 8192 pixels")
    return w, h


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a finite number > 0")
    return value


def add_parsers(sub) -> None:
    r = sub.add_parser(
        "render", help="draw a scene: MP4, GIF, PNG, numbered PNGs or a browser player (.html)",
        description="Simulate a scene with the reference and draw it as FOSSSim does: particles as discs of their "
                    "radius and colour, edges as thick lines, particle paths, the background colour and the time. "
                    "The output's name says what to write: OUT.mp4 (needs imageio-ffmpeg; a GIF otherwise), OUT.gif, "
                    "OUT.png (one frame: --frame T, or the last), FOLDER/ (numbered PNGs), or OUT.html (one "
                    "self-contained page that plays the run in a browser; needs no extra). The view fits the whole "
                    "run unless --viewport is given.")
    r.add_argument("scene", help="scene file (.xml)")
    r.add_argument("-o", "--output", required=True, metavar="OUT", help="OUT.mp4, OUT.gif, OUT.png, FOLDER/ or OUT.html")
    r.add_argument("--fps", type=_positive, default=30.0, help="frames per second of video (default 30)")
    r.add_argument("--size", type=_size, default=DEFAULT_SIZE, metavar="WxH",
                   help="picture size in pixels (default 640x480)")
    r.add_argument("--duration", type=float, help="simulated seconds to show (default: the scene's duration)")
    r.add_argument("--speed", type=_positive, default=1.0,
                   help="simulated seconds per second of video (default 1: real time)")
    r.add_argument("--frame", type=float, metavar="T", help="with OUT.png: the picture at simulated time T")
    r.add_argument("--viewport", type=float, nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                   help="the world rectangle to show (widened to the picture's shape)")
    r.add_argument("--integrator", choices=INTEGRATORS, help="override the scene's integrator")
    r.add_argument("--dt", type=float, help="override the scene's time step (seconds)")
    r.add_argument("--no-time", action="store_true", help="leave out the time readout")
    r.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    r.set_defaults(run=_guarded(run_render))

    p = sub.add_parser(
        "plot", help="plot kinetic, potential and total energy over time (and orbits)",
        description="Run a scene under one or several integrators and plot kinetic, potential and total energy over "
                    "time on one chart. With --orbits (automatic for a two-particle gravitation scene such as "
                    "assets/GravityTests/test00*.xml) it adds the particles' paths under explicit and symplectic Euler "
                    "side by side. The format follows the output's suffix (.png, .svg, .pdf).")
    p.add_argument("scene", help="scene file (.xml)")
    p.add_argument("-o", "--output", required=True, metavar="OUT.png", help="the picture to write")
    p.add_argument("--integrators", nargs="+", choices=INTEGRATORS, metavar="INTEGRATOR",
                   help=f"integrators to compare (default: the scene's own; explicit and symplectic Euler with "
                        f"--orbits). Choices: {', '.join(INTEGRATORS)}")
    orbit = p.add_mutually_exclusive_group()
    orbit.add_argument("--orbits", dest="orbits", action="store_true", default=None,
                       help="add orbit panels: explicit against symplectic Euler")
    orbit.add_argument("--no-orbits", dest="orbits", action="store_false", help="never add orbit panels")
    p.add_argument("--dt", type=float, help="override the scene's time step (seconds)")
    p.add_argument("--duration", type=float, help="override the scene's duration (simulated seconds)")
    p.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    p.set_defaults(run=_guarded(run_plot))


def _guarded(command):
    """Report a missing extra or a bad request as one line and exit status 2."""
    def guarded(args) -> int:
        from massspring.reference.render.extras import MissingExtra
        from massspring.reference.render.errors import RenderError

        try:
            return command(args)
        except (MissingExtra, RenderError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_USER_ERROR
    guarded.__name__ = command.__name__
    return guarded


def _load(args):
    from massspring.reference.scene_file import load_scene

    spec = load_scene(args.scene)
    for warning in spec.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    return spec


def run_render(args) -> int:
    import numpy as np

    from massspring.reference.progress import progress_bar
    from massspring.reference.simulation import settings_for
    from massspring.reference.render.extras import require
    from massspring.reference.render.errors import RenderError
    from massspring.reference.render.movie import check_writable, mp4_or_fallback, output_kind
    from massspring.reference.render.recording import frame_times, record
    from massspring.reference.render.viewport import Viewport, fit

    out = args.output
    kind = output_kind(out)
    if args.frame is not None and kind != "png":
        raise RenderError(f"--frame {args.frame:g} draws one picture; give an output ending in .png, not {out}")
    if kind != "html":
        require("PIL.Image", f"massspring render -o {out}")
    if kind == "mp4":
        kind, out = mp4_or_fallback(out)
    viewport = Viewport(*args.viewport) if args.viewport else None
    check_writable(out, kind)
    spec = _load(args)
    settings = settings_for(spec, args.integrator, args.dt, args.duration)
    times = frame_times(settings.duration, args.fps, args.speed)
    chosen = None
    if args.frame is not None:
        if not 0 <= args.frame <= settings.duration:
            raise RenderError(f"--frame {args.frame:g} is outside the run, which lasts {settings.duration:g} s")
        times = np.union1d(times, [args.frame])
        chosen = int(np.searchsorted(times, args.frame))

    started = time.perf_counter()
    with progress_bar(settings.steps, enabled=not args.no_progress, desc="simulating") as progress:
        rec = record(spec, settings, times, progress=progress)
    simulated = time.perf_counter() - started
    if rec.blow_up:
        print(f"warning: {rec.blow_up}; drawing the {rec.frames} frames before it", file=sys.stderr)
    if not rec.frames:
        raise RenderError(f"{args.scene}: nothing to draw, the run has no finite frame")
    viewport = viewport or fit(rec)

    started = time.perf_counter()
    count = _write(rec, viewport, kind, out, args, chosen)
    drawn = time.perf_counter() - started
    what = "a browser player" if kind == "html" else f"{count} frame{'s' * (count != 1)}"
    print(f"wrote {out}: {what}, {args.size[0]}x{args.size[1]}"
          + (f" at {args.fps:g} fps" if kind in ("mp4", "gif", "html", "folder") else "")
          + f" (simulated in {simulated:.2f} s, drawn in {drawn:.2f} s)")
    return EXIT_BLOW_UP if rec.blow_up else 0


def _write(rec, viewport, kind: str, out: str, args, chosen: int | None) -> int:
    from massspring.reference.progress import progress_bar

    if kind == "html":
        from massspring.reference.render.html_player import write_player

        write_player(rec, viewport, args.size, args.fps, out)
        return rec.frames
    from massspring.reference.render.movie import write_folder, write_gif, write_mp4, write_png
    from massspring.reference.render.raster import Painter

    painter = Painter(rec, viewport, args.size, show_time=not args.no_time)
    if kind == "png":
        write_png(painter.frame(rec.frames - 1 if chosen is None else min(chosen, rec.frames - 1)), out)
        return 1

    def frames(update):
        for k in range(rec.frames):
            yield painter.frame(k)
            if update is not None:
                update(k + 1)

    with progress_bar(rec.frames, enabled=not args.no_progress, unit="frame", desc="drawing") as update:
        if kind == "mp4":
            write_mp4(frames(update), out, args.fps, args.size)
        elif kind == "gif":
            write_gif(frames(update), out, args.fps)
        else:
            write_folder(frames(update), out)
    return rec.frames


def run_plot(args) -> int:
    from massspring.reference.progress import progress_bar
    from massspring.reference.simulation import settings_for
    from massspring.reference.render.extras import require
    from massspring.reference.render.history import run_history
    from massspring.reference.render.movie import check_writable
    from massspring.reference.render.plot import ORBIT_INTEGRATORS, energy_figure, is_two_body_gravitation, save_figure

    require("matplotlib", "massspring plot")
    check_writable(args.output, "png")
    spec = _load(args)
    orbits = is_two_body_gravitation(spec) if args.orbits is None else args.orbits
    names = list(dict.fromkeys(args.integrators or (ORBIT_INTEGRATORS if orbits else [spec.integrator])))
    runs = {}
    for name in dict.fromkeys([*names, *(ORBIT_INTEGRATORS if orbits else ())]):
        settings = settings_for(spec, name, args.dt, args.duration)
        with progress_bar(settings.steps, enabled=not args.no_progress, desc=name) as progress:
            runs[name] = run_history(spec, settings, keep_positions=orbits and name in ORBIT_INTEGRATORS,
                                     progress=progress)
        if runs[name].blow_up:
            print(f"note: under {name}, {runs[name].blow_up}; plotted up to there", file=sys.stderr)
    figure = energy_figure(spec, {n: runs[n] for n in names},
                           {n: runs[n] for n in ORBIT_INTEGRATORS} if orbits else None)
    save_figure(figure, args.output)
    print(f"wrote {args.output}: energy of {', '.join(names)}" + (" and orbits" if orbits else ""))
    return 0
