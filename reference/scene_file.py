"""Read FOSSSim scene files (XML, root ``<scene>``) into a :class:`SceneSpec`.

Every element and default of the course tool is understood (see ``../shared/FOSSSIM.md``).
A bad scene raises :class:`SceneError`, whose message names the file, the line, the element,
the attribute and what was expected. Unknown elements and attributes are kept as warnings on
the spec: they are usually typos, so they are reported rather than silently dropped.

Attributes are read a whole element kind at a time and converted by numpy in one call; only
when that fails do we walk the elements one by one to say which one is wrong. That keeps a
50,000-element cloth under a tenth of a second.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
from lxml import etree

from massspring.reference.scene_xml import (  # noqa: F401 (INTEGRATORS, MAX_STEPS, check_step_count: imported from here too)
    ELEMENTS, INTEGRATORS, MAX_STEPS, SceneError, check_step_count, collect, parser_options, read_bytes, steps_for)

DEFAULT_PARTICLE_COLOR = (0.651, 0.294, 0.0)
DEFAULT_EDGE_COLOR = (0.0, 0.388, 0.388)
DEFAULT_BACKGROUND_COLOR = (1.0, 1.0, 1.0)


@dataclass
class ParticlePath:
    particle: int
    duration: float
    color: tuple[float, float, float]


@dataclass
class SceneSpec:
    """Everything a scene file says, as plain arrays. Particle i is row i."""

    path: str
    description: str = ""
    tag: str = ""
    duration: float | None = None
    integrator: str | None = None
    dt: float | None = None
    max_sim_freq: float | None = None
    mass: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (N,)
    position: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (N, 2)
    velocity: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (N, 2)
    fixed: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # (N,)
    particle_radius: np.ndarray = field(default_factory=lambda: np.zeros(0))
    particle_tags: list[str] = field(default_factory=list)
    particle_color: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    edges: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.intp))  # (E, 2)
    edge_radius: np.ndarray = field(default_factory=lambda: np.zeros(0))
    edge_color: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    spring_edge: np.ndarray = field(default_factory=lambda: np.zeros(0, np.intp))  # (S,)
    spring_k: np.ndarray = field(default_factory=lambda: np.zeros(0))
    spring_l0: np.ndarray = field(default_factory=lambda: np.zeros(0))
    spring_b: np.ndarray = field(default_factory=lambda: np.zeros(0))
    gravity: list[tuple[float, float]] = field(default_factory=list)  # simplegravity (fx, fy)
    gravitation_pairs: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.intp))
    gravitation_G: np.ndarray = field(default_factory=lambda: np.zeros(0))
    drag: list[float] = field(default_factory=list)
    background_color: tuple[float, float, float] = DEFAULT_BACKGROUND_COLOR
    particle_paths: list[ParticlePath] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def num_particles(self) -> int:
        return len(self.mass)

    @property
    def fixed_count(self) -> int:
        return int(self.fixed.sum())

    @property
    def spring_endpoints(self) -> np.ndarray:
        """(S, 2) particle indices of each spring's two ends."""
        return self.edges[self.spring_edge]

    @property
    def steps(self) -> int:
        """Number of steps the course tool takes: ceil(duration / dt)."""
        return steps_for(self.duration, self.dt)


