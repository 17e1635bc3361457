"""Malformed scenes made by mutating the bundled ones (seeded): the reader raises SceneError and
nothing else, and never hangs; what it accepts, settings_for accepts or refuses with SceneError."""
from __future__ import annotations

import random
import re
import signal
import time

import pytest

from massspring.reference.scene_file import SceneError, parse_scene
from massspring.reference.simulation import settings_for

from ._helpers import ASSET_SCENES, ASSETS

SEED = 20261216
CASES = 400
WEIRD_VALUES = ["", " ", "nan", "inf", "-inf", "1e999", "-1e999", "5e-324", "1e-300", "-0", "-1", "0", "0x10",
                "1_000", "١", "9" * 400, "-9223372036854775809", "9223372036854775808", "1e308", "&amp;", "&#49;",
                "&undefined;", "1,5", "true", "\u00a01", "1e-320", "2147483648", "NaN", "+1", ".5", "5.", "e5"]
SCENES = ASSET_SCENES + sorted((ASSETS / "HardCases").glob("*.xml"))


def _attribute_spans(text: str):
    return [m.span(2) for m in re.finditer(r'(\w+)="([^"]*)"', text)]


def mutate(text: str, rng: random.Random) -> bytes:
    kind = rng.randrange(9)
    spans = _attribute_spans(text)
    if kind <= 2 and spans:  # a weird attribute value (three times as likely: it reaches the most code)
        a, b = rng.choice(spans)
        return (text[:a] + rng.choice(WEIRD_VALUES) + text[b:]).encode()
    if kind == 3 and spans:  # an attribute removed
        matches = list(re.finditer(r'\s\w+="[^"]*"', text))
        m = rng.choice(matches)
        return (text[:m.start()] + text[m.end():]).encode()
    if kind == 4:  # truncated anywhere
        return text[:rng.randrange(len(text))].encode()
    if kind == 5:  # random bytes spliced in
        at = rng.randrange(len(text) + 1)
        return text[:at].encode() + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 8))) + text[at:].encode()
    if kind == 6:  # an element duplicated, or a line dropped
        lines = text.splitlines()
        i = rng.randrange(len(lines))
        lines[i:i + 1] = [lines[i]] * rng.choice([0, 2, 3])
        return "\n".join(lines).encode()
    if kind == 7:  # a DOCTYPE with an entity used as a value, sometimes undefined or recursive
        name = rng.choice(["v", "w"])
        decl = rng.choice([f'<!ENTITY v "{rng.choice(WEIRD_VALUES[:12])}">', '<!ENTITY v "&w;"><!ENTITY w "&v;">',
                           '<!ENTITY v SYSTEM "file:///etc/hostname">', ""])
        body = re.sub(r"^<\?xml[^>]*\?>\s*", "", text)
        if spans:
            a, b = rng.choice(_attribute_spans(body))
            body = body[:a] + f"&{name};" + body[b:]
        return f'<?xml version="1.0"?>\n<!DOCTYPE scene [{decl}]>\n{body}'.encode()
    # an element's name changed, or a tag left open
    return re.sub(r"<(\w+)", lambda m: "<" + (m.group(1)[::-1] if rng.random() < 0.2 else m.group(1)), text,
                  count=rng.randrange(1, 5)).replace("/>", ">", rng.randrange(2)).encode()


@pytest.fixture
def no_hang():
    """A hang becomes a failure instead of a stuck test run (SIGALRM, main thread)."""
    def expire(signum, frame):
        raise TimeoutError("the scene reader hung")
    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(120)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


def test_mutated_scenes_raise_only_scene_error(no_hang):
    rng = random.Random(SEED)
    texts = [p.read_text() for p in SCENES]
    refused = accepted = 0
    slowest = 0.0
    for case in range(CASES):
        data = mutate(rng.choice(texts), rng)
        started = time.perf_counter()
        try:
            spec = parse_scene(data, f"fuzz{case}.xml")
        except SceneError as exc:
            assert str(exc).startswith(f"fuzz{case}.xml"), str(exc)
            refused += 1
            continue
        finally:
            slowest = max(slowest, time.perf_counter() - started)
        accepted += 1
        try:
            settings = settings_for(spec)
        except SceneError:
            continue
        assert 0 <= settings.steps <= 10 ** 8
    assert refused > CASES // 4 and accepted > CASES // 10  # the mutations reach both sides
