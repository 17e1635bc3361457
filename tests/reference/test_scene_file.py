"""reference.scene_file: every element, attribute and default of the scene format, and bad scenes."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from massspring.reference.scene_file import SceneError, load_scene, parse_scene, steps_for

from ._helpers import ASSETS, BAD_SCENES, DURATION, INTEGRATOR, particle, scene_text, spec_of

DEFAULT_PARTICLE_COLOR = (0.651, 0.294, 0.0)  # FOSSSIM.md
DEFAULT_EDGE_COLOR = (0.0, 0.388, 0.388)


# --- settings -------------------------------------------------------------------------------

def test_settings_elements_are_read():
    spec = spec_of('<description text="A test scene"/>', '<scenetag tag="MyTag"/>', '<duration time="2.5"/>',
                   '<integrator type="symplectic-euler" dt="0.005"/>', '<maxsimfreq max="250"/>', particle())
    assert spec.description == "A test scene"
    assert spec.tag == "MyTag"
    assert spec.duration == 2.5
    assert spec.integrator == "symplectic-euler"
    assert spec.dt == 0.005
    assert spec.max_sim_freq == 250.0
    assert spec.warnings == []


@pytest.mark.parametrize("kind", ["explicit-euler", "symplectic-euler", "linearized-implicit-euler", "implicit-euler"])
def test_every_integrator_type_of_the_format_is_accepted(kind):
    assert spec_of(f'<integrator type="{kind}" dt="0.1"/>', particle()).integrator == kind


def test_settings_are_absent_when_not_given():
    spec = spec_of(particle())
    assert (spec.description, spec.tag, spec.duration, spec.integrator, spec.dt, spec.max_sim_freq) == \
        ("", "", None, None, None, None)


@pytest.mark.parametrize("duration, dt, steps", [
    (1.005, 0.01, 101),   # 100.5 steps: ceil
    (1.0, 0.01, 100),     # exact
    (2.05, 0.1, 21),      # 20.5
    (0.2505, 0.001, 251),  # 250.5
    (4.0, 0.001, 4000),
    (0.3, 0.1, 3),        # 0.3 / 0.1 = 2.9999999999999996 in floating point: still 3
    (0.0, 0.01, 0),
])
def test_step_count_is_ceil_of_duration_over_dt(duration, dt, steps):
    assert steps_for(duration, dt) == steps
    spec = spec_of(f'<duration time="{duration}"/>', f'<integrator type="explicit-euler" dt="{dt}"/>', particle())
    assert spec.steps == steps


# --- particles ------------------------------------------------------------------------------

def test_particle_attributes_and_defaults():
    spec = spec_of(particle(m=2, px=1.5, py=-2, vx=0.25, vy=-3, fixed=0),
                   particle(m=0.5, px=0, py=4, vx=0, vy=0, fixed=1, radius=0.3, tag="anchor"))
    assert spec.num_particles == 2
    np.testing.assert_array_equal(spec.mass, [2, 0.5])
    np.testing.assert_array_equal(spec.position, [[1.5, -2], [0, 4]])
    np.testing.assert_array_equal(spec.velocity, [[0.25, -3], [0, 0]])
    np.testing.assert_array_equal(spec.fixed, [False, True])
    np.testing.assert_array_equal(spec.particle_radius, [0.1, 0.3])  # default radius 0.1
    assert spec.particle_tags == ["", "anchor"]                       # default tag ""
    np.testing.assert_array_equal(spec.particle_color, [DEFAULT_PARTICLE_COLOR] * 2)


def test_numbers_may_carry_surrounding_spaces():
    spec = spec_of(particle(m=" 2", px=" 0.5 ", py=" 0.6", vx="1 ", vy="  -1", fixed=" 1 ", radius=" 0.2"),
                   particle(px=1), '<edge i=" 0 " j="1 " radius=" 0.05"/>',
                   '<springforce edge=" 0" k=" 10 " l0=" 1" b=" 0.5 "/>', '<duration time=" 3 "/>',
                   '<integrator type="explicit-euler" dt=" 0.01 "/>', '<simplegravity fx=" 0" fy=" -9.81 "/>')
    assert spec.mass[0] == 2 and spec.position[0].tolist() == [0.5, 0.6] and spec.velocity[0].tolist() == [1, -1]
    assert spec.fixed[0] and spec.particle_radius[0] == 0.2
    assert spec.edges.tolist() == [[0, 1]] and spec.edge_radius[0] == 0.05
    assert (spec.spring_k[0], spec.spring_l0[0], spec.spring_b[0]) == (10, 1, 0.5)
    assert (spec.duration, spec.dt, spec.gravity) == (3, 0.01, [(0, -9.81)])


def test_integrator_type_and_tags_may_carry_spaces():
    spec = spec_of('<integrator type=" symplectic-euler " dt="0.1"/>', '<scenetag tag=" T "/>', particle(tag=" a "))
    assert (spec.integrator, spec.tag, spec.particle_tags) == ("symplectic-euler", "T", ["a"])


def test_exponent_notation():
    spec = spec_of(particle(m="0.331436e6", px="1E-3"))
    assert spec.mass[0] == 331436.0 and spec.position[0, 0] == 0.001


def test_non_positive_mass_is_allowed_on_a_fixed_particle():
    spec = spec_of(particle(m=0, fixed=1), particle(m=-1, fixed=1))
    np.testing.assert_array_equal(spec.mass, [0, -1])
    assert spec.fixed.all()


# --- edges and springs ----------------------------------------------------------------------

def test_edges_and_springs():
    spec = spec_of(particle(), particle(px=1), particle(px=2),
                   '<edge i="0" j="1"/>', '<edge i="1" j="2" radius="0.04"/>', '<edge i="2" j="0"/>',
                   '<springforce edge="2" k="7" l0="2"/>', '<springforce edge="0" k="3" l0="0.5" b="0.25"/>')
    assert spec.edges.tolist() == [[0, 1], [1, 2], [2, 0]]
    np.testing.assert_array_equal(spec.edge_radius, [0.015, 0.04, 0.015])  # default edge radius 0.015
    np.testing.assert_array_equal(spec.edge_color, [DEFAULT_EDGE_COLOR] * 3)
    assert spec.spring_edge.tolist() == [2, 0]
    np.testing.assert_array_equal(spec.spring_k, [7, 3])
    np.testing.assert_array_equal(spec.spring_l0, [2, 0.5])
    np.testing.assert_array_equal(spec.spring_b, [0, 0.25])  # default b 0
    assert spec.spring_endpoints.tolist() == [[2, 0], [0, 1]]


def test_edge_without_spring_is_geometry_only():
    spec = spec_of(particle(), particle(px=1), '<edge i="0" j="1"/>')
    assert len(spec.edges) == 1 and len(spec.spring_k) == 0


def test_a_spring_may_join_two_fixed_particles():
    spec = spec_of(particle(fixed=1), particle(px=1, fixed=1), '<edge i="0" j="1"/>', '<springforce edge="0" k="1" l0="1"/>')
    assert spec.spring_endpoints.tolist() == [[0, 1]]


# --- other forces ---------------------------------------------------------------------------

def test_simple_gravity_elements_are_all_kept():
    spec = spec_of(particle(), '<simplegravity fx="0" fy="-9.81"/>', '<simplegravity fx="2" fy="4.81"/>')
    assert spec.gravity == [(0.0, -9.81), (2.0, 4.81)]


def test_gravitational_force():
    spec = spec_of(particle(), particle(px=1), particle(px=2),
                   '<gravitationalforce i="0" j="1" G="0.5"/>', '<gravitationalforce i="2" j="0" G="1e-3"/>')
    assert spec.gravitation_pairs.tolist() == [[0, 1], [2, 0]]
    np.testing.assert_array_equal(spec.gravitation_G, [0.5, 1e-3])


def test_drag_damping():
    spec = spec_of(particle(), '<dragdamping b="0.1"/>', '<dragdamping b="0"/>')
    assert spec.drag == [0.1, 0.0]


def test_no_forces():
    spec = spec_of(particle())
    assert (len(spec.spring_k), len(spec.gravitation_G), spec.gravity, spec.drag) == (0, 0, [], [])


# --- looks ----------------------------------------------------------------------------------

def test_colours_backgrounds_and_paths():
    spec = spec_of(particle(), particle(px=1), '<edge i="0" j="1"/>', '<edge i="1" j="0"/>',
                   '<particlecolor i="1" r="0.1" g="0.2" b="0.3"/>', '<edgecolor i="0" r="1" g="0.5" b="0"/>',
                   '<backgroundcolor r="0.25" g="0.5" b="0.75"/>',
                   '<particlepath i="1" duration="2.5" r="0" g="1" b="0"/>')
    np.testing.assert_allclose(spec.particle_color, [DEFAULT_PARTICLE_COLOR, (0.1, 0.2, 0.3)])
    np.testing.assert_allclose(spec.edge_color, [(1, 0.5, 0), DEFAULT_EDGE_COLOR])
    assert spec.background_color == (0.25, 0.5, 0.75)
    assert len(spec.particle_paths) == 1
    path = spec.particle_paths[0]
    assert (path.particle, path.duration, path.color) == (1, 2.5, (0.0, 1.0, 0.0))


# --- element order --------------------------------------------------------------------------

def test_element_order_does_not_matter():
    lines = [INTEGRATOR, DURATION, particle(m=1), particle(m=2, px=1), particle(m=3, px=2),
             '<edge i="0" j="1"/>', '<edge i="1" j="2"/>', '<springforce edge="1" k="5" l0="1"/>',
             '<springforce edge="0" k="6" l0="1"/>', '<particlecolor i="2" r="1" g="0" b="0"/>',
             '<gravitationalforce i="0" j="2" G="1"/>', '<simplegravity fx="0" fy="-1"/>', '<dragdamping b="1"/>']
    shuffled = [lines[i] for i in (12, 7, 5, 2, 9, 0, 3, 11, 8, 6, 1, 4, 10)]
    a, b = spec_of(*lines), spec_of(*shuffled)
    for name in ("mass", "position", "velocity", "fixed", "edges", "spring_edge", "spring_k", "spring_l0",
                 "spring_b", "gravitation_pairs", "gravitation_G", "particle_color"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert (a.gravity, a.drag, a.dt, a.duration) == (b.gravity, b.drag, b.dt, b.duration)


def test_indices_count_elements_of_the_same_kind_in_file_order():
    # edges and particles interleaved with other elements: edge 1 is the second <edge>, whatever sits between
    spec = spec_of(particle(m=1), '<edge i="0" j="1"/>', '<springforce edge="1" k="9" l0="1"/>',
                   particle(m=2, px=1), '<dragdamping b="1"/>', '<edge i="2" j="1"/>', particle(m=3, px=2))
    assert spec.mass.tolist() == [1, 2, 3]
    assert spec.spring_endpoints.tolist() == [[2, 1]]


# --- warnings -------------------------------------------------------------------------------

def test_unknown_element_is_a_warning_with_its_line():
    spec = spec_of(particle(), '<partikel m="1"/>', path="typo.xml")
    assert len(spec.warnings) == 1
    assert "typo.xml:3" in spec.warnings[0] and "<partikel>" in spec.warnings[0]
    assert spec.num_particles == 1


def test_unknown_attribute_is_a_warning_naming_it():
    spec = spec_of(particle(), particle(colour="red"), path="typo.xml")
    assert len(spec.warnings) == 1
    assert "typo.xml:3" in spec.warnings[0] and "<particle>" in spec.warnings[0] and "'colour'" in spec.warnings[0]
    assert spec.num_particles == 2


def test_nested_element_is_a_warning():
    spec = spec_of('<particle m="1" px="0" py="0" vx="0" vy="0" fixed="0"><edge i="0" j="0"/></particle>')
    assert len(spec.warnings) == 1 and "<edge>" in spec.warnings[0]
    assert len(spec.edges) == 0


def test_an_element_nested_through_an_entity_is_still_a_warning():
    # "&#60;" in an entity's value becomes "<" when the entity is used: the file's only "</" is
    # the root's, yet an element is nested (so scene_xml reads it with the depth-keeping Collector)
    nested = ("&#60;particle m='1' px='0' py='0' vx='0' vy='0' fixed='0'>&#60;edge i='0' j='0'/>"
              "&#60;/particle>")
    text = f'<!DOCTYPE scene [<!ENTITY e "{nested}">]>\n' + scene_text("&e;")
    assert text.count("</") == 1
    spec = parse_scene(text.encode(), "entity.xml")
    assert len(spec.warnings) == 1 and "<edge>" in spec.warnings[0] and len(spec.edges) == 0


@pytest.mark.parametrize("path", sorted(ASSETS.rglob("*.xml")), ids=lambda p: p.name)
def test_self_closing_scenes_collect_as_with_the_depth_collector(path):
    from lxml import etree

    from massspring.reference.scene_xml import Collector, collect, parser_options

    data = path.read_bytes()
    expected = Collector()
    etree.fromstring(data, etree.XMLParser(target=expected, **parser_options()))
    got = collect(data, str(path))
    assert (got.root, got.groups, got.nested) == (expected.root, expected.groups, expected.nested)


def test_repeated_once_only_element_warns_and_the_last_wins():
    spec = spec_of('<duration time="1"/>', particle(), '<duration time="2"/>', path="twice.xml")
    assert spec.duration == 2.0
    assert len(spec.warnings) == 1 and "<duration>" in spec.warnings[0] and "twice.xml:4" in spec.warnings[0]


def test_comments_and_xml_declaration_are_fine():
    text = '<?xml version="1.0" encoding="UTF-8"?>\n<!-- a comment -->\n' + scene_text("<!-- inside -->", particle())
    spec = parse_scene(text.encode(), "c.xml")
    assert spec.num_particles == 1 and spec.warnings == []


# --- bad scenes -----------------------------------------------------------------------------

@pytest.mark.parametrize("lines, element, attribute, words",
                         [case[1:] for case in BAD_SCENES], ids=[case[0] for case in BAD_SCENES])
def test_bad_scene_message_names_file_line_element_attribute_and_expectation(lines, element, attribute, words,
                                                                            write_scene):
    path = write_scene(scene_text(*lines), "bad.xml")
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    message = str(caught.value)
    line = len(lines) + 1
    assert message.startswith(f"{path}:{line}: <{element}>"), message
    assert f"'{attribute}'" in message, message
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"


def test_bad_element_line_is_the_offending_one_not_the_first_of_its_kind():
    text = scene_text(particle(), particle(), particle(), particle(m=1, px="oops"), particle())
    with pytest.raises(SceneError, match=r"^s\.xml:5: <particle> attribute 'px' is 'oops'"):
        parse_scene(text.encode(), "s.xml")


def test_missing_file(tmp_path):
    path = tmp_path / "nowhere.xml"
    with pytest.raises(SceneError, match="no such scene file") as caught:
        load_scene(path)
    assert str(path) in str(caught.value)


def test_folder_instead_of_file(tmp_path):
    with pytest.raises(SceneError, match="folder"):
        load_scene(tmp_path)


@pytest.mark.parametrize("text", ["", "  \n\t\n"], ids=["empty", "whitespace-only"])
def test_empty_file(text, write_scene):
    path = write_scene(text, "empty.xml")
    with pytest.raises(SceneError, match="empty") as caught:
        load_scene(path)
    assert str(caught.value).startswith(str(path))


def test_malformed_xml_names_the_line(write_scene):
    path = write_scene('<scene>\n<particle m="1" px="0"\n<edge/>\n</scene>\n', "broken.xml")
    with pytest.raises(SceneError, match="not well-formed XML") as caught:
        load_scene(path)
    assert str(caught.value).startswith(f"{path}:3:")


def test_unclosed_root(write_scene):
    path = write_scene('<scene>\n' + particle() + '\n', "open.xml")
    with pytest.raises(SceneError, match="not well-formed"):
        load_scene(path)


def test_root_must_be_scene(write_scene):
    path = write_scene("<fosssim>\n" + particle() + "\n</fosssim>\n", "root.xml")
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    message = str(caught.value)
    assert message.startswith(str(path)) and "<fosssim>" in message and "<scene>" in message


def test_path_may_be_a_string_or_a_path(write_scene):
    path = write_scene(scene_text(particle()))
    assert load_scene(str(path)).num_particles == load_scene(Path(path)).num_particles == 1
    assert load_scene(path).path == str(path)
