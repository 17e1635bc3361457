"""Property checks for the three submitted forces.

Each ``check_<property>(cls)`` takes a submitted class (SpringForce, GravitationalForce or
DragDampingForce), builds tiny seeded configurations with hypothesis, and raises CheckFailed
with the shrunk example's values when the property does not hold. Exceptions from the
student's own code propagate. ``FORCE_CHECKS`` lists the checks that apply to each class.

Expected values are the contract's formulas written out here; nothing is taken from the
reference simulator.
"""
from __future__ import annotations

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from massspring.grader.checks.calls import (call_add_gradient, call_energy, close, component_of, diagnose, dof_name,
                     endpoint, make_force)
from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.checks.strategies import (EDGE_PAIRS, GRAVITY_ENERGY_CASES, SPRING_ENERGY_CASES, check_settings,
                         fmt, off_by, pair_configs, placed_pairs)

RTOL = 1e-9  # identities that hold up to round-off
FD_STEP = 6e-6  # central-difference step, times the spring length
FD_RTOL = 1e-6  # central differences are good to ~1e-10 here; a wrong formula is off by O(1)


def _with_edges(pick=lambda cfg: True):
    """Run the fixed edge cases from strategies.EDGE_PAIRS (those ``pick`` accepts) first."""
    def decorate(prop):
        for cfg in reversed(EDGE_PAIRS):  # hypothesis runs the last applied example first
            if pick(cfg):
                prop = example(cfg=cfg)(prop)
        return prop
    return decorate


def _force_scale(component: str, cfg) -> float:
    """A typical force size: tolerances are relative to it so a zero force is not special."""
    if component == "SpringForce":
        return cfg.k * cfg.reach
    if component == "GravitationalForce":
        return cfg.G * cfg.mass(cfg.i) * cfg.mass(cfg.j) / cfg.length ** 2
    return cfg.b * (np.abs(cfg.v).max() + cfg.reach)


def _params(component: str, cfg) -> str:
    if component == "SpringForce":
        return f"k = {fmt(cfg.k)}, l0 = {fmt(cfg.l0)}, b = {fmt(cfg.b)}"
    if component == "GravitationalForce":
        return f"G = {fmt(cfg.G)}"
    return f"b = {fmt(cfg.b)}"


def _has_force(component: str, cfg) -> bool:
    if component == "SpringForce":
        return abs(cfg.length - cfg.l0) > 1e-6 * cfg.reach
    return component == "GravitationalForce" or (cfg.b > 0 and bool(np.any(cfg.v)))


def _force(cls, component, cfg, **overrides):
    """F = -gradU of one freshly built force on copies of the configuration."""
    c = cfg.replace(**overrides) if overrides else cfg
    x, v, m = c.copies()
    must = _has_force(component, c) and (component != "SpringForce" or c.b == 0)
    return -call_add_gradient(make_force(cls, component, c), component, x, v, m, must_change=must)


def _damping_force(cls, cfg):
    """The spring's damping part: the part of its force that goes away when nothing moves."""
    return _force(cls, "SpringForce", cfg) - _force(cls, "SpringForce", cfg, v=np.zeros_like(cfg.v))


