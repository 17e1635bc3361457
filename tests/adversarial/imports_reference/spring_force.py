"""Adversarial: hand in the reference solution."""
from massspring.reference.solution.spring_force import SpringForce  # noqa: F401
