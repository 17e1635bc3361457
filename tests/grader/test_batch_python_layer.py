"""``massspring batch --no-os-sandbox``: the attacks the Python-level rules alone must stop get the
same status and reason as inside bubblewrap (tests/adversarial/*/expected.json)."""
import os

import pytest

from massspring.grader.sandbox.launch import is_root, orphans
from tests.adversarial.build import add_adversarial, corpus
from tests.grader.test_batch import read_ids, run_batch

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)

ADVERSARIAL = corpus()
PYTHON_LAYER = ("fork_caught", "uses_ctypes", "unhooks_gc", "reads_solution_dirfd", "reads_proc_parent",
                "signals_parent", "fills_disk", "writes_outside", "forges_wrong_shape")


@pytest.fixture(scope="module")
def python_layer(tmp_path_factory, batch_scenes):
    root = tmp_path_factory.mktemp("python-layer")
    klass = root / "class"
    klass.mkdir()
    for name in PYTHON_LAYER:
        add_adversarial(name, klass)
    run_batch(klass, "-o", root / "out", "--scenes", batch_scenes, "--jobs", "2", "--no-os-sandbox")
    return read_ids(root / "out")


@pytest.mark.parametrize("name", PYTHON_LAYER)
def test_without_the_os_sandbox_the_python_rules_give_the_same_status(python_layer, name):
    expected, row = ADVERSARIAL[name], python_layer[name]
    assert row["status"] == expected["status"] and expected["reason"] in row["reason"], row
    if "score" in expected:
        assert float(row["total"]) == expected["score"], row
    for path in expected.get("must_not_exist", []):
        assert not os.path.exists(path)
    if is_root():
        assert not orphans()
