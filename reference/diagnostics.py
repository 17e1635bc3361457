"""Why a run blew up, in words: stability limits, coincident springs, close approaches, overflow.

:class:`Explainer` names the likely cause of a blow-up that ``reference.watch`` caught, judged
on the last finite state: a spring whose particles coincide, gravitating particles that
coincide, a time step above the explicit integrators' stability limit of the stiffest
vibration, a close approach under gravitation, or numbers leaving the range of float64. The
stability limits and the stiffest vibration are also what ``massspring bench stability``
compares its bisection with.

Stability of one vibration u'' = -omega^2 u - gamma u' (angular frequency omega, damping rate
gamma), from the eigenvalues of one step:

- explicit Euler multiplies by 1 + h s for each root s of s^2 + gamma s + omega^2. Underdamped
  (gamma < 2 omega): |1 + h s|^2 = 1 - h gamma + h^2 omega^2, < 1 iff h < gamma / omega^2; with no
  damping it is unstable for every h (each step multiplies the energy by 1 + h^2 omega^2).
  Critically or overdamped: h < 2 / |s_fastest| = 4 / (gamma + sqrt(gamma^2 - 4 omega^2)).
- symplectic Euler's step matrix on (u, v) has determinant 1 - h gamma and trace
  2 - h gamma - h^2 omega^2; by the Jury criterion it is stable iff h gamma < 2 and
  h^2 omega^2 + 2 h gamma < 4, that is h < 4 / (gamma + sqrt(gamma^2 + 4 omega^2)) (the second
  implies the first), for any damping; 2 / omega undamped.
- linearized implicit and implicit Euler multiply by 1 / (1 - h s), of modulus < 1 for every
  h > 0 (A-stable): no limit.

The vibration of a spring: the relative motion of its two particles along it, omega^2 = k / mu
with the reduced mass mu = m_i m_j / (m_i + m_j) (the free particle's mass when the other is
fixed), gamma = (b + b_drag (m_i^2 + m_j^2) / (m_i + m_j)^2) / mu (the drag term is the exact
Rayleigh quotient of drag on that motion). A particle held by many springs vibrates faster than
any one of them, so the stiffest vibration of the scene is also computed, as the largest
eigenvalue of M^-1 K with K = -dF/dx of the springs at the initial positions (dense up to
``DENSE_MODE_MAX_DOFS`` free unknowns, scipy's Lanczos solver up to ``SPARSE_MODE_MAX_DOFS``),
and named by the particle it is concentrated on.

Gravitation between particles i and j at distance l has the time scale
tau = sqrt(l^3 / (G (m_i + m_j))) (1 / tau is the angular speed of a circular orbit there); a
step much longer than tau/10 jumps across a close approach.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SAFETY = 0.9  # the suggested dt is this fraction of the estimated limit
DENSE_MODE_MAX_DOFS = 600  # free unknowns up to which the stiffest vibration is found by dense eigh
SPARSE_MODE_MAX_DOFS = 200_000  # and beyond which it is not looked for (per-spring estimates only)
CLOSE_APPROACH = 0.1  # a gravitating pair is a likely cause when dt > CLOSE_APPROACH * tau
OVERFLOW = 1e150  # a velocity change or a coordinate this large is about to overflow float64
MANY_SPRINGS = 3  # a particle with this many springs is named as a whole when it vibrates faster
FASTER = 1.25  # ... than FASTER times its stiffest single spring
EXPLICIT = ("explicit-euler", "symplectic-euler")


def stability_limit(integrator: str, omega: float, gamma: float = 0.0) -> float:
    """The largest stable time step for one vibration (module docstring); 0 if every step is
    unstable, inf if none is."""
    omega, gamma = float(omega), float(gamma)
    if integrator == "explicit-euler":
        if gamma <= 0.0:
            return 0.0 if omega > 0.0 else math.inf
        if gamma < 2.0 * omega:
            return gamma / (omega * omega)
        return 4.0 / (gamma + math.sqrt(gamma * gamma - 4.0 * omega * omega))
    if integrator == "symplectic-euler":
        if omega <= 0.0 and gamma <= 0.0:
            return math.inf
        return 4.0 / (gamma + math.sqrt(gamma * gamma + 4.0 * omega * omega))
    return math.inf


@dataclass
class SpringVibrations:
    """Per spring: its two-particle vibration. ``omega`` is 0 where both ends are fixed."""

    omega: np.ndarray  # (S,) rad/s
    gamma: np.ndarray  # (S,) 1/s
    mass: np.ndarray  # (S,) reduced mass, inf where both ends are fixed


def spring_vibrations(spec) -> SpringVibrations:
    ends = spec.spring_endpoints
    m, fixed = spec.mass.astype(np.float64), spec.fixed
    mi, mj = m[ends[:, 0]], m[ends[:, 1]]
    fi, fj = fixed[ends[:, 0]], fixed[ends[:, 1]]
    drag = float(sum(spec.drag))
    with np.errstate(all="ignore"):
        mu = np.where(fi & fj, np.inf, np.where(fi, mj, np.where(fj, mi, mi * mj / (mi + mj))))
        share = np.where(fi | fj, 1.0, (mi * mi + mj * mj) / ((mi + mj) ** 2))
        omega = np.where(np.isinf(mu), 0.0, np.sqrt(spec.spring_k / mu))
        gamma = np.where(np.isinf(mu), 0.0, (spec.spring_b + drag * share) / mu)
    return SpringVibrations(omega, gamma, mu)


@dataclass
class Vibration:
    """The stiffest vibration of a scene, and the words naming what vibrates."""

    omega: float
    gamma: float
    what: str  # e.g. "the spring on edge 3: k = 1e+06, m = 1"
    particle: int | None = None
    spring: int | None = None

    def limit(self, integrator: str) -> float:
        return stability_limit(integrator, self.omega, self.gamma)


def describe_spring(spec, s: int, mass: float | None = None) -> str:
    """'the spring on edge 3: k = 1e+06, m = 1' (m: the reduced mass of its two particles)."""
    i, j = (int(p) for p in spec.spring_endpoints[s])
    if mass is None:
        mass = float(spring_vibrations(spec).mass[s])
    fixed = spec.fixed
    if fixed[i] or fixed[j]:
        m = f"m = {mass:.3g}"
    else:
        m = f"reduced mass m = {mass:.3g} (masses {spec.mass[i]:.3g} and {spec.mass[j]:.3g})"
    b = f", b = {spec.spring_b[s]:.3g}" if spec.spring_b[s] else ""
    return f"the spring on edge {int(spec.spring_edge[s])}: k = {spec.spring_k[s]:.3g}{b}, {m}"


def stiffest_vibration(spec) -> Vibration | None:
    """The scene's fastest spring vibration (module docstring), or None without moving springs."""
    if not len(spec.spring_k):
        return None
    pairs = spring_vibrations(spec)
    if not np.any(pairs.omega > 0):
        return None
    mode = _scene_mode(spec)
    if mode is None:
        s = int(np.argmax(pairs.omega))
        return Vibration(float(pairs.omega[s]), float(pairs.gamma[s]), describe_spring(spec, s, pairs.mass[s]),
                         spring=s)
    omega, gamma, p = mode
    on_p = np.flatnonzero((spec.spring_endpoints == p).any(axis=1))
    if not len(on_p):  # cannot happen for a spring mode, but name something sensible
        s = int(np.argmax(pairs.omega))
        return Vibration(omega, gamma, describe_spring(spec, s, pairs.mass[s]), spring=s)
    s = int(on_p[np.argmax(pairs.omega[on_p])])
    if len(on_p) >= MANY_SPRINGS and omega > FASTER * pairs.omega[s]:
        what = (f"particle {p}, held by {len(on_p)} springs (total k = {spec.spring_k[on_p].sum():.3g}), "
                f"m = {spec.mass[p]:.3g}")
        return Vibration(omega, gamma, what, particle=p)
    return Vibration(omega, gamma, describe_spring(spec, s, pairs.mass[s]), particle=p, spring=s)


