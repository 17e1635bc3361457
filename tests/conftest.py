"""Shared test paths. (A student folder is graded as pytest tests with the installed plugin:
``pytest --massspring DIR``, grader/pytest_plugin.py.)"""
from pathlib import Path

SUBMISSIONS = Path(__file__).resolve().parent / "submissions"


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: builds and installs things (a wheel or a handout in a fresh venv)")
