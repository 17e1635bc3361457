"""Gradescope: building the autograder zip, and what its run_autograder runs.

``build_autograder`` writes a zip with ``setup.sh`` (installs the dependencies, pinned to the
versions installed where the zip is built),
``run_autograder``, ``autograder.json`` (limits) and ``massspring/``: the framework and the
whole grader without the solution components or the instructor commands, the public scenes
in ``massspring/assets`` and the extra (usually hidden) scenes in ``massspring/scenes/hidden``,
each with its stored reference data. A scene is hidden unless byte-identical to a public one.

``python -m massspring.grader.instructor.gradescope --root ROOT`` (what run_autograder runs, ROOT from
$AUTOGRADER_ROOT, default /autograder) grades ROOT/submission in the same sandbox as
``massspring batch`` (inside bubblewrap, which setup.sh installs, wherever the container lets it
run; otherwise with the other walls and a note in the output) and writes ROOT/results/results.json. The submission's code never runs
in this process, so it cannot write that file itself; run_autograder also makes ROOT/source
(the scenes and stored data) unreadable to anyone but root, and the sandbox user is not root.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import sys
import tempfile
import zipfile
from pathlib import Path

from massspring.reference.atomic import atomic_write

SETUP_SH = """#!/usr/bin/env bash
# Gradescope runs this once, as root, when the autograder image is built.
# It installs the versions this autograder was built and checked with ({built}).
set -euo pipefail
PINNED=({pinned})
# the package's own ranges, for an image where a pinned version does not install (another Python)
RANGES=({ranges})
apt-get update -qq
apt-get install -y -qq --no-install-recommends python3 python3-pip python3-venv bubblewrap >/dev/null
pip_install() {{ python3 -m pip install --break-system-packages -q "$@" 2>/dev/null || python3 -m pip install -q "$@"; }}
if ! pip_install "${{PINNED[@]}}"; then
    echo "setup.sh: WARNING: the pinned versions do not install here ($(python3 --version 2>&1));" >&2
    echo "setup.sh: installing the newest versions within massspring's ranges instead" >&2
    pip_install "${{RANGES[@]}}"
