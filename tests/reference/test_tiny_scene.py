"""reference.tiny_scene: it takes only scenes scene_file reads cleanly, and reads them to the same numbers.

The reader without numpy decides on its own whether a scene is clean; scene_file is the judge.
Every bundled scene, every bad scene of the scene-file tests and random breakages of tiny
scenes go through both: wherever tiny_scene takes a scene, scene_file must read it with no
warning, to the same values, forces and energies.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from lxml import etree

from massspring.reference.components import build_scene
from massspring.reference.engines.floats import plain_forces
from massspring.reference.engines.table import force_table
from massspring.reference.scene_file import SceneError, load_scene, parse_scene
from massspring.reference.tiny_scene import read_tiny

from ._helpers import ASSETS, BAD_SCENES, particle, scene_text

BUNDLED = sorted(ASSETS.rglob("*.xml"))
SMALL = [p for p in BUNDLED if p.stat().st_size < 3000]  # the scenes the breakage test starts from
SUN_EARTH_BYTES = (ASSETS / "GravityTests" / "test00symplectic.xml").read_bytes()


def assert_read_alike(tiny, spec) -> None:
    """tiny_scene's numbers are scene_file's, to the bit."""
    assert spec.warnings == []
    assert (tiny.path, tiny.description, tiny.tag) == (spec.path, spec.description, spec.tag)
    assert (tiny.integrator, tiny.dt, tiny.duration) == (spec.integrator, spec.dt, spec.duration)
    assert tiny.mass == spec.mass.tolist() and tiny.fixed == spec.fixed.tolist()
    assert tiny.x == spec.position.ravel().tolist() and tiny.v == spec.velocity.ravel().tolist()
    assert tiny.springs == [(int(i), int(j), k, l0, b) for (i, j), k, l0, b in zip(
        spec.spring_endpoints.tolist(), spec.spring_k.tolist(), spec.spring_l0.tolist(), spec.spring_b.tolist())]
    assert tiny.pairs == [(i, j, G) for (i, j), G in zip(spec.gravitation_pairs.tolist(), spec.gravitation_G.tolist())]
    assert tiny.gravity == spec.gravity and tiny.drag == spec.drag
    assert tiny.num_particles == spec.num_particles and tiny.fixed_count == spec.fixed_count


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: str(p.relative_to(ASSETS)))
def test_a_bundled_scene_is_read_as_scene_file_reads_it(path):
    tiny, spec = read_tiny(str(path)), load_scene(path)
    if tiny is None:  # declined: a scene above floats' size (select.FLOAT_PARTICLES, FLOAT_FORCES)
        assert spec.num_particles > 64 or len(spec.spring_k) + len(spec.gravitation_G) > 40
        return
    assert_read_alike(tiny, spec)
    scene = build_scene(spec)
    assert tiny.forces() == plain_forces(scene, force_table(scene))  # k l0, G m_i m_j, m g, 1/m: the same bits
    start = tiny.energies(tiny.x, tiny.v)
    assert start == pytest.approx(scene.energies(), rel=1e-13, abs=1e-300)


def test_most_bundled_scenes_are_tiny():
    """The course's scenes are a handful of particles: all but the cloths, the fountain and the big systems."""
    taken = [p for p in BUNDLED if read_tiny(str(p)) is not None]
    assert len(taken) >= len(BUNDLED) - 6


def test_energies_are_the_scenes_at_any_state():
    """Kinetic, spring, gravitation and uniform gravity energies at a state far from the start."""
    path = ASSETS / "GravityTests" / "test00symplectic.xml"
    spring = ASSETS / "SpringDampingTests" / "test00symplectic.xml"
    rng = np.random.default_rng(3)
    for p in (path, spring, *[q for q in SMALL if "SimpleGravity" in str(q)][:1]):
        tiny, scene = read_tiny(str(p)), build_scene(load_scene(p))
        scene.x = rng.normal(size=len(scene.x)) * 3
        scene.v = rng.normal(size=len(scene.v))
        assert tiny.energies(scene.x.tolist(), scene.v.tolist()) == pytest.approx(scene.energies(), rel=1e-12)


