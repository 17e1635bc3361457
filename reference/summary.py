"""The short report ``massspring simulate`` prints."""
from __future__ import annotations

from collections import Counter


def force_counts(scene) -> str:
    counts = Counter()
    for force in scene.forces:
        name = type(force).__name__
        counts[name] += len(getattr(force, "endpoints", [None])) if getattr(force, "vectorized", False) else 1
    return ", ".join(f"{n} {name}" for name, n in counts.items()) or "none"


def print_summary(spec, settings, scene, result, output=None, file=None) -> None:
    rate = result.steps / result.wall_time if result.wall_time > 0 else float("inf")
    e0, e1 = result.energy_start[2], result.energy_end[2]
    lines = [
        ("scene", spec.path + (f"  ({spec.description})" if spec.description else "")),
        ("particles", f"{spec.num_particles} ({int(spec.fixed.sum())} fixed)"),
        ("forces", force_counts(scene)),
        ("integrator", f"{settings.integrator}, dt = {settings.dt:g} s, {result.steps} steps ({settings.duration:g} s)"),
        ("engine", result.engine + ("" if result.engine != "numpy" else " (the reference's own classes)")),
        ("wall time", f"{result.wall_time:.3f} s ({rate:,.0f} steps/s, {1e6 / rate if rate else 0:.1f} us/step)"),
        ("energy", f"total {e0:.6g} -> {e1:.6g} (relative drift {result.relative_energy_drift:.3g})"),
    ]
    if output:
        lines.append(("output", f"{output} ({result.frames} frame{'' if result.frames == 1 else 's'})"))
    width = max(len(k) for k, _ in lines)
    print("\n".join(f"{k:<{width}}  {v}" for k, v in lines), file=file)