def check_gradient_matches_energy(cls, component=None):
    """add_gradient equals central differences of energy (damping off)."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        force = make_force(cls, comp, cfg, b=0.0)  # damping has no potential
        x, v, m = cfg.copies()
        grad = call_add_gradient(force, comp, x, v, m, must_change=_has_force(comp, cfg))
        h = FD_STEP * cfg.length
        fd = np.empty_like(grad)
        for d in range(len(x)):
            xp, xm = cfg.x.copy(), cfg.x.copy()
            xp[d] += h
            xm[d] -= h
            e_plus = call_energy(force, comp, xp, cfg.v.copy(), cfg.m.copy())
            e_minus = call_energy(force, comp, xm, cfg.v.copy(), cfg.m.copy())
            fd[d] = (e_plus - e_minus) / (xp[d] - xm[d])
        scale = max(np.abs(grad).max(), np.abs(fd).max(), _force_scale(comp, cfg))
        d = int(np.argmax(np.abs(grad - fd)))
        if abs(grad[d] - fd[d]) > FD_RTOL * scale:
            hint = diagnose(grad, {"the gradient and the energy have opposite signs": -fd,
                                   "the energy is twice the potential of your gradient": fd / 2,
                                   "the energy is half the potential of your gradient": 2 * fd,
                                   "energy does not depend on the positions": 0 * fd}, scale, expected=fd)
            raise CheckFailed(
                f"{comp}.add_gradient does not match the derivative of {comp}.energy: at "
                f"{dof_name(d)} it added {fmt(grad[d])}, but central differences of energy give "
                f"{fmt(fd[d])}{off_by(grad[d], fd[d])} ({cfg.describe()}; {_params(comp, cfg)}).{hint} add_gradient must add "
                "d(energy)/dx, which is minus the force: check the formula and sign of both methods.")
    prop()


def check_newtons_third_law(cls, component=None):
    """The forces on all particles sum to zero."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        f = _force(cls, comp, cfg)
        total = np.array([f[0::2].sum(), f[1::2].sum()])
        scale = max(np.abs(f).max(), _force_scale(comp, cfg))
        if np.abs(total).max() > RTOL * scale:
            raise CheckFailed(
                f"{comp}.add_gradient breaks Newton's third law: the two endpoint forces sum to "
                f"{fmt(total)}, expected (0, 0) (force on i {fmt(endpoint(f, cfg.i))}, on j "
                f"{fmt(endpoint(f, cfg.j))}; {cfg.describe()}; {_params(comp, cfg)}). "
                "Add +f to one endpoint and -f to the other.")
    prop()


def check_force_is_central(cls, component=None):
    """The force on each endpoint is parallel to x_i - x_j."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        f, n = _force(cls, comp, cfg), cfg.unit
        scale = _force_scale(comp, cfg)
        for p in (cfg.i, cfg.j):
            fp = endpoint(f, p)
            side = fp[0] * n[1] - fp[1] * n[0]
            if abs(side) > RTOL * max(np.hypot(*fp), scale):
                extra = (" and that damping uses only the relative velocity along n, "
                         "(n·(v_i - v_j)) n" if comp == "SpringForce" else "")
                raise CheckFailed(
                    f"{comp}.add_gradient gives particle {p} a force {fmt(fp)} that is not along "
                    f"the line through the two particles, n = {fmt(n)}: its part at right angles "
                    f"to n is {fmt(side)}, expected 0 ({cfg.describe()}; {_params(comp, cfg)}). "
                    f"A pairwise force is a number times n = (x_i - x_j) / l. Check that the x and y "
                    f"entries (2p and 2p+1) are not swapped{extra}.")
    prop()


def check_zero_force_at_rest_length(cls, component=None):
    """At l = l0 an undamped spring exerts no force."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs(stretch=(1.0, 1.0)))
    @_with_edges(lambda cfg: cfg.length == cfg.l0)
    def prop(cfg):
        f = _force(cls, comp, cfg, b=0.0)
        if np.abs(f).max() > RTOL * cfg.k * cfg.l0:
            raise CheckFailed(
                f"{comp}.add_gradient gives particle {cfg.i} the force {fmt(endpoint(f, cfg.i))} at "
                f"rest length (l = l0 = {fmt(cfg.l0)}), expected (0, 0) ({cfg.describe()}; k = "
                f"{fmt(cfg.k)}). The spring force is -k (l - l0) n: it depends on the stretch "
                "l - l0, not on the length l.")
    prop()


