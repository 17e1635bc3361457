"""Trajectory files: FOSSSim's binary ``.bin`` and numpy's ``.npz``, chosen by suffix.

``.bin`` (FOSSSIM.md): little-endian float64, no header; per frame x (2N) then v (2N).
``.npz``: arrays t (F,), x (F, 2N), v (F, 2N), kinetic, potential, total (F,).

Writers stream: a frame goes to disk when it is made, so memory stays flat however long the
run. For ``.npz`` each array streams to its own raw temporary file, zipped with its ``.npy``
header when the run ends; a run that stops early still leaves every frame it made.

numpy and the zip modules are imported where .npz files are made or any file is read: a
tiny run writing .bin never loads them (reference.tiny_run), and ``BinWriter`` takes plain
lists of floats as well as arrays.
"""
from __future__ import annotations

import os
import struct
import sys
from array import array
from dataclasses import dataclass
from typing import TYPE_CHECKING

from massspring.reference.atomic import atomic_write

if TYPE_CHECKING:
    import numpy as np

FORMATS = (".npz", ".bin")
_NPZ_ARRAYS = ("t", "x", "v", "kinetic", "potential", "total")


class TrajectoryError(ValueError):
    """A trajectory file that cannot be read or written; the message names it."""


@dataclass
class Trajectory:
    x: np.ndarray  # (F, 2N)
    v: np.ndarray  # (F, 2N)
    t: np.ndarray | None = None
    kinetic: np.ndarray | None = None
    potential: np.ndarray | None = None
    total: np.ndarray | None = None

    @property
    def frames(self) -> int:
        return len(self.x)


def format_of(path: str | os.PathLike) -> str:
    suffix = os.path.splitext(os.fspath(path))[1].lower()
    if suffix not in FORMATS:
        raise TrajectoryError(f"{path}: unknown trajectory format {suffix or '(no suffix)'!r}; "
                              f"expected a file name ending in {' or '.join(FORMATS)}")
    return suffix


class BinWriter:
    needs_energies = False

    def __init__(self, path: str, n_dofs: int):
        self.path = path
        self._file = open(path, "wb")
        self.written = 0

    def write(self, t: float, x, v, energies=None) -> None:
        self._file.write(_little_endian(x))
        self._file.write(_little_endian(v))
        self.written += 1

    def close(self) -> None:
        self._file.close()


def _little_endian(values):
    """float64 little-endian bytes of an array or a list of floats."""
    if hasattr(values, "astype"):
        return values.astype("<f8", copy=False).data
    doubles = array("d", values)
    if sys.byteorder != "little":
        doubles.byteswap()
    return doubles


class NpzWriter:
    """Streams each array to a raw temporary file; ``close`` zips them with .npy headers
    for the frames actually written (fewer than announced if a run stopped early)."""

    needs_energies = True

    def __init__(self, path: str, n_dofs: int):
        import tempfile

        self.path = path
        self.n_dofs = n_dofs
        self._dir = tempfile.mkdtemp(prefix=".massspring-", dir=os.path.dirname(os.path.abspath(path)))
        self._files = {name: open(os.path.join(self._dir, name), "wb") for name in _NPZ_ARRAYS}
        self.written = 0

    def write(self, t: float, x, v, energies=(float("nan"),) * 3) -> None:
        f = self._files
        f["t"].write(struct.pack("<d", t))
        f["x"].write(_little_endian(x))
        f["v"].write(_little_endian(v))
        for name, value in zip(("kinetic", "potential", "total"), energies):
            f[name].write(struct.pack("<d", value))
        self.written += 1

    def close(self) -> None:
        import shutil
        import zipfile

        import numpy as np

        for f in self._files.values():
            f.close()
        try:
            with atomic_write(self.path, "wb") as out, \
                    zipfile.ZipFile(out, "w", zipfile.ZIP_STORED, allowZip64=True) as z:
                for name in _NPZ_ARRAYS:
                    shape = (self.written, self.n_dofs) if name in ("x", "v") else (self.written,)
                    with open(os.path.join(self._dir, name), "rb") as src, \
                            z.open(name + ".npy", "w", force_zip64=True) as dst:
                        np.lib.format.write_array_header_1_0(
                            dst, {"descr": "<f8", "fortran_order": False, "shape": shape})
                        shutil.copyfileobj(src, dst, 1 << 20)
        finally:
            shutil.rmtree(self._dir, ignore_errors=True)


def open_writer(path: str | os.PathLike, n_dofs: int):
    path = os.fspath(path)
    writer = {".bin": BinWriter, ".npz": NpzWriter}[format_of(path)]
    try:
        return writer(path, n_dofs)
    except OSError as exc:
        raise TrajectoryError(f"{path}: cannot write the trajectory ({exc.strerror})") from None


def read_trajectory(path: str | os.PathLike, num_particles: int | None = None) -> Trajectory:
    """Read either format; ``.bin`` needs the particle count (it has no header)."""
    import zipfile

    import numpy as np

    path = os.fspath(path)
    kind = format_of(path)
    try:
        if kind == ".npz":
            with np.load(path) as data:
                return Trajectory(**{name: data[name] for name in _NPZ_ARRAYS})
        if num_particles is None:
            raise TrajectoryError(f"{path}: a .bin trajectory has no header; give the scene's particle count")
        raw = np.fromfile(path, dtype="<f8")
    except (OSError, ValueError, KeyError, zipfile.BadZipFile) as exc:
        if isinstance(exc, TrajectoryError):
            raise
        raise TrajectoryError(f"{path}: cannot read the trajectory ({exc})") from None
    per_frame = 4 * num_particles
    if per_frame == 0 or len(raw) % per_frame:
        raise TrajectoryError(f"{path}: {len(raw) * 8} bytes is not a whole number of frames of "
                              f"{num_particles} particles ({per_frame * 8} bytes each)")
    frames = raw.reshape(-1, per_frame)
    half = 2 * num_particles
    return Trajectory(x=frames[:, :half], v=frames[:, half:])
