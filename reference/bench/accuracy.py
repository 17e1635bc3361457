"""``massspring bench accuracy``: error against wall time on the scenes with closed forms.

Every scene of ``assets/Analytic/`` (see :mod:`reference.bench.analytic`) is run by each of the
four integrators over its own duration T, with a sweep of time steps h = T / n, n = n0, 2 n0,
4 n0, ... (n0 = 2 for the springs and the projectile, whose first step is then past the explicit
integrators' stability limits, and 8 for the Kepler orbit). For every run the report gives:

- h and h * omega (omega: the scene's rate, named in its heading);
- wall time: the minimum over ``REPEATS`` runs of the integrator's steps alone (from a fresh
  scene; no recording, no error computation);
- errors of the positions against the closed form, divided by the scene's length scale L:
  the L2 error over the run, sqrt(mean over frames n of |x_n - x(t_n)|^2) (the headline: the
  final-time error alone can show a false order when a run ends at a special point of an
  orbit), the final-time error and the largest error;
- the largest relative energy error, max |E_n - E(t_n)| / |E_0| (E(t): the closed form's energy);
- where the exact motion conserves them, the drift of linear momentum, max |P_n - P_0| divided
  by sum m |v_0|, and of angular momentum about the origin, max |L_n - L_0| / |L_0|;
- the status: ``ok``; ``UNSTABLE`` when the state stopped being finite or the energy rose above
  E_0 + STABLE_GROWTH * S (``reference.bench.stability``'s definition of a stable run); ``past limit``
  when it did not, but h is above the integrator's theoretical stability limit (a longer run
  would grow); ``NEWTON`` when implicit Euler's Newton iteration did not converge.

The observed order of convergence is the least-squares slope of log(L2 error) against log(h)
over the asymptotic points: ``ok``, with L2 error at most ``ASYMPTOTIC_ERROR`` and h * omega at
most ``ASYMPTOTIC_H_OMEGA`` (where the leading error term dominates: an implicit integrator's
error stays small but is not yet proportional to h at h * omega ~ 1), reported when there are at
least ``MIN_ORDER_POINTS`` of them. Theory: 1 for all four Euler methods.

Finally each integrator is compared with its own exact discrete solution where one exists
(``Solution.discrete`` of :mod:`reference.bench.analytic`): agreement to rounding shows that what is
left against the closed form is discretisation error, not a bug.

The table goes to stdout; ``accuracy.csv`` and the log-log plot of L2 error against wall time,
``accuracy.png`` (matplotlib, Agg), go to ``--output-dir``.
"""
from __future__ import annotations

import csv
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from massspring.reference.bench.common import SHORT, STABLE_GROWTH, default_scenes, table
from massspring.reference.bench.analytic import INTEGRATORS, NoClosedForm, Solution, frame_energies, frame_momenta, solution_for

REPEATS = 5  # wall time: the minimum over this many runs
POINTS = 11  # time steps per scene and integrator
QUICK_POINTS = 8
FIRST_STEPS = {"spring": 2, "projectile": 2, "kepler": 8}  # n0 per kind of scene
ASYMPTOTIC_ERROR = 0.2  # L2 error (relative to L) up to which a point counts for the order
ASYMPTOTIC_H_OMEGA = 0.1  # and h * omega up to which it does
MIN_ORDER_POINTS = 3
DISCRETE_STEPS = 64  # h = T / 64 for the exact discrete comparison
DISCRETE_TOLERANCE = 1e-9  # agreement (relative to L) that counts as exact to rounding


@dataclass
class Point:
    """One run: one scene, one integrator, one time step."""

    integrator: str
    steps: int
    h: float
    h_omega: float
    status: str
    wall: float | None  # seconds, None if Newton failed
    l2: float
    final: float
    largest: float
    energy: float
    momentum: float | None
    angular: float | None


@dataclass
class Order:
    integrator: str
    order: float | None
    points: int


@dataclass
class DiscreteCheck:
    integrator: str
    h: float
    deviation: float | None  # max |x_n - x_n(discrete)| / L; None: no discrete solution
    error: float  # max |x_n - x(t_n)| / L at the same h, for contrast

    @property
    def exact(self) -> bool:
        return self.deviation is not None and self.deviation <= DISCRETE_TOLERANCE


@dataclass
class CaseReport:
    path: Path
    solution: Solution
    duration: float
    points: list[Point] = field(default_factory=list)
    orders: list[Order] = field(default_factory=list)
    discrete: list[DiscreteCheck] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.path.stem


# --- running ----------------------------------------------------------------------------------

def _fresh(spec, integrator: str):
    from massspring.reference.components import build_scene
    from massspring.reference.simulation import make_integrator

    return build_scene(spec), make_integrator(integrator)


