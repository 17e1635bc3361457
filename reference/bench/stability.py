"""``massspring bench stability``: the largest stable time step of each integrator on the hard cases.

For every scene of ``assets/HardCases/`` the largest stable dt of each integrator is found by
bisection and printed next to the theoretical limit (:func:`reference.diagnostics.stability_limit`)
and the estimate the blow-up diagnostics would give (:func:`reference.diagnostics.stiffest_vibration`).

Definition of a stable run. From the scene's initial state, ``STEPS`` steps of size h are taken;
the run is stable when the state stays finite and the total energy E never exceeds
E0 + STABLE_GROWTH * S, with S the initial energy scale of
:func:`reference.watch.energy_scale` (kinetic energy plus |potential energy|),
checked every ``CHECK_EVERY`` steps; a run stops at the first failed check. A bounded but large
oscillation (symplectic Euler just below its limit) passes; any exponential growth fails once it
has had STEPS steps to show, so the measured limit of a slowly growing instability (explicit
Euler on a lightly damped spring) lies a little above the true one, and for explicit Euler on an
undamped spring (unstable for every h; its energy grows by 1 + (h omega)^2 per step) the
measured value is where STEPS steps multiply the energy by about STABLE_GROWTH: (h omega)^2 ~
ln(STABLE_GROWTH) / STEPS.

For the close approach under gravitation (no linear theory) each trial run covers only the
encounter, with the same definition of stable: it starts from the closed-form (Kepler) state
W before periapsis and ends W after it, W = max(ENCOUNTER_WINDOW tau_p, 10 h) with the pericentre
time scale tau_p = sqrt(r_p^3 / (G (m_1 + m_2))), since a whole orbit at such steps would take
millions of them; S is taken at the start of the window. Stable there means only that the
energy does not run away: keeping the orbit itself (|dE| <= 0.1 |E|, a 10% change of the
semi-major axis) needs steps far below tau_p on this orbit.

Bisection. h_ref is the theoretical limit where it is finite and positive, else 2 / omega for a
vibration or tau_p for an encounter. If h_hi = HIGH * h_ref is stable the result is ">= h_hi"
(no limit found); if h_lo = LOW * h_ref is not, "< h_lo"; otherwise h is bisected geometrically
until h_hi / h_lo < 1 + TOLERANCE and h_lo is reported. This assumes that stability is monotone in
h, which holds for the linear cases. For the encounter it does not (linearized implicit Euler
fails at 0.1 tau_p and passes at 1000 tau_p), so its bracket, ENCOUNTER_LOW to ENCOUNTER_HIGH
times tau_p, is first sampled at ENCOUNTER_SCAN log-spaced steps from the smallest up, and the
bisection runs between the last stable sample and the first unstable one: the result is the
largest step below which every sample was stable. A Newton failure of implicit Euler counts as
unstable.
"""
from __future__ import annotations

import copy
import csv
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from massspring.reference.bench.common import SHORT, STABLE_GROWTH, default_scenes, table
from massspring.reference.bench.analytic import INTEGRATORS

STEPS = 10_000
QUICK_STEPS = 2_000
CHECK_EVERY = 10
LOW, HIGH = 1e-4, 10.0  # the bisection's bracket, in units of h_ref
TOLERANCE = 1e-3  # relative width at which the bisection stops
QUICK_TOLERANCE = 1e-2
ENCOUNTER_WINDOW = 100.0  # pericentre time scales on either side of periapsis (at least 10 steps)
ENCOUNTER_LOW, ENCOUNTER_HIGH = 1e-2, 1e3  # the bracket for an encounter, in units of tau_p
ENCOUNTER_SCAN = 16  # log-spaced samples of that bracket before bisecting (stability is not monotone there)

# Why a measured limit differs from the linear theory, where it does (printed under the table).
NOTES = {
    "long_run": "symplectic below theory: its bounded energy oscillation (peak E0 / (1 - h omega / 2)) swings the "
                "particle (amplitude 0.5) past the anchor (l0 = 1) from h omega ~ 1.5, where the spring is no longer linear",
    "fixed_spring": "symplectic a little below theory: the free particle also swings sideways, and its large "
                    "near-limit oscillation leaves the linear regime",
}

# What the table says about a hard case that has no time step to bisect.
NOT_BISECTED = {
    "coincident_particles": "no stable dt: the spring's force is undefined at the start (the run stops at step 1 with a diagnostic)",
    "past_stability_limit": "the stiff_spring scene with dt = 0.0025, above its symplectic limit: see stiff_spring",
}


@dataclass
class Theory:
    """The linear theory of a case: its stiffest vibration and each integrator's limit."""

    omega: float
    gamma: float
    limits: dict[str, float]  # inf: no limit; 0: unstable for every h
    words: str  # what vibrates, and the formula used
    encounter: dict | None = None  # for the gravitation case: the pericentre data