def _scene_mode(spec) -> tuple[float, float, int] | None:
    """(omega, gamma, particle) of the largest eigenvalue of M^-1 K of the springs at the initial
    positions, or None if the scene is too large, has no such vibration, or it cannot be found."""
    from massspring.reference.solution.drag_damping_force import DragDampingForce
    from massspring.reference.jacobian import Jacobian, add_jacobians_v, add_jacobians_x
    from massspring.reference.solution.spring_force import SpringForce

    free = ~np.repeat(spec.fixed, 2)
    count = int(free.sum())
    if count == 0 or count > SPARSE_MODE_MAX_DOFS:
        return None
    forces = [SpringForce(spec.spring_endpoints, spec.spring_k, spec.spring_l0, spec.spring_b)]
    forces += [DragDampingForce(b) for b in spec.drag]
    x = spec.position.ravel().astype(np.float64)
    v = np.zeros_like(x)
    m = np.repeat(spec.mass.astype(np.float64), 2)
    Jx, Jv = Jacobian(len(x)), Jacobian(len(x))
    try:
        with np.errstate(all="ignore"):
            add_jacobians_x(forces, x, v, m, Jx)
            add_jacobians_v(forces, x, v, m, Jv)
            scale = 1.0 / np.sqrt(m[free])
            if count <= DENSE_MODE_MAX_DOFS:
                K = -Jx.toarray()[np.ix_(free, free)]
                C = -Jv.toarray()[np.ix_(free, free)]
                if not (np.isfinite(K).all() and np.isfinite(C).all()):
                    return None
                A = scale[:, None] * (0.5 * (K + K.T)) * scale[None, :]
                values, vectors = np.linalg.eigh(A)
                top, q = float(values[-1]), vectors[:, -1]
            else:
                from scipy.sparse import diags
                from scipy.sparse.linalg import eigsh

                index = np.flatnonzero(free)
                K = -Jx.tosparse()[index][:, index]
                C = -Jv.tosparse()[index][:, index]
                if not (np.isfinite(K.data).all() and np.isfinite(C.data).all()):
                    return None
                S = diags(scale)
                A = S @ (0.5 * (K + K.T)) @ S
                values, vectors = eigsh(A, k=1, which="LA", tol=1e-4)
                top, q = float(values[0]), vectors[:, 0]
    except (np.linalg.LinAlgError, ArithmeticError, RuntimeError, ValueError, TypeError):
        return None
    if not top > 0.0:
        return None
    u = scale * q  # displacement of the mode (q is mass-normalised)
    gamma = float(u @ (C @ u)) / float(u @ (m[free] * u))
    share = np.zeros(len(x))
    share[free] = m[free] * u * u
    particle = int(np.argmax(share[0::2] + share[1::2]))
    return math.sqrt(top), max(gamma, 0.0), particle


