"""Finding a class's submissions and copying each into a private folder, safely.

A SUBMISSIONS folder holds one entry per student, as course platforms export them: a folder,
or a ``.zip`` (with or without a single top-level folder inside). The identifier is the
folder's name or the zip's name without ``.zip``. Staging copies regular files only (never
following a symlink) and extracts zips with grader.unpack (the checks ``massspring grade x.zip``
makes too), so nothing lands outside the staging folder. An archive that cannot be graded as it is (not a
zip, empty, a ``../`` or absolute entry, a link, encryption, too large) raises NotGradable
with a reason for the gradebook; nothing of it is extracted.
"""
from __future__ import annotations

import os
import shutil
import stat
from dataclasses import dataclass
from pathlib import Path

from massspring.grader import unpack
from massspring.grader.unpack import JUNK, NotGradable, extract_zip, is_junk, submission_root

__all__ = ["Entry", "NotGradable", "content_digest", "discover", "folder_files", "stage", "submission_root"]


@dataclass(frozen=True)
class Entry:
    id: str
    path: Path
    kind: str  # "folder" or "zip"


def discover(folder) -> tuple[list[Entry], list[str]]:
    """(submissions in a stable order, notes on what was skipped) of a SUBMISSIONS folder."""
    entries, notes, seen = [], [], {}
    for path in sorted(Path(folder).iterdir(), key=lambda p: p.name):
        if path.name.startswith(".") or path.name in JUNK:
            continue
        if path.is_symlink():
            notes.append(f"{path.name}: a symbolic link, skipped")
            continue
        if path.is_dir():
            entry = Entry(path.name, path, "folder")
        elif path.suffix.lower() == ".zip" and path.is_file():
            entry = Entry(path.name[:-4], path, "zip")
        else:
            notes.append(f"{path.name}: neither a folder nor a .zip, skipped")
            continue
        if entry.id in seen:
            notes.append(f"{path.name}: the same identifier as {seen[entry.id].path.name}, graded as {path.name}")
            entry = Entry(path.name, path, entry.kind)
        seen[entry.id] = entry
        entries.append(entry)
    return entries, notes


def folder_files(src: Path):
    """(folder relative to ``src``, name, path) of each regular file staging copies; NotGradable if too large."""
    count = total = 0
    for dirpath, dirnames, filenames in os.walk(src, followlinks=False):
        rel = Path(dirpath).relative_to(src)
        dirnames[:] = sorted(d for d in dirnames if d not in JUNK and not os.path.islink(os.path.join(dirpath, d)))
        for name in sorted(filenames):
            source = Path(dirpath) / name
            info = source.lstat()
            if not stat.S_ISREG(info.st_mode) or is_junk((name,)):
                continue  # symlinks, devices, fifos: never followed or copied
            count, total = count + 1, total + info.st_size
            if count > unpack.MAX_FILES or total > unpack.MAX_BYTES:
                raise NotGradable(f"the folder is too large (more than {unpack.MAX_FILES} files or "
                                  f"{unpack.MAX_BYTES >> 20} MB)")
            yield rel, name, source


def _copy_folder(src: Path, dest: Path) -> None:
    for rel, name, source in folder_files(src):
        (dest / rel).mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, dest / rel / name, follow_symlinks=False)


def stage(entry: Entry, dest) -> Path:
    """Copy or extract ``entry`` into the new folder ``dest``; the folder to grade."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=False)
    if entry.kind == "zip":
        extract_zip(entry.path, dest)  # the same checks as ``massspring grade x.zip``
        return submission_root(dest)
    try:
        _copy_folder(entry.path, dest)
    except (OSError, RuntimeError) as exc:  # a name the file system refuses, a file gone meanwhile
        raise NotGradable(f"{entry.path.name} could not be copied ({type(exc).__name__}: {exc})") from None
    return submission_root(dest)


def content_digest(entry: Entry) -> str:
    """A fingerprint of the submission's bytes (to notice a resubmission on resume)."""
    import hashlib
    h = hashlib.sha256()
    if entry.kind == "zip":
        with open(entry.path, "rb") as f:
            while chunk := f.read(1 << 20):
                h.update(chunk)
        return h.hexdigest()
    for dirpath, dirnames, filenames in os.walk(entry.path, followlinks=False):
        dirnames.sort()
        for name in sorted(filenames):
            p = Path(dirpath) / name
            if p.is_file() and not p.is_symlink():
                h.update(str(p.relative_to(entry.path)).encode() + b"\0")
                h.update(p.read_bytes()[:unpack.MAX_BYTES])
    return h.hexdigest()
