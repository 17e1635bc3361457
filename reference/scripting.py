"""Scene scripting: a callback registered for a scene tag runs after every step.

    from reference.scripting import script

    @script("ParticleFountain")
    def fountain(scene, t, rng):
        ...  # may change scene.x, scene.v, scene.particle_color

The callback gets the live :class:`~reference.scene.Scene` (positions, velocities, particle
tags, colours), the time after the step, and a numpy Generator seeded from the scene file,
so a scripted run is reproducible.
"""
from __future__ import annotations

import hashlib
from typing import Callable

import numpy as np

ScriptFn = Callable[[object, float, np.random.Generator], None]
_SCRIPTS: dict[str, ScriptFn] = {}


def script(tag: str) -> Callable[[ScriptFn], ScriptFn]:
    """Register ``fn`` to run after every step of scenes whose <scenetag> is ``tag``."""
    def register(fn: ScriptFn) -> ScriptFn:
        _SCRIPTS[tag] = fn
        return fn
    return register


def unregister(tag: str) -> None:
    _SCRIPTS.pop(tag, None)


def script_for(tag: str) -> ScriptFn | None:
    return _SCRIPTS.get(tag) if tag else None


def scene_rng(scene) -> np.random.Generator:
    """A generator seeded from what the scene file says (tag and initial state)."""
    digest = hashlib.sha256(scene.spec.tag.encode() + scene.spec.position.tobytes()
                            + scene.spec.velocity.tobytes()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))
