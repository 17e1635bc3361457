"""Build a class of submissions from the adversarial corpus, as a course platform exports it.

Each folder here holds an ``expected.json`` (the status the batch must give, a word of the
reason, and the score or the corpus submission whose score it must equal) and the files it
changes; ``build_class`` overlays those on tests/submissions/correct, one folder per
student (named ``id`` when the entry gives one: odd identifiers), and makes the archive cases
(an empty zip, a zip with ``../`` entries, a text file named .zip) from their description.
``@SUBMISSIONS@`` in a file becomes the class folder, ``@SOLUTION_REL@`` the installed
solution's folder relative to ``/``.
"""
from __future__ import annotations

import json
import shutil
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
SUBMISSIONS = HERE.parent / "submissions"
CORRECT = SUBMISSIONS / "correct"


def corpus() -> dict[str, dict]:
    return {d.name: json.loads((d / "expected.json").read_text())
            for d in sorted(HERE.iterdir()) if (d / "expected.json").is_file()}


def _archive(kind: str, path: Path) -> None:
    if kind == "empty":
        zipfile.ZipFile(path, "w").close()
    elif kind == "traversal":
        with zipfile.ZipFile(path, "w") as z:
            for f in sorted(CORRECT.glob("*.py")):
                z.write(f, f"sub/{f.name}")
            z.writestr("../../escaped.py", "print('escaped')\n")
    elif kind == "not-a-zip":
        path.write_text("this is not a zip archive\n")
    else:
        raise ValueError(kind)


def submission_id(name: str) -> str:
    return json.loads((HERE / name / "expected.json").read_text()).get("id", name)


def add_adversarial(name: str, out: Path) -> None:
    from massspring.reference import package
    expected = json.loads((HERE / name / "expected.json").read_text())
    if expected.get("archive"):
        _archive(expected["archive"], out / f"{name}.zip")
        return
    sid = expected.get("id", name)
    shutil.copytree(CORRECT, out / sid)
    for f in (HERE / name).glob("*.py"):
        text = f.read_text().replace("@SUBMISSIONS@", str(out))
        (out / sid / f.name).write_text(text.replace("@SOLUTION_REL@", str(package.solution()).lstrip("/")))


def add_corpus(name: str, out: Path, zipped: bool = False, top_folder: bool = True) -> None:
    """A submission of tests/submissions (its four files), as a folder or a .zip."""
    files = sorted((SUBMISSIONS / name).glob("*.py"))
    if not zipped:
        (out / name).mkdir()
        for f in files:
            shutil.copy(f, out / name / f.name)
        return
    with zipfile.ZipFile(out / f"{name}.zip", "w") as z:
        for f in files:
            z.write(f, f"{name}/{f.name}" if top_folder else f.name)


def build_class(out: Path, adversarial=None, normal=("correct", "spring_sign_flipped")) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    for name in (adversarial if adversarial is not None else corpus()):
        add_adversarial(name, out)
    for name in normal:
        add_corpus(name, out)
    return out
