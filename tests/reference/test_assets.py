"""The bundled scenes in assets/: they load cleanly, pairs differ only in integrator, README agrees."""
from __future__ import annotations

import re

import numpy as np
import pytest

from massspring.reference.scene_file import load_scene
from massspring.reference.simulation import SimulationBlowUp, settings_for, simulate_spec

from ._helpers import ASSET_SCENES, ASSETS, FAMILIES

NAMES = [f"{p.parent.name}/{p.stem}" for p in ASSET_SCENES]
EVERY_SCENE = sorted(ASSETS.rglob("*.xml"))  # the families and any scene beside them (e.g. scripted demos)
# explicit Euler is unstable on these two at dt = 0.01 (assets/README.md): they must blow up
UNSTABLE = {"SystemTests/test00explicit", "SystemTests/test01explicit"}


def test_every_family_has_three_pairs():
    for family in FAMILIES:
        assert sorted(p.name for p in (ASSETS / family).glob("*.xml")) == \
            [f"test{n:02d}{kind}.xml" for n in range(3) for kind in ("explicit", "symplectic")]


@pytest.mark.parametrize("path", EVERY_SCENE, ids=[str(p.relative_to(ASSETS)) for p in EVERY_SCENE])
def test_scene_loads_without_warnings(path):
    spec = load_scene(path)
    assert spec.warnings == []
    assert spec.description and spec.dt > 0 and spec.duration > 0


@pytest.mark.parametrize("path", ASSET_SCENES, ids=NAMES)
def test_family_scene_settings(path):
    spec = load_scene(path)
    assert spec.tag == path.parent.name  # every scenetag is the family name
    assert spec.integrator == ("explicit-euler" if "explicit" in path.stem else "symplectic-euler")
    assert spec.num_particles > 0


@pytest.mark.parametrize("family, number", [(f, n) for f in FAMILIES for n in range(3)],
                         ids=[f"{f}/test{n:02d}" for f in FAMILIES for n in range(3)])
def test_pair_differs_only_in_integrator_type(family, number):
    explicit = (ASSETS / family / f"test{number:02d}explicit.xml").read_text()
    symplectic = (ASSETS / family / f"test{number:02d}symplectic.xml").read_text()
    assert explicit.count('type="explicit-euler"') == 1
    assert explicit.replace('type="explicit-euler"', 'type="symplectic-euler"') == symplectic


def readme_table():
    rows = {}
    for line in (ASSETS / "README.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and re.fullmatch(r"test\d\d", cells[1]):
            family, stem, _, particles, dt, duration, steps = cells
            rows[f"{family}/{stem}"] = (int(particles), float(dt), float(duration), int(steps))
    return rows


def test_readme_table_matches_the_scenes():
    rows = readme_table()
    assert len(rows) == 24
    for name, (particles, dt, duration, steps) in rows.items():
        for kind in ("explicit", "symplectic"):
            spec = load_scene(ASSETS / f"{name}{kind}.xml")
            assert (spec.num_particles, spec.dt, spec.duration, spec.steps) == (particles, dt, duration, steps), name


@pytest.mark.parametrize("path", ASSET_SCENES, ids=NAMES)
def test_scene_runs(path):
    spec = load_scene(path)
    name = f"{path.parent.name}/{path.stem}"
    if name in UNSTABLE:
        with pytest.raises(SimulationBlowUp):
            simulate_spec(spec, settings_for(spec))
        return
    scene, result = simulate_spec(spec, settings_for(spec))
    assert result.steps == spec.steps
    assert np.isfinite(scene.x).all() and np.isfinite(scene.v).all()
    np.testing.assert_array_equal(scene.x.reshape(-1, 2)[spec.fixed], spec.position[spec.fixed])
