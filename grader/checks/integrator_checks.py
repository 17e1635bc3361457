"""Property checks for the submitted ``SymplecticEuler`` integrator.

Each check builds CheckScene objects (forces computed by the grader's own code), calls
``SymplecticEuler().step(scene, dt)`` and compares with the update rule of the contract:
v' = v + dt M^-1 F(x, v), x' = x + dt v', fixed particles: zero acceleration, x unchanged.
"""
from __future__ import annotations

import math

import numpy as np
from hypothesis import example, given

from massspring.grader.checks.calls import close, diagnose, dof_name, endpoint
from massspring.grader.checks.check_failed import CheckFailed
from massspring.grader.worker.check_scene import CheckScene
from massspring.grader.checks.strategies import (SystemConfig, check_settings, fmt, off_by, oscillator_configs,
                                                 system_configs)

WHO = "SymplecticEuler.step"
RTOL = 1e-10

# Two particles at rest joined by a stretched spring: only the velocity update moves them.
AT_REST = SystemConfig(x=np.array([0.0, 0.0, 2.0, 0.0]), v=np.zeros(4), m=np.array([2.0, 2.0, 5.0, 5.0]),
                       fixed=np.zeros(2, dtype=bool), springs=((0, 1, 10.0, 1.0),), drag=0.0, dt=0.1)
# The same with particle 0 fixed but moving, and a free particle 2 below it.
FIXED_MOVING = SystemConfig(x=np.array([0.0, 0.0, 2.0, 0.0, 0.0, -1.5]),
                            v=np.array([1.0, -0.5, 0.0, 0.0, 0.0, 0.0]), m=np.array([1.0, 1.0, 2.0, 2.0, 3.0, 3.0]),
                            fixed=np.array([True, False, False]),
                            springs=((0, 1, 10.0, 1.0), (0, 2, 5.0, 1.0)), drag=0.1, dt=0.1)


def _step(integrator, scene: CheckScene, dt: float) -> None:
    """One step, then make sure scene.x and scene.v are still sane flat float arrays."""
    n = len(scene.m)
    integrator.step(scene, dt)
    for name in ("x", "v"):
        a = getattr(scene, name)
        if not isinstance(a, np.ndarray) or a.shape != (n,) or a.dtype != np.float64:
            got = f"{type(a).__name__} {getattr(a, 'shape', '')} {getattr(a, 'dtype', '')}".strip()
            raise CheckFailed(f"{WHO} left scene.{name} as {got}, expected a float64 array of "
                              f"shape ({n},): update the arrays in place.")
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            value = "NaN" if np.isnan(a[bad[0]]) else str(a[bad[0]])
            raise CheckFailed(f"{WHO} put {value} into scene.{name} at {dof_name(int(bad[0]))}, "
                              f"expected a finite number (dt = {fmt(dt)}).")


def _expected(cfg: SystemConfig):
    """(x', v') by the contract's rule, with the grader's own forces."""
    held = np.repeat(cfg.fixed, 2)
    force = -CheckScene.from_config(cfg).grad_u()
    a = np.where(held, 0.0, force / cfg.m)
    v1 = cfg.v + cfg.dt * a
    x1 = np.where(held, cfg.x, cfg.x + cfg.dt * v1)
    return x1, v1, force


def _stepped(cls, cfg: SystemConfig):
    scene = CheckScene.from_config(cfg)
    _step(cls(), scene, cfg.dt)
    return np.array(scene.x), np.array(scene.v)


def _worst(got, want) -> int:
    return int(np.argmax(np.abs(np.asarray(got) - np.asarray(want))))


