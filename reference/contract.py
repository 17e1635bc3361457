"""The student contract: the four components a student writes, in grading order.

One table, used wherever the components are listed: the loader, the sandbox's proxies, the
handout, packing, the gradebook's columns and the reference solution's folder.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Component:
    name: str  # the class a student writes
    file: str  # the file it lives in, in the submission folder and in reference/solution
    methods: tuple  # the methods the grader calls
    short: str  # the name ``--part`` also accepts

    @property
    def module(self) -> str:
        return self.file.removesuffix(".py")


COMPONENTS = (
    Component("SpringForce", "spring_force.py", ("energy", "add_gradient"), "spring"),
    Component("GravitationalForce", "gravitational_force.py", ("energy", "add_gradient"), "gravity"),
    Component("DragDampingForce", "drag_damping_force.py", ("energy", "add_gradient"), "drag"),
    Component("SymplecticEuler", "symplectic_euler.py", ("step",), "integrator"),
)
COMPONENT_NAMES = tuple(c.name for c in COMPONENTS)
BY_NAME = {c.name: c for c in COMPONENTS}
FILES = {c.name: c.file for c in COMPONENTS}
