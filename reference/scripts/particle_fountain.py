"""The particle fountain (``assets/ParticleFountain.xml``, scene tag ``ParticleFountain``).

After every step, each particle tagged ``teleport`` that has fallen below y = -1.25 goes back
to the origin with a random upward velocity, vx uniform in [-0.1, 0.1] and vy uniform in
[0, 0.15], and a random colour. Untagged particles are left alone, whatever their height.
The random numbers come from the scene's seeded generator, so a run is reproducible.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.scripting import script

TAG = "ParticleFountain"
PARTICLE_TAG = "teleport"
FLOOR = -1.25  # y below which a tagged particle returns to the origin
VX = (-0.1, 0.1)  # range of the new horizontal velocity
VY = (0.0, 0.15)  # range of the new vertical velocity
COLOR = (0.25, 1.0)  # range of each colour channel (bright, so a fountain drop shows on a dark basin)


@script(TAG)
def particle_fountain(scene, t: float, rng: np.random.Generator) -> None:
    tagged = _tagged(scene)
    fallen = tagged[scene.x[2 * tagged + 1] < FLOOR]
    if not len(fallen):
        return
    k = len(fallen)
    scene.x[2 * fallen] = 0.0
    scene.x[2 * fallen + 1] = 0.0
    scene.v[2 * fallen] = rng.uniform(*VX, size=k)
    scene.v[2 * fallen + 1] = rng.uniform(*VY, size=k)
    scene.particle_color[fallen] = rng.uniform(*COLOR, size=(k, 3))


def _tagged(scene) -> np.ndarray:
    """Indices of the free particles tagged ``teleport`` (a fixed particle never moves)."""
    return np.array([i for i, tag in enumerate(scene.particle_tags) if tag == PARTICLE_TAG and not scene.fixed[i]],
                    dtype=np.intp)
