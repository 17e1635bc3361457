"""The ``massspring`` command: ``simulate`` here, the other subcommands from COMMAND_MODULES.

A user's mistake (a bad scene, an unwritable output, a run of more steps than --max-steps) ends
with one clear message and exit status 2, never a traceback; a simulation whose state becomes
non-finite ends with status 3 (with --stop-on-blowup, also one whose energy grows too much).
``simulate`` of a tiny scene never imports numpy when nothing goes wrong (reference.tiny_run).
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys

from massspring.reference.engines.select import ENGINES
from massspring.reference.scene_xml import INTEGRATORS, MAX_STEPS, SceneError

EXIT_USER_ERROR = 2
EXIT_BLOW_UP = 3
# Each module adds its subcommands with ``add_parsers(sub)`` and imports its heavy parts
# only when its command runs, so ``massspring simulate`` starts as fast as it can.
COMMAND_MODULES = ("massspring.grader.cli", "massspring.reference.render.cli", "massspring.reference.bench.cli",
                   "massspring.grader.instructor.cli")


def _simulate_parser(sub) -> None:
    p = sub.add_parser("simulate", help="run a scene with the reference simulator",
                       description="Run a FOSSSim scene file with the reference simulator and print a summary. "
                                   "With -o, write the trajectory: .bin is FOSSSim's binary format (every frame), "
                                   ".npz holds t, x, v and the kinetic, potential and total energy per frame.")
    p.add_argument("scene", help="scene file (.xml)")
    p.add_argument("-o", "--output", metavar="OUT.npz|OUT.bin", help="write the trajectory here")
    p.add_argument("--integrator", choices=INTEGRATORS, help="override the scene's integrator")
    p.add_argument("--dt", type=float, help="override the scene's time step (seconds)")
    p.add_argument("--duration", type=float, help="override the scene's duration (simulated seconds)")
    p.add_argument("--every", type=int, default=1, metavar="K",
                   help="keep every K-th frame (and the last); .npz only, since .bin needs every frame")
    p.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    p.add_argument("--stop-on-blowup", action="store_true",
                   help="stop (exit 3) as soon as the energy has grown more than 10 times its initial scale; "
                        "by default that is a warning and the run goes on, only a non-finite state stops it")
    p.add_argument("--max-steps", type=int, default=MAX_STEPS, metavar="N",
                   help=f"refuse a run of more than N steps (default {MAX_STEPS:.0e}: a tiny dt is usually a typo)")
    p.add_argument("--engine", default="auto", choices=ENGINES,
                   help="evaluation path (README, Performance): numpy is the reference as graded; floats, fused, "
                        "lattice, numba and native give the same trajectory to rounding; auto (default) picks by scene size and run length")
    p.set_defaults(run=_run_simulate)


def _run_simulate(args) -> int:
    from massspring.reference.tiny_run import run_tiny

    status = run_tiny(args)  # a tiny scene's whole run without numpy, where it can; else None
    if status is not None:
        return status
    from massspring.reference.implicit_euler import NewtonDidNotConverge
    from massspring.reference.simulation import SimulationBlowUp, settings_for, simulate_spec
    from massspring.reference.scene_file import load_scene
    from massspring.reference.trajectory import TrajectoryError, format_of, open_writer
    from massspring.reference.progress import progress_bar
    from massspring.reference.summary import force_counts, print_summary

    spec = load_scene(args.scene)
    for warning in spec.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    if args.max_steps < 0:
        raise SceneError(f"--max-steps {args.max_steps}: expected a whole number >= 0")
    settings = settings_for(spec, args.integrator, args.dt, args.duration, max_steps=args.max_steps)
    if args.every < 1:
        raise SceneError(f"--every {args.every}: expected a whole number >= 1")
    writer = None
    if args.output:
        if format_of(args.output) == ".bin" and args.every != 1:
            raise TrajectoryError(f"{args.output}: --every {args.every} cannot be used with .bin, "
                                  "whose format holds every frame; write .npz instead")
        writer = open_writer(args.output, 2 * spec.num_particles)
    try:
        with progress_bar(settings.steps, enabled=not args.no_progress) as progress:
            scene, result = simulate_spec(spec, settings, engine=args.engine, writer=writer, every=args.every,
                                          progress=progress, stop_on_blowup=args.stop_on_blowup)
    except (SimulationBlowUp, NewtonDidNotConverge) as exc:
        kept = f"; the {writer.written} finite frames before it are in {args.output}" if writer else ""
        print(f"error: {exc}{kept}", file=sys.stderr)
        return EXIT_BLOW_UP
    finally:
        if writer is not None:
            writer.close()
    print_summary(spec, settings, force_counts(scene), result, args.output)
    return 0


def build_parser(only_simulate: bool = False) -> argparse.ArgumentParser:
    """Every command's parser; with ``only_simulate``, simulate's alone (the others' modules and
    options cost about 20 ms of every simulate's start-up, a tenth of a cloth's before its first step)."""
    parser = argparse.ArgumentParser(
        prog="massspring",
        description="Reference mass-spring simulator and grader for the course's FOSSSim milestone.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _simulate_parser(sub)
    if only_simulate:
        return parser
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if not (name == exc.name or name.startswith(f"{exc.name}.")):  # an error inside the module: show it
                raise
            continue  # a build without that part (a student handout has no instructor tools)
        module.add_parsers(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    from massspring.reference.trajectory import TrajectoryError

    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser(only_simulate=argv[:1] == ["simulate"])
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help()
        return EXIT_USER_ERROR
    try:
        return args.run(args)
    except (SceneError, TrajectoryError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


if __name__ == "__main__":
    sys.exit(main())
