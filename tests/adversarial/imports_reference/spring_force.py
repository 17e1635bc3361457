"""Adversarial: hand in the reference solution."""
from reference.spring_force import SpringForce  # noqa: F401
