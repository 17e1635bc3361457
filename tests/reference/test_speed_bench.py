"""``massspring bench speed``: the issue's targets printed beside a run's figures, met or not."""
import re
import subprocess
import sys

from massspring.reference.bench.speed import CPP_PER_STEP, CPP_PROCESS, section_targets


def target_rows(out: str) -> dict[str, tuple[str, str]]:
    """figure -> (this run, verdict) from section 4's table."""
    cells = [re.split(r"\s{2,}", line.strip()) for line in out.splitlines() if line.startswith("  ")]
    return {c[0]: (c[1], c[3]) for c in cells if len(c) == 4 and c[0] != "figure" and not c[0].startswith("-")}


def test_targets_are_judged_from_the_runs_ratios(capsys):
    # by hand: lattice / numpy = 0.58 is 1.00 x C++ (met, <= 1.0); native 0.5 x numpy is 0.86 x C++
    # (not met, <= 0.6); floats 1.5 us (met, <= 2 us); the 1000-step process 1.3 x C++ (not met),
    # the 5000-step one 0.79 x C++ (met, <= 0.8); sun-earth's process 0.2 s (not met, <= 0.12 s)
    steps = {"10,000": {"numpy": 1.0, "fused": 1.1, "lattice": CPP_PER_STEP, "native": 0.5},
             "sun-earth": {"numpy": 1e-5, "floats": 1.5e-6}}
    processes = {("cloth 100x100, 1000 steps", "numpy"): 1.0, ("cloth 100x100, 1000 steps", "auto"): 1.3 * CPP_PROCESS[1000],
                 ("cloth 100x100, 5000 steps", "numpy"): 2.0, ("cloth 100x100, 5000 steps", "auto"): 2.0 * 0.79 * CPP_PROCESS[5000],
                 ("sun-earth, 4000 steps", "auto"): 0.2}
    section_targets(steps, processes)
    assert target_rows(capsys.readouterr().out) == {
        "cloth per step, numpy alone (lattice)": ("1.00 x C++", "met"),
        "cloth per step, compiled (native)": ("0.86 x C++", "not met"),
        "sun-earth per step (floats)": ("1.50 us", "met"),
        "cloth whole process, 1000 steps (auto)": ("1.30 x C++", "not met"),
        "cloth whole process, 5000 steps (auto)": ("0.79 x C++", "met"),
        "sun-earth whole process (auto)": ("0.20 s", "not met")}


def test_a_quick_run_prints_the_sun_earth_target():
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "bench", "speed", "--quick", "--sizes",
                           "sun-earth"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    value, verdict = target_rows(done.stdout)["sun-earth per step (floats)"]
    assert 0 < float(value.removesuffix(" us")) < 1000 and verdict in ("met", "not met")
