"""How long a student waits for ``massspring grade``: the old path and the fast one, side by side.

Each figure is the median wall time of the whole ``massspring grade`` process (import included),
run from the repository root with an empty cache folder warmed once (the fast path's reference
data is computed once per version, then read). The old path is ``--jobs 1 --no-cache`` (one
check after another, reference data recomputed every time, as before); the fast one is the
default (one process per core, cached reference data). Free runs are informative, not scored,
and are timed separately (``--no-free-run`` for the targets). Targets (2 idle cores):

- the 48 public scenes + property checks: <= 3 s (correct and broken submissions);
- public + an official-size set (about 85 scenes: the bundled ones varied in a temp folder): <= 10 s;
- one part (``--part SpringForce`` etc.): <= 1.5 s.

    python benchmarks/grading_speed.py            # every figure, about 5 minutes on a quiet machine
    python benchmarks/grading_speed.py --quick    # fast path only, one run each
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ASSETS, REPO, OtherLoad, header, result  # noqa: E402

SUBMISSIONS = REPO / "tests" / "submissions"
OLD = ["--jobs", "1", "--no-cache"]
PARTS = ["SpringForce", "GravitationalForce", "DragDampingForce", "SymplecticEuler"]


def official_size_scenes(dest: Path, extra: int = 37) -> Path:
    """The bundled scenes plus ``extra`` variants of them (initial velocities scaled, so new
    content and new reference data): about the size of the official set."""
    shutil.copytree(ASSETS, dest / "public", ignore=shutil.ignore_patterns("*.ref.npz"))
    sources = sorted(p for p in (dest / "public").rglob("test*.xml"))
    for n in range(extra):
        source = sources[n % len(sources)]
        text = source.read_text()
        scaled = re.sub(r'vx="\s*([-0-9.eE+]+)\s*"', lambda m: f'vx="{float(m.group(1)) * 1.01 + 1e-3:.12g}"', text)
        target = dest / "official" / source.parent.name / f"test{50 + n:02d}{source.stem[6:]}.xml"
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(scaled)
    return dest


def grade_time(args: list[str], cache: Path, runs: int) -> tuple[float, str]:
    env = {**os.environ, "XDG_CACHE_HOME": str(cache)}
    walls, out = [], ""
    for _ in range(runs):
        start = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "grade", *map(str, args)], cwd=REPO,
                              env=env, capture_output=True, text=True)
        walls.append(time.perf_counter() - start)
        if done.returncode != 0:
            raise SystemExit(f"massspring grade {' '.join(map(str, args))} failed:\n{done.stderr}")
        out = done.stdout
    return statistics.median(walls), out


def total_line(out: str) -> str:
    match = re.search(r"^Total .*?/ \d+", out, re.M)
    return match.group(0) if match else "?"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="runs per figure (median)")
    parser.add_argument("--quick", action="store_true", help="the fast path only, one run each")
    args = parser.parse_args(argv)
    runs = 1 if args.quick else args.runs
    header("Grading speed: massspring grade, old path (--jobs 1 --no-cache) against the default")
    with tempfile.TemporaryDirectory(prefix="massspring-gradespeed-") as tmp:
        tmp = Path(tmp)
        cache = tmp / "cache"
        scenes = official_size_scenes(tmp / "scenes")
        count = len(list(scenes.rglob("test*.xml")))
        grade_time([SUBMISSIONS / "correct", "--scenes", scenes, "--no-free-run"], cache, 1)  # fills the cache
        cases = [
            ("correct, 48 public scenes", [SUBMISSIONS / "correct", "--no-free-run"], 3.0),
            ("spring_sign_flipped, 48 public", [SUBMISSIONS / "spring_sign_flipped", "--no-free-run"], 3.0),
            ("integrator_force_sign, 48 public", [SUBMISSIONS / "integrator_force_sign", "--no-free-run"], 3.0),
            (f"correct, {count} scenes (official size)", [SUBMISSIONS / "correct", "--scenes", scenes,
                                                         "--no-free-run"], 10.0),
            *[(f"correct, --part {p}", [SUBMISSIONS / "correct", "--part", p], 1.5) for p in PARTS],
            ("correct, 48 public, with free runs", [SUBMISSIONS / "correct"], None),
        ]
        print(f"  {'':<44} {'old path':>10} {'fast':>8} {'ratio':>7}   target")
        with OtherLoad() as other:
            for label, case, target in cases:
                fast, out_fast = grade_time(case, cache, runs)
                if args.quick:
                    old, out_old = float("nan"), out_fast
                else:
                    old, out_old = grade_time([*case, *OLD], cache, runs)
                same = total_line(out_old) == total_line(out_fast)
                verdict = "" if target is None else ("PASS" if fast <= target else "MISS")
                print(f"  {label:<44} {old:>9.2f}s {fast:>7.2f}s {old / fast:>6.2f}x   "
                      f"{'' if target is None else f'<= {target:g} s'} {verdict}"
                      f"{'' if same else '  SCORES DIFFER: ' + total_line(out_old) + ' vs ' + total_line(out_fast)}")
        print(other.note())
        result("cores", str(os.cpu_count()), "", None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
