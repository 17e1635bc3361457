"""Unpacking a submission's zip safely: every name checked before anything is written.

Shared by ``massspring grade x.zip`` (a student checking what they will hand in) and the
instructor tools (``batch``, Gradescope), so a zip is accepted or refused the same way
everywhere. A zip that cannot be graded as it is (not a zip, empty, a ``../`` or absolute
entry, a link, encryption, too large) raises NotGradable with a reason; nothing of it is
extracted.
"""
from __future__ import annotations

import contextlib
import stat
import tempfile
import zipfile
from pathlib import Path, PurePosixPath

from massspring.reference.contract import FILES

MAX_FILES = 500
MAX_BYTES = 50 << 20  # uncompressed total per submission
JUNK = ("__MACOSX", ".DS_Store", "__pycache__", "Thumbs.db")


class NotGradable(Exception):
    """The submission cannot be graded as it is; ``str(exc)`` says why."""


def is_junk(parts) -> bool:
    """Files an operating system or an editor adds (never part of a submission)."""
    return any(p in JUNK for p in parts) or parts[-1].startswith("._")


def member_parts(name: str) -> tuple[str, ...]:
    """The path parts of a zip member, or NotGradable if it would land outside the folder."""
    text = name.replace("\\", "/")
    path = PurePosixPath(text)
    parts = tuple(p for p in path.parts if p not in ("", "."))
    if text.startswith("/") or (parts and ":" in parts[0]) or ".." in parts:
        raise NotGradable(f"the zip has an entry that points outside its folder ({name!r}); nothing was extracted")
    return parts


def extract_zip(path: Path, dest: Path) -> None:
    """Extract the zip at ``path`` into the existing folder ``dest``, or raise NotGradable."""
    path, dest = Path(path), Path(dest)
    try:
        _extract(path, dest)
    except (OSError, zipfile.BadZipFile, EOFError, RuntimeError, NotImplementedError) as exc:
        # a corrupt member, an unsupported compression method, a name the file system refuses
        raise NotGradable(f"{path.name} could not be unpacked ({type(exc).__name__}: {exc})") from None


def _extract(path: Path, dest: Path) -> None:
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
            parts = member_parts(info.filename)
            mode = info.external_attr >> 16
            if stat.S_ISLNK(mode):
                raise NotGradable(f"the zip has a symbolic link ({info.filename!r}); nothing was extracted")
            if info.flag_bits & 0x1:
                raise NotGradable(f"the zip is encrypted ({info.filename!r}); submit it without a password")
            if not parts or info.is_dir() or is_junk(parts):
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


def submission_root(folder: Path) -> Path:
    """The folder holding the four files: ``folder`` itself, or its single top-level folder."""
    folder = Path(folder)
    for _ in range(3):
        if any((folder / f).is_file() for f in FILES.values()):
            return folder
        children = [c for c in folder.iterdir() if not is_junk((c.name,)) and not c.name.startswith(".")]
        if len(children) == 1 and children[0].is_dir():
            folder = children[0]
        else:
            break
    return folder


@contextlib.contextmanager
def unpacked(path):
    """The submission folder inside the zip at ``path``, extracted into a private temporary
    folder that is removed afterwards; NotGradable if the zip is refused."""
    with tempfile.TemporaryDirectory(prefix="massspring-zip-") as tmp:
        extract_zip(Path(path), Path(tmp))
        yield submission_root(Path(tmp))
