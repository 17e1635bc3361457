"""The short report ``massspring simulate`` prints (the full path's and ``tiny_run``'s alike)."""
from __future__ import annotations

from collections import Counter


def describe_forces(counts) -> str:
    """"19800 SpringForce, 1 SimpleGravityForce" from (class name, count) pairs in the scene's order."""
    totals = Counter()
    for name, n in counts:
        totals[name] += n
    return ", ".join(f"{n} {name}" for name, n in totals.items()) or "none"


def force_counts(scene) -> str:
    """A built scene's forces; a vectorized force counts each spring or pair it holds."""
    return describe_forces(
        (type(f).__name__, len(getattr(f, "endpoints", [None])) if getattr(f, "vectorized", False) else 1)
        for f in scene.forces)


def print_summary(spec, settings, forces: str, result, output=None, file=None) -> None:
    """``spec`` gives path, description, num_particles and fixed_count; ``forces`` is describe_forces'."""
    rate = result.steps / result.wall_time if result.wall_time > 0 else float("inf")
    e0, e1 = result.energy_start[2], result.energy_end[2]
    lines = [
        ("scene", spec.path + (f"  ({spec.description})" if spec.description else "")),
        ("particles", f"{spec.num_particles} ({spec.fixed_count} fixed)"),
        ("forces", forces),
        ("integrator", f"{settings.integrator}, dt = {settings.dt:g} s, {result.steps} steps ({settings.duration:g} s)"),
        ("engine", result.engine + ("" if result.engine != "numpy" else " (the reference's own classes)")),
        ("wall time", f"{result.wall_time:.3f} s ({rate:,.0f} steps/s, {1e6 / rate if rate else 0:.1f} us/step)"),
        ("energy", f"total {e0:.6g} -> {e1:.6g} (relative drift {result.relative_energy_drift:.3g})"),
    ]
    if output:
        lines.append(("output", f"{output} ({result.frames} frame{'' if result.frames == 1 else 's'})"))
    width = max(len(k) for k, _ in lines)
    print("\n".join(f"{k:<{width}}  {v}" for k, v in lines), file=file)
