"""reference.render.history: energies (and positions) of a run, at most max_points of them."""
from __future__ import annotations

import numpy as np

from massspring.reference.components import build_scene
from massspring.reference.render.history import run_history
from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import settings_for

from ._helpers import SUN_EARTH, particle, settings_of, spec_of


def test_history_keeps_at_most_max_points_with_the_first_and_last_frames():
    spec = load_scene(SUN_EARTH)  # 4000 steps
    h = run_history(spec, settings_for(spec), max_points=101)
    assert len(h.t) <= 101 and h.t[0] == 0.0 and h.t[-1] == 4.0
    assert h.x is None and h.blow_up is None
    e0 = build_scene(spec).energies()
    assert (h.kinetic[0], h.potential[0], h.total[0]) == e0
    np.testing.assert_allclose(h.total, h.kinetic + h.potential, rtol=1e-12)
    assert abs(h.total[-1] - h.total[0]) < 1e-3 * abs(h.total[0])  # symplectic Euler: bounded energy error


def test_history_keeps_positions_when_asked():
    spec = load_scene(SUN_EARTH)
    h = run_history(spec, settings_for(spec, "explicit-euler"), keep_positions=True, max_points=50)
    assert h.x.shape == (len(h.t), 2, 2)
    np.testing.assert_array_equal(h.x[0], spec.position)
    assert np.linalg.norm(h.x[-1, 1] - h.x[-1, 0]) > 1.1  # explicit Euler's earth has spiralled outward


def test_a_blow_up_keeps_the_finite_part_and_says_so():
    spec = spec_of(particle(px=0), particle(px=1.5), '<edge i="0" j="1"/>', '<springforce edge="0" k="1e6" l0="1"/>',
                   integrator="explicit-euler", dt=0.1, duration=100.0)
    h = run_history(spec, settings_of(spec))
    assert h.blow_up and 0 < len(h.t) < 1001
    assert np.isfinite(h.t).all()