def time_steps(spec, integrator: str, h: float, steps: int, repeats: int = REPEATS) -> float | None:
    """Minimum wall time over ``repeats`` runs of ``steps`` steps; None if Newton fails or repeats is 0."""
    from massspring.reference.implicit_euler import NewtonDidNotConverge

    if repeats < 1:
        return None
    best = math.inf
    for _ in range(repeats):
        scene, integ = _fresh(spec, integrator)
        step = integ.step
        with np.errstate(all="ignore"):
            start = time.perf_counter()
            try:
                for _ in range(steps):
                    step(scene, h)
            except NewtonDidNotConverge:
                return None
            best = min(best, time.perf_counter() - start)
    return best


def trajectory(spec, integrator: str, h: float, steps: int) -> tuple[np.ndarray, np.ndarray, int | None]:
    """Frames (steps + 1, 2N) of x and v, and the step where Newton failed (the frames stop there)."""
    from massspring.reference.implicit_euler import NewtonDidNotConverge

    scene, integ = _fresh(spec, integrator)
    X = np.empty((steps + 1, len(scene.x)))
    V = np.empty_like(X)
    X[0], V[0] = scene.x, scene.v
    with np.errstate(all="ignore"):
        for n in range(1, steps + 1):
            try:
                integ.step(scene, h)
            except NewtonDidNotConverge:
                return X[:n], V[:n], n
            X[n], V[n] = scene.x, scene.v
    return X, V, None


def measure(spec, solution: Solution, integrator: str, steps: int, duration: float,
            repeats: int = REPEATS) -> Point:
    """Run, time and score one point of the sweep."""
    from massspring.reference.components import build_scene
    from massspring.reference.watch import energy_scale

    h = duration / steps
    X, V, failed = trajectory(spec, integrator, h, steps)
    wall = None if failed else time_steps(spec, integrator, h, steps, repeats)
    t = h * np.arange(len(X))
    Xe, Ve = solution.exact(t)
    e0, scale = energy_scale(build_scene(spec))
    with np.errstate(all="ignore"):
        error = np.sqrt(np.sum((X - Xe) ** 2, axis=1)) / solution.length
        l2 = float(np.sqrt(np.mean(error ** 2)))
        E, Ee = frame_energies(spec, X, V), frame_energies(spec, Xe, Ve)
        energy = float(np.max(np.abs(E - Ee))) / abs(e0) if e0 else float(np.max(np.abs(E - Ee)))
        momentum = angular = None
        if solution.conserves_momentum or solution.conserves_angular_momentum:
            P, L = frame_momenta(spec, X, V)
            if solution.conserves_momentum:
                p_scale = float(np.sum(np.where(spec.fixed, 0.0, spec.mass) * np.hypot(*spec.velocity.T))) or 1.0
                momentum = float(np.max(np.hypot(*(P - P[0]).T))) / p_scale
            if solution.conserves_angular_momentum:
                angular = float(np.max(np.abs(L - L[0]))) / (abs(float(L[0])) or 1.0)
        finite = np.isfinite(X).all() and np.isfinite(V).all()
        bounded = finite and bool(np.all(E - e0 <= STABLE_GROWTH * scale))
    if failed:
        status = f"NEWTON@{failed}"
    elif not bounded:
        status = "UNSTABLE"
    elif 0 < solution.limits[integrator] < h:
        status = "past limit"
    else:
        status = "ok"
    nan = float("nan")
    return Point(integrator, steps, h, h * solution.omega, status, wall,
                 l2 if not failed else nan, float(error[-1]) if not failed else nan,
                 float(np.max(error)) if finite else math.inf, energy, momentum, angular)


def observed_order(points: list[Point]) -> Order:
    """Least-squares slope of log L2 error against log h over the asymptotic ok points."""
    used = [p for p in points if p.status == "ok" and 0 < p.l2 <= ASYMPTOTIC_ERROR and p.h_omega <= ASYMPTOTIC_H_OMEGA]
    if len(used) < MIN_ORDER_POINTS:
        return Order(points[0].integrator if points else "", None, len(used))
    slope = float(np.polyfit(np.log([p.h for p in used]), np.log([p.l2 for p in used]), 1)[0])
    return Order(used[0].integrator, slope, len(used))


def discrete_check(spec, solution: Solution, integrator: str, duration: float,
                   steps: int = DISCRETE_STEPS) -> DiscreteCheck:
    h = duration / steps
    X, _, _ = trajectory(spec, integrator, h, steps)
    Xe, _ = solution.exact(h * np.arange(len(X)))
    error = float(np.max(np.linalg.norm(X - Xe, axis=1))) / solution.length
    exact = solution.discrete(integrator, h, steps)
    if exact is None:
        return DiscreteCheck(integrator, h, None, error)
    deviation = float(np.max(np.linalg.norm(X - exact[0], axis=1))) / solution.length
    return DiscreteCheck(integrator, h, deviation, error)