class _Reader:
    """Turns collected elements into a SceneSpec; knows the file for messages."""

    def __init__(self, path: str, data: bytes, groups: dict[str, list[dict]]):
        self.path, self.data, self.groups = path, data, groups
        self.warnings: list[str] = []
        self._tree = None

    def where(self, tag: str, index: int) -> str:
        if self._tree is None:  # parse again, keeping line numbers, only to report
            self._tree = etree.fromstring(self.data, etree.XMLParser(**parser_options()))
        elements = [e for e in self._tree if e.tag == tag]
        return f"{self.path}:{elements[index].sourceline}: <{tag}>"

    def fail(self, tag: str, index: int, message: str) -> SceneError:
        return SceneError(f"{self.where(tag, index)} {message}")

    def attribute(self, tag: str, name: str, kind: type, only: int | None = None):
        """One attribute of every element of a kind (or of element ``only``) as an array."""
        elements = self.groups[tag]
        if only is not None:
            elements = elements[only:only + 1]
        required, optional = ELEMENTS[tag]
        raw = [e.get(name) for e in elements]
        if name in optional:
            raw = [optional[name] if r is None else r for r in raw]
        elif None in raw:
            raise self.fail(tag, (only or 0) + raw.index(None),
                            f"is missing the required attribute '{name}' (it needs {', '.join(required)})")
        if kind is str:
            return raw
        try:
            values = np.array(raw, dtype=np.float64 if kind is float else np.int64)
        except (ValueError, TypeError, OverflowError):
            values = None
        if values is not None and (kind is int or np.isfinite(values).all()):
            return values
        for index, text in enumerate(raw):  # slow path: find the offender
            self.number(tag, (only or 0) + index, name, text, kind)
        raise AssertionError("unreachable: numpy rejected a value that Python accepts")

    def scalar(self, tag: str, name: str, kind: type = float, index: int = -1):
        index = index % len(self.groups[tag])
        return kind(self.attribute(tag, name, kind, only=index)[0])

    def number(self, tag: str, index: int, name: str, text, kind: type):
        expected = "a whole number" if kind is int else "a finite number"
        try:
            value = int(text) if kind is int else float(text)
        except (ValueError, TypeError, OverflowError):
            raise self.fail(tag, index, f"attribute '{name}' is {text!r}; expected {expected}") from None
        if kind is float and not math.isfinite(value):
            raise self.fail(tag, index, f"attribute '{name}' is {text!r}; expected {expected}")
        if kind is int and not -2**63 <= value < 2**63:  # Python accepts it, numpy's int64 does not
            raise self.fail(tag, index, f"attribute '{name}' is {text!r}; expected a whole number "
                                        f"between {-2**63} and {2**63 - 1}")
        return value

    def index(self, tag: str, name: str, values: np.ndarray, count: int, what: str) -> None:
        bad = np.flatnonzero((values < 0) | (values >= count))
        if len(bad):
            valid = f"indices 0 to {count - 1}" if count else "so no index is valid"
            raise self.fail(tag, int(bad[0]), f"attribute '{name}' = {values[bad[0]]} is not a valid {what} index; "
                                              f"the scene has {count} {what}(s), {valid}")

    def first_bad(self, tag: str, bad: np.ndarray, message) -> None:
        """Raise for the first element flagged in ``bad`` (a boolean mask), if any."""
        where = np.flatnonzero(bad)
        if len(where):
            raise self.fail(tag, int(where[0]), message(int(where[0])))

    def single(self, tag: str) -> bool:
        """Whether a once-only element is present; repeats are warned about (the last wins)."""
        count = len(self.groups.get(tag, []))
        if count > 1:
            self.warnings.append(f"{self.where(tag, count - 1)} appears {count} times; the last one is used")
        return count > 0


def load_scene(path: str | os.PathLike) -> SceneSpec:
    """Parse and validate a scene file. Raises SceneError on any problem with the file."""
    path = os.fspath(path)
    return parse_scene(read_bytes(path), path)


def parse_scene(data: bytes, path: str = "<scene>") -> SceneSpec:
    collector = collect(data, path)
    r = _Reader(path, data, collector.groups)
    for tag in collector.nested:
        r.warnings.append(f"{path}: <{tag}> is nested inside another element; ignored (scene elements sit directly in <scene>)")
    for tag in [t for t in collector.groups if t not in ELEMENTS]:
        r.warnings.append(f"{r.where(tag, 0)} is not a scene element the simulator knows; ignored "
                          f"(known: {', '.join(sorted(ELEMENTS))})")
        del collector.groups[tag]
    for tag, elements in collector.groups.items():
        required, optional = ELEMENTS[tag]
        known = frozenset(required) | frozenset(optional)
        for index, element in enumerate(elements):
            if not known.issuperset(element):
                for name in sorted(set(element) - known):
                    r.warnings.append(f"{r.where(tag, index)} has an unknown attribute '{name}'; ignored "
                                      f"(known: {', '.join(sorted(known))})")

    spec = SceneSpec(path=path)
    _read_settings(r, spec)
    _read_particles(r, spec)
    _read_edges_and_springs(r, spec)
    _read_other_forces(r, spec)
    _read_looks(r, spec)
    spec.warnings = r.warnings
    return spec


def _read_settings(r: _Reader, spec: SceneSpec) -> None:
    if r.single("description"):
        spec.description = r.attribute("description", "text", str, only=len(r.groups["description"]) - 1)[0]
    if r.single("scenetag"):
        spec.tag = r.attribute("scenetag", "tag", str, only=len(r.groups["scenetag"]) - 1)[0].strip()
    if r.single("duration"):
        spec.duration = r.scalar("duration", "time")
        if spec.duration < 0:
            raise r.fail("duration", -1 % len(r.groups["duration"]),
                         f"attribute 'time' = {spec.duration} is negative; expected a duration >= 0 seconds")
    if r.single("integrator"):
        last = len(r.groups["integrator"]) - 1
        kind = r.attribute("integrator", "type", str, only=last)[0].strip()
        if kind not in INTEGRATORS:
            raise r.fail("integrator", last, f"attribute 'type' = {kind!r} is not an integrator; "
                                             f"expected one of {', '.join(INTEGRATORS)}")
        spec.integrator = kind
        spec.dt = r.scalar("integrator", "dt")
        if spec.dt <= 0:
            raise r.fail("integrator", last, f"attribute 'dt' = {spec.dt} must be > 0 (it is the time step in seconds)")
    if r.single("maxsimfreq"):
        spec.max_sim_freq = r.scalar("maxsimfreq", "max")
    if spec.duration is not None and spec.dt is not None:  # a step count no run can take (dt = 5e-324)
        try:
            steps_for(spec.duration, spec.dt)
        except SceneError as exc:
            raise r.fail("integrator", len(r.groups["integrator"]) - 1, f"attribute 'dt': {exc}") from None


