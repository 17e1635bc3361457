"""Every evaluation path side by side, per scene size, whole processes and start-up.

    python benchmarks/engine_speed.py [--quick] [--rounds N] [--no-process]

The same as ``massspring bench speed`` (reference/bench/speed.py, whose docstring says how
the figures are taken); asserts nothing.
"""
from __future__ import annotations

import argparse
import sys

from massspring.reference.bench import speed

if __name__ == "__main__":
    holder = argparse.ArgumentParser(prog="engine_speed.py")
    speed.add_parser(holder.add_subparsers(dest="benchmark"))
    args = holder.parse_args(["speed", *sys.argv[1:]])
    sys.exit(args.run(args))