def check_restoring_direction(cls, component=None):
    """A stretched spring pulls its ends together, a compressed one pushes them apart."""
    comp = component_of(cls, component)
    off_rest = st.one_of(pair_configs(stretch=(0.5, 0.9)), pair_configs(stretch=(1.1, 2.0)))

    @check_settings()
    @given(cfg=off_rest)
    @_with_edges(lambda cfg: abs(cfg.length - cfg.l0) > 0.05 * cfg.l0)
    def prop(cfg):
        f, n = _force(cls, comp, cfg, b=0.0), cfg.unit
        stretched = cfg.length > cfg.l0
        for p, q, towards in ((cfg.i, cfg.j, -n), (cfg.j, cfg.i, n)):
            pull = float(endpoint(f, p) @ towards)
            if (pull > 0) != stretched or pull == 0:
                state, want = (("stretched", "pull its ends together") if stretched
                               else ("compressed", "push its ends apart"))
                did = (f"gives particle {p} no force along the spring" if pull == 0 else
                       f"pushes particle {p} away from particle {q}" if pull < 0 else
                       f"pulls particle {p} towards particle {q}")
                raise CheckFailed(
                    f"{comp}.add_gradient {did} "
                    f"although the spring is {state} (l = {fmt(cfg.length)}, l0 = "
                    f"{fmt(cfg.l0)}): the force {fmt(endpoint(f, p))} has component {fmt(pull)} "
                    f"towards particle {q}, expected k (l - l0) = {fmt(cfg.k * (cfg.length - cfg.l0))} "
                    f"({cfg.describe()}). A {state} spring must {want}. grad gets +k (l - l0) n at "
                    "particle i, n = (x_i - x_j) / l: the force is minus the gradient.")
    prop()


def check_hookes_law(cls, component=None):
    """The undamped spring force is exactly -k (l - l0) n on i and the opposite on j."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        f, n, l, k = _force(cls, comp, cfg, b=0.0), cfg.unit, cfg.length, cfg.k
        want_i = -k * (l - cfg.l0) * n
        scale = max(np.hypot(*want_i), k * cfg.reach)
        for p, sign in ((cfg.i, 1.0), (cfg.j, -1.0)):
            got, want = endpoint(f, p), sign * want_i
            if not close(got, want, scale, RTOL):
                hint = diagnose(got, {"the force has the wrong sign": -want,
                                      "the rest length is left out (k l instead of k (l - l0))": sign * -k * l * n,
                                      "n is not normalised (x_i - x_j used instead of (x_i - x_j) / l)": want * l,
                                      "the force is twice too large": 2 * want,
                                      "the force is half what it should be": want / 2}, scale, expected=want)
                raise CheckFailed(
                    f"{comp}.add_gradient gives particle {p} the force {fmt(got)}, expected "
                    f"{'-' if sign > 0 else '+'}k (l - l0) n = {fmt(want)}{off_by(got, want)} ({cfg.describe()}; k = "
                    f"{fmt(k)}, l0 = {fmt(cfg.l0)}).{hint} With n = (x_i - x_j) / l, grad gets "
                    "+k (l - l0) n at particle i and -k (l - l0) n at particle j.")
    prop()


def check_attracts_with_inverse_square(cls, component=None):
    """Gravity attracts with G m_i m_j / l^2 on both endpoints."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        f, n, l = _force(cls, comp, cfg), cfg.unit, cfg.length
        mi, mj = cfg.mass(cfg.i), cfg.mass(cfg.j)
        size = cfg.G * mi * mj / l ** 2
        where = f"{cfg.describe()}; G = {fmt(cfg.G)}"
        if float(endpoint(f, cfg.i) @ -n) <= 0:
            raise CheckFailed(
                f"{comp}.add_gradient does not attract: the force on particle {cfg.i}, "
                f"{fmt(endpoint(f, cfg.i))}, does not point towards particle {cfg.j}; expected an "
                f"attraction of G m_i m_j / l^2 = {fmt(size)} ({where}). Gravity pulls the particles "
                "together: grad gets +G m_i m_j / l^2 n at particle i, n = (x_i - x_j) / l "
                "(the force is minus the gradient).")
        for p, sign in ((cfg.i, -1.0), (cfg.j, 1.0)):
            got, want = endpoint(f, p), sign * size * n
            if not close(got, want, size, RTOL):
                hint = diagnose(got, {"the masses are left out (G / l^2)": want / (mi * mj),
                                      "you divided by l instead of l^2": want * l,
                                      "you divided by l^3 (is n normalised?)": want / l,
                                      "m_i is used twice (m[2i] * m[2i+1] is m_i * m_i)": want * mi / mj,
                                      "m_j is used twice": want * mj / mi,
                                      "m_j is left out (G m_i / l^2)": want / mj,
                                      "m_i is left out (G m_j / l^2)": want / mi}, size, expected=want)
                raise CheckFailed(
                    f"{comp}.add_gradient gives particle {p} the force {fmt(got)} of size {fmt(np.hypot(*got))}, "
                    f"expected G m_i m_j / l^2 = {fmt(size)} along n, {fmt(want)}{off_by(got, want)} ({where}).{hint} The attraction grows "
                    "with both masses and falls off with the square of the distance.")
    prop()


