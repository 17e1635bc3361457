"""Closed-form solutions of the scenes in ``assets/Analytic/``, and the integrators' exact discrete ones.

:func:`solution_for` recognises a scene by its structure and builds its solution from the
scene's own parameters (masses, k, l0, b, G, gravity, drag, initial state), so the scene file is
the only place the numbers live:

- **a linear spring**: one free particle on a spring to a fixed one, moving along the spring
  (no velocity across it) and never reaching the anchor, or any motion on a zero-rest-length
  undamped spring (whose force -k d is linear in every direction). Along the spring the stretch
  u obeys u'' = -omega^2 u - gamma u' with omega^2 = k / m and gamma = (b + b_drag) / m, solved
  as u = e^(-gamma t / 2) (u0 C(t) + (v0 + gamma u0 / 2) S(t)) with C, S = cos, sin / w (under-
  damped, w^2 = omega^2 - gamma^2 / 4), 1, t (critical) or cosh, sinh / w (over-damped).
- **the Kepler problem**: two particles attracting each other by gravitation only, either both
  free (the centre of mass moves uniformly, the relative position follows Kepler with
  mu = G (m_1 + m_2)) or one fixed (mu = G m_fixed). Bound orbits only. The position at time t
  comes from Kepler's equation E - e sin E = M(t), solved by Newton's method.
- **projectiles with linear drag**: free particles under simple gravity g and drag b only:
  v = v_inf + (v0 - v_inf) e^(-gamma t), x = x0 + v_inf t + (v0 - v_inf) (1 - e^(-gamma t)) / gamma,
  with gamma = b / m and the terminal velocity v_inf = g / gamma (x0 + v0 t + g t^2 / 2 without drag).

Exact discrete solutions (:func:`discrete_solution`), which separate bugs from discretisation
error: an integrator that matches its own recurrence's closed form to rounding is implemented
right, whatever its error against the physics.

- Gravity and drag: every integrator's velocity obeys v_(n+1) = r v_n + (1 - r) v_inf, so
  v_n = v_inf + r^n (v0 - v_inf), with r = 1 - h gamma for explicit and symplectic Euler and
  r = 1 / (1 + h gamma) for both implicit ones (the linearized step is exact for a force linear
  in v). Positions sum the old velocities (explicit) or the new ones (the other three):
  x_n = x0 + h sum_(k<n) v_k or x0 + h sum_(1<=k<=n) v_k. Without drag this is
  x0 + v0 t + g t^2 / 2 - g h t / 2 for explicit Euler and x0 + v0 t + g t^2 / 2 + g h t / 2 for
  symplectic Euler and, since dF/dx = dF/dv = 0 makes the implicit system matrix M itself, for
  linearized implicit and implicit Euler too (t = n h).
- A linear spring: (u, v) is multiplied each step by
  explicit [[1, h], [-h w^2, 1 - h g]]; symplectic [[1 - h^2 w^2, h (1 - h g)], [-h w^2, 1 - h g]];
  implicit and linearized implicit the inverse of [[1, -h], [h w^2, 1 + h g]] (w = omega,
  g = gamma; the linearized step is exact: along the spring the force is linear in x and v).
- Kepler: none (the force is nonlinear).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

INTEGRATORS = ("explicit-euler", "symplectic-euler", "linearized-implicit-euler", "implicit-euler")


class NoClosedForm(ValueError):
    """The scene is not one whose solution this module knows; the message says why."""


# --- the closed forms, as plain functions -----------------------------------------------------

def damped_oscillation(u0: float, v0: float, omega: float, gamma: float, t) -> tuple[np.ndarray, np.ndarray]:
    """(u, u') of u'' = -omega^2 u - gamma u' with u(0) = u0, u'(0) = v0, at times t."""
    t = np.asarray(t, dtype=np.float64)
    disc = omega * omega - 0.25 * gamma * gamma
    if disc > 0:
        w = math.sqrt(disc)
        c, s, dc, ds = np.cos(w * t), np.sin(w * t) / w, -w * np.sin(w * t), np.cos(w * t)
    elif disc < 0:
        w = math.sqrt(-disc)
        c, s, dc, ds = np.cosh(w * t), np.sinh(w * t) / w, w * np.sinh(w * t), np.cosh(w * t)
    else:
        c, s, dc, ds = np.ones_like(t), t, np.zeros_like(t), np.ones_like(t)
    decay = np.exp(-0.5 * gamma * t)
    b = v0 + 0.5 * gamma * u0
    u = decay * (u0 * c + b * s)
    return u, -0.5 * gamma * u + decay * (u0 * dc + b * ds)


def solve_kepler(M, e: float, tol: float = 1e-15, max_iterations: int = 50) -> np.ndarray:
    """Eccentric anomaly E with E - e sin E = M (0 <= e < 1), by Newton's method, elementwise."""
    M = np.asarray(M, dtype=np.float64)
    M = np.remainder(M + math.pi, 2 * math.pi) - math.pi  # in [-pi, pi): where Newton starts well
    E = M + e * np.sin(M) if e < 0.8 else np.where(M >= 0, math.pi, -math.pi) * np.ones_like(M)
    for _ in range(max_iterations):
        step = (E - e * np.sin(E) - M) / (1.0 - e * np.cos(E))
        E = E - step
        if np.max(np.abs(step), initial=0.0) <= tol * max(1.0, float(np.max(np.abs(E), initial=0.0))):
            return E
    raise ArithmeticError(f"Kepler's equation did not converge for e = {e}")


@dataclass(frozen=True)
class KeplerOrbit:
    """A bound two-body orbit: relative position r = x_b - x_a under acceleration -mu r / |r|^3."""

    mu: float
    a: float  # semi-major axis
    e: float  # eccentricity
    n: float  # mean motion 2 pi / period
    M0: float  # mean anomaly at t = 0
    P: np.ndarray  # unit vector towards periapsis
    Q: np.ndarray  # unit vector 90 degrees ahead of P in the direction of motion

    @classmethod
    def from_state(cls, r0, v0, mu: float) -> "KeplerOrbit":
        r0, v0 = np.asarray(r0, dtype=np.float64), np.asarray(v0, dtype=np.float64)
        r, vv = float(np.hypot(*r0)), float(v0 @ v0)
        inverse_a = 2.0 / r - vv / mu
        if not inverse_a > 0:
            raise NoClosedForm(f"the two bodies are not bound (specific energy {vv / 2 - mu / r:.3g} >= 0); "
                               "only elliptic orbits have this closed form")
        a = 1.0 / inverse_a
        h = float(r0[0] * v0[1] - r0[1] * v0[0])
        e_vec = ((vv - mu / r) * r0 - float(r0 @ v0) * v0) / mu
        e = float(np.hypot(*e_vec))
        P = e_vec / e if e > 1e-12 else r0 / r
        sign = 1.0 if h >= 0 else -1.0
        Q = sign * np.array([-P[1], P[0]])
        b = a * math.sqrt(max(1.0 - e * e, 0.0))
        E0 = math.atan2(float(r0 @ Q) / b, float(r0 @ P) / a + e)
        return cls(mu, a, e, math.sqrt(mu / a ** 3), E0 - e * math.sin(E0), P, Q)

    @property
    def period(self) -> float:
        return 2 * math.pi / self.n

    def state(self, t) -> tuple[np.ndarray, np.ndarray]:
        """(r, v) at times t, each of shape (len(t), 2)."""
        t = np.atleast_1d(np.asarray(t, dtype=np.float64))
        E = solve_kepler(self.M0 + self.n * t, self.e)
        a, e = self.a, self.e
        b = a * math.sqrt(1.0 - e * e)
        cos, sin = np.cos(E), np.sin(E)
        rate = self.n / (1.0 - e * cos)
        xp, yp = a * (cos - e), b * sin
        vxp, vyp = -a * sin * rate, b * cos * rate
        r = xp[:, None] * self.P + yp[:, None] * self.Q
        v = vxp[:, None] * self.P + vyp[:, None] * self.Q
        return r, v


def projectile(x0, v0, g, gamma: float, t) -> tuple[np.ndarray, np.ndarray]:
    """(x, v) of x'' = g - gamma x' at times t (shape (len(t), 2))."""
    x0, v0, g = (np.asarray(a, dtype=np.float64) for a in (x0, v0, g))
    t = np.atleast_1d(np.asarray(t, dtype=np.float64))[:, None]
    if gamma == 0:
        return x0 + v0 * t + 0.5 * g * t * t, v0 + g * t
    s = gamma * t
    grown = -np.expm1(-s) / gamma  # (1 - e^(-gamma t)) / gamma, accurate for small gamma t
    # (t - grown) / gamma = t^2 (1/2 - s/6 + s^2/24 - s^3/120 ...), by its series where s is small
    series = t * t * (0.5 - s / 6 + s * s / 24 - s ** 3 / 120)
    with np.errstate(divide="ignore", invalid="ignore"):
        direct = (t - grown) / gamma
    lag = np.where(np.abs(s) < 1e-3, series, direct)
    return x0 + v0 * grown + g * lag, v0 * np.exp(-s) + g * grown


# --- the discrete solutions ---------------------------------------------------------------------

def drag_discrete(x0, v0, g, gamma: float, h: float, steps: int, integrator: str) -> tuple[np.ndarray, np.ndarray]:
    """Frames 0..steps of ``integrator`` on x'' = g - gamma x' (module docstring), shape (steps + 1, 2)."""
    x0, v0, g = (np.asarray(a, dtype=np.float64) for a in (x0, v0, g))
    n = np.arange(steps + 1, dtype=np.float64)[:, None]
    old = integrator == "explicit-euler"  # positions from the old velocities
    if gamma == 0:
        sums = n * v0 + h * g * (n * (n - 1) / 2 if old else n * (n + 1) / 2)
        return x0 + h * sums, v0 + n * h * g
    r = 1.0 - h * gamma if integrator in ("explicit-euler", "symplectic-euler") else 1.0 / (1.0 + h * gamma)
    v_inf = g / gamma
    power = r ** n
    v = v_inf + power * (v0 - v_inf)
    geometric = (1.0 - power) / (1.0 - r) * (1.0 if old else r)  # sum of r^k over the k used
    return x0 + h * (n * v_inf + geometric * (v0 - v_inf)), v


def spring_step_matrix(omega: float, gamma: float, h: float, integrator: str) -> np.ndarray:
    """The 2x2 matrix one step applies to (u, u') of u'' = -omega^2 u - gamma u' (module docstring)."""
    w2 = omega * omega
    if integrator == "explicit-euler":
        return np.array([[1.0, h], [-h * w2, 1.0 - h * gamma]])
    if integrator == "symplectic-euler":
        return np.array([[1.0 - h * h * w2, h * (1.0 - h * gamma)], [-h * w2, 1.0 - h * gamma]])
    return np.linalg.inv(np.array([[1.0, -h], [h * w2, 1.0 + h * gamma]]))


def spring_discrete(u0: float, v0: float, omega: float, gamma: float, h: float, steps: int,
                    integrator: str) -> tuple[np.ndarray, np.ndarray]:
    """(u_n, u'_n) for n = 0..steps: powers of the step matrix applied to (u0, v0)."""
    A = spring_step_matrix(omega, gamma, h, integrator)
    out = np.empty((steps + 1, 2))
    state = np.array([u0, v0], dtype=np.float64)
    out[0] = state
    power = np.eye(2)
    for n in range(1, steps + 1):  # A^n by repeated products (as exact as the binary powers, and simpler)
        power = A @ power
        out[n] = power @ state
    return out[:, 0], out[:, 1]


# --- energies and momenta of whole trajectories -----------------------------------------------------

def frame_energies(spec, X: np.ndarray, V: np.ndarray) -> np.ndarray:
    """Total energy of every frame (F, 2N) of ``spec``'s scene: kinetic plus every potential."""
    X, V = np.atleast_2d(X), np.atleast_2d(V)
    m = np.repeat(spec.mass.astype(np.float64), 2)
    free = ~np.repeat(spec.fixed, 2)
    total = 0.5 * np.sum((m * free) * V * V, axis=1)
    P = X.reshape(len(X), -1, 2)
    if len(spec.spring_k):
        e = spec.spring_endpoints
        l = np.linalg.norm(P[:, e[:, 0]] - P[:, e[:, 1]], axis=2)
        total = total + 0.5 * np.sum(spec.spring_k * (l - spec.spring_l0) ** 2, axis=1)
    if len(spec.gravitation_G):
        e = spec.gravitation_pairs
        l = np.linalg.norm(P[:, e[:, 0]] - P[:, e[:, 1]], axis=2)
        gmm = spec.gravitation_G * spec.mass[e[:, 0]] * spec.mass[e[:, 1]]
        total = total - np.sum(gmm / l, axis=1)
    for fx, fy in spec.gravity:
        total = total - np.sum(spec.mass * (fx * P[:, :, 0] + fy * P[:, :, 1]), axis=1)
    return total


def frame_momenta(spec, X: np.ndarray, V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Linear momentum (F, 2) and angular momentum about the origin (F,) of the free particles."""
    X, V = np.atleast_2d(X), np.atleast_2d(V)
    m = np.where(spec.fixed, 0.0, spec.mass)
    P, W = X.reshape(len(X), -1, 2), V.reshape(len(V), -1, 2)
    momentum = np.einsum("p,fpc->fc", m, W)
    angular = np.einsum("p,fp->f", m, P[:, :, 0] * W[:, :, 1] - P[:, :, 1] * W[:, :, 0])
    return momentum, angular


# --- a scene's solution ---------------------------------------------------------------------------

@dataclass
class Solution:
    """The closed form of one scene, and what a report needs to know about it."""

    kind: str  # "spring", "kepler" or "projectile"
    title: str  # plain words with the parameters
    omega: float  # the rate h is measured against (h * omega): omega_0, the mean motion, or b / m
    omega_name: str  # what omega is, for table headings
    length: float  # length scale errors are divided by
    length_name: str
    conserves_momentum: bool
    conserves_angular_momentum: bool
    exact: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]  # t (F,) -> x, v (F, 2N)
    discrete: Callable[[str, float, int], tuple[np.ndarray, np.ndarray] | None]  # (integrator, h, steps) -> x, v
    limits: dict[str, float]  # theoretical largest stable h per integrator (inf: none; 0: unstable for every h)
    limit_note: str


def solution_for(spec) -> Solution:
    """The closed form of ``spec``'s scene, or NoClosedForm saying why there is none."""
    springs, pairs = len(spec.spring_k), len(spec.gravitation_G)
    if springs and not pairs and not spec.gravity:
        return _spring_solution(spec)
    if pairs and not springs and not spec.gravity and not spec.drag:
        return _kepler_solution(spec)
    if not springs and not pairs and (spec.gravity or spec.drag):
        return _projectile_solution(spec)
    raise NoClosedForm(f"{spec.path}: no closed form for this combination of forces (known: one spring to a fixed "
                       "particle; two gravitating bodies; free particles under gravity and drag)")


def _stacked(spec, parts: dict[int, np.ndarray]) -> np.ndarray:
    """(F, 2N) positions from per-particle (F, 2) arrays; particles not given stay where they start."""
    frames = len(next(iter(parts.values())))
    out = np.tile(spec.position.ravel().astype(np.float64), (frames, 1))
    for p, values in parts.items():
        out[:, 2 * p:2 * p + 2] = values
    return out


def _zeros_but(spec, parts: dict[int, np.ndarray]) -> np.ndarray:
    frames = len(next(iter(parts.values())))
    out = np.zeros((frames, 2 * spec.num_particles))
    for p, values in parts.items():
        out[:, 2 * p:2 * p + 2] = values
    return out


def _spring_solution(spec) -> Solution:
    from massspring.reference.diagnostics import stability_limit

    if len(spec.spring_k) != 1 or spec.num_particles != 2 or spec.fixed.sum() != 1:
        raise NoClosedForm(f"{spec.path}: the spring closed form needs exactly one spring, from a fixed particle to "
                           "a free one")
    anchor, free = (0, 1) if spec.fixed[0] else (1, 0)
    k, l0, b = float(spec.spring_k[0]), float(spec.spring_l0[0]), float(spec.spring_b[0])
    m = float(spec.mass[free])
    omega, gamma = math.sqrt(k / m), (b + float(sum(spec.drag))) / m
    a = spec.position[anchor].astype(np.float64)
    d0, v0 = spec.position[free] - a, spec.velocity[free].astype(np.float64)
    l = float(np.hypot(*d0))
    if l0 == 0 and b == 0:  # linear in every direction: each axis separately
        def axes(fn):
            return [fn(float(d0[c]), float(v0[c])) for c in range(2)]
        length = max(math.hypot(*d0), math.hypot(*v0) / omega)

        def exact(t):
            (ux, vx), (uy, vy) = axes(lambda u, w: damped_oscillation(u, w, omega, gamma, t))
            return (_stacked(spec, {free: a + np.stack([ux, uy], axis=1)}),
                    _zeros_but(spec, {free: np.stack([vx, vy], axis=1)}))

        def discrete(integrator, h, steps):
            (ux, vx), (uy, vy) = axes(lambda u, w: spring_discrete(u, w, omega, gamma, h, steps, integrator))
            return (_stacked(spec, {free: a + np.stack([ux, uy], axis=1)}),
                    _zeros_but(spec, {free: np.stack([vx, vy], axis=1)}))
        title = f"zero-rest-length spring: k = {k:g}, m = {m:g}, omega = {omega:.4g} rad/s"
    else:
        if l == 0:
            raise NoClosedForm(f"{spec.path}: the particles start at the same point; the spring has no direction")
        n = d0 / l
        if abs(float(n[0] * v0[1] - n[1] * v0[0])) > 1e-12 * max(1.0, float(np.hypot(*v0))):
            raise NoClosedForm(f"{spec.path}: the free particle moves across the spring; only motion along it is linear")
        u0, w0 = l - l0, float(n @ v0)
        horizon = np.linspace(0.0, spec.duration or 2 * math.pi / omega, 4001)
        amplitude = float(np.max(np.abs(damped_oscillation(u0, w0, omega, gamma, horizon)[0])))
        if amplitude >= l0:  # a swing that reaches the anchor leaves the linear regime
            raise NoClosedForm(f"{spec.path}: the oscillation (amplitude {amplitude:g}) would reach the anchor "
                               f"(rest length {l0:g}); the closed form needs amplitude < l0")
        length = amplitude

        def place(u, w):
            return (_stacked(spec, {free: a + (l0 + u)[:, None] * n}), _zeros_but(spec, {free: w[:, None] * n}))

        def exact(t):
            return place(*damped_oscillation(u0, w0, omega, gamma, t))

        def discrete(integrator, h, steps):
            return place(*spring_discrete(u0, w0, omega, gamma, h, steps, integrator))
        regime = ("undamped" if gamma == 0 else "underdamped" if gamma < 2 * omega
                  else "critically damped" if gamma == 2 * omega else "overdamped")
        damping = f", b = {b:g} (gamma = {gamma:.4g}/s, zeta = {gamma / (2 * omega):.3g})" if gamma else ""
        title = f"{regime} spring: k = {k:g}, m = {m:g}, l0 = {l0:g}{damping}, omega_0 = {omega:.4g} rad/s"
    limits = {name: stability_limit(name, omega, gamma) for name in INTEGRATORS}
    if gamma == 0:
        note = "theory: explicit Euler unstable for every h (energy x (1 + (h omega)^2) per step); symplectic h omega < 2"
    else:
        note = (f"theory: explicit stable for h omega < {limits['explicit-euler'] * omega:.3g}, "
                f"symplectic for h omega < {limits['symplectic-euler'] * omega:.3g}")
    return Solution("spring", title, omega, "omega_0 = sqrt(k/m)", length, "amplitude",
                    False, False, exact, discrete, limits, note + "; both implicit ones stable for every h")


def _kepler_solution(spec) -> Solution:
    if len(spec.gravitation_G) != 1 or spec.num_particles != 2 or spec.fixed.all():
        raise NoClosedForm(f"{spec.path}: the Kepler closed form needs two particles and one gravitational pair")
    (i, j), G = spec.gravitation_pairs[0], float(spec.gravitation_G[0])
    i, j = int(i), int(j)
    m = spec.mass.astype(np.float64)
    x0, v0 = spec.position.astype(np.float64), spec.velocity.astype(np.float64)
    if spec.fixed[i] or spec.fixed[j]:
        centre, body = (i, j) if spec.fixed[i] else (j, i)
        mu = G * m[centre]
        orbit = KeplerOrbit.from_state(x0[body] - x0[centre], v0[body], mu)

        def exact(t):
            r, v = orbit.state(t)
            return _stacked(spec, {body: x0[centre] + r}), _zeros_but(spec, {body: v})
        free_note = f"body m = {m[body]:g} about a fixed centre m = {m[centre]:g}"
        conserves = False
    else:
        M = m[i] + m[j]
        mu = G * M
        orbit = KeplerOrbit.from_state(x0[j] - x0[i], v0[j] - v0[i], mu)
        R0, V0 = (m[i] * x0[i] + m[j] * x0[j]) / M, (m[i] * v0[i] + m[j] * v0[j]) / M

        def exact(t):
            r, v = orbit.state(t)
            R, V = R0 + np.asarray(t, dtype=np.float64)[:, None] * V0, np.broadcast_to(V0, r.shape)
            return (_stacked(spec, {i: R - m[j] / M * r, j: R + m[i] / M * r}),
                    _zeros_but(spec, {i: V - m[j] / M * v, j: V + m[i] / M * v}))
        free_note = f"two free bodies, m = {m[i]:g} and {m[j]:g}"
        conserves = True
    title = (f"Kepler ellipse: {free_note}, G = {G:.6g}, a = {orbit.a:.4g}, e = {orbit.e:.3g}, "
             f"period {orbit.period:.4g} s")
    limits = {name: math.inf for name in INTEGRATORS}
    return Solution("kepler", title, orbit.n, "mean motion n = 2 pi / period", orbit.a, "semi-major axis a",
                    conserves, True, exact, lambda integrator, h, steps: None, limits,
                    "no linear stability limit (nonlinear); explicit Euler spirals out, implicit Euler spirals in")


def _projectile_solution(spec) -> Solution:
    free = np.flatnonzero(~spec.fixed)
    if not len(free):
        raise NoClosedForm(f"{spec.path}: no free particle")
    g = np.sum(np.array(spec.gravity, dtype=np.float64).reshape(-1, 2), axis=0)
    b = float(sum(spec.drag))
    m = spec.mass.astype(np.float64)
    gammas = {int(p): b / m[p] for p in free}
    x0, v0 = spec.position.astype(np.float64), spec.velocity.astype(np.float64)

    def exact(t):
        states = {p: projectile(x0[p], v0[p], g, gammas[p], t) for p in gammas}
        return _stacked(spec, {p: s[0] for p, s in states.items()}), _zeros_but(spec, {p: s[1] for p, s in states.items()})

    def discrete(integrator, h, steps):
        states = {p: drag_discrete(x0[p], v0[p], g, gammas[p], h, steps, integrator) for p in gammas}
        return _stacked(spec, {p: s[0] for p, s in states.items()}), _zeros_but(spec, {p: s[1] for p, s in states.items()})
    gamma = max(gammas.values())
    horizon = spec.duration or 1.0
    end, _ = exact(np.array([horizon]))
    length = max(float(np.max(np.abs(end[0] - spec.position.ravel()))), 1e-300)
    rate = gamma if gamma > 0 else 1.0 / horizon
    limits = {name: (2.0 / gamma if gamma > 0 and name in ("explicit-euler", "symplectic-euler") else math.inf)
              for name in INTEGRATORS}
    title = (f"projectile: g = ({g[0]:g}, {g[1]:g}), drag b = {b:g}, m = {', '.join(f'{m[p]:g}' for p in free)}"
             + (f" (gamma = b/m = {gamma:.4g}/s, terminal speed {float(np.hypot(*g)) / gamma:.4g} m/s)" if gamma else ""))
    note = ("theory: explicit and symplectic Euler stable for h gamma < 2 (velocity factor 1 - h gamma), "
            "both implicit ones for every h" if gamma else "no stability limit (the force is constant)")
    return Solution("projectile", title, rate, "gamma = b / m" if gamma else "1 / duration", length,
                    "distance travelled", False, False, exact, discrete, limits, note)
