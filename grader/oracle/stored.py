"""Stored reference data: what grading a scene needs, without the reference solution.

Per scene one compressed ``<scene>.ref.npz`` beside its XML file: the reference's frames x
and v over the gradable range and, for each force kind, its gradient at those frames
(float64; see scene_checks.ReferenceRun), with the SHA-256 of the scene file it was made
from. A handout or a Gradescope autograder has these instead of the four solution
components; its ``grader/mode.json`` says so, and its grader then loads runs instead of
simulating them. Both paths give the same ReferenceRun, so the same scores.

Where the reference solution is present, computed runs are cached in the same format in the
user's cache folder ($XDG_CACHE_HOME/massspring, else ~/.cache/massspring), one file per scene
named by the SHA-256 of the scene file, the massspring version, FORMAT and a digest of the code
that computes runs (so an edited checkout never reads data from older code). A cached run is
read, never recomputed; one that cannot be read is recomputed and replaced. Writes are atomic
(a unique temporary file, then a rename), so concurrent graders never see half a file.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import zipfile
from importlib import metadata, resources
from pathlib import Path

import numpy as np

from massspring.reference.atomic import atomic_write
from massspring.reference.scene_file import SceneError, SceneSpec

from massspring.grader.oracle.scene_checks import FORCE_ORDER, ReferenceRun, reference_run

FORMAT = 1
SUFFIX = ".ref.npz"


def stored_only() -> bool:
    """True in a handout or autograder build: there is no reference solution to simulate with."""
    try:
        mode = json.loads(resources.files("massspring.grader").joinpath("mode.json").read_text())
    except (FileNotFoundError, OSError, ValueError):
        return False
    return mode.get("reference") == "stored"


def stored_path(scene_path) -> Path:
    path = Path(scene_path)
    return path.with_name(path.stem + SUFFIX)


def file_sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def save_run(run: ReferenceRun, scene_path, out_path=None, compressed: bool = True) -> Path:
    """Write ``run`` for the scene at ``scene_path`` (beside it unless ``out_path``), atomically."""
    out = Path(out_path) if out_path else stored_path(scene_path)
    meta = {"format": FORMAT, "name": run.name, "steps": run.steps, "scene_sha256": file_sha256(scene_path),
            "kinds": [k for k in FORCE_ORDER if k in run.grads]}
    arrays = {"x": run.x, "v": run.v, "meta": np.array(json.dumps(meta))}
    arrays.update({f"grad_{kind}": g for kind, g in run.grads.items()})
    with atomic_write(out, "wb") as f:
        (np.savez_compressed if compressed else np.savez)(f, **arrays)
    return out


def load_run(scene_path, name: str, spec: SceneSpec, path=None) -> ReferenceRun:
    """The stored run of the scene at ``scene_path`` (read from ``path``, by default beside it);
    SceneError if missing, stale or malformed."""
    path = Path(path) if path else stored_path(scene_path)
    if not path.is_file():
        raise SceneError(f"{scene_path}: no stored reference data ({path.name}), and this build has no "
                         "reference solution to compute it; rebuild the handout with this scene")
    try:
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
            x, v = data["x"], data["v"]
            grads = {kind: data[f"grad_{kind}"] for kind in meta["kinds"]}
    except (OSError, ValueError, KeyError, EOFError, TypeError, zipfile.BadZipFile) as exc:
        raise SceneError(f"{path}: unreadable stored reference data ({exc})") from None
    if meta.get("format") != FORMAT or meta.get("scene_sha256") != file_sha256(scene_path):
        raise SceneError(f"{path}: the stored reference data was made from another version of "
                         f"{Path(scene_path).name}; rebuild the handout")
    dofs = 2 * spec.num_particles
    shapes_ok = (x.ndim == 2 and x.shape == v.shape and x.shape[1] == dofs and len(x) >= 1
                 and all(g.shape == (len(x) - 1, dofs) for g in grads.values())
                 and set(grads) <= set(FORCE_ORDER) and x.dtype == v.dtype == np.float64)
    if not shapes_ok:
        raise SceneError(f"{path}: stored reference data does not fit {Path(scene_path).name}")
    return ReferenceRun(name, spec, x, v, grads, int(meta["steps"]))


def cache_folder() -> Path:
    """Where computed runs are cached: $XDG_CACHE_HOME/massspring, else ~/.cache/massspring."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "massspring"


@functools.lru_cache(maxsize=1)
def code_key() -> str:
    """The massspring version and a digest of the code that computes reference runs (the
    reference package and scene_checks), so data from other code is never read."""
    from massspring.grader.oracle import scene_checks
    from massspring.reference import package

    try:
        version = metadata.version("massspring")
    except metadata.PackageNotFoundError:
        version = "unknown"
    digest = hashlib.sha256()
    sources = sorted((package.root() / "reference").rglob("*.py")) + [Path(scene_checks.__file__)]
    for path in sources:
        digest.update(path.as_posix().encode() + b"\0" + path.read_bytes())
    return f"{version}-f{FORMAT}-{digest.hexdigest()[:16]}"


def cache_path(scene_path) -> Path:
    return cache_folder() / f"{file_sha256(scene_path)}-{code_key()}{SUFFIX}"


def load_or_compute(scene_path, name: str, spec: SceneSpec, cache: bool = True) -> ReferenceRun:
    """The scene's ReferenceRun: stored data in a build without the reference solution, else
    from the cache (``cache``) or computed (and then cached)."""
    if stored_only():
        return load_run(scene_path, name, spec)
    if not cache:
        return reference_run(name, spec)
    path = cache_path(scene_path)
    try:
        return load_run(scene_path, name, spec, path)
    except SceneError:  # not cached yet, or unreadable: compute it (again)
        pass
    run = reference_run(name, spec)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        save_run(run, scene_path, path, compressed=False)
    except OSError:  # a read-only or full cache folder only costs the recomputation next time
        pass
    return run