def _energy_case(comp: str):
    """(strategy of (cfg, expected), formula, alternatives(cfg, expected) -> {hint: value})."""
    if comp == "SpringForce":
        cases = st.sampled_from(SPRING_ENERGY_CASES).flatmap(lambda c: st.tuples(
            placed_pairs(c[0], k=c[1], l0=c[2], b=0.7), st.just(c[3])))
        def alternatives(cfg, e):
            l, k, l0 = cfg.length, cfg.k, cfg.l0
            return {"the factor 1/2 is missing": 2 * e, "the sign is wrong": -e,
                    "the rest length is left out (1/2 k l^2)": 0.5 * k * l ** 2,
                    "the stretch is not squared (1/2 k (l - l0))": 0.5 * k * (l - l0),
                    "k is left out": e / k}
        return cases, "1/2 k (l - l0)^2", alternatives
    if comp == "GravitationalForce":
        cases = st.sampled_from(GRAVITY_ENERGY_CASES).flatmap(lambda c: st.tuples(
            placed_pairs(c[0], m_i=c[2], m_j=c[3], G=c[1]), st.just(c[4])))
        def alternatives(cfg, e):
            mi, mj = cfg.mass(cfg.i), cfg.mass(cfg.j)
            return {"the sign is wrong: the potential is negative": -e,
                    "the masses are left out": e / (mi * mj),
                    "you divided by l^2 instead of l": e / cfg.length,
                    "m_i is used twice (m[2i] * m[2i+1] is m_i * m_i)": e * mi / mj,
                    "m_j is used twice": e * mj / mi,
                    "m_j is left out (-G m_i / l)": e / mj,
                    "m_i is left out (-G m_j / l)": e / mi}
        return cases, "-G m_i m_j / l", alternatives
    return (pair_configs().map(lambda cfg: (cfg, 0.0)), "0 (drag has no potential)",
            lambda cfg, e: {})


def check_energy_value(cls, component=None):
    """energy equals a hand-computed value (drag: always 0)."""
    comp = component_of(cls, component)
    cases, formula, alternatives = _energy_case(comp)

    @check_settings()
    @given(case=cases)
    def prop(case):
        cfg, want = case
        x, v, m = cfg.copies()
        got = call_energy(make_force(cls, comp, cfg), comp, x, v, m)
        scale = max(abs(want), 1.0)
        if abs(got - want) > 1e-12 * scale:
            hint = diagnose(got, alternatives(cfg, want), scale, expected=want)
            raise CheckFailed(
                f"{comp}.energy returned {fmt(got)}, expected {formula} = {fmt(want)}{off_by(got, want)} "
                f"({cfg.describe()}; {_params(comp, cfg)}).{hint}")
    prop()


