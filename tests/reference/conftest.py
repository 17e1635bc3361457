"""Fixtures for the reference simulator's tests."""
from __future__ import annotations

import pytest

from massspring.reference import scripting


@pytest.fixture
def write_scene(tmp_path):
    """write_scene(text, name="scene.xml") -> the path of a scene file holding ``text``."""
    def write(text: str, name: str = "scene.xml"):
        path = tmp_path / name
        path.write_text(text)
        return path
    return write


@pytest.fixture
def script_tag():
    """A fresh scene tag; whatever script a test registers for it is removed afterwards."""
    tag = "TestScriptingHook"
    yield tag
    scripting.unregister(tag)
