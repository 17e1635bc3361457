"""Watching a run for a blow-up, at no cost per step; the words come from ``reference.diagnostics``.

:func:`reference.simulation.run` keeps a :class:`BlowUpWatch`. When the state stops being
finite, the run stops with a :class:`~reference.simulation.SimulationBlowUp` whose message says
at which step, on which particle, and the likely cause, e.g. "the time step dt = 0.01 is above
the stability limit of about 0.002 for the spring on edge 3: k = 1e+06, m = 1; try dt <= 0.0018
or an implicit integrator"; a Newton failure of implicit Euler gets the step and the cause too.
When the total energy grows by more than ``ENERGY_GROWTH`` times its initial scale
(:func:`energy_scale`) while the state is still finite, the watch says so once (the run goes
on: a reference never changes a finite trajectory, the course tool runs such scenes to the
end); only with ``stop_on_blowup`` does that stop the run.

The watch looks only when the run checks anyway (every ``CHECKPOINT_EVERY`` steps and at
recorded frames), keeping a copy of the state every ``CHECKPOINT_EVERY`` steps, so that a
blow-up can be replayed step by step from there to find the exact step and the last finite
state. The energy is the one a recorded frame has anyway, or evaluated at every checkpoint
(an energy costs about a step, so 1/256 of a run). Nothing depends on timing: the same scene
gives the same checks, the same words and the same trajectory on any machine. After its one
warning the watch stops evaluating energies. A scene with a script is not replayed (the
script's random numbers would differ) and has no energy watch (a script may add energy on
purpose). This module is small on purpose: every run imports it; the analysis
(``reference.diagnostics``) is imported only when something went wrong.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

from massspring.reference.runs import CHECKPOINT_EVERY, ENERGY_GROWTH, energy_grew


def energy_scale(scene, energies: tuple[float, float, float] | None = None) -> tuple[float, float]:
    """(E, S) at the scene's current state (or for its ``energies``, (kinetic, potential, total)):
    the total energy, and its scale S = kinetic + |potential|; for a scene with neither (at rest,
    springs at rest length), the energy sum 1/2 k l0^2 of fully compressing every spring instead.
    A run whose energy rises above E0 + ENERGY_GROWTH * S is blowing up
    (``reference.bench.stability`` calls a run stable while it stays at most E0 + STABLE_GROWTH * S)."""
    kinetic, potential, total = scene.energies() if energies is None else energies
    scale = kinetic + abs(potential)
    if scale == 0 and len(scene.spec.spring_k):
        scale = 0.5 * float(np.sum(scene.spec.spring_k * scene.spec.spring_l0 ** 2))
    return total, scale


@dataclass
class _Replay:
    step: int | None = None  # the first step whose state is not finite
    x: np.ndarray | None = None  # the finite state before it
    v: np.ndarray | None = None
    bad_x: np.ndarray | None = None
    bad_v: np.ndarray | None = None
    closest: tuple[int, int, float, float] | None = None  # (after step, pair, l, tau) with the smallest tau

    def failed(self, k, x, v, bad_x, bad_v) -> None:
        self.step, self.x, self.v, self.bad_x, self.bad_v = k, x, v, bad_x, bad_v

    def approach(self, after: int, x, l, tau) -> None:
        q = int(np.argmin(tau))
        if self.closest is None or tau[q] < self.closest[3]:
            self.closest = (after, q, float(l[q]), float(tau[q]))


class BlowUpWatch:
    """What :func:`reference.simulation.run` consults to stop a blow-up and explain it.

    ``after_finite(n, energies)`` is called after the state of step n has been found finite:
    it keeps a checkpoint every CHECKPOINT_EVERY steps and returns a message the first time the
    energy has grown too much (never again after that). ``explain_non_finite(step, last_finite)`` and ``explain_newton(...)`` give
    the words for the other two ways a run fails.
    """

    def __init__(self, scene, integrator, name: str, dt: float, scripted: bool = False, energies=None,
                 stop: bool = False):
        """``energies``: the run's initial (kinetic, potential, total), if it has them already;
        ``stop``: the message about a growing energy stops the run (worded so) instead of a warning."""
        self.scene, self.integrator, self.name, self.dt = scene, integrator, name, float(dt)
        self.scripted = scripted
        self.energy_watch = not scripted
        self._checkpoint = (0, scene.x.copy(), scene.v.copy())  # the last state known finite
        self._verified = self._checkpoint  # the last one whose energy was checked too
        self._explainer = None  # a diagnostics.Explainer, made on the first blow-up
        self.e0 = self.scale = None
        self.stop = stop
        self._set_baseline(energies)

    # --- the energy watch -------------------------------------------------------------------

    def _set_baseline(self, energies=None) -> None:
        with np.errstate(all="ignore"):
            e0, scale = energy_scale(self.scene, energies)
        if self.e0 is None:
            self.e0 = e0
        if math.isfinite(scale) and scale > 0:
            self.scale = scale

    def _grown(self, x: np.ndarray, v: np.ndarray) -> bool:
        """Whether the energy at (x, v) is already far above the start (the run was blowing up)."""
        if self.scale is None:
            return False
        sim = copy.copy(self.scene)
        sim.x, sim.v = x, v
        with np.errstate(all="ignore"):
            total = sim.energies()[2]
        return energy_grew(total, self.e0, self.scale)

    def after_finite(self, n: int, energies=None) -> str | None:
        """A message the first time the energy grew too much by step n (whose state is finite); keep
        a checkpoint if n is a multiple of CHECKPOINT_EVERY."""
        every = not n % CHECKPOINT_EVERY
        verified = False
        if self.energy_watch and (energies is not None or every):
            if energies is None:
                with np.errstate(all="ignore"):
                    energies = self.scene.energies()
            if self.scale is None:  # the run started with no energy at all: the first one seen sets the scale
                self._set_baseline(energies)
            elif energy_grew(energies[2], self.e0, self.scale):
                self.energy_watch = False  # said once; the run goes on unless told to stop
                message = self._energy_message(n, energies[2])
                if every:
                    self._checkpoint = (n, self.scene.x.copy(), self.scene.v.copy())
                return message
            verified = True
        if every:
            self._checkpoint = (n, self.scene.x.copy(), self.scene.v.copy())
            if verified:
                self._verified = self._checkpoint
        return None

    def _energy_message(self, n: int, total: float) -> str:
        scene = self.scene
        speed = np.hypot(scene.v[0::2], scene.v[1::2])
        p = int(np.argmax(np.where(np.isfinite(speed), speed, np.inf)))
        replay = self._replay(n, stop=False, start=self._verified)  # since the energy was last fine
        factor = (total - self.e0) / self.scale
        what = ("the run is blowing up, stopped while the state is still finite" if self.stop else
                "the run may be blowing up; it goes on (the trajectory is not changed; --stop-on-blowup stops here)")
        return (f"{scene.spec.path}: the energy grew from {self.e0:.6g} to {total:.6g} by step {n}, "
                f"{factor:.4g} times its initial scale {self.scale:.3g} (the watch's threshold is {ENERGY_GROWTH:g}): "
                f"{what} (particle {p} is the fastest); "
                f"{self._cause(scene.x, scene.v, n, closest=replay.closest if replay else None)}")

    # --- non-finite states ------------------------------------------------------------------

    def explain_non_finite(self, step: int, last_finite: int | None = None) -> str:
        """Words for a state found non-finite at ``step``: the exact step (by replaying from the
        last checkpoint) and the likely cause, judged on the last finite state."""
        replay = self._replay(step)
        if replay is None or replay.step is None:
            n, x, v = self._checkpoint
            return self._cause(x, v, n, closest=replay.closest if replay else None)
        bad = ~(np.isfinite(replay.bad_x) & np.isfinite(replay.bad_v))
        p = int(np.flatnonzero(bad)[0] // 2) if bad.any() else None
        k = replay.step
        first = "" if k == step else f"first in step {k}" + (f" (particle {p})" if p is not None else "") + "; "
        return first + self._cause(replay.x, replay.v, k - 1, closest=replay.closest)

    def _replay(self, step: int, stop: bool = True, start=None) -> "_Replay | None":
        """Step again from the last checkpoint (or ``start``) up to ``step``: the first step whose
        state is not finite (with ``stop``) and the finite state before it, and the closest
        gravitational approach on the way; None if the run cannot be replayed (a script, or
        nothing to replay)."""
        n0, x0, v0 = self._checkpoint if start is None else start
        if self.scripted or n0 >= step:
            return None
        from massspring.reference.diagnostics import gravitation_time_scales

        spec = self.scene.spec
        sim = copy.copy(self.scene)
        sim.x, sim.v = x0.copy(), v0.copy()
        replay = _Replay()
        with np.errstate(all="ignore"):
            for k in range(n0 + 1, step + 1):
                x, v = sim.x.copy(), sim.v.copy()
                try:
                    self.integrator.step(sim, self.dt)
                except Exception:  # e.g. Newton failing on a NaN: this step is where it went wrong
                    replay.failed(k, x, v, np.full_like(x, np.nan), np.full_like(v, np.nan))
                    return replay
                sim.t = k * self.dt
                finite = np.isfinite(sim.x).all() and np.isfinite(sim.v).all()
                if len(spec.gravitation_G):
                    replay.approach(k - 1, x, *gravitation_time_scales(spec, x))
                if stop and not finite:
                    replay.failed(k, x, v, sim.x, sim.v)
                    return replay
        return replay

    # --- Newton's method ----------------------------------------------------------------------

    def explain_newton(self, message: str, step: int) -> str:
        """The message for implicit Euler's Newton failing in ``step`` (the scene holds the state before it)."""
        scene = self.scene
        cause = self._cause(scene.x, scene.v, step - 1, newton=True)
        return f"{scene.spec.path}: step {step}: {message}; {cause}"

    # --- the words ---------------------------------------------------------------------------

    def _cause(self, x: np.ndarray, v: np.ndarray, step: int, newton: bool = False, closest=None) -> str:
        """'likely cause: ...' for a run that went wrong from the finite state (x, v) after ``step``."""
        if self._explainer is None:
            from massspring.reference.diagnostics import Explainer

            self._explainer = Explainer(self.scene, self.name, self.dt)
        return self._explainer.cause(x, v, step, newton=newton, closest=closest, grown=self._grown(x, v))
