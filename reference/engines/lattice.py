"""The lattice engine: springs of a regular mesh evaluated with slices instead of gathers.

In a cloth, most springs join particle p to particle p + o for a few offsets o (1 along a row,
the row length across rows). For such an offset, x_p - x_(p+o) for every p at once is one
subtraction of two shifted slices of the state, and adding each push to both ends is two
shifted in-place additions: no gather (``take``) and no scatter (``bincount``), which are
two thirds of the numpy path's cloth step. A *band* is an offset used by at least half of the
positions p it could have: the positions without a spring (a row's end) are holes, evaluated
at a harmless length and their pushes zeroed. Springs in no band (an irregular part, a spring
of zero rest length, a repeated pair) keep the reference's own SpringForce.

Each push is the reference's formula, but the sums per state entry are taken in another order
(band by band), so results agree with the numpy path to rounding, not bit for bit.
"""
from __future__ import annotations

import numpy as np

from massspring.reference.engines.fused import FusedStepper
from massspring.reference.engines.table import ForceTable
from massspring.reference.solution.spring_force import SpringForce

MIN_FILL = 0.5  # a band's springs per position it spans (the rest is holes, computed for nothing)


class Band:
    """The springs joining particles p and p + ``offset``, as arrays over every such p
    (0 <= p < ``positions``); ``holes`` are the positions without a spring."""

    def __init__(self, offset: int, lows: np.ndarray, k, k_l0, b, positions: int):
        self.offset, self.positions = offset, positions
        self.k, self.k_l0, self.b = (np.zeros(positions) for _ in range(3))
        self.k[lows], self.k_l0[lows], self.b[lows] = k, k_l0, b
        hole = np.ones(positions, dtype=bool)
        hole[lows] = False
        self.holes = np.flatnonzero(hole)


class Lattice:
    """Every band of a scene, side by side in one set of buffers.

    x_p - x_(p+o) for every p, in the state's own interleaved (x, y) order, is one contiguous
    subtraction of shifted slices per band, written into the band's part of a buffer; so are
    adding the pushes back. Everything between (lengths, coefficients, pushes) is one numpy
    call for all bands together, which halves the calls of a cloth's step. Only the sums over a
    spring's two coordinates and the scaling by its coefficient go through strided views: numpy's
    loops over an (M, 2) array with an inner axis of length 2 (``einsum``, broadcasting
    ``c[:, None]``) cost several times more than two strided passes over M entries."""

    def __init__(self, bands: list[Band]):
        starts = np.cumsum([0] + [band.positions for band in bands]).tolist()
        self.spans = [(2 * band.offset, 2 * a, 2 * z) for band, a, z in zip(bands, starts, starts[1:])]
        self.k, self.k_l0, self.b = (np.concatenate([getattr(band, name) for band in bands])
                                     for name in ("k", "k_l0", "b"))
        self.holes = np.concatenate([band.holes + a for band, a in zip(bands, starts)])
        self.hole_entries = np.stack([2 * self.holes, 2 * self.holes + 1], 1).ravel()
        self.damped = bool(np.any(self.b != 0))
        total = starts[-1]
        self.d, self.s = np.empty(2 * total), np.empty(2 * total)  # (x, y) per position
        self.dz = self.d.view(np.complex128)
        self.l2, self.l, self.c, self.t = (np.empty(total) for _ in range(4))

    def add_gradient(self, x: np.ndarray, v: np.ndarray, grad: np.ndarray) -> None:
        d, s, l2, l, c, t = self.d, self.s, self.l2, self.l, self.c, self.t
        for o2, a, z in self.spans:
            np.subtract(x[:-o2], x[o2:], out=d[a:z])
        np.multiply(d, d, out=s)
        np.add(s[0::2], s[1::2], out=l2)  # dx dx + dy dy
        l2[self.holes] = 1.0  # no spring here: any finite length will do, its k, k l0 and b are 0
        np.sqrt(l2, out=l)
        np.divide(self.k_l0, l, out=c)
        np.subtract(self.k, c, out=c)  # k (l - l0) / l, as SpringForce
        if self.damped:
            for o2, a, z in self.spans:
                np.subtract(v[:-o2], v[o2:], out=s[a:z])
            s *= d
            power = np.add(s[0::2], s[1::2], out=t)  # dx vx + dy vy
            power *= self.b
            power /= l2
            c += power
        np.multiply(self.dz, c, out=self.dz)  # (dx, dy) c: one pass, where two strided ones cost twice the time
        d[self.hole_entries] = 0.0  # 0 * inf is NaN where a hole's particles have run away
        for o2, a, z in self.spans:
            grad[:-o2] += d[a:z]
            grad[o2:] -= d[a:z]


def band_members(table: ForceTable, particles: int) -> list[tuple[int, np.ndarray]]:
    """(offset, indices of its springs) for every offset that makes a band."""
    ends = table.spring_ends
    low, offset = ends.min(axis=1), np.abs(ends[:, 1] - ends[:, 0])
    offsets, counts = np.unique(offset, return_counts=True)
    found = []
    for o, count in zip(offsets.tolist(), counts.tolist()):
        if count < MIN_FILL * (particles - o):  # (no spring joins a particle to itself: o > 0)
            continue
        members = np.flatnonzero((offset == o) & (table.l0 != 0))
        _, first = np.unique(low[members], return_index=True)  # a repeated pair stays with SpringForce
        if len(first) >= MIN_FILL * (particles - o):
            found.append((o, members[first]))
    return found


def bands_of(table: ForceTable, particles: int) -> tuple[list[Band], np.ndarray]:
    """The scene's bands and the indices of the springs in none."""
    low = table.spring_ends.min(axis=1)
    banded = np.zeros(table.springs, dtype=bool)
    bands = []
    for o, members in band_members(table, particles):
        bands.append(Band(o, low[members], table.k[members], table.k_l0[members], table.b[members], particles - o))
        banded[members] = True
    return bands, np.flatnonzero(~banded)


def banded_share(table: ForceTable, particles: int) -> float:
    """The share of the scene's springs a lattice engine would evaluate in bands."""
    if table.springs == 0:
        return 0.0
    return sum(len(members) for _, members in band_members(table, particles)) / table.springs


class LatticeStepper(FusedStepper):
    """The fused engine's step (cached m g, preallocated buffers) with the springs in bands."""
    name = "lattice"

    def _build_springs(self, scene, table: ForceTable) -> None:
        self._bands, rest = bands_of(table, len(scene.x) // 2)
        self._lattice = Lattice(self._bands) if self._bands else None
        self._rest = (SpringForce(table.spring_ends[rest], table.k[rest], table.l0[rest], table.b[rest])
                      if len(rest) else None)

    def _springs(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        grad = np.zeros(self._n2)
        if self._lattice is not None:
            with np.errstate(invalid="ignore", divide="ignore"):  # as numpy: inf or NaN, reported as a blow-up
                self._lattice.add_gradient(x, v, grad)
        if self._rest is not None:
            self._rest.add_gradient(x, v, self._m, grad)
        return grad