def test_a_sun_earth_energy_by_hand():
    """Sun (m = 331436, at rest at 0) and earth (m = 1 at (1, 0), v = (0, 6.28316)), G = 1.18419e-4:
    kinetic 1/2 6.28316^2, potential -G 331436 / 1."""
    tiny = read_tiny(str(ASSETS / "GravityTests" / "test00symplectic.xml"))
    kinetic, potential, total = tiny.energies(tiny.x, tiny.v)
    assert kinetic == pytest.approx(0.5 * 6.28316 ** 2, rel=1e-15)
    assert potential == pytest.approx(-0.000118419 * 331436.0, rel=1e-15)
    assert total == pytest.approx(kinetic + potential, rel=1e-15)


@pytest.mark.parametrize("name, lines, element, attribute, words", BAD_SCENES, ids=[b[0] for b in BAD_SCENES])
def test_a_bad_scene_is_declined(write_scene, name, lines, element, attribute, words):
    path = write_scene(scene_text(*lines))
    with pytest.raises(SceneError):
        load_scene(path)
    assert read_tiny(str(path)) is None


@pytest.mark.parametrize("text", [
    "<scene><particle m='1' px='0' py='0' vx='0' vy='0' fixed='0' colour='red'/></scene>",  # unknown attribute
    "<scene><particle m='1' px='0' py='0' vx='0' vy='0' fixed='0'/><sprngforce edge='0'/></scene>",  # unknown element
    "<scene><particle m='1' px='0' py='0' vx='0' vy='0' fixed='0'><x/></particle></scene>",  # nested
    "<scene><duration time='1'/><duration time='2'/>"
    "<particle m='1' px='0' py='0' vx='0' vy='0' fixed='0'/></scene>",  # a once-only element twice
    "<scene><duration time='1'/></scene>",  # no particles
])
def test_a_scene_scene_file_warns_about_is_declined(write_scene, text):
    path = write_scene(text)
    assert load_scene(path).warnings
    assert read_tiny(str(path)) is None


def test_a_missing_or_unreadable_file_is_declined(tmp_path):
    assert read_tiny(str(tmp_path / "absent.xml")) is None
    assert read_tiny(str(tmp_path)) is None
    (tmp_path / "broken.xml").write_text("<scene><particle")
    assert read_tiny(str(tmp_path / "broken.xml")) is None


def test_a_namespaced_scene_is_declined(write_scene):
    """lxml reads <scene xmlns="..."> as another root element; expat (without namespaces) would not."""
    path = write_scene("<scene xmlns='http://example.org/s'><particle m='1' px='0' py='0' vx='0' vy='0' fixed='0'/>"
                       "<integrator type='explicit-euler' dt='0.1'/><duration time='1'/></scene>")
    with pytest.raises(SceneError, match="root element"):
        load_scene(path)
    assert read_tiny(str(path)) is None


# --- random breakage: tiny_scene takes a broken scene only where scene_file reads it cleanly ----------

TEXTS = ["0", "1", "-1", "2", "0.5", "-0.0", " 3 ", "+1", "1_0", "1e400", "-1e400", "1e-400", "nan", "inf",
         "", "abc", "0x10", "1.0", "3.", "9223372036854775808", "-9223372036854775809", "1e308", "64", "100"]
PARSER = etree.XMLParser(resolve_entities=False)
RANDOM_FILES = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def read_tiny_of(tmp_path, data: bytes):
    path = tmp_path / "random.xml"
    path.write_bytes(data)
    return read_tiny(str(path)), str(path)


@st.composite
def broken_scenes(draw) -> bytes:
    root = etree.fromstring(draw(st.sampled_from(SMALL)).read_bytes(), PARSER)
    for _ in range(draw(st.integers(1, 3))):
        element = draw(st.sampled_from(list(root)))
        action = draw(st.sampled_from(["set", "set", "set", "drop", "unknown", "copy", "remove", "nest"]))
        names = list(element.attrib)
        if action == "set" and names:
            element.set(draw(st.sampled_from(names)), draw(st.sampled_from(TEXTS)))
        elif action == "drop" and names:
            del element.attrib[draw(st.sampled_from(names))]
        elif action == "unknown":
            element.set("extra", "1")
        elif action == "copy":
            root.append(etree.fromstring(etree.tostring(element)))
        elif action == "remove" and len(root) > 1:
            root.remove(element)
        elif action == "nest":
            etree.SubElement(element, "inner")
    return etree.tostring(root)


