"""The wheel's package list names every package folder of the checkout (a new subpackage left out of
pyproject.toml would be missing after ``pip install .``, which only the slow installed test sees)."""
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_every_package_folder_is_listed_in_pyproject():
    text = (REPO / "pyproject.toml").read_text()
    block = text[text.index("packages = ["):]
    listed = set(re.findall(r'"(massspring\.[\w.]+)"', block[:block.index("]")]))
    found = {"massspring." + ".".join(p.parent.relative_to(REPO).parts)
             for part in ("reference", "grader") for p in (REPO / part).rglob("__init__.py")}
    assert found <= listed, sorted(found - listed)
    assert {"massspring.assets", "massspring.student_template"} <= listed
