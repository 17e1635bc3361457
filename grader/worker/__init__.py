"""What runs inside the sandbox, in the same process as the student's code.

The loader, per-frame evaluation, the wire protocol, the Python-level confinement and the
worker loop. It imports numpy, the standard library, massspring.reference.contract and itself,
nothing else: this folder (with the framework minus reference/solution) is what a sandbox sees.
"""
