"""Run the benchmark scripts one after another and print their figures.

    python benchmarks/run_all.py                  # all of them, about 75 s
    python benchmarks/run_all.py cloth scaling    # only these

Each runs in its own process (``python benchmarks/NAME.py``), so one's memory and warm caches
do not colour the next. Exit status 1 if a script failed; a MISS is a figure, not a failure.
"""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCRIPTS = ("sun_earth", "scaling", "cloth_profile", "cloth", "engine_speed")


def main(argv: list[str]) -> int:
    names = argv or list(SCRIPTS)
    unknown = [n for n in names if n not in SCRIPTS]
    if unknown:
        print(f"unknown benchmark(s): {', '.join(unknown)}; expected some of {', '.join(SCRIPTS)}", file=sys.stderr)
        return 2
    failed = []
    start = time.perf_counter()
    for name in names:
        print(f"$ python benchmarks/{name}.py", flush=True)
        status = subprocess.call([sys.executable, str(HERE / f"{name}.py")], cwd=HERE.parent)
        if status:
            failed.append(name)
            print(f"benchmarks/{name}.py failed with status {status}", file=sys.stderr)
        print(flush=True)
    print(f"{len(names)} benchmark(s) in {time.perf_counter() - start:.0f} s"
          + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