@dataclass
class Result:
    integrator: str
    value: float | None
    relation: str  # "=", ">=", "<"
    theory: float | None
    estimate: float | None  # what reference.diagnostics would say
    trials: int
    seconds: float


@dataclass
class CaseResult:
    name: str
    theory: Theory | None
    results: list[Result] = field(default_factory=list)
    note: str = ""


# --- theory ---------------------------------------------------------------------------------------

def theory_for(spec) -> Theory:
    """Closed-form stability data: a single spring (two-particle formula), a particle held by many
    springs to fixed anchors (the 2x2 stiffness of all of them), or a two-body encounter."""
    from massspring.reference.diagnostics import spring_vibrations, stability_limit

    if len(spec.gravitation_G) and not len(spec.spring_k):
        return _encounter_theory(spec)
    ends = spec.spring_endpoints
    moving = np.flatnonzero(~(spec.fixed[ends[:, 0]] & spec.fixed[ends[:, 1]]))
    free = np.flatnonzero(~spec.fixed)
    if len(moving) == 1:
        s = int(moving[0])
        vib = spring_vibrations(spec)
        omega, gamma = float(vib.omega[s]), float(vib.gamma[s])
        words = (f"one spring: omega^2 = k / mu = {spec.spring_k[s]:g} / {vib.mass[s]:.6g}"
                 + (f", gamma = b / mu = {gamma:.4g}" if gamma else ""))
    elif len(free) == 1 and spec.fixed[ends[moving]].sum() == len(moving):
        p = int(free[0])
        K = np.zeros((2, 2))
        x = spec.position
        for s in moving:
            i, j = ends[s]
            d = x[i] - x[j]
            l = float(np.hypot(*d))
            n = d / l
            nn = np.outer(n, n)
            K += spec.spring_k[s] * (nn + (1 - spec.spring_l0[s] / l) * (np.eye(2) - nn))
        top = float(np.linalg.eigvalsh(K)[-1])
        omega, gamma = math.sqrt(top / spec.mass[p]), 0.0
        words = (f"particle {p} on {len(moving)} springs to fixed anchors: omega^2 = largest eigenvalue of "
                 f"sum k (n n^T + (1 - l0/l)(I - n n^T)) / m = {top:.6g} / {spec.mass[p]:g}")
    else:
        raise ValueError(f"{spec.path}: no closed-form stability theory for this scene")
    limits = {name: stability_limit(name, omega, gamma) for name in INTEGRATORS}
    return Theory(omega, gamma, limits, words)


def _encounter_theory(spec) -> Theory:
    from massspring.reference.bench.analytic import KeplerOrbit

    (i, j), G = (int(q) for q in spec.gravitation_pairs[0]), float(spec.gravitation_G[0])
    m = spec.mass
    mu = G * (m[i] + m[j])
    x0, v0 = spec.position, spec.velocity
    orbit = KeplerOrbit.from_state(x0[j] - x0[i], v0[j] - v0[i], mu)
    r_p = orbit.a * (1 - orbit.e)
    tau = math.sqrt(r_p ** 3 / mu)
    # time of the first periapsis passage: the mean anomaly reaches 2 pi (or 0 from below)
    t_p = ((2 * math.pi - orbit.M0) % (2 * math.pi)) / orbit.n
    words = (f"close approach: periapsis r_p = {r_p:.3g} at t = {t_p:.4g} s, time scale "
             f"tau_p = sqrt(r_p^3 / (G (m_i + m_j))) = {tau:.3g} s; no linear limit")
    return Theory(1.0 / tau, 0.0, {name: math.inf for name in INTEGRATORS}, words,
                  encounter={"orbit": orbit, "tau": tau, "t_p": t_p, "pair": (i, j)})


# --- one trial --------------------------------------------------------------------------------------

def stable(spec, integrator: str, h: float, steps: int = STEPS) -> bool:
    """Whether ``steps`` steps of size h keep the state finite and E <= E0 + STABLE_GROWTH * S."""
    from massspring.reference.components import build_scene
    from massspring.reference.watch import energy_scale
    from massspring.reference.implicit_euler import NewtonDidNotConverge
    from massspring.reference.simulation import make_integrator

    scene = build_scene(spec)
    step = make_integrator(integrator).step
    e0, scale = energy_scale(scene)
    bound = e0 + STABLE_GROWTH * scale
    with np.errstate(all="ignore"):
        for n in range(1, steps + 1):
            try:
                step(scene, h)
            except NewtonDidNotConverge:
                return False
            if not n % CHECK_EVERY or n == steps:
                total = scene.energies()[2]
                if not total <= bound:  # also catches NaN
                    return False
    return bool(np.isfinite(scene.x).all() and np.isfinite(scene.v).all())