fi
"""

RUN_AUTOGRADER = """#!/usr/bin/env bash
# Gradescope runs this for every submission, as root. AUTOGRADER_ROOT (default /autograder)
# lets a test run it against a folder laid out like Gradescope's; MASSSPRING_PYTHON picks the
# interpreter (default python3).
set -u
ROOT="${AUTOGRADER_ROOT:-/autograder}"
PYTHON="${MASSSPRING_PYTHON:-python3}"
SOURCE="$ROOT/source"
mkdir -p "$ROOT/results"
# the scenes and stored data are for the grader only (the sandbox user is not root)
chmod -R go-rwx "$SOURCE" 2>/dev/null || true
cd "$SOURCE"
PYTHONPATH="$SOURCE" exec "$PYTHON" -m massspring.grader.instructor.gradescope --root "$ROOT"
"""


def pinned_dependencies() -> list[str]:
    """massspring's requirements pinned to the versions installed here (what the zip is built
    and checked with); a requirement that is not installed keeps its range."""
    from importlib import metadata

    from massspring.grader.instructor.project import dependencies

    pinned = []
    for requirement in dependencies():
        name = re.match(r"[A-Za-z0-9._-]+", requirement).group(0)
        try:
            pinned.append(f"{name}=={metadata.version(name)}")
        except metadata.PackageNotFoundError:
            pinned.append(requirement)
    return pinned


def setup_sh() -> str:
    import platform

    from massspring.grader.instructor.project import dependencies

    quoted = lambda items: " ".join(shlex.quote(i) for i in items)  # noqa: E731
    built = f"Python {platform.python_version()}"
    return SETUP_SH.format(built=built, pinned=quoted(pinned_dependencies()), ranges=quoted(dependencies()))


def build_autograder(outzip: Path, public: Path, hidden: Path | None, timeout: float = 600.0,
                     memory_mb: int = 1024) -> Path:
    from massspring.grader.instructor.handout import copy_framework, copy_grader, store_scenes

    outzip = Path(outzip).resolve()
    with tempfile.TemporaryDirectory(prefix="massspring-gradescope-") as tmp:
        root = Path(tmp)
        source = root / "massspring"
        source.mkdir()
        copy_framework(source)
        copy_grader(source, leave_out=())
        store_scenes(public, source / "assets")
        if hidden is not None:
            store_scenes(hidden, source / "scenes" / "hidden")
        (root / "setup.sh").write_text(setup_sh())
        (root / "run_autograder").write_text(RUN_AUTOGRADER)
        (root / "autograder.json").write_text(json.dumps({"timeout": timeout, "memory_mb": memory_mb}) + "\n")
        with atomic_write(outzip, "wb") as out, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
            for path in sorted(root.rglob("*")):
                if path.is_file():
                    info = zipfile.ZipInfo.from_file(path, path.relative_to(root).as_posix())
                    if path.name in ("setup.sh", "run_autograder"):
                        info.external_attr = (0o100755 << 16)
                    info.compress_type = zipfile.ZIP_DEFLATED
                    z.writestr(info, path.read_bytes())
    return outzip


def grade_gradescope(root: Path) -> dict:
    """Grade ROOT/submission against the scenes in ROOT/source; write ROOT/results/results.json."""
    from massspring.grader.instructor import archive
    from massspring.grader.instructor.batch import BatchOptions
    from massspring.grader.instructor.one_submission import Context, grade_entry, load_runs, make_work_root
    from massspring.grader.instructor.gradebook import student_folder
    from massspring.grader.sandbox import bwrap
    from massspring.grader.sandbox.launch import remove_tree

    source = root / "source" / "massspring"
    config = json.loads((root / "source" / "autograder.json").read_text())
    results = root / "results"
    results.mkdir(parents=True, exist_ok=True)
    runs, problems = load_runs(source / "assets", source / "assets")
    hidden_dir = source / "scenes" / "hidden"
    if hidden_dir.is_dir():
        more, more_problems = load_runs(hidden_dir, source / "assets", names_root=source / "scenes")
        runs, problems = runs + more, problems + more_problems
    work_root, framework = make_work_root()
    try:
        outdir = work_root / "stage" / "out"
        options = BatchOptions(submissions=root / "submission", outdir=outdir, scenes=source / "assets",
                               jobs=1, timeout=float(config.get("timeout", 600)),
                               memory_mb=int(config.get("memory_mb", 1024)),
                               os_sandbox=bwrap.available() is not None)
        private = [root / "source", root / "results", root / "submission", work_root]
        ctx = Context(runs, framework, options, [str(Path(p).resolve()) for p in private], work_root)
        entry = archive.Entry("submission", root / "submission", "folder")
        row = grade_entry(entry, 0, ctx)
        data = json.loads((student_folder(outdir, "submission") / "results.json").read_text())
        if not options.os_sandbox:  # the container cannot run bubblewrap: say what that means
            problems = [*problems, "note: graded without the OS sandbox (bubblewrap cannot run in this container)"]
        if problems:
            from massspring.grader.report.render import markdown_text
            data["output"] = data.get("output", "") + "\n\n" + "\n".join(f"- {markdown_text(p)}" for p in problems)
        from massspring.grader.report.render import write_json_data
        write_json_data(data, results / "results.json")
        return row
    finally:
        remove_tree(str(work_root))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m massspring.grader.instructor.gradescope")
    parser.add_argument("--root", default=os.environ.get("AUTOGRADER_ROOT", "/autograder"))
    args = parser.parse_args(argv)
    row = grade_gradescope(Path(args.root).resolve())
    print(f"{row['total']} / 100 ({row['status']}{': ' + row['reason'] if row['reason'] else ''})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