def check_matches_update_rule(cls, component=None):
    """One step gives v' = v + dt F/m, then x' = x + dt v' (no fixed particles)."""
    @check_settings()
    @given(cfg=system_configs())
    @example(cfg=AT_REST)
    def prop(cfg):
        x, v, m, dt = cfg.x, cfg.v, cfg.m, cfg.dt
        want_x, want_v, f = _expected(cfg)
        got_x, got_v = _stepped(cls, cfg)
        v_scale = np.abs(v).max() + dt * np.abs(f / m).max()
        if not close(got_v, want_v, v_scale, RTOL):
            p = _worst(got_v, want_v) // 2
            per_index_mass = np.repeat(m[:len(m) // 2], 2)  # m[p] instead of m[2p]
            hint = diagnose(got_v, {"the mass is left out (v + dt F)": v + dt * f,
                                    "the force is divided by the mass twice": v + dt * f / m ** 2,
                                    "the force has the wrong sign: F = -scene.grad_u()": v - dt * f / m,
                                    "dt is left out": v + f / m,
                                    "the mass is read as m[p] instead of m[2p]": v + dt * f / per_index_mass,
                                    "the velocity is not updated": v}, v_scale, expected=want_v)
            raise CheckFailed(
                f"{WHO} gives particle {p} the new velocity {fmt(endpoint(got_v, p))}, expected "
                f"v + dt F / m = {fmt(endpoint(want_v, p))}{off_by(endpoint(got_v, p), endpoint(want_v, p))} with F = -grad_u() = "
                f"{fmt(endpoint(f, p))} ({cfg.describe()}).{hint}")
        x_scale = np.abs(x).max() + dt * np.abs(want_v).max()
        if not close(got_x, want_x, x_scale, RTOL):
            p = _worst(got_x, want_x) // 2
            hint = diagnose(got_x, {"x moves with the old velocity (explicit Euler)": x + dt * v,
                                    "x is not updated": x}, x_scale, expected=want_x)
            raise CheckFailed(
                f"{WHO} moves particle {p} to {fmt(endpoint(got_x, p))}, expected x + dt v' = "
                f"{fmt(endpoint(want_x, p))}{off_by(endpoint(got_x, p), endpoint(want_x, p))} with the new velocity v' = {fmt(endpoint(want_v, p))} "
                f"({cfg.describe()}).{hint}")
    prop()


def check_updates_velocity_before_position(cls, component=None):
    """Positions move by dt times the NEW velocity."""
    @check_settings(30)
    @given(cfg=system_configs())
    @example(cfg=AT_REST)
    def prop(cfg):
        got_x, got_v = _stepped(cls, cfg)
        moved, want = got_x - cfg.x, cfg.dt * got_v
        scale = np.abs(cfg.x).max() + np.abs(want).max()
        if not close(moved, want, scale, RTOL):
            p = _worst(moved, want) // 2
            raise CheckFailed(
                f"{WHO} moved particle {p} by {fmt(endpoint(moved, p))}, but dt times its new "
                f"velocity is {fmt(endpoint(want, p))} (dt times the old velocity is "
                f"{fmt(endpoint(cfg.dt * cfg.v, p))}; {cfg.describe()}). Symplectic Euler updates "
                "the velocity first and then moves with the new one, x' = x + dt v'; moving with "
                "the old velocity is explicit Euler.")
    prop()


def check_fixed_particles_stay(cls, component=None):
    """Fixed particles keep x and v exactly; free ones follow the update rule."""
    @check_settings()
    @given(cfg=system_configs(fixed=True))
    @example(cfg=FIXED_MOVING)
    def prop(cfg):
        want_x, want_v, f = _expected(cfg)
        got_x, got_v = _stepped(cls, cfg)
        mask = "scene.fixed has one entry per particle; for the 2N layout use np.repeat(scene.fixed, 2)"
        for p in range(len(cfg.fixed)):
            x0, v0 = endpoint(cfg.x, p), endpoint(cfg.v, p)
            x1, v1 = endpoint(got_x, p), endpoint(got_v, p)
            if cfg.fixed[p] and not np.array_equal(x1, x0):
                raise CheckFailed(
                    f"{WHO} moved fixed particle {p} from {fmt(x0)} to {fmt(x1)} (its velocity is "
                    f"{fmt(v0)}; {cfg.describe()}). A fixed particle's position never changes, even "
                    f"when its velocity is not zero: skip the position update for it. {mask}.")
            if cfg.fixed[p] and not np.array_equal(v1, v0):
                raise CheckFailed(
                    f"{WHO} changed the velocity of fixed particle {p} from {fmt(v0)} to {fmt(v1)} "
                    f"({cfg.describe()}). A fixed particle has zero acceleration, so its velocity "
                    f"stays as it is. {mask}.")
        scale = np.abs(cfg.x).max() + np.abs(cfg.v).max() + cfg.dt * np.abs(f / cfg.m).max()
        for p in np.flatnonzero(~cfg.fixed):
            if not (close(endpoint(got_x, p), endpoint(want_x, p), scale, RTOL)
                    and close(endpoint(got_v, p), endpoint(want_v, p), scale, RTOL)):
                raise CheckFailed(
                    f"{WHO} gives free particle {p} x = {fmt(endpoint(got_x, p))}, v = "
                    f"{fmt(endpoint(got_v, p))}, expected x = {fmt(endpoint(want_x, p))}, v = "
                    f"{fmt(endpoint(want_v, p))} ({cfg.describe()}). Only particles with "
                    f"scene.fixed[p] True are held. {mask}.")
    prop()


def check_oscillator_energy_bounded(cls, component=None):
    """An undamped two-body spring keeps its energy within symplectic Euler's bounds for three periods."""
    @check_settings(15)
    @given(osc=oscillator_configs())
    def prop(osc):
        cfg, wh = osc.system, osc.omega_dt
        # Symplectic Euler keeps a modified energy exactly; the true one stays within these
        # factors of the start (5 % margin). Explicit Euler gains (1 + (omega dt)^2) per step.
        hi = (1 + wh / 2) / (1 - wh / 2) * 1.05
        lo = 1 / hi
        scene, integrator = CheckScene.from_config(cfg), cls()
        e0 = scene.energy()
        steps = math.ceil(3 * 2 * math.pi / wh)  # three periods
        for s in range(1, steps + 1):
            _step(integrator, scene, cfg.dt)
            ratio = scene.energy() / e0
            if not lo <= ratio <= hi:
                raise CheckFailed(
                    f"{WHO} does not keep the energy of an undamped spring bounded: it starts at "
                    f"{fmt(e0)} and after {s} steps (t = {fmt(s * cfg.dt)}) is {fmt(ratio)} times "
                    f"that, but symplectic Euler keeps it between {fmt(lo)} and {fmt(hi)} times the "
                    f"start for omega dt = {fmt(wh)} ({cfg.describe()}). A growing energy usually "
                    "means x moved with the old velocity (explicit Euler) or F has the wrong sign "
                    "(F = -scene.grad_u()).")
    prop()


def _momenta(x, v, m):
    px, py = float(m[0::2] @ v[0::2]), float(m[1::2] @ v[1::2])
    ang = float(m[0::2] @ (x[0::2] * v[1::2] - x[1::2] * v[0::2]))
    return np.array([px, py]), ang


def check_conserves_momentum(cls, component=None):
    """With pairwise central forces only, linear and angular momentum are conserved."""
    @check_settings(30)
    @given(cfg=system_configs(drag=False))
    def prop(cfg):
        got_x, got_v = _stepped(cls, cfg)
        p0, l0 = _momenta(cfg.x, cfg.v, cfg.m)
        p1, l1 = _momenta(got_x, got_v, cfg.m)
        p_scale = float(cfg.m @ (np.abs(cfg.v) + np.abs(got_v)))
        if not close(p1, p0, p_scale, RTOL):
            raise CheckFailed(
                f"{WHO} changes the total momentum sum(m v) from {fmt(p0)} to {fmt(p1)} although "
                f"every force here comes in equal and opposite pairs ({cfg.describe()}). Each "
                "particle's velocity must change by dt F_p / m_p, with its own mass.")
        l_scale = float(cfg.m @ ((np.abs(cfg.x) + np.abs(got_x)) * (np.abs(cfg.v) + np.abs(got_v))))
        if abs(l1 - l0) > RTOL * l_scale:
            raise CheckFailed(
                f"{WHO} changes the total angular momentum sum(m x × v) from {fmt(l0)} to "
                f"{fmt(l1)} with only central pairwise forces ({cfg.describe()}). Symplectic Euler "
                "conserves it exactly because x moves with the new velocity, x' = x + dt v'; "
                "moving with the old velocity (explicit Euler) does not.")
    prop()


def check_modifies_scene_in_place(cls, component=None):
    """scene.x and scene.v stay the same array objects and get the new state."""
    @check_settings(10)
    @given(cfg=system_configs())
    @example(cfg=AT_REST)
    def prop(cfg):
        scene = CheckScene.from_config(cfg)
        arrays = {"x": scene.x, "v": scene.v}
        _step(cls(), scene, cfg.dt)
        for name, original in arrays.items():
            if getattr(scene, name) is not original:
                raise CheckFailed(
                    f"{WHO} replaced scene.{name} with a new array instead of updating it in place "
                    f"({cfg.describe()}). The simulator holds on to scene.x and scene.v: write "
                    f"scene.{name} += ... or scene.{name}[:] = ..., not scene.{name} = ....")
        if np.array_equal(scene.v, cfg.v) and not np.array_equal(_expected(cfg)[1], cfg.v):
            raise CheckFailed(f"{WHO} did not change scene.v although the forces are not zero "
                              f"({cfg.describe()}).")
    prop()


INTEGRATOR_CHECKS = {
    "SymplecticEuler": [check_matches_update_rule, check_updates_velocity_before_position,
                        check_fixed_particles_stay, check_oscillator_energy_bounded,
                        check_conserves_momentum, check_modifies_scene_in_place],
}

__all__ = ["INTEGRATOR_CHECKS", "CheckScene", *(c.__name__ for c in INTEGRATOR_CHECKS["SymplecticEuler"])]