@RANDOM_FILES
@given(data=broken_scenes())
def test_a_broken_tiny_scene_is_taken_only_if_scene_file_reads_it_cleanly(tmp_path, data):
    tiny, path = read_tiny_of(tmp_path, data)
    try:
        spec = parse_scene(data, path)
    except SceneError:
        event("scene_file rejects it")
        assert tiny is None, "tiny_scene took a scene scene_file rejects"
        return
    if spec.warnings or spec.num_particles > 64 or len(spec.spring_k) + len(spec.gravitation_G) > 40:
        event("scene_file warns, or it is not tiny")
        assert tiny is None, f"tiny_scene took a scene scene_file warns about: {spec.warnings}"
        return
    event("read cleanly")
    assert tiny is not None, "a clean tiny scene was declined"
    assert_read_alike(tiny, spec)
    for value in tiny.mass + tiny.x + tiny.v:
        assert math.isfinite(value)


# XML-level breakage, where expat (tiny_scene) and libxml2 (scene_file) must agree on what a file says
PIECES = [b"<", b">", b"&", b'"', b"'", b"=", b"/", b" ", b"\t", b"\n", b"\r", b"&#9;", b"&#10;", b"&amp;", b"&lt;",
          b"&bogus;", b"<!-- c -->", b"<?pi x?>", b"<![CDATA[x]]>", b' xmlns="u"', b"\xc3\xa9", b"\x00",
          b"<!DOCTYPE scene>", b'<?xml version="1.0" encoding="UTF-8"?>', b'<?xml version="2.0"?>',
          b'<?xml version="1.0" encoding="bogus"?>', b"<a/>", b"</scene>", b"e5", b"-"]


@st.composite
def garbled_files(draw) -> bytes:
    data = draw(st.sampled_from(SMALL)).read_bytes()
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(data)))
        if draw(st.booleans()):
            data = data[:at] + draw(st.sampled_from(PIECES)) + data[at:]
        else:
            data = data[:at] + data[at + draw(st.integers(1, 8)):]
    return data


@RANDOM_FILES
@given(data=garbled_files())
def test_a_garbled_file_is_taken_only_if_scene_file_reads_it_cleanly_to_the_same_numbers(tmp_path, data):
    tiny, path = read_tiny_of(tmp_path, data)
    if tiny is None:
        event("declined")
        return
    event("taken")
    assert_read_alike(tiny, parse_scene(data, path))  # raises if scene_file rejects it


PLAIN = ['<?xml version="1.0"?>', "<?xml version='1.1' encoding='UTF-8'?>",
         '<?xml version="1.0" encoding="us-ascii" standalone="yes"?>']
DECLARATIONS = [*PLAIN, '<?xml version="2.0"?>',
                '<?xml version="1.0" encoding="bogus"?>', '<?xml version="1.0" encoding="shift_jis"?>',
                '<?xml version="1.0" encoding="koi8-u"?>', '<?xml version="1.0" encoding="latin-1"?>', '<?xml version="1.0" encoding="UTF-16"?>',
                '<?xml version="1.0" encoding="cp500"?>', '<?xml  version="1.0"  ?>', '<?xml version="1.0" ?><?xml?>']


@pytest.mark.parametrize("declaration", DECLARATIONS)
def test_a_declaration_is_taken_only_where_scene_file_reads_the_scene(tmp_path, declaration):
    """expat takes version="2.0", which libxml2 rejects, and raises on an encoding Python has
    no codec for (bogus) or that is multi-byte (shift_jis): tiny_scene must decline all such files."""
    data = declaration.encode() + b"\n" + SUN_EARTH_BYTES
    tiny, path = read_tiny_of(tmp_path, data)  # never raises
    try:
        spec = parse_scene(data, path)
    except SceneError:
        assert tiny is None, "tiny_scene took a scene scene_file rejects"
        return
    if tiny is not None:
        assert_read_alike(tiny, spec)
    else:  # declined although scene_file reads it: only an unusual declaration
        assert declaration not in PLAIN


def test_a_large_file_is_declined_unparsed(write_scene, monkeypatch):
    """A cloth's process must not parse its scene twice: a file over MAX_BYTES is never handed to lxml."""
    from massspring.reference import tiny_scene

    path = write_scene(scene_text(particle(), f"<description text='{'x' * tiny_scene.MAX_BYTES}'/>"))
    monkeypatch.setattr(tiny_scene, "parse_plain", lambda data: pytest.fail("the large file was parsed"))
    assert read_tiny(str(path)) is None