def encounter_spec(spec, theory: Theory, h: float):
    """(spec, steps): the scene started W before periapsis (module docstring), and the steps to W after."""
    enc = theory.encounter
    orbit, tau, t_p, (i, j) = enc["orbit"], enc["tau"], enc["t_p"], enc["pair"]
    window = min(max(ENCOUNTER_WINDOW * tau, 10 * h), 0.5 * orbit.period)
    start = t_p - window
    r, v = orbit.state([start])
    m = spec.mass
    M = m[i] + m[j]
    R0 = (m[i] * spec.position[i] + m[j] * spec.position[j]) / M
    V0 = (m[i] * spec.velocity[i] + m[j] * spec.velocity[j]) / M
    trial = copy.copy(spec)
    trial.position, trial.velocity = spec.position.astype(np.float64), spec.velocity.astype(np.float64)
    trial.position[i], trial.position[j] = R0 + start * V0 - m[j] / M * r[0], R0 + start * V0 + m[i] / M * r[0]
    trial.velocity[i], trial.velocity[j] = V0 - m[j] / M * v[0], V0 + m[i] / M * v[0]
    return trial, max(1, math.ceil(2 * window / h))


def _encounter_test(spec, theory: Theory, integrator: str):
    def test(h: float) -> bool:
        trial, steps = encounter_spec(spec, theory, h)
        return stable(trial, integrator, h, steps)
    return test


def largest_stable(is_stable, h_ref: float, tolerance: float = TOLERANCE, low: float = LOW,
                   high: float = HIGH, scan: int = 0) -> tuple[float, str, int]:
    """(h, relation, trials) by geometric bisection of ``is_stable(h)`` on [low, high] * h_ref.

    With ``scan``, the bracket is first sampled at that many log-spaced steps from the smallest up,
    and the bisection runs between the last stable sample and the first unstable one: the result
    is then the largest h below which every sample was stable (for a stability that is not
    monotone in h)."""
    lo, hi = low * h_ref, high * h_ref
    if scan:
        samples = np.geomspace(lo, hi, scan)
        trials = 0
        for k, h in enumerate(samples):
            trials += 1
            if not is_stable(float(h)):
                break
        else:
            return hi, ">=", trials
        if k == 0:
            return lo, "<", trials
        lo, hi = float(samples[k - 1]), float(samples[k])
    else:
        if is_stable(hi):
            return hi, ">=", 1
        if not is_stable(lo):
            return lo, "<", 2
        trials = 2
    while hi / lo > 1 + tolerance:
        mid = math.sqrt(lo * hi)
        trials += 1
        if is_stable(mid):
            lo = mid
        else:
            hi = mid
    return lo, "=", trials


def run_case(path, integrators=INTEGRATORS, steps: int = STEPS, tolerance: float = TOLERANCE) -> CaseResult:
    from massspring.reference.diagnostics import stiffest_vibration
    from massspring.reference.scene_file import load_scene

    path = Path(path)
    if path.stem in NOT_BISECTED:
        return CaseResult(path.stem, None, note=NOT_BISECTED[path.stem])
    spec = load_scene(path)
    theory = theory_for(spec)
    vibration = None if theory.encounter else stiffest_vibration(spec)
    result = CaseResult(path.stem, theory)
    for integrator in integrators:
        limit = theory.limits[integrator]
        if theory.encounter:
            h_ref, bracket, scan = theory.encounter["tau"], (ENCOUNTER_LOW, ENCOUNTER_HIGH), ENCOUNTER_SCAN
            test = _encounter_test(spec, theory, integrator)
        else:
            h_ref, bracket, scan = (limit if 0 < limit < math.inf else 2.0 / theory.omega), (LOW, HIGH), 0
            test = lambda h, i=integrator: stable(spec, i, h, steps)  # noqa: E731
        started = time.perf_counter()
        value, relation, trials = largest_stable(test, h_ref, tolerance, *bracket, scan=scan)
        estimate = vibration.limit(integrator) if vibration is not None else None
        result.results.append(Result(integrator, value, relation, None if theory.encounter else limit,
                                     estimate, trials, time.perf_counter() - started))
    return result


def hard_cases(folder=None) -> list[Path]:
    folder = Path(folder) if folder else default_scenes("HardCases")
    scenes = sorted(p for p in folder.glob("*.xml") if not p.name.startswith("test"))
    if not scenes:
        from massspring.reference.scene_file import SceneError
        raise SceneError(f"{folder}: no hard-case scenes (*.xml) found; pass --scenes DIR")
    return scenes


# --- reporting ------------------------------------------------------------------------------------

def _limit(value: float | None) -> str:
    if value is None:
        return "-"
    if value == 0:
        return "none (unstable for every h)"
    if math.isinf(value):
        return "none (stable for every h)"
    return f"{value:.4g}"


