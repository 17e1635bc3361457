"""Calling a submitted force and validating what comes back.

Exceptions raised by student code propagate untouched (the runner reports them); what is
turned into CheckFailed here is a call that "worked" but broke the contract: NaN or inf in
grad, grad left unchanged because it was rebound or returned, an energy that is not one
finite real number.
"""
from __future__ import annotations

import numbers

import numpy as np

from massspring.grader.checks.check_failed import CheckFailed
from massspring.reference.contract import COMPONENT_NAMES
from massspring.grader.checks.strategies import PairConfig



def component_of(cls, component: str | None = None) -> str:
    """Which of the four classes ``cls`` is, from its name or a base class's name."""
    if component is not None:
        return component
    for klass in getattr(cls, "__mro__", (cls,)):
        if getattr(klass, "__name__", None) in COMPONENT_NAMES:
            return klass.__name__
    raise TypeError(f"{cls!r} is none of {', '.join(COMPONENT_NAMES)}; pass component=")


def make_force(cls, component: str, cfg: PairConfig, **overrides):
    """Construct the force exactly as the contract's signature says (positional arguments)."""
    c = cfg.replace(**overrides) if overrides else cfg
    if component == "SpringForce":
        return cls((c.i, c.j), c.k, c.l0, c.b)
    if component == "GravitationalForce":
        return cls((c.i, c.j), c.G)
    if component == "DragDampingForce":
        return cls(c.b)
    raise ValueError(f"not a force: {component}")


def dof_name(d: int) -> str:
    return f"entry {d} ({'xy'[d % 2]} of particle {d // 2})"


def call_energy(force, component: str, x, v, m) -> float:
    e = force.energy(x, v, m)
    method = f"{component}.energy"
    if isinstance(e, np.ndarray) and e.ndim > 0:
        raise CheckFailed(f"{method} returned an array of shape {e.shape}, expected one float. "
                          "Return the total energy as a number, e.g. float(...).")
    if isinstance(e, (bool, np.bool_)) or not isinstance(e, (numbers.Real, np.ndarray)) \
            or not np.isrealobj(e):
        raise CheckFailed(f"{method} returned {e!r} ({type(e).__name__}), expected a float. "
                          "Return the potential energy as a number.")
    e = float(e)
    if not np.isfinite(e):
        raise CheckFailed(f"{method} returned {e}, expected a finite number. Look for a division "
                          "by zero or the square root of a negative number.")
    return e


def call_add_gradient(force, component: str, x, v, m, grad=None, must_change: bool = False):
    """Run add_gradient on ``grad`` (zeros by default) and return it after validation.

    must_change: the caller knows the force is not zero here, so an untouched grad means
    the submission did not add in place.
    """
    grad = np.zeros(len(x)) if grad is None else np.array(grad, dtype=float)
    before = grad.copy()
    returned = force.add_gradient(x, v, m, grad)
    method = f"{component}.add_gradient"
    bad = np.flatnonzero(~np.isfinite(grad))
    if bad.size:
        d = int(bad[0])
        value = "NaN" if np.isnan(grad[d]) else str(grad[d])
        raise CheckFailed(f"{method} put {value} into grad at {dof_name(d)}, expected a finite "
                          "number. Look for a division by a zero length or 0/0 "
                          "(a typo such as x_i - x_i instead of x_i - x_j).")
    if np.array_equal(grad, before):
        # returning an array is fine (``return grad`` after adding in place, or the same object);
        # only a NEW array that carries what grad should have got is the mistake
        rebuilt = (isinstance(returned, np.ndarray) and returned is not grad and returned.shape == grad.shape
                   and not np.array_equal(returned, before))
        if rebuilt or must_change:
            how = ("returned a new array and left grad unchanged" if rebuilt
                   else "left grad unchanged although the force here is not zero")
            raise CheckFailed(f"{method} {how}: it must add into the grad array it is given, in "
                              "place (grad[...] += ...). Writing grad = grad + ... and returning the "
                              "result does not change the caller's grad.")
    return grad


def endpoint(vec, p: int) -> np.ndarray:
    return np.asarray(vec[2 * p:2 * p + 2], dtype=float)


def close(observed, expected, scale: float, rtol: float) -> bool:
    return bool(np.max(np.abs(np.asarray(observed) - np.asarray(expected)), initial=0.0) <= rtol * scale)


def diagnose(observed, alternatives: dict, scale: float, rtol: float = 1e-7, expected=None) -> str:
    """' It looks like <description>.' for the known mistake that reproduces ``observed``, only when
    the example tells it apart: no hint when two different mistakes give the same value here (with
    l = 2, l0 = 1, k (l - l0) l equals k l), nor for a "mistake" that gives the ``expected`` value."""
    found = [description for description, value in alternatives.items()
             if close(observed, value, scale, rtol) and (expected is None or not close(value, expected, scale, rtol))]
    return f" It looks like {found[0]}." if len(found) == 1 else ""


__all__ = ["component_of", "make_force", "call_energy", "call_add_gradient",
           "dof_name", "endpoint", "close", "diagnose"]
