"""Scene scripting: a callback registered for a scene tag runs after every step.

    from massspring.reference.scripting import script

    @script("ParticleFountain")
    def fountain(scene, t, rng):
        ...  # may change scene.x, scene.v, scene.particle_color

The callback gets the live :class:`~reference.scene.Scene` (positions, velocities, particle
tags, colours), the time after the step, and a numpy Generator seeded from the scene file,
so a scripted run is reproducible.

Bundled scripts live in :mod:`reference.scripts`, one module per scene (e.g.
``particle_fountain`` for ``assets/ParticleFountain.xml``). :func:`script_for` imports that
package the first time it is asked for a tag, so a scene finds its bundled script without
the user importing anything. A script registered by the user for the same tag wins.
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Callable

if TYPE_CHECKING:  # numpy.random and hashlib cost 10 ms of start-up; only scripted runs need them
    import numpy as np

ScriptFn = Callable[[object, float, "np.random.Generator"], None]
_SCRIPTS: dict[str, ScriptFn] = {}
_BUNDLED = __package__ + ".scripts"
BUNDLED_TAGS = ("ParticleFountain",)  # the tags reference.scripts registers (a test keeps this in step)
_bundled_loaded = False
_loading_bundled = False


def script(tag: str) -> Callable[[ScriptFn], ScriptFn]:
    """Register ``fn`` to run after every step of scenes whose <scenetag> is ``tag``."""
    def register(fn: ScriptFn) -> ScriptFn:
        if _loading_bundled and tag in _SCRIPTS:
            return fn  # a bundled script never replaces one the user registered first
        _SCRIPTS[tag] = fn
        return fn
    return register


def _load_bundled() -> None:
    """Import :mod:`reference.scripts` (which registers the bundled scripts) once."""
    global _bundled_loaded, _loading_bundled
    if _bundled_loaded:
        return
    _bundled_loaded = _loading_bundled = True
    try:
        importlib.import_module(_BUNDLED)
    except ModuleNotFoundError as exc:
        if exc.name != _BUNDLED:  # a real import error inside a bundled script: let it show
            raise
        # a build without bundled scripts (e.g. a student handout): nothing to register
    finally:
        _loading_bundled = False


def unregister(tag: str) -> None:
    _SCRIPTS.pop(tag, None)


def script_for(tag: str) -> ScriptFn | None:
    """The script registered for ``tag`` (bundled scripts included), or None."""
    if not tag:
        return None
    _load_bundled()
    return _SCRIPTS.get(tag)


def may_have_script(tag: str) -> bool:
    """Whether ``script_for(tag)`` could find a script, known without importing the bundled
    scripts (they import numpy, which a tiny run's process never loads: reference.tiny_run)."""
    return tag in _SCRIPTS or tag in BUNDLED_TAGS


def scene_rng(scene) -> "np.random.Generator":
    """A generator seeded from what the scene file says (tag and initial state)."""
    import hashlib

    import numpy as np

    digest = hashlib.sha256(scene.spec.tag.encode() + scene.spec.position.tobytes()
                            + scene.spec.velocity.tobytes()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))
