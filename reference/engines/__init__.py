"""Evaluation paths ("engines") for the reference's own forces and explicit integrators.

``numpy`` is the reference as the grader runs it: each force's ``add_gradient`` and the
integrator's ``step``. The other engines compute the same pushes from the same constants (to
rounding; ``fused`` in the same order, bit for bit), for scenes built entirely from the
reference's classes:

- ``floats``: plain Python floats, no numpy call per step (tiny scenes, e.g. sun-earth; the
  ``simulate`` command runs such a scene's whole process on it without numpy: reference.tiny_run);
- ``fused``: numpy with preallocated buffers, cached m g and one ``bincount`` scatter
  (bit for bit the numpy engine's results);
- ``lattice``: a regular mesh's springs as shifted slices of the state, no gather or scatter;
- ``numba``: one compiled loop per step (the optional ``[fast]`` extra);
- ``native``: the same loop as a C extension, built at install where a C compiler is.

The choice is made once, when the run is built (``select.choose``); a scene with a student's
class, a script or an implicit integrator always runs on ``numpy``.
"""
from massspring.reference.engines.select import ENGINES, EngineError, choose, stepper_for

__all__ = ["ENGINES", "EngineError", "choose", "stepper_for"]
