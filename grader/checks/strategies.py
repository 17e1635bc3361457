"""Hypothesis strategies for the property checks: small, well-conditioned particle systems.

Particles sit on a jittered lattice; the particle pair a force acts on is placed at a length
drawn as a factor of the rest length l0; masses are log-uniform within a ratio of 1e3 and
velocities are bounded by l0 per second. Drawn values shrink towards simple ones (factor 1,
angle 0, mass 1) so a failure message shows an easy example.

Boundary values the contract allows (rest length 0, b = 0, zero velocity, fixed particles)
are drawn on purpose in about one example in six; cases random draws almost never hit
(axis-aligned springs, l exactly l0, endpoints given as (larger, smaller) index, far from the
origin) are fixed examples in ``EDGE_PAIRS``. Coincident particles (l = 0) are never generated: the direction
n = (x_i - x_j) / l is undefined there, so the contract says nothing about it.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st

LENGTHS = (0.1, 10.0)  # rest length l0 [m], also the lattice spacing
MASSES = (0.1, 100.0)  # [kg], ratio 1e3
STIFFNESS = (0.1, 1e3)  # k [N/m]
DAMPING = (0.01, 10.0)  # b [N s/m]
GRAVITY = (1e-5, 1e5)  # G [N m^2/kg^2]: the course's scenes use 1.2e-4 (sun-earth) to 100
STRETCH = (0.5, 2.0)  # l / l0


def _without_local_constants() -> None:
    """Make the drawn examples depend on the seed alone.

    Recent hypothesis versions also draw literal constants mined from every "local" module
    loaded in the process (the grader, the tests, the submission's own files). Then the
    same check on the same class generates different examples depending on what happens to
    be imported: ``massspring grade``, a test run, a handout installed in site-packages (not
    "local") and the sandboxed batch (the submission's files load in another process) could
    disagree on a borderline submission. The grader turns that pool off; a no-op where a
    hypothesis version does not have it.
    """
    try:
        from hypothesis.internal.conjecture import providers
        empty = providers.Constants()
        providers._get_local_constants = lambda: empty
        providers.CONSTANTS_CACHE.cache.clear()
    except (ImportError, AttributeError, TypeError):
        pass


_without_local_constants()


def check_settings(max_examples: int = 30):
    """Deterministic, quick settings shared by every check (no database, no deadline)."""
    return settings(derandomize=True, database=None, deadline=None, max_examples=max_examples,
                    suppress_health_check=list(HealthCheck), report_multiple_bugs=False,
                    phases=(Phase.explicit, Phase.generate, Phase.shrink))


def log_uniform(lo: float, hi: float):
    """Floats even in log scale between lo and hi; they shrink towards 1 when 1 is inside."""
    return st.floats(math.log(lo), math.log(hi)).map(math.exp)


def _number(c) -> str:
    """The shortest text that reads back as the same float (repr), without a trailing ".0"."""
    text = repr(float(c))
    return text[:-2] if text.endswith(".0") else text


def fmt(value) -> str:
    """A number or small vector with every digit that matters: ``1.5``, ``(0.30000000000000004, 0)``,
    so a float32 result never prints the same as the expected value."""
    if np.ndim(value) == 0:
        return _number(value)
    return "(" + ", ".join(_number(c) for c in np.ravel(value)) + ")"


def off_by(got, want) -> str:
    """' (off by 1.2e-07)': the size of the difference, shown beside got and expected."""
    difference = float(np.max(np.abs(np.asarray(got, dtype=float) - np.asarray(want, dtype=float)), initial=0.0))
    return f" (off by {difference:.3g})"


@dataclass(frozen=True, repr=False)
class PairConfig:
    """N particles and the parameters of one pairwise force between particles i and j."""

    x: np.ndarray  # (2N,) positions [m], particle p at 2p, 2p+1
    v: np.ndarray  # (2N,) velocities [m/s]
    m: np.ndarray  # (2N,) masses [kg], each particle's twice
    i: int
    j: int
    k: float = 1.0
    l0: float = 1.0
    b: float = 0.0
    G: float = 1.0

    @property
    def n_particles(self) -> int:
        return len(self.x) // 2

    def pos(self, p: int) -> np.ndarray:
        return self.x[2 * p:2 * p + 2].copy()

    def vel(self, p: int) -> np.ndarray:
        return self.v[2 * p:2 * p + 2].copy()

    def mass(self, p: int) -> float:
        return float(self.m[2 * p])

    @property
    def length(self) -> float:
        return float(np.hypot(*(self.pos(self.i) - self.pos(self.j))))

    @property
    def reach(self) -> float:
        """A length scale that is never zero (l0 may be): tolerances and drawn offsets use it."""
        return max(self.l0, self.length)

    @property
    def unit(self) -> np.ndarray:
        """n = (x_i - x_j) / l, pointing from j to i."""
        return (self.pos(self.i) - self.pos(self.j)) / self.length

    def copies(self):
        """Fresh copies of x, v, m, so nothing a submission does can leak between calls."""
        return self.x.copy(), self.v.copy(), self.m.copy()

    def replace(self, **changes) -> "PairConfig":
        return dataclasses.replace(self, **changes)

    def with_velocity(self, p: int, vp) -> "PairConfig":
        v = self.v.copy()
        v[2 * p:2 * p + 2] = vp
        return self.replace(v=v)

    def describe(self) -> str:
        i, j = self.i, self.j
        return (f"{self.n_particles} particles, endpoints (i, j) = ({i}, {j}), "
                f"x_i = {fmt(self.pos(i))}, x_j = {fmt(self.pos(j))}, l = {fmt(self.length)}, "
                f"v_i = {fmt(self.vel(i))}, v_j = {fmt(self.vel(j))}, "
                f"m_i = {fmt(self.mass(i))}, m_j = {fmt(self.mass(j))}")

    __repr__ = describe


def _flat(pairs) -> np.ndarray:
    return np.array(pairs, dtype=float).ravel()


def _snap(t: float) -> float:
    """Values below 1e-3 become 0: no subnormal velocities whose products underflow."""
    return t if abs(t) >= 1e-3 else 0.0


UNIT = st.floats(-1.0, 1.0).map(_snap)
_SEEDS = st.integers(0, 2 ** 16)
_L0, _MASS = log_uniform(*LENGTHS), log_uniform(*MASSES)
_K, _B, _G = log_uniform(*STIFFNESS), log_uniform(*DAMPING), log_uniform(*GRAVITY)
_ANGLE = st.floats(0.0, 2 * math.pi)


def _log_uniform_np(rng, lo, hi, size):
    return np.exp(rng.uniform(math.log(lo), math.log(hi), size))


def _lattice(rng, n: int, spacing: float) -> np.ndarray:
    """(2N,) positions: two columns ``spacing`` apart, each jittered by up to 0.3 spacing."""
    p = np.arange(n)
    grid = np.stack([p % 2, p // 2], axis=1).astype(float)
    return (spacing * (grid + 0.3 * rng.uniform(-1, 1, (n, 2)))).ravel()


def _rarely(draw) -> bool:
    """True for about one example in six; shrinks to False (the common case)."""
    return draw(st.integers(0, 5)) == 5


@st.composite
def pair_configs(draw, n_min: int = 2, n_max: int = 4, stretch=STRETCH, moving: bool = True):
    """A pair (i, j) among 2..4 particles, |x_i - x_j| = factor * l0 with factor in ``stretch``.

    What the pair's force depends on is drawn by hypothesis (so it shrinks); the bystander
    particles come from a numpy generator seeded by one drawn integer, which keeps drawing fast.
    The boundaries the contract allows are drawn too, each in about one example in six: a rest
    length of zero (with the default ``stretch``; the length is then the drawn scale times the
    factor), no damping (b = 0), everything at rest (zero velocity).
    """
    n = draw(st.integers(n_min, n_max))
    i = draw(st.integers(0, n - 1))
    j = draw(st.integers(0, n - 2))
    j += j >= i  # any other particle, either side of i
    l0 = draw(_L0)
    factor, theta = draw(st.floats(*stretch)), draw(_ANGLE)
    rng = np.random.default_rng(draw(_SEEDS))
    x = _lattice(rng, n, 1.5 * l0)
    x[2 * j:2 * j + 2] = x[2 * i:2 * i + 2] + factor * l0 * np.array([math.cos(theta), math.sin(theta)])
    if stretch[0] == stretch[1] == 1.0:  # exactly at rest: take l0 as the length just built
        l0 = float(np.hypot(*(x[2 * i:2 * i + 2] - x[2 * j:2 * j + 2])))
    masses = _log_uniform_np(rng, *MASSES, n)
    masses[i], masses[j] = draw(_MASS), draw(_MASS)
    moving = moving and not _rarely(draw)
    v = l0 * rng.uniform(-1, 1, 2 * n) if moving else np.zeros(2 * n)
    if moving:
        for d in (2 * i, 2 * i + 1, 2 * j, 2 * j + 1):
            v[d] = l0 * draw(UNIT)
    if stretch == STRETCH and _rarely(draw):
        l0 = 0.0  # a zero-rest-length spring: the force is -k l n
    b = 0.0 if _rarely(draw) else draw(_B)
    return PairConfig(x=x, v=v, m=np.repeat(masses, 2), i=i, j=j, k=draw(_K), l0=l0, b=b, G=draw(_G))


# Fixed examples every pair check also runs (see the module docstring). Their numbers are chosen
# so that the known mistakes the checks name give different values (no l = 2 with l0 = 1, where
# k (l - l0) l equals k l; no mass equal to the length or to 1 / the other mass): a hint names
# the mistake only where the example tells it apart (calls.diagnose).
EDGE_PAIRS = (
    # along the x axis, stretched, one particle at rest
    PairConfig(x=_flat([(0, 0), (3, 0)]), v=_flat([(0.5, -1), (0, 0)]), m=_flat([(2, 2), (5, 5)]),
               i=0, j=1, k=3.0, l0=1.0, b=0.5, G=2.0),
    # along the y axis, compressed, endpoints given larger index first, a bystander particle
    PairConfig(x=_flat([(0, 0), (1, 1), (0, -0.6)]), v=_flat([(0, 1), (0, 0), (0.25, 0)]),
               m=_flat([(3, 3), (3, 3), (0.5, 0.5)]), i=2, j=0, k=10.0, l0=1.0, b=2.0, G=0.3),
    # exactly at rest length (3-4-5), nothing moving
    PairConfig(x=_flat([(3, 4), (0, 0)]), v=np.zeros(4), m=_flat([(4, 4), (3, 3)]),
               i=0, j=1, k=2.0, l0=5.0, b=1.0, G=1.0),
    # mass ratio 1e3, small scale, far from the origin
    PairConfig(x=_flat([(0, 0), (100, 50), (100.06, 50.08)]), v=_flat([(0, 0), (0.01, 0), (0, -0.02)]),
               m=_flat([(1, 1), (0.2, 0.2), (200, 200)]), i=1, j=2, k=500.0, l0=0.25, b=0.05, G=5.0),
)


# Energies worked out by hand: particle j sits at x_i + dx, so l = |dx| is a whole number.
SPRING_ENERGY_CASES = (  # (dx, k, l0, expected 1/2 k (l - l0)^2)
    ((3.0, 4.0), 4.0, 2.0, 18.0),  # l = 5: 1/2 * 4 * 3^2
    ((0.0, 2.0), 10.0, 1.0, 5.0),  # l = 2: 1/2 * 10 * 1^2
    ((1.0, 0.0), 2.0, 3.0, 4.0),  # l = 1, compressed: 1/2 * 2 * (-2)^2
    ((5.0, -12.0), 1.0, 3.0, 50.0),  # l = 13: 1/2 * 1 * 10^2
    ((-6.0, 8.0), 0.5, 10.0, 0.0),  # l = 10 = l0
)
GRAVITY_ENERGY_CASES = (  # (dx, G, m_i, m_j, expected -G m_i m_j / l); no mass equals l, 1 / l or the other's inverse
    ((3.0, 4.0), 2.0, 3.0, 7.0, -8.4),  # -2 * 21 / 5
    ((0.0, -2.0), 1.0, 3.0, 0.5, -0.75),  # -1 * 1.5 / 2
    ((8.0, 6.0), 10.0, 2.0, 7.0, -14.0),  # -10 * 14 / 10
    ((-1.0, 0.0), 0.5, 10.0, 3.0, -15.0),  # -0.5 * 30 / 1
)


@st.composite
def placed_pairs(draw, dx, m_i: float = 1.0, m_j: float = 1.0, **params):
    """A PairConfig whose pair is (x_i, x_i + dx) turned by a multiple of 90 degrees (exact)."""
    n = draw(st.integers(2, 4))
    i = draw(st.integers(0, n - 1))
    j = draw(st.integers(0, n - 2))
    j += j >= i
    x = np.array([draw(st.integers(-20, 20)) for _ in range(2 * n)], dtype=float)  # exact
    d = np.array(dx, dtype=float)
    for _ in range(draw(st.integers(0, 3))):
        d = np.array([-d[1], d[0]])
    x[2 * j:2 * j + 2] = x[2 * i:2 * i + 2] + d
    masses = np.array([draw(_MASS) for _ in range(n)])
    masses[i], masses[j] = m_i, m_j
    v = np.random.default_rng(draw(_SEEDS)).uniform(-1, 1, 2 * n)
    return PairConfig(x=x, v=v, m=np.repeat(masses, 2), i=i, j=j, **params)


@dataclass(frozen=True, repr=False)
class SystemConfig:
    """A whole small system for an integrator: particles, linear springs, drag and dt."""

    x: np.ndarray  # (2N,)
    v: np.ndarray  # (2N,)
    m: np.ndarray  # (2N,)
    fixed: np.ndarray  # (N,) bool
    springs: tuple  # ((i, j, k, l0), ...)
    drag: float
    dt: float

    def describe(self) -> str:
        n = len(self.x) // 2
        parts = [f"particle {p}: x = {fmt(self.x[2*p:2*p+2])}, v = {fmt(self.v[2*p:2*p+2])}, "
                 f"m = {fmt(self.m[2*p])}" + (", fixed" if self.fixed[p] else "") for p in range(n)]
        springs = ", ".join(f"({i}, {j}, k={fmt(k)}, l0={fmt(l0)})" for i, j, k, l0 in self.springs)
        return f"dt = {fmt(self.dt)}, drag b = {fmt(self.drag)}, springs {springs}; " + "; ".join(parts)

    __repr__ = describe


@st.composite
def system_configs(draw, fixed: bool = False, drag: bool = True, moving: bool = True):
    """2..4 particles on a jittered lattice joined in a chain of springs off their rest length.

    Scale, dt, drag and which particles are fixed are drawn by hypothesis; positions,
    velocities, masses and springs come from a numpy generator seeded by a drawn integer.
    """
    n = draw(st.integers(2, 4))
    scale = draw(_L0)
    rng = np.random.default_rng(draw(_SEEDS))
    x = _lattice(rng, n, scale)
    springs = []
    zero_rest = _rarely(draw)  # one spring of the chain with rest length 0
    for p in range(n - 1):  # a chain 0-1-2-3, each spring stretched or compressed
        length = float(np.hypot(*(x[2 * p:2 * p + 2] - x[2 * p + 2:2 * p + 4])))
        k = float(_log_uniform_np(rng, *STIFFNESS, 1)[0])
        springs.append((p, p + 1, k, 0.0 if zero_rest and p == 0 else length / rng.uniform(*STRETCH)))
    masses = _log_uniform_np(rng, *MASSES, n)
    moving = moving and not _rarely(draw)
    v = scale * rng.uniform(-1, 1, 2 * n) if moving else np.zeros(2 * n)
    is_fixed = np.zeros(n, dtype=bool)
    if fixed:  # at least one fixed and one free particle
        is_fixed[:] = [draw(st.booleans()) for _ in range(n)]
        f = draw(st.integers(0, n - 1))
        g = draw(st.integers(0, n - 2))
        g += g >= f
        is_fixed[f], is_fixed[g] = True, False
    return SystemConfig(x=x, v=v, m=np.repeat(masses, 2), fixed=is_fixed, springs=tuple(springs),
                        drag=draw(log_uniform(0.01, 1.0)) if drag and not _rarely(draw) else 0.0,
                        dt=draw(log_uniform(1e-3, 1e-1)))


@dataclass(frozen=True, repr=False)
class OscillatorConfig:
    """Two free particles joined by one undamped spring, moving along the spring only."""

    system: SystemConfig
    omega_dt: float  # omega * dt, with omega = sqrt(k / reduced mass)

    def describe(self) -> str:
        return f"omega * dt = {fmt(self.omega_dt)}, {self.system.describe()}"

    __repr__ = describe


@st.composite
def oscillator_configs(draw):
    """Relative motion is a harmonic oscillator; total momentum is zero so the centre stays put."""
    l0 = draw(log_uniform(*LENGTHS))
    k = draw(log_uniform(*STIFFNESS))
    m1, m2 = draw(log_uniform(*MASSES)), draw(log_uniform(*MASSES))
    mu = m1 * m2 / (m1 + m2)
    omega = math.sqrt(k / mu)
    omega_dt = draw(st.floats(0.05, 0.5))
    theta = draw(st.floats(0.0, 2 * math.pi))
    amplitude = l0 * draw(st.floats(0.05, 0.5))  # keeps l > 0 with room to spare
    phase = draw(st.floats(0.0, 2 * math.pi))
    d = np.array([math.cos(theta), math.sin(theta)])
    stretch, rel_speed = amplitude * math.cos(phase), -amplitude * omega * math.sin(phase)
    x = np.concatenate([np.zeros(2), (l0 + stretch) * d])
    v = np.concatenate([-rel_speed * m2 / (m1 + m2) * d, rel_speed * m1 / (m1 + m2) * d])
    system = SystemConfig(x=x, v=v, m=np.array([m1, m1, m2, m2]), fixed=np.zeros(2, dtype=bool),
                          springs=((0, 1, k, l0),), drag=0.0, dt=omega_dt / omega)
    return OscillatorConfig(system=system, omega_dt=omega_dt)
