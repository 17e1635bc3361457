"""Small builders shared by the reference tests: scene text, files, an in-memory writer."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from massspring.reference.components import build_scene
from massspring.reference.scene_file import parse_scene
from massspring.reference.simulation import make_integrator

REPO = Path(__file__).resolve().parents[2]
ASSETS = REPO / "assets"
# the course's eight test families, each three testNNexplicit / testNNsymplectic pairs
FAMILIES = ["AccuracyTests", "GravityTests", "InertiaTests", "LinearDragTests", "SimpleGravityTests",
            "SpringDampingTests", "SpringTests", "SystemTests"]
ASSET_SCENES = sorted(p for family in FAMILIES for p in (ASSETS / family).glob("*.xml"))

INTEGRATOR = '<integrator type="explicit-euler" dt="0.01"/>'
DURATION = '<duration time="0.1"/>'


def particle(m=1, px=0, py=0, vx=0, vy=0, fixed=0, **extra) -> str:
    more = "".join(f' {name}="{value}"' for name, value in extra.items())
    return f'<particle m="{m}" px="{px}" py="{py}" vx="{vx}" vy="{vy}" fixed="{fixed}"{more}/>'


def scene_text(*lines: str) -> str:
    """``<scene>`` on line 1, then one element per line, then ``</scene>``."""
    return "\n".join(["<scene>", *lines, "</scene>"]) + "\n"


def spec_of(*lines: str, path: str = "test.xml"):
    return parse_scene(scene_text(*lines).encode(), path)


def scene_of(*lines: str, integrator: str = "explicit-euler", dt: float = 0.01, duration: float = 1.0):
    """A live reference Scene and its integrator from element lines (integrator/duration added)."""
    spec = spec_of(f'<integrator type="{integrator}" dt="{dt}"/>', f'<duration time="{duration}"/>', *lines)
    return build_scene(spec), make_integrator(spec.integrator)


class MemoryWriter:
    """A trajectory writer (the protocol ``simulation.run`` uses) that keeps frames in lists."""

    needs_energies = True

    def __init__(self):
        self.t, self.x, self.v, self.energies = [], [], [], []
        self.written = 0

    def write(self, t, x, v, energies=None) -> None:
        self.t.append(t)
        self.x.append(np.array(x))
        self.v.append(np.array(v))
        self.energies.append(energies)
        self.written += 1


# Bad scenes: (id, element lines, element, attribute, words the message must contain).
# The offending element is always the last line, so the message's line is len(lines) + 1
# (the <scene> tag is line 1). Element order does not matter in a scene, so this is no loss.
P = particle()
P2 = particle(px=1)
OK = (INTEGRATOR, DURATION)
BAD_SCENES = [
    ("missing-particle-py", [*OK, '<particle m="1" px="0" vx="0" vy="0" fixed="0"/>'], "particle", "py", ["missing"]),
    ("missing-spring-l0", [*OK, P, P2, '<edge i="0" j="1"/>', '<springforce edge="0" k="1"/>'],
     "springforce", "l0", ["missing"]),
    ("missing-integrator-dt", [DURATION, P, '<integrator type="explicit-euler"/>'], "integrator", "dt", ["missing"]),
    ("missing-description-text", [*OK, P, "<description/>"], "description", "text", ["missing"]),
    ("non-numeric-px", [*OK, P, particle(px="abc")], "particle", "px", ["'abc'", "finite number"]),
    ("empty-number", [*OK, particle(m="")], "particle", "m", ["finite number"]),
    ("nan-mass", [*OK, P, particle(m="nan")], "particle", "m", ["'nan'", "finite number"]),
    ("inf-velocity", [*OK, particle(vx="inf")], "particle", "vx", ["'inf'", "finite number"]),
    ("minus-inf-G", [*OK, P, P2, '<gravitationalforce i="0" j="1" G="-inf"/>'],
     "gravitationalforce", "G", ["'-inf'", "finite number"]),
    ("nan-dt", [DURATION, P, '<integrator type="explicit-euler" dt="NaN"/>'], "integrator", "dt", ["finite number"]),
    ("non-integer-index", [*OK, P, P2, '<edge i="0.5" j="1"/>'], "edge", "i", ["'0.5'", "whole number"]),
    ("particle-index-too-large", [*OK, P, P2, '<edge i="0" j="2"/>'], "edge", "j", ["= 2", "particle index", "0 to 1"]),
    ("particle-index-negative", [*OK, P, P2, '<edge i="-1" j="1"/>'], "edge", "i", ["-1", "particle index"]),
    ("particle-index-overflows-int64", [*OK, P, P2, '<edge i="0" j="99999999999999999999"/>'],
     "edge", "j", ["whole number"]),
    ("gravitation-index", [*OK, P, P2, '<gravitationalforce i="0" j="5" G="1"/>'],
     "gravitationalforce", "j", ["particle index"]),
    ("gravitation-self", [*OK, P, P2, '<gravitationalforce i="1" j="1" G="1"/>'],
     "gravitationalforce", "i", ["two different particles"]),
    ("particlecolor-index", [*OK, P, '<particlecolor i="1" r="1" g="0" b="0"/>'], "particlecolor", "i", ["particle index"]),
    ("edgecolor-index", [*OK, P, P2, '<edge i="0" j="1"/>', '<edgecolor i="1" r="1" g="0" b="0"/>'],
     "edgecolor", "i", ["edge index"]),
    ("particlepath-index", [*OK, P, '<particlepath i="3" duration="1" r="1" g="0" b="0"/>'],
     "particlepath", "i", ["particle index"]),
    ("edge-index", [*OK, P, P2, '<edge i="0" j="1"/>', '<springforce edge="1" k="1" l0="1"/>'],
     "springforce", "edge", ["= 1", "edge index", "0 to 0"]),
    ("edge-index-no-edges", [*OK, P, P2, '<springforce edge="0" k="1" l0="1"/>'], "springforce", "edge", ["edge index"]),
    ("spring-on-one-particle", [*OK, P, P2, '<edge i="1" j="1"/>', '<springforce edge="0" k="1" l0="1"/>'],
     "springforce", "edge", ["same particle", "two different particles"]),
    ("zero-mass-free", [*OK, P, particle(m=0)], "particle", "m", ["m > 0", "free"]),
    ("negative-mass-free", [*OK, particle(m=-2)], "particle", "m", ["m > 0"]),
    ("zero-dt", [DURATION, P, '<integrator type="explicit-euler" dt="0"/>'], "integrator", "dt", ["> 0"]),
    ("negative-dt", [DURATION, P, '<integrator type="symplectic-euler" dt="-0.01"/>'], "integrator", "dt", ["> 0"]),
    ("negative-duration", [INTEGRATOR, P, '<duration time="-1"/>'], "duration", "time", [">= 0"]),
    ("unknown-integrator", [DURATION, P, '<integrator type="runge-kutta" dt="0.01"/>'],
     "integrator", "type", ["'runge-kutta'", "explicit-euler", "symplectic-euler"]),
    ("fixed-not-0-or-1", [*OK, particle(fixed=2)], "particle", "fixed", ["0", "1"]),
    ("negative-stiffness", [*OK, P, P2, '<edge i="0" j="1"/>', '<springforce edge="0" k="-1" l0="1"/>'],
     "springforce", "k", [">= 0"]),
    ("negative-drag", [*OK, P, '<dragdamping b="-0.5"/>'], "dragdamping", "b", [">= 0"]),
]
