"""A scene file's XML read into plain groups of attributes, and what every scene reader shares.

Nothing here imports numpy, and lxml only when ``collect`` parses: ``scene_file`` turns the
groups into a SceneSpec (numpy arrays, every check with its message) and ``tiny_scene`` reads a
small clean scene into Python numbers (with the standard library's expat, 1 ms to import where
lxml takes 25), for a run whose whole process loads neither.
"""
from __future__ import annotations

import math

INTEGRATORS = ("explicit-euler", "symplectic-euler", "linearized-implicit-euler", "implicit-euler")
DEFAULT_PARTICLE_RADIUS = 0.1
DEFAULT_EDGE_RADIUS = 0.015

# element -> (required attributes, optional attributes with defaults)
ELEMENTS: dict[str, tuple[tuple[str, ...], dict[str, object]]] = {
    "description": (("text",), {}),
    "scenetag": (("tag",), {}),
    "duration": (("time",), {}),
    "integrator": (("type", "dt"), {}),
    "maxsimfreq": (("max",), {}),
    "particle": (("m", "px", "py", "vx", "vy", "fixed"), {"radius": DEFAULT_PARTICLE_RADIUS, "tag": ""}),
    "edge": (("i", "j"), {"radius": DEFAULT_EDGE_RADIUS}),
    "springforce": (("edge", "k", "l0"), {"b": 0.0}),
    "simplegravity": (("fx", "fy"), {}),
    "gravitationalforce": (("i", "j", "G"), {}),
    "dragdamping": (("b",), {}),
    "particlecolor": (("i", "r", "g", "b"), {}),
    "edgecolor": (("i", "r", "g", "b"), {}),
    "backgroundcolor": (("r", "g", "b"), {}),
    "particlepath": (("i", "duration", "r", "g", "b"), {}),
}
SINGLE = ("description", "scenetag", "duration", "integrator", "maxsimfreq", "backgroundcolor")  # the last one counts
TEXT_ATTRIBUTES = {("description", "text"), ("scenetag", "tag"), ("integrator", "type"), ("particle", "tag")}
INT_ATTRIBUTES = {("particle", "fixed"), ("edge", "i"), ("edge", "j"), ("springforce", "edge"),
                  ("gravitationalforce", "i"), ("gravitationalforce", "j"), ("particlecolor", "i"),
                  ("edgecolor", "i"), ("particlepath", "i")}  # every other attribute is a float
MAX_STEPS = 10 ** 8  # a run of more steps is refused unless the caller allows it (massspring simulate --max-steps)


class SceneError(ValueError):
    """A scene file that cannot be simulated; the message says where and why."""


def steps_for(duration: float, dt: float) -> int:
    """ceil(duration / dt); a SceneError when that is not a number of steps any run could take."""
    ratio = float(duration) / float(dt) if dt else math.inf
    if not math.isfinite(ratio) or ratio >= 2.0 ** 63:
        raise SceneError(f"duration {duration!r} s with dt = {dt!r} s would take {ratio:.3g} steps; "
                         f"no run can take that many (the cap is {MAX_STEPS:.0e} steps): use a larger dt")
    return int(math.ceil(ratio))


def check_step_count(path: str, duration: float, dt: float, max_steps: int = MAX_STEPS) -> int:
    """The number of steps of a run, or a SceneError naming the cap when there are more than ``max_steps``."""
    try:
        steps = steps_for(duration, dt)
    except SceneError as exc:
        raise SceneError(f"{path}: {exc}") from None
    if steps > max_steps:
        raise SceneError(f"{path}: duration {duration!r} s with dt = {dt!r} s is {steps} steps, more than the "
                         f"cap of {max_steps} steps; use a larger dt or a shorter duration "
                         "(massspring simulate --max-steps N allows more)")
    return steps


def parser_options() -> dict:
    """Internal entities (``<!ENTITY dt "0.01">`` in the DOCTYPE) are expanded as any XML reader
    does; external ones (SYSTEM "file:..." or a URL) are never fetched: they are undefined here,
    so using one is a clear error. libxml2's entity amplification limit stops "billion laughs"."""
    return dict(resolve_entities="internal", no_network=True, load_dtd=False, huge_tree=True)


class Collector:
    """lxml parser target: gathers each top-level element's attributes, grouped by tag.

    Plain dicts instead of element objects make reading a large scene about three times
    faster; the line numbers that messages need are looked up only when something is wrong.
    """

    def __init__(self):
        self.root: str | None = None
        self.groups: dict[str, list[dict]] = {}
        self.nested: list[str] = []
        self.depth = 0

    def start(self, tag, attrib):
        self.depth += 1
        if self.depth == 1:
            self.root = tag
        elif self.depth == 2:
            self.groups.setdefault(tag, []).append(attrib)
        else:
            self.nested.append(tag)

    def end(self, tag):
        self.depth -= 1

    def close(self):
        return self


class FlatCollector(Collector):
    """Collector for a file whose only end tag is the root's, so every other element closes
    itself and none can be nested: its target has no ``end`` (lxml then calls none) and no
    depth to keep, about 11 ms of a cloth's 86 ms parse."""

    end = None  # lxml asks the target for end; None: it has none

    def start(self, tag, attrib):
        if self.root is None:
            self.root = tag
        else:
            self.groups.setdefault(tag, []).append(attrib)


def read_bytes(path: str) -> bytes:
    """The scene file's bytes, or a SceneError saying why they cannot be read."""
    try:
        with open(path, "rb") as f:
            return f.read()
    except FileNotFoundError:
        raise SceneError(f"{path}: no such scene file") from None
    except IsADirectoryError:
        raise SceneError(f"{path}: is a folder, expected a scene file (.xml)") from None
    except OSError as exc:
        raise SceneError(f"{path}: cannot read the scene file ({exc.strerror})") from None


def collect(data: bytes, path: str) -> Collector:
    """The elements of a well-formed file whose root is <scene>, or a SceneError saying what it is instead."""
    from lxml import etree

    if not data.strip():
        raise SceneError(f"{path}: the scene file is empty; expected XML with a <scene> root element")
    # one "</", the root's, and no entity (whose value may hold "&#60;/a>", an end tag once it is
    # used): no element can be nested in another
    flat = data.count(b"</") == 1 and b"<!ENTITY" not in data
    collector = FlatCollector() if flat else Collector()
    parser = etree.XMLParser(target=collector, **parser_options())
    try:
        etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        line = exc.position[0] if exc.position else "?"
        raise SceneError(f"{path}:{line}: the file is not well-formed XML: {exc.msg}") from None
    if collector.root != "scene":
        raise SceneError(f"{path}: the root element is <{collector.root}>; expected <scene>")
    return collector