def run_case(path, integrators=INTEGRATORS, points: int = POINTS, repeats: int = REPEATS,
             first: int | None = None, progress=None) -> CaseReport:
    """The sweep for one scene file: ``points`` step counts from ``first`` (default FIRST_STEPS of
    the scene's kind) up, doubling; ``repeats`` = 0 skips the timing."""
    from massspring.reference.scene_file import load_scene

    spec = load_scene(path)
    solution = solution_for(spec)
    duration = float(spec.duration)
    report = CaseReport(Path(path), solution, duration)
    first = first or FIRST_STEPS[solution.kind]
    for integrator in integrators:
        row = []
        for k in range(points):
            row.append(measure(spec, solution, integrator, first * 2 ** k, duration, repeats))
            if progress:
                progress()
        report.points += row
        report.orders.append(observed_order(row))
        report.discrete.append(discrete_check(spec, solution, integrator, duration))
    return report


def analytic_scenes(folder=None) -> list[Path]:
    folder = Path(folder) if folder else default_scenes("Analytic")
    scenes = sorted(p for p in folder.glob("*.xml") if not p.name.startswith("test"))
    if not scenes:
        from massspring.reference.scene_file import SceneError
        raise SceneError(f"{folder}: no scenes with closed forms (*.xml) found; pass --scenes DIR")
    return scenes


# --- reporting ----------------------------------------------------------------------------------

def _g(value, digits: int = 3) -> str:
    if value is None:
        return "-"
    if isinstance(value, float) and not math.isfinite(value):
        return "inf" if value > 0 else "nan"
    return f"{value:.{digits}g}"


def format_case(report: CaseReport) -> str:
    s = report.solution
    lines = [f"{report.name}: {s.title}",
             f"  run {report.duration:.6g} s; omega = {s.omega_name} = {s.omega:.4g}; errors relative to "
             f"L = {s.length:.4g} ({s.length_name}); {s.limit_note}"]
    headers = ["integrator", "steps", "h", "h*omega", "status", "wall ms", "L2 err", "final err", "max err",
               "energy err"]
    if s.conserves_momentum:
        headers.append("momentum")
    if s.conserves_angular_momentum:
        headers.append("ang. mom.")
    rows = []
    for p in report.points:
        row = [SHORT.get(p.integrator, p.integrator), str(p.steps), _g(p.h), _g(p.h_omega), p.status,
               "-" if p.wall is None else f"{p.wall * 1e3:.3g}", _g(p.l2), _g(p.final), _g(p.largest), _g(p.energy)]
        if s.conserves_momentum:
            row.append(_g(p.momentum, 2))
        if s.conserves_angular_momentum:
            row.append(_g(p.angular, 2))
        rows.append(row)
    return "\n".join(lines + table(headers, rows))


def format_orders(reports: list[CaseReport]) -> str:
    integrators = [o.integrator for o in reports[0].orders]
    lines = [f"Observed order of convergence: least-squares slope of log(L2 error) against log(h) over the ok points "
             f"with L2 error <= {ASYMPTOTIC_ERROR:g} and h*omega <= {ASYMPTOTIC_H_OMEGA:g} (points used in brackets); "
             "theory: 1 for all four"]
    rows = []
    for r in reports:
        rows.append([r.name] + [("n/a" if o.order is None else f"{o.order:.3f}") + f" ({o.points})" for o in r.orders])
    return "\n".join(lines + table(["scene"] + [SHORT.get(i, i) for i in integrators], rows))


def format_discrete(reports: list[CaseReport]) -> str:
    lines = [f"Exact discrete solutions (h = T / {DISCRETE_STEPS}): largest deviation of each integrator from the "
             "closed form of its own recurrence, against its error from the physics (both relative to L)"]
    rows = []
    for r in reports:
        for c in r.discrete:
            if c.deviation is None:
                verdict = "no discrete closed form (nonlinear force)"
            else:
                verdict = "exact to rounding: the error is discretisation" if c.exact else "MISMATCH: a bug"
            rows.append([r.name, c.integrator, _g(c.deviation, 2), _g(c.error, 3), verdict])
    return "\n".join(lines + table(["scene", "integrator", "deviation", "error", "verdict"], rows))


def format_report(reports: list[CaseReport]) -> str:
    parts = [format_case(r) for r in reports]
    parts += [format_orders(reports), format_discrete(reports)]
    return "\n\n".join(parts)


