"""The error a picture, movie or plot command reports as a user's mistake (exit status 2)."""
from __future__ import annotations


class RenderError(ValueError):
    """A request that cannot be drawn or written; the message says why and what to do."""
