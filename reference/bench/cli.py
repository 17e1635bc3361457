"""``massspring bench NAME``: every module of this package with ``add_parser(sub)`` is a benchmark.

A benchmark is found by its file name (any module here but ``cli``, ``analytic`` and ``_private``
ones), listed with the first line of its docstring, and imported only when it runs: building the
command line costs ``massspring simulate`` a directory listing, not the benchmarks' imports.
Its options are then parsed by the parser its ``add_parser(sub)`` adds, so adding
``reference/bench/speed.py`` with ``add_parser`` and a ``main(args)`` is all a new benchmark takes.
"""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
NOT_BENCHMARKS = {"cli", "analytic"}


def benchmark_names() -> dict[str, str]:
    """{name: one-line summary} of the benchmark modules, without importing them."""
    found = {}
    for info in sorted(pkgutil.iter_modules([str(HERE)]), key=lambda m: m.name):
        if info.name.startswith("_") or info.name in NOT_BENCHMARKS:
            continue
        try:
            with open(HERE / f"{info.name}.py", encoding="utf-8") as f:
                first = f.readline()
        except OSError:
            first = ""
        # '"""``massspring bench accuracy``: error against wall time ...' -> 'error against wall time ...'
        summary = re.sub(r'^[\'"]{3}|[\'"]{3}\s*$', "", first.strip())
        found[info.name] = summary.split(": ", 1)[-1].rstrip(".") if ": " in summary else summary
    return found


def add_parsers(sub) -> None:
    names = benchmark_names()
    listing = "\n".join(f"  {name:<12} {summary}" for name, summary in names.items())
    p = sub.add_parser("bench", help="benchmarks: accuracy against speed, stability limits",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description=f"Benchmarks of the reference simulator; each prints a table.\n\n{listing}\n\n"
                                   "Options of one: massspring bench NAME --help")
    p.add_argument("benchmark", nargs="?", choices=list(names), metavar="NAME", help="the benchmark to run")
    p.add_argument("options", nargs=argparse.REMAINDER, help="its options")
    p.set_defaults(run=lambda args: _run(p, args))


def _run(parser, args) -> int:
    if not args.benchmark:
        parser.print_help()
        return 2
    module = importlib.import_module(f"{__package__}.{args.benchmark}")
    holder = argparse.ArgumentParser(prog=parser.prog)
    module.add_parser(holder.add_subparsers(dest="benchmark"))
    own = holder.parse_args([args.benchmark, *args.options])
    return own.run(own)
