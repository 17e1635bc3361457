"""grader.instructor.roster: a class list read with a clear error naming the file and line."""
import pytest

from massspring.grader.instructor.roster import RosterError, read_roster, write_roster


def roster_file(tmp_path, text, name="roster.csv", encoding="utf-8"):
    path = tmp_path / name
    path.write_bytes(text.encode(encoding))
    return path


def test_id_name_and_email_any_case_any_order_other_columns_ignored(tmp_path):
    path = roster_file(tmp_path, "\ufeffEmail,Section,ID,Name\na@x.org,1,alice,\"Smith, Alice\"\n,2,bob,\n\n")
    roster = read_roster(path)
    assert list(roster.students) == ["alice", "bob"]
    assert roster.students["alice"].name == "Smith, Alice" and roster.students["alice"].email == "a@x.org"
    assert roster.students["bob"].email == "" and roster.students["bob"].name == ""


def test_only_an_id_column(tmp_path):
    assert list(read_roster(roster_file(tmp_path, "id\n s1 \ns2\n")).students) == ["s1", "s2"]


@pytest.mark.parametrize("text, where, says", [
    ("name,email\nAlice,a@x.org\n", "line 1", "no 'id' column"),
    ("id,name\nalice,A\nbob,B\nalice,C\n", "line 4", "already on line 2"),
    ("id,name\nalice,A\n,B\n", "line 3", "the id is empty"),
    ("", "roster.csv:", "empty"),
    ("id,name\n", "roster.csv:", "no students"),
])
def test_bad_rosters_name_the_file_and_line(tmp_path, text, where, says):
    path = roster_file(tmp_path, text)
    with pytest.raises(RosterError) as err:
        read_roster(path)
    assert str(path) in str(err.value) and where in str(err.value) and says in str(err.value)


def test_not_utf8_names_the_line(tmp_path):
    path = roster_file(tmp_path, "id,name\nalice,A\nbob,Bj\xf6rn\n", encoding="latin-1")
    with pytest.raises(RosterError, match=r"roster.csv line 3: not UTF-8"):
        read_roster(path)


def test_no_such_file(tmp_path):
    with pytest.raises(RosterError, match="cannot read the roster"):
        read_roster(tmp_path / "nope.csv")


def test_the_copy_reads_back_the_same(tmp_path):
    roster = read_roster(roster_file(tmp_path, "id,name,email\nalice,\"Smith, Alice\",a@x.org\nbob,,\n"))
    write_roster(roster, tmp_path / "copy.csv")
    assert read_roster(tmp_path / "copy.csv").students == roster.students


def test_batch_reports_a_bad_roster_without_a_traceback(tmp_path):
    import subprocess
    import sys
    from tests.grader.conftest import REPO
    (tmp_path / "class" / "alice").mkdir(parents=True)
    bad = roster_file(tmp_path, "name\nAlice\n")
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "batch", str(tmp_path / "class"), "-o",
                           str(tmp_path / "out"), "--roster", str(bad)], capture_output=True, text=True, timeout=120,
                          cwd=REPO)
    assert done.returncode == 2 and f"{bad} line 1: no 'id' column" in done.stderr
    assert "Traceback" not in done.stderr
