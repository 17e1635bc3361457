"""Grader for the mass-spring milestone: property checks, strategies and the submission loader."""
