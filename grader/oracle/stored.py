"""Stored reference data: what grading a scene needs, without the reference solution.

Per scene one compressed ``<scene>.ref.npz`` beside its XML file: the reference's frames x
and v over the gradable range and, for each force kind, its gradient at those frames
(float64; see scene_checks.ReferenceRun), with the SHA-256 of the scene file it was made
from. A handout or a Gradescope autograder has these instead of the four solution
components; its ``grader/mode.json`` says so, and its grader then loads runs instead of
simulating them. Both paths give the same ReferenceRun, so the same scores.
"""
from __future__ import annotations

import hashlib
import json
from importlib import resources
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


def save_run(run: ReferenceRun, scene_path, out_path=None) -> Path:
    """Write ``run`` for the scene at ``scene_path`` (beside it unless ``out_path``), atomically."""
    out = Path(out_path) if out_path else stored_path(scene_path)
    meta = {"format": FORMAT, "name": run.name, "steps": run.steps, "scene_sha256": file_sha256(scene_path),
            "kinds": [k for k in FORCE_ORDER if k in run.grads]}
    arrays = {"x": run.x, "v": run.v, "meta": np.array(json.dumps(meta))}
    arrays.update({f"grad_{kind}": g for kind, g in run.grads.items()})
    with atomic_write(out, "wb") as f:
        np.savez_compressed(f, **arrays)
    return out


def load_run(scene_path, name: str, spec: SceneSpec) -> ReferenceRun:
    """The stored run of the scene at ``scene_path``; SceneError if missing, stale or malformed."""
    path = stored_path(scene_path)
    if not path.is_file():
        raise SceneError(f"{scene_path}: no stored reference data ({path.name}), and this build has no "
                         "reference solution to compute it; rebuild the handout with this scene")
    try:
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
            x, v = data["x"], data["v"]
            grads = {kind: data[f"grad_{kind}"] for kind in meta["kinds"]}
    except (OSError, ValueError, KeyError) as exc:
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


def load_or_compute(scene_path, name: str, spec: SceneSpec) -> ReferenceRun:
    return load_run(scene_path, name, spec) if stored_only() else reference_run(name, spec)