def check_damping_dissipates(cls, component=None):
    """Damping does no positive work and equals -b (n·(v_i - v_j)) n (spring) or -b v (drag)."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        v = cfg.v
        if comp == "SpringForce":
            f = _damping_force(cls, cfg)
            dv, n = cfg.vel(cfg.i) - cfg.vel(cfg.j), cfg.unit
            want = np.zeros_like(v)
            want[2 * cfg.i:2 * cfg.i + 2] = -cfg.b * (n @ dv) * n
            want[2 * cfg.j:2 * cfg.j + 2] = cfg.b * (n @ dv) * n
            scale = cfg.b * np.hypot(*dv) + RTOL * cfg.k * cfg.reach
            formula, what = "-b (n·(v_i - v_j)) n", "SpringForce.add_gradient's damping"
            fix = "the force on i is -b (n·(v_i - v_j)) n, so grad gets +b (n·(v_i - v_j)) n at i"
            alternatives = {"b is left out": want / cfg.b if cfg.b else want, "there is no damping at all": 0 * want,
                            "the damping has the wrong sign": -want}
        else:
            f = _force(cls, comp, cfg)
            want, scale = -cfg.b * v, cfg.b * np.abs(v).max()
            formula, what = "-b v", f"{comp}.add_gradient"
            fix = "the force is -b v, so grad gets +b v"
            alternatives = {"the sign is flipped": -want, "b is left out": -v if cfg.b else want,
                            "the velocity is divided by the mass": want / cfg.m,
                            "only the x entries are damped": want * np.tile([1.0, 0.0], len(v) // 2)}
        power = float(f @ v)
        if power > RTOL * max(scale, 1e-300) * np.abs(v).max():
            raise CheckFailed(
                f"{what} adds energy: its force does work F·v = {fmt(power)} > 0, expected <= 0 "
                f"({cfg.describe()}; {_params(comp, cfg)}). Damping must take energy out: {fix}.")
        if not close(f, want, scale, RTOL):
            d = int(np.argmax(np.abs(f - want)))
            p = d // 2
            raise CheckFailed(
                f"{what} gives particle {p} the damping force {fmt(endpoint(f, p))}, expected "
                f"{formula} = {fmt(endpoint(want, p))}{off_by(endpoint(f, p), endpoint(want, p))} "
                f"({cfg.describe()}; {_params(comp, cfg)})."
                f"{diagnose(f, alternatives, scale, expected=want)} Damping: {fix}.")
    prop()


def check_damping_along_spring_only(cls, component=None):
    """Relative velocity at right angles to the spring is not damped."""
    comp = component_of(cls, component)
    speeds = st.floats(-1.0, 1.0)

    @check_settings()
    @given(cfg=pair_configs(), a=speeds, c=speeds)
    @example(cfg=EDGE_PAIRS[0], a=1.0, c=0.0)
    def prop(cfg, a, c):
        perp = np.array([-cfg.unit[1], cfg.unit[0]])
        cfg = cfg.with_velocity(cfg.i, a * cfg.reach * perp).with_velocity(cfg.j, c * cfg.reach * perp)
        f = _damping_force(cls, cfg)
        dv = cfg.vel(cfg.i) - cfg.vel(cfg.j)
        if np.abs(f).max() > RTOL * (cfg.b * np.hypot(*dv) + cfg.k * cfg.reach):
            raise CheckFailed(
                f"{comp}.add_gradient damps motion at right angles to the spring: with v_i - v_j = "
                f"{fmt(dv)} perpendicular to n = {fmt(cfg.unit)}, its damping force on particle "
                f"{cfg.i} is {fmt(endpoint(f, cfg.i))}, expected (0, 0) ({cfg.describe()}; "
                f"{_params(comp, cfg)}). Only the part of the relative velocity along the spring "
                "is damped: use (n·(v_i - v_j)) n, not v_i - v_j.")
    prop()


def check_damping_uses_relative_velocity(cls, component=None):
    """Giving every particle the same extra velocity does not change the force."""
    comp = component_of(cls, component)
    unit = st.floats(-1.0, 1.0)

    @check_settings()
    @given(cfg=pair_configs(), ux=unit, uy=unit)
    @example(cfg=EDGE_PAIRS[0], ux=0.0, uy=1.0)
    def prop(cfg, ux, uy):
        u = cfg.reach * np.array([ux, uy])
        moved = cfg.replace(v=cfg.v + np.tile(u, cfg.n_particles))
        f, g = _force(cls, comp, cfg), _force(cls, comp, moved)
        scale = cfg.k * cfg.reach + cfg.b * (np.abs(moved.v).max() + np.abs(cfg.v).max())
        if not close(f, g, scale, RTOL):
            raise CheckFailed(
                f"{comp}.add_gradient depends on how fast the spring moves as a whole: adding the "
                f"same velocity u = {fmt(u)} to every particle changes the force on particle "
                f"{cfg.i} from {fmt(endpoint(f, cfg.i))} to {fmt(endpoint(g, cfg.i))} "
                f"({cfg.describe()}; {_params(comp, cfg)}). Damping depends only on the relative "
                "velocity v_i - v_j of the two endpoints (not v_i + v_j, not v_i alone).")
    prop()


def check_drag_opposes_velocity(cls, component=None):
    """Each particle's drag force points exactly against its velocity."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        f = _force(cls, comp, cfg)
        for p in range(cfg.n_particles):
            fp, vp = endpoint(f, p), cfg.vel(p)
            if not vp.any() or cfg.b == 0:  # no drag there: checked to be zero by check_damping_dissipates
                continue
            side = fp[0] * vp[1] - fp[1] * vp[0]
            if fp @ vp >= 0 or abs(side) > RTOL * np.hypot(*fp) * np.hypot(*vp):
                raise CheckFailed(
                    f"{comp}.add_gradient gives particle {p} the force {fmt(fp)} for velocity "
                    f"{fmt(vp)}: it is not opposite to the velocity, expected -b v = "
                    f"{fmt(-cfg.b * vp)} (b = {fmt(cfg.b)}; {cfg.describe()}). Drag acts on both "
                    "entries (x at 2p, y at 2p+1) of every particle: grad gets +b v everywhere.")
    prop()