def format_report(cases: list[CaseResult], steps: int = STEPS) -> str:
    lines = [f"Largest stable time step by bisection. Stable: {steps} steps from the initial state keep the state finite "
             f"and the energy E <= E0 + {STABLE_GROWTH:g} S (S = K0 + |U0|, the initial kinetic energy plus the size of the potential); "
             f"near_collision: the same, through the close approach only. 'measured / theory' is 1 where they agree; "
             f"'diagnostics' is the limit the blow-up message would quote."]
    rows = []
    for case in cases:
        if case.theory is None:
            continue
        for r in case.results:
            measured = f"{r.relation} {r.value:.4g}" if r.relation != "=" else f"{r.value:.4g}"
            ratio = (f"{r.value / r.theory:.3f}" if r.theory and 0 < r.theory < math.inf and r.relation == "="
                     else "-")
            h_omega = f"{r.value * case.theory.omega:.4g}" if not case.theory.encounter else f"{r.value * case.theory.omega:.3g} (h/tau_p)"
            rows.append([case.name, SHORT[r.integrator], measured, h_omega, _limit(r.theory), ratio,
                         _limit(r.estimate) if r.estimate is not None else "-"])
    lines += table(["case", "integrator", "largest stable dt", "h*omega", "theory", "measured / theory",
                     "diagnostics"], rows)
    lines += [f"  {case.name}: {case.note}" for case in cases if case.theory is None]
    lines += [f"  {case.name}: {NOTES[case.name]}" for case in cases if case.name in NOTES and case.theory is not None]
    lines.append(f"  explicit Euler on an undamped spring is unstable for every h; the measured value is where {steps} steps "
                 f"multiply its energy by about {STABLE_GROWTH + 1:g}: (h omega)^2 ~ ln({STABLE_GROWTH + 1:g}) / {steps}, "
                 f"h omega ~ {math.sqrt(math.log(STABLE_GROWTH + 1) / steps):.3g}")
    lines.append(f"  symplectic Euler just below its limit oscillates with peak energy E0 / (1 - h omega / 2), which passes "
                 f"the bound for h omega > 2 {STABLE_GROWTH:g} / {STABLE_GROWTH + 1:g} = {2 * STABLE_GROWTH / (STABLE_GROWTH + 1):.3f}: "
                 "hence measured / theory = 0.990 on the undamped springs")
    lines.append("")
    lines.append("Theory used per case:")
    for case in cases:
        if case.theory is not None:
            lines.append(f"  {case.name}: {case.theory.words}; omega = {case.theory.omega:.6g} rad/s")
    return "\n".join(lines)


def write_csv(cases: list[CaseResult], path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "integrator", "relation", "largest_stable_dt", "theory", "diagnostics", "omega", "trials",
                    "seconds", "note"])
        for case in cases:
            if case.theory is None:
                w.writerow([case.name, "", "", "", "", "", "", "", "", case.note])
            for r in case.results:
                w.writerow([case.name, r.integrator, r.relation, repr(r.value), repr(r.theory), repr(r.estimate),
                            repr(case.theory.omega), r.trials, f"{r.seconds:.3f}", case.note])


# --- the command ----------------------------------------------------------------------------------

def add_parser(sub) -> None:
    p = sub.add_parser("stability", help="largest stable time step of each integrator on the hard cases",
                       description="For every scene of assets/HardCases, the largest stable time step of each "
                                   "integrator found by bisection, next to the theoretical limit and the estimate of "
                                   "the blow-up diagnostics. Writes stability.csv to --output-dir.")
    p.add_argument("--output-dir", default="bench-results", metavar="DIR",
                   help="folder for stability.csv (default: bench-results)")
    p.add_argument("--quick", action="store_true",
                   help=f"shorter trial runs ({QUICK_STEPS} steps) and a coarser bisection ({QUICK_TOLERANCE:g})")
    p.add_argument("--scenes", metavar="DIR", help="folder of hard-case scenes (default: assets/HardCases)")
    p.set_defaults(run=main)


def main(args) -> int:
    steps, tolerance = (QUICK_STEPS, QUICK_TOLERANCE) if args.quick else (STEPS, TOLERANCE)
    started = time.perf_counter()
    cases = []
    for path in hard_cases(args.scenes):
        try:
            cases.append(run_case(path, steps=steps, tolerance=tolerance))
        except ValueError as exc:
            print(f"warning: skipped {path}: {exc}", file=sys.stderr)
    print(format_report(cases, steps))
    os.makedirs(args.output_dir, exist_ok=True)
    table = os.path.join(args.output_dir, "stability.csv")
    write_csv(cases, table)
    print(f"\nwrote {table} ({time.perf_counter() - started:.0f} s)")
    return 0