def gravitation_time_scales(spec, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per gravitating pair: the distance l and tau = sqrt(l^3 / (G (m_i + m_j))) at positions x."""
    pairs = spec.gravitation_pairs
    p = x.reshape(-1, 2)
    l = np.hypot(*(p[pairs[:, 0]] - p[pairs[:, 1]]).T)
    gm = np.abs(spec.gravitation_G * (spec.mass[pairs[:, 0]] + spec.mass[pairs[:, 1]]))
    with np.errstate(all="ignore"):
        tau = np.where(gm > 0, np.sqrt(l ** 3 / gm), np.inf)
    return l, tau


def _point(x: np.ndarray, p: int) -> str:
    return f"({x[2 * p]:.6g}, {x[2 * p + 1]:.6g})"


def _after(step: int) -> str:
    return "at the start" if step == 0 else f"after step {step}"


class Explainer:
    """The likely cause of a blow-up of ``scene`` run by integrator ``name`` at time step ``dt``."""

    def __init__(self, scene, name: str, dt: float):
        self.scene, self.name, self.dt = scene, name, float(dt)
        self._vibration: Vibration | None | bool = False  # False: not computed yet
        self._closest = None  # the closest gravitational approach seen on the way, if replayed

    def cause(self, x: np.ndarray, v: np.ndarray, step: int, newton: bool = False, closest=None,
              grown: bool = False) -> str:
        """'likely cause: ...' for a run that went wrong from the finite state (x, v) after ``step``;
        ``closest`` is the closest gravitational approach (after step, pair, l, tau) seen on the way,
        ``grown`` whether the energy at (x, v) was already far above the start."""
        self._closest = closest
        with np.errstate(all="ignore"):
            checks = [self._coincident_spring, self._coincident_gravitation, self._stiffness, self._close_approach,
                      self._overflow]
            if grown:  # growth first: particles that meet at 1e38 are a symptom, not the cause
                checks = checks[2:] + checks[:2]
            for check in checks:
                text = check(x, v, step)
                if text:
                    return "likely cause: " + text
        if newton:
            return ("likely cause: the forces change too much within one step for Newton's method started at v' = v; "
                    "try a smaller dt, or linearized implicit Euler (one linear solve per step, nothing to converge)")
        return f"likely cause: none found; the time step dt = {self.dt:g} is probably too large for the stiffest force"

    def _positions_used(self, x: np.ndarray, v: np.ndarray) -> list[np.ndarray]:
        """The positions the integrator evaluates forces at: x, and x + h v for the implicit ones."""
        if self.name in EXPLICIT:
            return [x]
        moved = x + self.dt * np.where(np.repeat(self.scene.fixed, 2), 0.0, v)
        return [x, moved]

    def _coincident_spring(self, x, v, step) -> str | None:
        spec = self.scene.spec
        if not len(spec.spring_k):
            return None
        ends = spec.spring_endpoints
        for label, pos in zip(("", " (at the predicted positions x + dt v)"), self._positions_used(x, v)):
            p = pos.reshape(-1, 2)
            l = np.hypot(*(p[ends[:, 0]] - p[ends[:, 1]]).T)
            hit = np.flatnonzero((l == 0) & (spec.spring_l0 > 0))
            if len(hit):
                s = int(hit[0])
                i, j = (int(q) for q in ends[s])
                return (f"the spring on edge {int(spec.spring_edge[s])} joins particles {i} and {j}, which are at the "
                        f"same point {_point(pos, i)} {_after(step)}{label}: with length 0 its direction is undefined, and "
                        f"so is its force (of size k l0 = {spec.spring_k[s] * spec.spring_l0[s]:.3g}); start the two "
                        "particles apart (a spring with l0 = 0 is fine: its force k d is defined everywhere)")
        return None

    def _coincident_gravitation(self, x, v, step) -> str | None:
        spec = self.scene.spec
        if not len(spec.gravitation_G):
            return None
        for pos in self._positions_used(x, v):
            l, _ = gravitation_time_scales(spec, pos)
            hit = np.flatnonzero(l == 0)
            if len(hit):
                i, j = (int(q) for q in spec.gravitation_pairs[hit[0]])
                return (f"particles {i} and {j}, which attract each other by gravitation (G = "
                        f"{spec.gravitation_G[hit[0]]:.3g}), are at the same point {_point(pos, i)} {_after(step)}: "
                        "the force G m_i m_j / l^2 is infinite there; start them apart")
        return None

    def vibration(self) -> Vibration | None:
        if self._vibration is False:
            self._vibration = stiffest_vibration(self.scene.spec)
        return self._vibration

    def _stiffness(self, x, v, step) -> str | None:
        if self.name not in EXPLICIT:
            return None
        mode = self.vibration()
        if mode is None:
            return None
        limit = mode.limit(self.name)
        dt = self.dt
        if limit == 0.0:
            growth = 1.0 + (dt * mode.omega) ** 2
            shown = f"{growth:.{3 + max(0, -math.floor(math.log10((dt * mode.omega) ** 2)))}g}"  # 1.002, never "1"
            safe = SAFETY * stability_limit("symplectic-euler", mode.omega, mode.gamma)
            return (f"explicit Euler is unstable for every time step on an undamped spring: each step multiplies the energy of "
                    f"the stiffest vibration ({mode.what}, omega = {mode.omega:.3g} rad/s) by 1 + (dt omega)^2 = "
                    f"{shown}; try symplectic Euler with dt <= {safe:.2g}, or an implicit integrator")
        if dt > limit:
            return (f"the time step dt = {dt:g} is above the stability limit of about {limit:.2g} for {mode.what}; "
                    f"try dt <= {SAFETY * limit:.2g} or an implicit integrator")
        return None

    def _close_approach(self, x, v, step) -> str | None:
        spec = self.scene.spec
        if not len(spec.gravitation_G):
            return None
        l, tau = gravitation_time_scales(spec, x)
        q = int(np.argmin(tau))
        after, l_q, tau_q = step, float(l[q]), float(tau[q])
        if self._closest is not None and self._closest[3] < tau_q:
            after, q, l_q, tau_q = self._closest
        if not self.dt > CLOSE_APPROACH * tau_q:
            return None
        i, j = (int(p) for p in spec.gravitation_pairs[q])
        return (f"particles {i} and {j}, attracted by gravitation (G = {spec.gravitation_G[q]:.3g}), are {l_q:.3g} apart "
                f"{_after(after)}: at that distance their motion has the time scale sqrt(l^3 / (G (m_i + m_j))) "
                f"= {tau_q:.2g} s, too short for the time step dt = {self.dt:g}, so a step jumps across the close "
                f"approach; try dt <= {CLOSE_APPROACH / 2 * tau_q:.2g} there, or start the bodies on a wider orbit")

    def _overflow(self, x, v, step) -> str | None:
        scene = self.scene
        free = ~np.repeat(scene.fixed, 2)
        grad = np.zeros_like(x)
        for force in scene.forces:
            force.add_gradient(x, v, scene.m, grad)
        kick = np.abs(self.dt * grad[free] / scene.m[free])
        worst = float(np.max(kick, initial=0.0))
        size = max(float(np.max(np.abs(x), initial=0.0)), float(np.max(np.abs(v), initial=0.0)))
        if not (worst > OVERFLOW or size > OVERFLOW or not math.isfinite(worst)):
            return None
        which, largest = "", 0.0
        for force in scene.forces:  # the force with the largest push on any free particle
            g = np.zeros_like(x)
            force.add_gradient(x, v, scene.m, g)
            size_f = float(np.max(np.abs(g[free]), initial=0.0))
            if not size_f <= largest:
                which, largest = type(force).__name__, size_f
        return (f"the numbers leave the range of float64 (largest 1.8e308): one step changes a velocity by up to "
                f"dt |F| / m = {worst:.3g}" + (f", the largest force being {which} ({largest:.3g})" if which else "")
                + "; the scene's forces, masses or velocities are too large for double precision at this dt")