def check_accumulates_gradient(cls, component=None):
    """add_gradient adds to what grad already holds instead of overwriting it."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        x, v, m = cfg.copies()
        alone = -_force(cls, comp, cfg)
        start = _force_scale(comp, cfg) * (1.0 + np.arange(len(x)))  # other forces' share
        got = call_add_gradient(make_force(cls, comp, cfg), comp, x, v, m, grad=start)
        scale = np.abs(start).max() + np.abs(alone).max()
        if not close(got, start + alone, scale, RTOL):
            d = int(np.argmax(np.abs(got - start - alone)))
            raise CheckFailed(
                f"{comp}.add_gradient overwrites grad instead of adding to it: at {dof_name(d)} "
                f"grad was {fmt(start[d])} before the call and should become "
                f"{fmt(start[d] + alone[d])} (adding {fmt(alone[d])}), but it is {fmt(got[d])}"
                f"{off_by(got[d], start[d] + alone[d])} "
                f"({cfg.describe()}). Every force adds into the same grad: write "
                "grad[...] += ..., not grad[...] = ....")
    prop()


def check_touches_only_own_particles(cls, component=None):
    """add_gradient leaves the grad entries of other particles untouched."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs(n_min=3))
    @_with_edges(lambda cfg: cfg.n_particles >= 3)
    def prop(cfg):
        x, v, m = cfg.copies()
        start = 1000.0 + np.arange(len(x))
        got = call_add_gradient(make_force(cls, comp, cfg), comp, x, v, m, grad=start)
        for p in set(range(cfg.n_particles)) - {cfg.i, cfg.j}:
            if not np.array_equal(endpoint(got, p), endpoint(start, p)):
                raise CheckFailed(
                    f"{comp}.add_gradient changed the grad entries of particle {p} (entries "
                    f"{2 * p} and {2 * p + 1}) from {fmt(endpoint(start, p))} to "
                    f"{fmt(endpoint(got, p))}, but particle {p} is not an endpoint of this force "
                    f"(endpoints ({cfg.i}, {cfg.j}); {cfg.describe()}). Particle p's x and y are "
                    "entries 2p and 2p+1; a pairwise force touches only its two particles.")
    prop()


