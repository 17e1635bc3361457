"""Benchmarks of the reference simulator, run as ``massspring bench NAME``.

Each benchmark is a module here with ``add_parser(sub)``, which adds its ``bench NAME`` command;
``reference.bench.cli`` finds them by that name, so a new benchmark is a new module and nothing
else changes. They import their heavy parts (matplotlib, scipy) only when they run.

- ``accuracy``: error against wall time on the scenes with closed forms (``assets/Analytic``),
  the observed order of convergence, and each integrator against its exact discrete solution.
- ``stability``: the largest stable time step of each integrator on the hard cases
  (``assets/HardCases``), by bisection, next to the theoretical limit.

``analytic`` holds the closed forms both use.
"""
