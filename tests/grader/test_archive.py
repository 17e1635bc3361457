"""Finding and staging submissions: folders and zips, never anything outside the staging folder."""
import os
import stat
import zipfile

import pytest

from massspring.grader.instructor.archive import NotGradable, discover, stage
from tests.conftest import SUBMISSIONS

FOUR = sorted(p.name for p in (SUBMISSIONS / "correct").glob("*.py"))


def zip_of(path, members: dict):
    with zipfile.ZipFile(path, "w") as z:
        for name, data in members.items():
            if isinstance(data, zipfile.ZipInfo):
                z.writestr(data, "x")
            else:
                z.writestr(name, data)
    return path


def staged(tmp_path, entry):
    return sorted(p.name for p in stage(entry, tmp_path / "out").iterdir())


def test_identifiers_are_folder_and_zip_names(tmp_path):
    (tmp_path / "alice").mkdir()
    zip_of(tmp_path / "bob.zip", {"spring_force.py": ""})
    (tmp_path / ".hidden").mkdir()
    (tmp_path / "notes.txt").write_text("")
    (tmp_path / "alice.zip").write_text("")
    entries, notes = discover(tmp_path)
    assert [(e.id, e.kind) for e in entries] == [("alice", "folder"), ("alice.zip", "zip"), ("bob", "zip")]
    assert any("notes.txt" in n for n in notes) and any("same identifier" in n for n in notes)


@pytest.mark.parametrize("top", ["", "student/"])
def test_zips_with_and_without_a_top_folder(tmp_path, top):
    zip_of(tmp_path / "s.zip", {f"{top}{name}": "pass\n" for name in FOUR} | {"__MACOSX/._x": "junk"})
    entries, _ = discover(tmp_path)
    assert staged(tmp_path, entries[0]) == FOUR


@pytest.mark.parametrize("name", ["../evil.py", "a/../../evil.py", "/etc/evil.py", "..\\evil.py", "C:/evil.py"])
def test_entries_outside_the_folder_refuse_the_whole_zip(tmp_path, name):
    zip_of(tmp_path / "s.zip", {"spring_force.py": "", name: "boom"})
    entries, _ = discover(tmp_path)
    with pytest.raises(NotGradable, match="outside its folder"):
        stage(entries[0], tmp_path / "out")
    assert not (tmp_path / "evil.py").exists() and not list((tmp_path / "out").rglob("*.py"))


def test_empty_fake_encrypted_and_linked_zips_are_not_gradable(tmp_path):
    zipfile.ZipFile(tmp_path / "empty.zip", "w").close()
    zip_of(tmp_path / "dirs.zip", {"only/": ""})
    (tmp_path / "fake.zip").write_bytes(b"PK\x03\x04 not really")
    link = zipfile.ZipInfo("spring_force.py")
    link.external_attr = (stat.S_IFLNK | 0o777) << 16
    zip_of(tmp_path / "link.zip", {"spring_force.py": link})
    reasons = {}
    for entry in discover(tmp_path)[0]:
        with pytest.raises(NotGradable) as info:
            stage(entry, tmp_path / "out" / entry.id)
        reasons[entry.id] = str(info.value)
    assert "empty" in reasons["empty"] and "empty" in reasons["dirs"]
    assert "not a zip" in reasons["fake"] and "symbolic link" in reasons["link"]


def test_a_zip_bomb_is_stopped(tmp_path, monkeypatch):
    import massspring.grader.unpack as unpack
    monkeypatch.setattr(unpack, "MAX_BYTES", 1000)
    zip_of(tmp_path / "bomb.zip", {"spring_force.py": "#" * 5000})
    with pytest.raises(NotGradable, match="too large"):
        stage(discover(tmp_path)[0][0], tmp_path / "out")


def test_folders_are_copied_without_following_links(tmp_path):
    src = tmp_path / "class" / "eve"
    src.mkdir(parents=True)
    secret = tmp_path / "secret.py"
    secret.write_text("SECRET")
    (src / "spring_force.py").write_text("pass\n")
    os.symlink(secret, src / "gravitational_force.py")
    os.symlink(tmp_path, src / "up")
    out = stage(discover(tmp_path / "class")[0][0], tmp_path / "out")
    assert sorted(p.name for p in out.iterdir()) == ["spring_force.py"]
