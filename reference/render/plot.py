"""Energy over time for one scene under several integrators, and orbits side by side.

The energy chart draws, per integrator (one colour each), the total energy as a solid line,
kinetic dashed and potential dotted. The orbit panels (for ``--orbits``, or a two-body
gravitation scene) draw every particle's path under explicit and under symplectic Euler on
the same axes limits, as in the assignment's figure: explicit Euler spirals outward, symplectic
Euler stays on its orbit. When a run's energy grows a thousandfold beyond the start's scale
(explicit Euler blowing up on a stiff scene) the chart keeps to the runs that stay bounded and
marks where the runaway one leaves it.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.render.extras import require
from massspring.reference.render.errors import RenderError
from massspring.reference.render.history import History

LABELS = {"explicit-euler": "explicit Euler", "symplectic-euler": "symplectic Euler",
          "linearized-implicit-euler": "linearized implicit Euler", "implicit-euler": "implicit Euler"}
COLORS = {"explicit-euler": "#d62728", "symplectic-euler": "#1f77b4",
          "linearized-implicit-euler": "#2ca02c", "implicit-euler": "#9467bd"}
ORBIT_INTEGRATORS = ("explicit-euler", "symplectic-euler")
DYNAMIC_RANGE = 1e3  # a run whose energy exceeds this many times the starting scale is a runaway


def is_two_body_gravitation(spec) -> bool:
    """The sun-and-earth kind of scene, which gets orbit panels without being asked."""
    return spec.num_particles == 2 and len(spec.gravitation_G) > 0


def _finite(h: History, values: np.ndarray):
    keep = np.isfinite(values)
    return h.t[keep], values[keep]


def _drift(h: History) -> str:
    total = h.total[np.isfinite(h.total)]
    if len(total) < 2:
        return ""
    e0, e1 = total[0], total[-1]
    if not e0:
        return f"energy {e0:.4g} -> {e1:.4g}"
    drift = (e1 - e0) / abs(e0)
    return f"energy {e0:.4g} -> {e1:.4g} (" + (f"{drift:+.2%}" if abs(drift) >= 1e-4 else f"relative {drift:+.1e}") + ")"


def _scale(h: History) -> float:
    """The size of a run's energies at the start, its yardstick for "leaving the chart"."""
    first = [abs(float(v[0])) for v in (h.kinetic, h.potential, h.total) if len(v) and np.isfinite(v[0])]
    return max(first, default=0.0)


def _extent(h: History) -> tuple[float, float]:
    values = np.concatenate([v[np.isfinite(v)] for v in (h.kinetic, h.potential, h.total)])
    return (float(values.min()), float(values.max())) if len(values) else (np.inf, -np.inf)


def _runaway(histories: dict[str, History]) -> set[str]:
    """Runs whose energies grow far beyond the start's scale (explicit Euler on a stiff scene)."""
    scale = max((_scale(h) for h in histories.values()), default=0.0) or 1.0
    return {name for name, h in histories.items()
            if max(abs(v) for v in _extent(h) if np.isfinite(v)) > DYNAMIC_RANGE * scale} \
        if any(len(h.t) for h in histories.values()) else set()


def _energy_axes(ax, histories: dict[str, History]) -> None:
    for name, h in histories.items():
        color, label = COLORS.get(name), LABELS.get(name, name)
        for values, style, kind in ((h.total, "-", "total"), (h.kinetic, "--", "kinetic"), (h.potential, ":", "potential")):
            t, y = _finite(h, values)
            ax.plot(t, y, style, color=color, lw=2.0 if kind == "total" else 1.2,
                    label=f"{label}: {kind}" + (" (blew up)" if h.blow_up and kind == "total" else ""))
    runaway = _runaway(histories)
    bounded = [h for name, h in histories.items() if name not in runaway and len(h.t)]
    if runaway and bounded:  # keep the chart on the runs that stay bounded; say where the others leave it
        lo = min(_extent(h)[0] for h in bounded)
        hi = max(_extent(h)[1] for h in bounded)
        pad = 0.25 * max(hi - lo, 1e-12)
        lo, hi = lo - pad, hi + pad
        ax.set_ylim(lo, hi)
        for name in runaway:
            h = histories[name]
            out = np.flatnonzero(~((h.total >= lo) & (h.total <= hi)))
            if len(out):
                t_out = h.t[out[0]]
                ax.axvline(t_out, color=COLORS.get(name, "k"), lw=0.8, alpha=0.6)
                ax.annotate(f"{LABELS.get(name, name)} leaves the chart at t = {t_out:.3g} s",
                            (t_out, hi), xytext=(4, -14), textcoords="offset points", fontsize=8,
                            color=COLORS.get(name, "k"))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("energy")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=max(1, len(histories)), loc="best")


def _orbit_axes(axes, spec, orbits: dict[str, History]) -> None:
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for h in orbits.values():
        if h.x is not None and len(h.x):
            lo, hi = np.minimum(lo, h.x.min(axis=(0, 1))), np.maximum(hi, h.x.max(axis=(0, 1)))
    centre, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2 * 1.08, 1e-9)
    for ax, name in zip(axes, ORBIT_INTEGRATORS):
        h = orbits[name]
        for i in range(spec.num_particles):
            color = np.clip(spec.particle_color[i] * 0.85, 0, 1)  # a little darker, for a white chart
            ax.plot(h.x[:, i, 0], h.x[:, i, 1], "-", color=color, lw=1.0)
            ax.plot(h.x[0, i, 0], h.x[0, i, 1], "o", color=color, ms=4)
        ax.set_title(f"{LABELS[name]}" + (" (blew up)" if h.blow_up else "") + f"\n{_drift(h)}", fontsize=10)
        if np.isfinite(centre).all():
            ax.set_xlim(centre[0] - half, centre[0] + half)
            ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.grid(True, alpha=0.3)


def energy_figure(spec, histories: dict[str, History], orbits: dict[str, History] | None = None):
    """A matplotlib Figure (no pyplot, no global state; drawn by the Agg canvas)."""
    require("matplotlib", "plotting")
    from matplotlib.figure import Figure

    if orbits:
        fig = Figure(figsize=(10, 9), dpi=100, layout="constrained")
        grid = fig.add_gridspec(2, 2, height_ratios=[1, 1.25])
        energy = fig.add_subplot(grid[0, :])
        _orbit_axes([fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])], spec, orbits)
    else:
        fig = Figure(figsize=(10, 5), dpi=100, layout="constrained")
        energy = fig.add_subplot()
    _energy_axes(energy, histories)
    title = spec.description if len(spec.description) <= 110 else spec.description[:107] + "..."
    energy.set_title(f"{spec.path}\n{title}", fontsize=10)
    return fig


def save_figure(fig, path: str) -> None:
    require("matplotlib", "plotting")
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    try:
        fig.savefig(path)
    except (OSError, ValueError) as exc:
        raise RenderError(f"{path}: cannot write the plot ({exc})") from None
