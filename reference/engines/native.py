"""The native engine: compiled.py's loop as a C extension, built from _native.pyx at install.

``pip install`` compiles it with Cython when the machine has a C compiler (the extension is
optional: without one, the install goes on and this engine is simply not there). Unlike numba
it costs nothing to start (importing it is loading one small shared library), so ``select``
uses it for every scene too large for ``floats``.
"""
from __future__ import annotations

from massspring.reference.engines._native import advance
from massspring.reference.engines.loop import LoopStepper


class NativeStepper(LoopStepper):
    name = "native"
    kernel = staticmethod(advance)
