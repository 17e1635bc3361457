"""Finding a class's submissions and copying each into a private folder, safely.

A SUBMISSIONS folder holds one entry per student, as course platforms export them: a folder,
or a ``.zip`` (with or without a single top-level folder inside). The identifier is the
folder's name or the zip's name without ``.zip``. Staging copies regular files only (never
following a symlink) and extracts zips member by member after checking every name, so
nothing lands outside the staging folder. An archive that cannot be graded as it is (not a
zip, empty, a ``../`` or absolute entry, a link, encryption, too large) raises NotGradable
with a reason for the gradebook; nothing of it is extracted.
"""
from __future__ import annotations

import os
import shutil
import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from massspring.reference.contract import FILES

MAX_FILES = 500
MAX_BYTES = 50 << 20  # uncompressed total per submission
JUNK = ("__MACOSX", ".DS_Store", "__pycache__", "Thumbs.db")


class NotGradable(Exception):
    """The submission cannot be graded as it is; ``str(exc)`` says why."""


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


def _junk(parts) -> bool:
    return any(p in JUNK for p in parts) or parts[-1].startswith("._")


def _member_parts(name: str) -> tuple[str, ...]:
    """The path parts of a zip member, or NotGradable if it would land outside the folder."""
    text = name.replace("\\", "/")
    path = PurePosixPath(text)
    parts = tuple(p for p in path.parts if p not in ("", "."))
    if text.startswith("/") or (parts and ":" in parts[0]) or ".." in parts:
        raise NotGradable(f"the zip has an entry that points outside its folder ({name!r}); nothing was extracted")
    return parts


def _extract_zip(path: Path, dest: Path) -> None:
    if not zipfile.is_zipfile(path):
        raise NotGradable(f"{path.name} is not a zip archive (it cannot be opened as one)")
    try:
        archive = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError, ValueError) as exc:
        raise NotGradable(f"{path.name} is not a readable zip archive ({exc})") from None
    with archive:
        members = []
        total = 0
        for info in archive.infolist():
            parts = _member_parts(info.filename)
            mode = info.external_attr >> 16
            if stat.S_ISLNK(mode):
                raise NotGradable(f"the zip has a symbolic link ({info.filename!r}); nothing was extracted")
            if info.flag_bits & 0x1:
                raise NotGradable(f"the zip is encrypted ({info.filename!r}); submit it without a password")
            if not parts or info.is_dir() or _junk(parts):
                continue
            total += info.file_size
            members.append((info, parts))
        if not members:
            raise NotGradable(f"{path.name} is empty (it holds no files)")
        if len(members) > MAX_FILES or total > MAX_BYTES:
            raise NotGradable(f"{path.name} is too large ({len(members)} files, {total} bytes unpacked; "
                              f"the limit is {MAX_FILES} files, {MAX_BYTES >> 20} MB)")
        written = 0
        for info, parts in members:
            target = dest.joinpath(*parts)
            target.parent.mkdir(parents=True, exist_ok=True)
            with archive.open(info) as src, open(target, "wb") as out:
                while chunk := src.read(1 << 16):
                    written += len(chunk)
                    if written > MAX_BYTES:  # the declared sizes lied (a zip bomb)
                        raise NotGradable(f"{path.name} unpacks to more than {MAX_BYTES >> 20} MB")
                    out.write(chunk)


def folder_files(src: Path):
    """(folder relative to ``src``, name, path) of each regular file staging copies; NotGradable if too large."""
    count = total = 0
    for dirpath, dirnames, filenames in os.walk(src, followlinks=False):
        rel = Path(dirpath).relative_to(src)
        dirnames[:] = sorted(d for d in dirnames if d not in JUNK and not os.path.islink(os.path.join(dirpath, d)))
        for name in sorted(filenames):
            source = Path(dirpath) / name
            info = source.lstat()
            if not stat.S_ISREG(info.st_mode) or _junk((name,)):
                continue  # symlinks, devices, fifos: never followed or copied
            count, total = count + 1, total + info.st_size
            if count > MAX_FILES or total > MAX_BYTES:
                raise NotGradable(f"the folder is too large (more than {MAX_FILES} files or {MAX_BYTES >> 20} MB)")
            yield rel, name, source


def _copy_folder(src: Path, dest: Path) -> None:
    for rel, name, source in folder_files(src):
        (dest / rel).mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, dest / rel / name, follow_symlinks=False)


def submission_root(folder: Path) -> Path:
    """The folder holding the four files: ``folder`` itself, or its single top-level folder."""
    for _ in range(3):
        if any((folder / f).is_file() for f in FILES.values()):
            return folder
        children = [c for c in folder.iterdir() if not _junk((c.name,)) and not c.name.startswith(".")]
        if len(children) == 1 and children[0].is_dir():
            folder = children[0]
        else:
            break
    return folder


def stage(entry: Entry, dest) -> Path:
    """Copy or extract ``entry`` into the new folder ``dest``; the folder to grade."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=False)
    try:
        if entry.kind == "zip":
            _extract_zip(entry.path, dest)
        else:
            _copy_folder(entry.path, dest)
    except (OSError, zipfile.BadZipFile, EOFError, RuntimeError, NotImplementedError) as exc:
        # a corrupt member, an unsupported compression method, a name the file system refuses
        raise NotGradable(f"{entry.path.name} could not be unpacked ({type(exc).__name__}: {exc})") from None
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
                h.update(p.read_bytes()[:MAX_BYTES])
    return h.hexdigest()
