"""Choosing a scene's evaluation path once, when the run is built.

``choose`` names the engine for a run: ``numpy`` unless the run qualifies for another (every
force and the integrator are the reference's own classes, explicit or symplectic Euler, no
scene script); then ``floats`` for tiny scenes, ``native`` for every larger one (when the
install built it), else ``numba`` for runs long enough to repay importing it (when the
``[fast]`` extra is installed), ``lattice`` for large scenes whose springs are mostly a regular
mesh, ``fused`` for other mid-sized scenes and ``numpy`` above (where
fused's strided complex views cost more memory traffic than they save). The thresholds
are measured by ``benchmarks/engine_speed.py`` (README, "Performance").
"""
from __future__ import annotations

import importlib.util

from massspring.reference.scene_xml import SceneError

ENGINES = ("auto", "numpy", "floats", "fused", "lattice", "numba", "native")
# Plain floats beat numpy's per-call overhead up to about 45 springs and pairs (measured side
# by side on damped cloths: floats / fused = 0.26 at 13 springs, 0.69 at 31, 1.03 at 49).
FLOAT_FORCES = 40
FLOAT_PARTICLES = 64
# numba costs 0.7-0.8 s more start-up than numpy (importing it and loading its disk cache) and
# takes about a third of numpy's time per step and 0.62 of lattice's. On the 19,800-spring cloth,
# whole processes at 1000 and 5000 steps put its break-even at 2,650-2,800 steps against fused
# (5e7 spring-steps), 8,700-9,350 against lattice (1.7-1.85e8; 2026-12-18, two runs of
# benchmarks/engine_speed.py, which prints both, measured side by side).
NUMBA_SPRING_STEPS = 5e7
NUMBA_OVER_LATTICE = 1.8e8
# fused / numpy per step, side by side: 0.92 at 180 and 1,984 springs, 1.05-1.09 at 19,800, 1.05-1.20 at 199,080
FUSED_MAX_SPRINGS = 5000
# lattice / numpy per step: 0.79-0.95 at 1,984 springs, 0.52-0.59 at 19,800, 0.47-0.53 at 199,080 (grid cloths);
# below about 1,000 springs its two passes per band cost more calls than they save
LATTICE_MIN_SPRINGS = 1000
LATTICE_MIN_SHARE = 0.9  # of the springs in bands; the rest goes through SpringForce's gather
# native runs numba's loop (faster: GCC packs it better) with no start-up cost (loading one small
# library), so where it is built it takes every scene above floats' size: 0.033 x numpy per step
# at 180 springs, 0.15 at 1,984, 0.25-0.26 at 19,800 (2026-12-18, benchmarks/engine_speed.py).
EXPLICIT = ("explicit-euler", "symplectic-euler")


class EngineError(SceneError):
    """An engine was asked for a run it cannot take; the message says why and what to use."""


def numba_available() -> bool:
    return importlib.util.find_spec("numba") is not None


def native_available() -> bool:
    """Whether the install built the native engine's extension (it needs a C compiler)."""
    return importlib.util.find_spec("massspring.reference.engines._native") is not None


def _mostly_banded(table, particles: int) -> bool:
    from massspring.reference.engines.lattice import banded_share

    return banded_share(table, particles) >= LATTICE_MIN_SHARE


def why_not(scene, integrator: str, components, scripted: bool) -> str | None:
    """Why only the numpy path can run this, or None if every engine can."""
    from massspring.reference.components import REFERENCE
    from massspring.reference.engines.table import force_table

    if components != REFERENCE:
        return "a component other than the reference's is swapped in (only the numpy path runs it)"
    if integrator not in EXPLICIT:
        return f"{integrator} runs on the numpy path only (engines take explicit-euler and symplectic-euler)"
    if scripted:
        return f"the scene's script ({scene.tag!r}) changes the state between steps; it runs on the numpy path"
    if force_table(scene) is None:
        return "the scene's forces are not the reference's own classes"
    return None


def choose(scene, integrator: str, steps: int, components, scripted: bool, requested: str = "auto") -> str:
    """The engine for this run; EngineError if ``requested`` names one that cannot run it."""
    if requested not in ENGINES:
        raise EngineError(f"engine {requested!r} is not available; expected one of {', '.join(ENGINES)}")
    if requested == "numpy":
        return "numpy"
    reason = why_not(scene, integrator, components, scripted)
    if requested == "auto":
        if reason is not None:
            return "numpy"
        from massspring.reference.engines.table import force_table

        table = force_table(scene)
        springs, forces = table.springs, table.springs + table.pairs
        if forces <= FLOAT_FORCES and scene.num_particles <= FLOAT_PARTICLES:
            return "floats"
        if native_available():
            return "native"
        lattice = springs >= LATTICE_MIN_SPRINGS and _mostly_banded(table, scene.num_particles)
        if numba_available() and springs * steps >= (NUMBA_OVER_LATTICE if lattice else NUMBA_SPRING_STEPS):
            return "numba"
        if lattice:
            return "lattice"
        return "fused" if springs <= FUSED_MAX_SPRINGS else "numpy"
    if reason is not None:
        raise EngineError(f"{scene.spec.path}: --engine {requested} cannot run this: {reason}")
    if requested == "numba" and not numba_available():
        raise EngineError("--engine numba needs numba: pip install 'massspring[fast]'")
    if requested == "native" and not native_available():
        raise EngineError("--engine native is not built in this install (it needs a C compiler when "
                          "massspring is installed): install one (e.g. apt-get install gcc) and pip install massspring again")
    return requested


def stepper_for(name: str, scene, integrator: str, reference_integrator):
    """What ``simulation.run`` steps with: the reference integrator for ``numpy``, else the engine
    (which takes the reference integrator for a step it hands back, see ``floats``)."""
    if name == "numpy":
        return reference_integrator
    from massspring.reference.engines.table import force_table

    table = force_table(scene)
    if name == "floats":
        from massspring.reference.engines.floats import FloatStepper as cls
    elif name == "fused":
        from massspring.reference.engines.fused import FusedStepper as cls
    elif name == "lattice":
        from massspring.reference.engines.lattice import LatticeStepper as cls
    elif name == "native":
        from massspring.reference.engines.native import NativeStepper as cls
    else:
        from massspring.reference.engines.compiled import CompiledStepper as cls
    return cls(scene, table, integrator, reference_integrator)
