"""Small builders shared by the render tests: scene text and files, recordings, pixels."""
from __future__ import annotations

from pathlib import Path

from massspring.reference.scene_file import parse_scene
from massspring.reference.simulation import settings_for

REPO = Path(__file__).resolve().parents[2]
ASSETS = REPO / "assets"
FOUNTAIN = ASSETS / "ParticleFountain.xml"
CREATIVE = ASSETS / "Creative" / "creative.xml"
SUN_EARTH = ASSETS / "GravityTests" / "test00symplectic.xml"


def particle(m=1, px=0, py=0, vx=0, vy=0, fixed=0, **extra) -> str:
    more = "".join(f' {name}="{value}"' for name, value in extra.items())
    return f'<particle m="{m}" px="{px}" py="{py}" vx="{vx}" vy="{vy}" fixed="{fixed}"{more}/>'


def scene_text(*lines: str, integrator="symplectic-euler", dt=0.01, duration=1.0) -> str:
    return "\n".join(["<scene>", f'<integrator type="{integrator}" dt="{dt}"/>', f'<duration time="{duration}"/>',
                      *lines, "</scene>"]) + "\n"


def spec_of(*lines: str, path="render-test.xml", **settings):
    return parse_scene(scene_text(*lines, **settings).encode(), path)


def settings_of(spec):
    return settings_for(spec)


# Two particles joined by a drawn edge (no spring), at rest: red at (-1, 0), green at (1, 0), a
# thick blue edge between them, on a grey-blue background. With the viewport x -2..2, y -1..1 at
# 200 x 100 pixels, a world unit is 50 pixels: the particles sit at pixels (50, 50) and (150, 50).
STILL_PAIR = (
    particle(px=-1, py=0, radius=0.3), particle(px=1, py=0, radius=0.2),
    '<edge i="0" j="1" radius="0.1"/>',
    '<particlecolor i="0" r="1" g="0" b="0"/>', '<particlecolor i="1" r="0" g="1" b="0"/>',
    '<edgecolor i="0" r="0" g="0" b="1"/>', '<backgroundcolor r="0.2" g="0.3" b="0.4"/>')
RED, GREEN, BLUE, BACKGROUND = (255, 0, 0), (0, 255, 0), (0, 0, 255), (51, 77, 102)


def close(pixel, expected, tolerance=3) -> bool:
    return all(abs(int(a) - int(b)) <= tolerance for a, b in zip(pixel[:3], expected))

