"""Which class implements each part of the simulator, and building a scene's forces from them.

The grader swaps a student's class in for one component (``Components.with_(...)``); it
never patches the reference. A class that declares ``vectorized = True`` receives all of
a scene's springs (or gravitating pairs) at once as arrays; any other class is built once per
spring or pair with the plain student signature, e.g. ``SpringForce((i, j), k, l0, b)``.
Only force kinds the scene declares are built.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from massspring.reference.solution.drag_damping_force import DragDampingForce
from massspring.reference.explicit_euler import ExplicitEuler
from massspring.reference.solution.gravitational_force import GravitationalForce
from massspring.reference.implicit_euler import ImplicitEuler
from massspring.reference.linearized_implicit_euler import LinearizedImplicitEuler
from massspring.reference.scene import Scene
from massspring.reference.scene_file import SceneSpec
from massspring.reference.simple_gravity_force import SimpleGravityForce
from massspring.reference.solution.spring_force import SpringForce
from massspring.reference.solution.symplectic_euler import SymplecticEuler

@dataclass(frozen=True)
class Components:
    SpringForce: type = SpringForce
    GravitationalForce: type = GravitationalForce
    DragDampingForce: type = DragDampingForce
    SimpleGravityForce: type = SimpleGravityForce
    ExplicitEuler: type = ExplicitEuler
    SymplecticEuler: type = SymplecticEuler
    LinearizedImplicitEuler: type = LinearizedImplicitEuler
    ImplicitEuler: type = ImplicitEuler

    def with_(self, **classes) -> "Components":
        return replace(self, **classes)


REFERENCE = Components()


def build_forces(spec: SceneSpec, components: Components = REFERENCE) -> list:
    forces = []
    if len(spec.spring_k):
        forces += _pair_forces(components.SpringForce, spec.spring_endpoints,
                               spec.spring_k, spec.spring_l0, spec.spring_b)
    if len(spec.gravitation_G):
        forces += _pair_forces(components.GravitationalForce, spec.gravitation_pairs, spec.gravitation_G)
    forces += [components.SimpleGravityForce(fx, fy) for fx, fy in spec.gravity]
    forces += [components.DragDampingForce(b) for b in spec.drag]
    return forces


def _pair_forces(cls, endpoints, *params) -> list:
    if getattr(cls, "vectorized", False):
        return [cls(endpoints, *params)]
    return [cls((int(e[0]), int(e[1])), *(float(p[s]) for p in params)) for s, e in enumerate(endpoints)]


def build_scene(spec: SceneSpec, components: Components = REFERENCE) -> Scene:
    return Scene(spec, build_forces(spec, components))


def force_kinds(spec: SceneSpec) -> list[str]:
    """The force components a scene exercises, in a fixed order."""
    kinds = []
    if len(spec.spring_k):
        kinds.append("SpringForce")
    if len(spec.gravitation_G):
        kinds.append("GravitationalForce")
    if spec.drag:
        kinds.append("DragDampingForce")
    if spec.gravity:
        kinds.append("SimpleGravityForce")
    return kinds
