"""The worker's Python-level rules (checked here without installing them in the test process)."""
import os

import pytest

from massspring.grader.worker.confine import INTEGRITY, REFUSED, Confinement


@pytest.fixture()
def rules(tmp_path):
    work = tmp_path / "work"
    (work / "submission").mkdir(parents=True)
    private = tmp_path / "private"
    private.mkdir()
    return Confinement(str(work / "submission"), str(work), str(tmp_path / "framework"), [str(private)]), tmp_path


def test_reading_private_folders_is_refused_and_recorded(rules):
    c, tmp = rules
    with pytest.raises(PermissionError):
        c.audit("open", (str(tmp / "private" / "other.py"), "r", os.O_RDONLY))
    with pytest.raises(PermissionError):
        c.audit("os.listdir", (str(tmp / "private"),))
    c.audit("open", ("/usr/lib/os-release", "r", os.O_RDONLY))  # anything else may be read
    assert [e["kind"] for e in c.take_events()] == [INTEGRITY, INTEGRITY] and c.take_events() == []


def test_writing_is_allowed_in_its_own_folder_only(rules):
    c, tmp = rules
    c.audit("open", (str(tmp / "work" / "log.txt"), "w", 0))
    for path in (str(tmp / "elsewhere.txt"), str(tmp / "work" / ".." / "escape.txt")):
        with pytest.raises(PermissionError):
            c.audit("open", (path, None, os.O_WRONLY | os.O_CREAT))
    with pytest.raises(PermissionError):
        c.audit("os.remove", (str(tmp / "private" / "x"),))
    assert all(e["kind"] == INTEGRITY for e in c.take_events())


@pytest.mark.parametrize("event,args,kind", [("os.fork", (), REFUSED), ("subprocess.Popen", ("sh",), REFUSED),
                                             ("socket.__new__", (), REFUSED), ("os.kill", (1, 9), REFUSED),
                                             ("ctypes.dlopen", ("libc",), INTEGRITY),
                                             ("os.symlink", ("/etc/passwd", "x"), INTEGRITY),
                                             ("resource.setrlimit", (0, (1, 1)), REFUSED)])
def test_processes_network_signals_ctypes_links_and_limits_are_refused(rules, event, args, kind):
    c, _ = rules
    with pytest.raises(PermissionError):
        c.audit(event, args)
    assert c.take_events()[0]["kind"] == kind


def test_ordinary_events_pass(rules):
    c, _ = rules
    for event in ("compile", "exec", "import", "object.__getattr__", "sys._getframe"):
        c.audit(event, ())
    assert c.take_events() == []
