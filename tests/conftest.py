"""Shared test paths. (A student folder is graded as pytest tests with the installed plugin:
``pytest --massspring DIR``, grader/pytest_plugin.py.)"""
import os
from pathlib import Path

SUBMISSIONS = Path(__file__).resolve().parent / "submissions"


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: builds and installs things, or grades a class: scheduled first")

    # Without a working bubblewrap (a plain machine with only Python and pip) batch refuses to run
    # student code; the tests then grade with the Python-level rules alone, as --no-os-sandbox
    # does, and the tests of the OS layer itself skip (tests/grader/test_sandbox.py).
    from massspring.grader.sandbox import bwrap
    if bwrap.available() is None:
        os.environ.setdefault("MASSSPRING_NO_OS_SANDBOX", "1")


def pytest_collection_modifyitems(items):
    """The slow files first (a stable sort keeps each file's order): with pytest-xdist handing out
    whole files, the last file to finish on one core, while the other waits, is then a short one."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
