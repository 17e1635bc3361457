"""Shared pytest options: ``--submission DIR`` grades a student folder with the property checks
(tests/grader/test_submission_checks.py); without it those tests check our own correct solution."""
from pathlib import Path

SUBMISSIONS = Path(__file__).resolve().parent / "submissions"


def pytest_addoption(parser):
    parser.addoption("--submission", metavar="DIR", default=None,
                     help="a student submission folder to run the property checks against")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: builds and installs things (a wheel or a handout in a fresh venv)")