def write_csv(reports: list[CaseReport], path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "integrator", "steps", "h", "h_omega", "status", "wall_s", "l2_error", "final_error",
                    "max_error", "energy_error", "momentum_drift", "angular_momentum_drift"])
        for r in reports:
            for p in r.points:
                w.writerow([r.name, p.integrator, p.steps, repr(p.h), repr(p.h_omega), p.status,
                            "" if p.wall is None else repr(p.wall), repr(p.l2), repr(p.final), repr(p.largest),
                            repr(p.energy), "" if p.momentum is None else repr(p.momentum),
                            "" if p.angular is None else repr(p.angular)])


def plot(reports: list[CaseReport], path) -> bool:
    """The log-log plot of L2 error against wall time, one panel per scene; False without matplotlib."""
    try:
        import matplotlib
    except ImportError:
        return False
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = min(3, len(reports))
    rows = math.ceil(len(reports) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns, 4 * rows), squeeze=False)
    colours = dict(zip(INTEGRATORS, ("tab:red", "tab:blue", "tab:green", "tab:purple")))
    for ax, r in zip(axes.flat, reports):
        for integrator in dict.fromkeys(p.integrator for p in r.points):
            pts = [p for p in r.points if p.integrator == integrator and p.wall and np.isfinite(p.l2) and p.l2 > 0]
            if not pts:
                continue
            colour = colours.get(integrator, "black")
            ax.loglog([p.wall for p in pts], [p.l2 for p in pts], "-", color=colour, alpha=0.6, label=SHORT[integrator])
            ok = [p for p in pts if p.status == "ok"]
            bad = [p for p in pts if p.status != "ok"]
            ax.loglog([p.wall for p in ok], [p.l2 for p in ok], "o", color=colour, ms=4)
            ax.loglog([p.wall for p in bad], [p.l2 for p in bad], "x", color=colour, ms=6)
        ax.set_title(r.name, fontsize=10)
        ax.set_xlabel("wall time (s, min of runs)")
        ax.set_ylabel("L2 position error / L")
        ax.grid(True, which="both", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
        else:
            ax.text(0.5, 0.5, "not timed", transform=ax.transAxes, ha="center")
    for ax in list(axes.flat)[len(reports):]:
        ax.axis("off")
    fig.suptitle("Work-precision: L2 error against wall time (o stable, x unstable, past the limit or Newton failed)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


# --- the command ----------------------------------------------------------------------------------

def add_parser(sub) -> None:
    p = sub.add_parser("accuracy", help="error against wall time on scenes with closed forms",
                       description="Work-precision report: every integrator on every scene of assets/Analytic over a "
                                   "sweep of time steps, with wall time, errors against the closed form, energy and "
                                   "momentum drift, the observed order of convergence, and each integrator against its "
                                   "exact discrete solution. Writes accuracy.csv and accuracy.png to --output-dir.")
    p.add_argument("--output-dir", default="bench-results", metavar="DIR",
                   help="folder for accuracy.csv and accuracy.png (default: bench-results)")
    p.add_argument("--quick", action="store_true",
                   help=f"a smaller sweep ({QUICK_POINTS} time steps instead of {POINTS}) for a fast look")
    p.add_argument("--scenes", metavar="DIR", help="folder of scenes with closed forms (default: assets/Analytic)")
    p.add_argument("--repeats", type=int, default=REPEATS, metavar="R",
                   help=f"runs per point whose minimum wall time is reported (default {REPEATS})")
    p.set_defaults(run=main)


def main(args) -> int:
    from massspring.reference.scene_file import SceneError

    if args.repeats < 1:
        raise SceneError(f"--repeats {args.repeats}: expected a whole number >= 1")
    scenes = analytic_scenes(args.scenes)
    points = QUICK_POINTS if args.quick else POINTS
    started = time.perf_counter()
    reports = []
    for path in scenes:
        try:
            reports.append(run_case(path, points=points, repeats=args.repeats))
        except NoClosedForm as exc:
            print(f"warning: skipped {path}: {exc}", file=sys.stderr)
    if not reports:
        raise SceneError(f"{args.scenes or default_scenes('Analytic')}: none of the scenes has a known closed form")
    print(format_report(reports))
    os.makedirs(args.output_dir, exist_ok=True)
    table = os.path.join(args.output_dir, "accuracy.csv")
    write_csv(reports, table)
    picture = os.path.join(args.output_dir, "accuracy.png")
    print()
    if plot(reports, picture):
        print(f"wrote {table} and {picture} ({time.perf_counter() - started:.0f} s)")
    else:
        print(f"wrote {table}; the plot needs matplotlib: pip install \".[plot]\" ({time.perf_counter() - started:.0f} s)")
    return 0
