"""The worker's Python-level rules (checked here without installing them in the test process)."""
import os
import sys

import pytest

from massspring.grader.worker.confine import IMPORT_EVENT, INTEGRITY, MAX_RECORDS, disk_usage, make_rules


@pytest.fixture()
def rules(tmp_path):
    work = tmp_path / "work"
    (work / "submission").mkdir(parents=True)
    private = tmp_path / "private"
    private.mkdir()
    (tmp_path / "framework").mkdir()
    records = []
    audit = make_rules(str(work / "submission"), str(work), str(tmp_path / "framework"), [str(private)],
                       [sys.prefix], lambda kind, what, where: records.append((kind, what, where)),
                       disk_quota=1000, disk_used=disk_usage(str(work), tmpfs=False))
    return audit, records, tmp_path


def test_reading_private_folders_and_other_places_is_refused_and_recorded(rules):
    audit, records, tmp = rules
    for path in (tmp / "private" / "other.py", tmp / "elsewhere.txt", f"/proc/{os.getppid()}/cmdline"):
        with pytest.raises(PermissionError):
            audit("open", (str(path), "r", os.O_RDONLY))
    with pytest.raises(PermissionError):
        audit("os.listdir", (str(tmp / "private"),))
    audit("open", (os.path.join(sys.prefix, "lib"), "r", os.O_RDONLY))  # the Python runtime may be read
    audit("open", ("/proc/self/status", "r", os.O_RDONLY))
    audit("open", (str(tmp / "work" / "submission" / "spring_force.py"), "r", os.O_RDONLY))
    assert [r[0] for r in records] == [INTEGRITY] * 4
    assert "cmdline" in records[2][1] and "another process" in records[2][1]


def test_a_folder_descriptor_outside_its_own_is_refused(rules):
    """os.open(rel, dir_fd=os.open('/')) would pass a relative path the rules cannot place."""
    audit, records, tmp = rules
    with pytest.raises(PermissionError):
        audit("open", ("/", None, os.O_RDONLY))
    audit("open", (str(tmp / "work"), None, os.O_RDONLY))  # its own folder: allowed
    assert len(records) == 1 and "as a descriptor" in records[0][1]


def test_a_link_to_a_private_folder_is_followed(rules, tmp_path):
    audit, records, tmp = rules
    (tmp / "work" / "link").symlink_to(tmp / "private")
    with pytest.raises(PermissionError):
        audit("open", (str(tmp / "work" / "link" / "x.py"), "r", os.O_RDONLY))
    assert "private" in records[0][1]


def test_writing_is_allowed_in_its_own_folder_only_and_up_to_the_quota(rules):
    audit, records, tmp = rules
    audit("open", (str(tmp / "work" / "log.txt"), "w", 0))
    for path in (str(tmp / "elsewhere.txt"), str(tmp / "work" / ".." / "escape.txt")):
        with pytest.raises(PermissionError):
            audit("open", (path, None, os.O_WRONLY | os.O_CREAT))
    with pytest.raises(PermissionError):
        audit("os.remove", (str(tmp / "private" / "x"),))
    (tmp / "work" / "big.bin").write_bytes(b"x" * 1500)  # past the quota of 1000 bytes
    with pytest.raises(PermissionError):
        audit("open", (str(tmp / "work" / "more.txt"), "w", 0))
    assert [r[0] for r in records] == [INTEGRITY] * 4 and "disk quota" in records[-1][1]


@pytest.mark.parametrize("event,args,words", [("os.fork", (), "start a process"),
                                              ("subprocess.Popen", ("sh",), "start a process"),
                                              ("socket.__new__", (), "network"),
                                              ("os.kill", (1, 9), "signal"),
                                              ("os.killpg", (1, 9), "signal"),
                                              ("ctypes.dlopen", ("libc",), "ctypes"),
                                              ("os.symlink", ("/etc/passwd", "x"), "symlink"),
                                              ("resource.setrlimit", (0, (1, 1)), "resource limits"),
                                              ("gc.get_objects", (), "grader's objects"),
                                              ("gc.get_referrers", (), "grader's objects")])
def test_processes_network_signals_ctypes_links_limits_and_gc_are_integrity(rules, event, args, words):
    audit, records, _ = rules
    with pytest.raises(PermissionError):
        audit(event, args)
    assert records[0][0] == INTEGRITY and words in records[0][1]


def test_a_signal_to_itself_and_ordinary_events_pass(rules):
    audit, records, _ = rules
    audit("os.kill", (os.getpid(), 0))
    for event in ("compile", "exec", "import", "object.__getattr__"):
        audit(event, ())
    audit("sys._getframe", (sys._getframe(0),))  # a frame of this file, not the framework's
    assert records == []


def test_the_solution_import_is_recorded_only_from_student_code(rules):
    audit, records, _ = rules
    audit(IMPORT_EVENT, ("massspring.reference.solution.spring_force",))  # no student frame: the framework's own
    assert records == []


def test_records_are_bounded(rules):
    audit, records, _ = rules
    for _ in range(MAX_RECORDS + 20):
        with pytest.raises(PermissionError):
            audit("os.fork", ())
    assert len(records) == MAX_RECORDS
