"""The property checks: hypothesis strategies, calling a student's class, one flat check per property.

Runs in the trusted grader (``massspring grade``) or, for a sandboxed submission, against proxies
of the worker's classes (massspring.grader.sandbox.remote). May read the reference solution.
"""