def _read_particles(r: _Reader, spec: SceneSpec) -> None:
    if "particle" not in r.groups:
        r.warnings.append(f"{r.path}: the scene has no particles")
        return
    get = lambda name, kind=float: r.attribute("particle", name, kind)  # noqa: E731
    spec.mass = get("m")
    spec.position = np.stack([get("px"), get("py")], axis=1)
    spec.velocity = np.stack([get("vx"), get("vy")], axis=1)
    fixed = get("fixed", int)
    r.first_bad("particle", (fixed != 0) & (fixed != 1),
                lambda i: f"attribute 'fixed' = {fixed[i]}; expected 0 (free) or 1 (fixed)")
    spec.fixed = fixed.astype(bool)
    r.first_bad("particle", ~spec.fixed & (spec.mass <= 0),
                lambda i: f"(particle {i}) attribute 'm' = {spec.mass[i]}; a free particle needs a mass m > 0 "
                          "(only a fixed particle may have m <= 0)")
    spec.particle_radius = get("radius")
    spec.particle_tags = [t.strip() for t in get("tag", str)]
    spec.particle_color = np.tile(DEFAULT_PARTICLE_COLOR, (spec.num_particles, 1))


def _read_edges_and_springs(r: _Reader, spec: SceneSpec) -> None:
    if "edge" in r.groups:
        i, j = r.attribute("edge", "i", int), r.attribute("edge", "j", int)
        r.index("edge", "i", i, spec.num_particles, "particle")
        r.index("edge", "j", j, spec.num_particles, "particle")
        spec.edges = np.stack([i, j], axis=1).astype(np.intp)
        spec.edge_radius = r.attribute("edge", "radius", float)
        spec.edge_color = np.tile(DEFAULT_EDGE_COLOR, (len(spec.edges), 1))
    if "springforce" not in r.groups:
        return
    edge = r.attribute("springforce", "edge", int)
    r.index("springforce", "edge", edge, len(spec.edges), "edge")
    ends = spec.edges[edge]
    r.first_bad("springforce", ends[:, 0] == ends[:, 1],
                lambda s: f"attribute 'edge' = {edge[s]} names an edge whose two ends are the same particle "
                          f"{ends[s, 0]}; a spring needs two different particles")
    spec.spring_edge = edge.astype(np.intp)
    spec.spring_k = r.attribute("springforce", "k", float)
    spec.spring_l0 = r.attribute("springforce", "l0", float)
    spec.spring_b = r.attribute("springforce", "b", float)
    for name, values in (("k", spec.spring_k), ("l0", spec.spring_l0), ("b", spec.spring_b)):
        r.first_bad("springforce", values < 0,
                    lambda s: f"attribute '{name}' = {values[s]} is negative; expected a value >= 0")


def _read_other_forces(r: _Reader, spec: SceneSpec) -> None:
    for index in range(len(r.groups.get("simplegravity", []))):
        spec.gravity.append((r.scalar("simplegravity", "fx", index=index), r.scalar("simplegravity", "fy", index=index)))
    for index in range(len(r.groups.get("dragdamping", []))):
        b = r.scalar("dragdamping", "b", index=index)
        if b < 0:
            raise r.fail("dragdamping", index, f"attribute 'b' = {b} is negative; drag needs b >= 0 (a negative b adds energy)")
        spec.drag.append(b)
    if "gravitationalforce" in r.groups:
        i, j = r.attribute("gravitationalforce", "i", int), r.attribute("gravitationalforce", "j", int)
        r.index("gravitationalforce", "i", i, spec.num_particles, "particle")
        r.index("gravitationalforce", "j", j, spec.num_particles, "particle")
        r.first_bad("gravitationalforce", i == j,
                    lambda p: f"attributes 'i' and 'j' are both {i[p]}; gravitation needs two different particles")
        spec.gravitation_pairs = np.stack([i, j], axis=1).astype(np.intp)
        spec.gravitation_G = r.attribute("gravitationalforce", "G", float)


def _read_looks(r: _Reader, spec: SceneSpec) -> None:
    for tag, colors, count, what in (("particlecolor", spec.particle_color, spec.num_particles, "particle"),
                                     ("edgecolor", spec.edge_color, len(spec.edges), "edge")):
        if tag not in r.groups:
            continue
        index = r.attribute(tag, "i", int)
        r.index(tag, "i", index, count, what)
        colors[index] = np.stack([r.attribute(tag, c, float) for c in "rgb"], axis=1)
    if r.single("backgroundcolor"):
        spec.background_color = tuple(r.scalar("backgroundcolor", c) for c in "rgb")
    for index in range(len(r.groups.get("particlepath", []))):
        i = r.scalar("particlepath", "i", int, index=index)
        if not 0 <= i < spec.num_particles:
            raise r.fail("particlepath", index, f"attribute 'i' = {i} is not a valid particle index; "
                                                f"the scene has {spec.num_particles} particle(s)")
        spec.particle_paths.append(ParticlePath(i, r.scalar("particlepath", "duration", index=index),
                                                tuple(r.scalar("particlepath", c, index=index) for c in "rgb")))
