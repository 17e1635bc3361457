"""The wheel's package list names every package folder of the checkout (a new subpackage left out of
pyproject.toml would be missing after ``pip install .``, which only the slow installed test sees)."""
import ast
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


def _module_imports() -> dict[str, set[str]]:
    """massspring module -> the massspring modules it imports, at the top or inside a function."""
    files = {}
    for part in ("reference", "grader"):
        for f in (REPO / part).rglob("*.py"):
            names = [p for p in f.relative_to(REPO / part).with_suffix("").parts if p != "__init__"]
            files[".".join(["massspring", part, *names])] = f
    graph = {}
    for name, f in files.items():
        found = set()
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module:
                found |= {node.module, *(f"{node.module}.{a.name}" for a in node.names)}
            elif isinstance(node, ast.Import):
                found |= {a.name for a in node.names}
        graph[name] = {m for m in found if m in files and m != name}
    return graph


def test_no_module_imports_itself_through_others():
    """A circle of imports (batch -> cluster -> batch was one) means a concept split in the wrong place."""
    graph = _module_imports()
    assert len(graph) > 50 and graph["massspring.grader.instructor.cluster"]  # the walk found the modules
    for start in graph:
        via, todo = {}, [(start, m) for m in graph[start]]  # via: module -> who imported it first
        while todo:
            parent, name = todo.pop()
            if name in via:
                continue
            via[name] = parent
            if name == start:
                path = [start]
                while path[-1] != start or len(path) == 1:
                    path.append(via[path[-1]])
                raise AssertionError("import circle: " + " <- ".join(path))
            todo.extend((name, m) for m in graph[name])
