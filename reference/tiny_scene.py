"""A tiny clean scene read into Python numbers, with its energies: no numpy anywhere.

For a scene of a handful of particles (most course scenes) the ``massspring simulate`` process
is mostly importing numpy; ``tiny_run`` runs such a scene without it, from a :class:`TinyScene`.
:func:`read_tiny` takes a scene only when ``scene_file`` would read it with nothing to warn
about, and it reads every number as ``scene_file`` does (numpy converts strings with Python's
own ``float`` and ``int``). It never reports a problem: anything it does not take, for any
reason, it declines (None), and ``scene_file`` then says what is wrong in its own words.
``tests/reference/test_tiny_scene.py`` checks, on every bundled scene and on broken ones, that
it takes nothing ``scene_file`` rejects or warns about and reads what it takes to the same numbers.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

from massspring.reference.engines.floats import PlainForces
from massspring.reference.engines.select import FLOAT_FORCES, FLOAT_PARTICLES
from massspring.reference.scene_xml import (ELEMENTS, INT_ATTRIBUTES, INTEGRATORS, SINGLE, TEXT_ATTRIBUTES,
                                            Collector, SceneError, steps_for)


# A tiny scene's file is far smaller (the largest bundled one is 8 KB); a larger one is left to
# scene_file unparsed, so a cloth's process does not parse its scene twice.
MAX_BYTES = 1 << 16


class _Declined(Exception):
    """The scene is not one read_tiny takes; scene_file reads it instead."""


@dataclass
class TinyScene:
    path: str
    description: str
    tag: str
    integrator: str | None
    dt: float | None
    duration: float | None
    mass: list  # per particle
    fixed: list  # per particle, bools
    x: list  # per state entry: particle i at 2i, 2i + 1 (as Scene.x)
    v: list
    springs: list  # (i, j, k, l0, b), in the file's order
    pairs: list  # (i, j, G)
    gravity: list  # (fx, fy) per <simplegravity>
    drag: list  # b per <dragdamping>

    @property
    def num_particles(self) -> int:
        return len(self.mass)

    @property
    def fixed_count(self) -> int:
        return sum(self.fixed)

    def forces(self) -> PlainForces:
        """The constants engines.floats.plain_forces takes from a built Scene, with the same arithmetic."""
        m = [mass for mass in self.mass for _axis in (0, 1)]
        inverse = [0.0 if fixed else 1.0 / mass for mass, fixed in zip(self.mass, self.fixed) for _axis in (0, 1)]
        fixed_dofs = {2 * p + axis for p, fixed in enumerate(self.fixed) if fixed for axis in (0, 1)}
        return PlainForces(springs=[(i, j, k, k * l0, b, l0) for i, j, k, l0, b in self.springs],
                           pairs=[(i, j, self.mass[i] * self.mass[j] * G) for i, j, G in self.pairs],
                           gravity=[[m[a] * g[a % 2] for a in range(len(m))] for g in self.gravity],
                           drag=list(self.drag), inverse_mass=inverse, fixed_dofs=fixed_dofs)

    def force_counts(self) -> list[tuple[str, int]]:
        """(class name, count) as summary.force_counts counts a built Scene's forces."""
        return ([("SpringForce", len(self.springs))] * bool(self.springs)
                + [("GravitationalForce", len(self.pairs))] * bool(self.pairs)
                + [("SimpleGravityForce", 1)] * len(self.gravity) + [("DragDampingForce", 1)] * len(self.drag))

    def energies(self, x: list, v: list) -> tuple[float, float, float]:
        """(kinetic, potential, total) at (x, v), as Scene.energies sums them (to rounding: numpy
        sums pairwise and its hypot may differ from math.hypot in the last bit)."""
        m = self.mass
        kinetic = 0.5 * sum(m[a // 2] * v[a] * v[a] for a in range(len(v)))
        potential = 0.0
        if self.springs:
            potential += 0.5 * sum(k * (s := math.hypot(x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1]) - l0) * s
                                   for i, j, k, l0, _b in self.springs)
        if self.pairs:
            potential += -sum(m[i] * m[j] * G / math.hypot(x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1])
                              for i, j, G in self.pairs)
        for fx, fy in self.gravity:
            potential += -sum(m[a // 2] * (fx, fy)[a % 2] * x[a] for a in range(len(x)))
        return kinetic, potential, kinetic + potential

    def energy_scale(self, energies: tuple[float, float, float]) -> float:
        """watch.energy_scale's S for these energies."""
        kinetic, potential, _ = energies
        scale = kinetic + abs(potential)
        if scale == 0 and self.springs:
            scale = 0.5 * sum(k * (l0 * l0) for _i, _j, k, l0, _b in self.springs)
        return scale


def read_tiny(path: str) -> TinyScene | None:
    """The scene at ``path`` if it is tiny (floats' size: select.FLOAT_PARTICLES, FLOAT_FORCES)
    and clean, else None."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_BYTES + 1)
        if len(data) > MAX_BYTES:
            return None
        collector = parse_plain(data)
        groups = _clean_groups(collector) if collector is not None else None
        return _scene(path, groups) if groups is not None else None
    except (OSError, SceneError, _Declined):
        return None


# The XML declarations both parsers read alike: expat also takes version="2.0", which libxml2
# rejects, takes any encoding Python has a codec for, and raises LookupError or ValueError on
# one it has none for or that is multi-byte
_DECLARATION = re.compile(rb"""<\?xml\s+version\s*=\s*(["'])1\.[01]\1"""
                          rb"""(\s+encoding\s*=\s*(["'])(?i:utf-8|us-ascii|ascii|iso-8859-1)\3)?"""
                          rb"""(\s+standalone\s*=\s*(["'])(yes|no)\5)?\s*\?>""")


def parse_plain(data: bytes) -> Collector | None:
    """The elements of plain XML, parsed by the standard library's expat: ASCII, no DOCTYPE (so no
    entities), no namespaces, no XML declaration but a plain one, the subset where expat and
    lxml's libxml2 read a file alike (the tests cross-check them on broken files). Anything else,
    and anything expat rejects, is None."""
    from xml.parsers import expat

    if not data.isascii() or b"<!DOCTYPE" in data or b"xmlns" in data:
        return None
    if data.startswith(b"<?xml") and not _DECLARATION.match(data):
        return None
    collector = Collector()
    parser = expat.ParserCreate()
    parser.StartElementHandler, parser.EndElementHandler = collector.start, collector.end
    try:
        parser.Parse(data, True)
    except expat.ExpatError:
        return None
    return collector if collector.root == "scene" else None


def _clean_groups(collector) -> dict[str, list[dict]] | None:
    """Every element's attributes as numbers (or text), defaults filled in; None for a scene of
    more than floats' size, or one scene_file would warn about (unknown or nested elements,
    unknown attributes, a once-only element given twice, no particles)."""
    groups = collector.groups
    particles, forces = groups.get("particle", []), groups.get("springforce", []) + groups.get("gravitationalforce", [])
    if not 1 <= len(particles) <= FLOAT_PARTICLES or len(forces) > FLOAT_FORCES or collector.nested:
        return None
    if any(tag not in ELEMENTS for tag in groups) or any(len(groups.get(tag, [])) > 1 for tag in SINGLE):
        return None
    values = {}
    for tag, elements in groups.items():
        required, optional = ELEMENTS[tag]
        names = (*required, *optional)
        if any(not set(element) <= set(names) for element in elements):
            return None
        values[tag] = [{name: _value(tag, name, element.get(name, optional.get(name))) for name in names}
                       for element in elements]
    return values


def _value(tag: str, name: str, text):
    if text is None:  # a required attribute is missing
        raise _Declined
    if (tag, name) in TEXT_ATTRIBUTES:
        return text
    try:
        value = int(text) if (tag, name) in INT_ATTRIBUTES else float(text)
    except (ValueError, TypeError, OverflowError):
        raise _Declined from None
    if isinstance(value, float) and not math.isfinite(value) or isinstance(value, int) and not -2**63 <= value < 2**63:
        raise _Declined
    return value


def _scene(path: str, g: dict[str, list[dict]]) -> TinyScene:
    """The scene from clean groups; _Declined wherever scene_file's checks would fail."""
    def last(tag: str, name: str, absent=None):  # a once-only element's attribute (clean: given at most once)
        return g[tag][-1][name] if tag in g else absent

    def check(ok: bool) -> None:
        if not ok:
            raise _Declined

    duration = last("duration", "time")
    check(duration is None or duration >= 0)
    integrator, dt = last("integrator", "type"), last("integrator", "dt")
    if integrator is not None:
        integrator = integrator.strip()
        check(integrator in INTEGRATORS and dt > 0)
        if duration is not None:
            steps_for(duration, dt)  # a SceneError where scene_file's check fails
    particles = g["particle"]
    n = len(particles)
    check(all(p["fixed"] in (0, 1) and (p["fixed"] or p["m"] > 0) for p in particles))
    edges = [(e["i"], e["j"]) for e in g.get("edge", [])]
    check(all(0 <= i < n and 0 <= j < n for i, j in edges))
    springs = []
    for s in g.get("springforce", []):
        check(0 <= s["edge"] < len(edges) and min(s["k"], s["l0"], s["b"]) >= 0)
        i, j = edges[s["edge"]]
        check(i != j)
        springs.append((i, j, s["k"], s["l0"], s["b"]))
    check(all(d["b"] >= 0 for d in g.get("dragdamping", [])))
    pairs = [(p["i"], p["j"], p["G"]) for p in g.get("gravitationalforce", [])]
    check(all(0 <= i < n and 0 <= j < n and i != j for i, j, _G in pairs))
    check(all(0 <= c["i"] < n for c in g.get("particlecolor", []) + g.get("particlepath", [])))
    check(all(0 <= c["i"] < len(edges) for c in g.get("edgecolor", [])))
    return TinyScene(path=path, description=last("description", "text", ""), tag=last("scenetag", "tag", "").strip(),
                     integrator=integrator, dt=dt, duration=duration,
                     mass=[p["m"] for p in particles], fixed=[bool(p["fixed"]) for p in particles],
                     x=[p[a] for p in particles for a in ("px", "py")],
                     v=[p[a] for p in particles for a in ("vx", "vy")],
                     springs=springs, pairs=pairs, gravity=[(s["fx"], s["fy"]) for s in g.get("simplegravity", [])],
                     drag=[d["b"] for d in g.get("dragdamping", [])])