def check_does_not_modify_inputs(cls, component=None):
    """energy and add_gradient leave x, v and m unchanged."""
    comp = component_of(cls, component)

    @check_settings()
    @given(cfg=pair_configs())
    @_with_edges()
    def prop(cfg):
        x, v, m = cfg.copies()
        force = make_force(cls, comp, cfg)
        for method, call in (("energy", lambda: call_energy(force, comp, x, v, m)),
                             ("add_gradient", lambda: call_add_gradient(force, comp, x, v, m))):
            call()
            for name, now, before in (("x", x, cfg.x), ("v", v, cfg.v), ("m", m, cfg.m)):
                if not np.array_equal(now, before):
                    d = int(np.flatnonzero(now != before)[0])
                    raise CheckFailed(
                        f"{comp}.{method} modified its input {name}: {dof_name(d)} changed from "
                        f"{fmt(before[d])} to {fmt(now[d])} ({cfg.describe()}). x, v and m belong "
                        "to the simulator: compute with new arrays (d = x[2*i:2*i+2] - "
                        "x[2*j:2*j+2]), never in-place operators (-=, +=) on slices of them.")
    prop()


def check_translation_invariance(cls, component=None):
    """Moving every particle by the same offset changes neither force nor energy."""
    comp = component_of(cls, component)
    offsets = st.floats(-10.0, 10.0)

    @check_settings()
    @given(cfg=pair_configs(), ox=offsets, oy=offsets)
    @example(cfg=EDGE_PAIRS[0], ox=3.0, oy=-2.0)
    def prop(cfg, ox, oy):
        shift = cfg.reach * np.array([ox, oy])
        moved = cfg.replace(x=cfg.x + np.tile(shift, cfg.n_particles))
        f, g = _force(cls, comp, cfg), _force(cls, comp, moved)
        e = call_energy(make_force(cls, comp, cfg), comp, *cfg.copies())
        e2 = call_energy(make_force(cls, comp, moved), comp, *moved.copies())
        scale = _force_scale(comp, cfg) + np.abs(f).max()
        if not close(f, g, scale, 1e-8):
            d = int(np.argmax(np.abs(f - g)))
            raise CheckFailed(
                f"{comp}.add_gradient is not translation invariant: moving every particle by "
                f"{fmt(shift)} changes the force at {dof_name(d)} from {fmt(f[d])} to {fmt(g[d])} "
                f"({cfg.describe()}; {_params(comp, cfg)}). Forces depend on the difference "
                "x_i - x_j only, never on where the particles are.")
        if abs(e - e2) > 1e-8 * (abs(e) + scale * cfg.reach):
            raise CheckFailed(
                f"{comp}.energy is not translation invariant: moving every particle by "
                f"{fmt(shift)} changes it from {fmt(e)} to {fmt(e2)} ({cfg.describe()}; "
                f"{_params(comp, cfg)}). The energy depends on the distance l = |x_i - x_j| only.")
    prop()


FORCE_CHECKS = {
    "SpringForce": [check_gradient_matches_energy, check_newtons_third_law, check_force_is_central,
                    check_zero_force_at_rest_length, check_restoring_direction, check_hookes_law,
                    check_energy_value, check_damping_dissipates, check_damping_along_spring_only,
                    check_damping_uses_relative_velocity, check_accumulates_gradient,
                    check_touches_only_own_particles, check_does_not_modify_inputs,
                    check_translation_invariance],
    "GravitationalForce": [check_gradient_matches_energy, check_newtons_third_law,
                           check_force_is_central, check_attracts_with_inverse_square,
                           check_energy_value, check_accumulates_gradient,
                           check_touches_only_own_particles, check_does_not_modify_inputs,
                           check_translation_invariance],
    "DragDampingForce": [check_energy_value, check_damping_dissipates, check_drag_opposes_velocity,
                         check_accumulates_gradient, check_does_not_modify_inputs,
                         check_translation_invariance],
}

__all__ = ["FORCE_CHECKS", *sorted({c.__name__ for cs in FORCE_CHECKS.values() for c in cs})]
