"""The gradebook CSV: one sorted row per submission, written atomically, safe in a spreadsheet."""
from massspring.grader.instructor import gradebook


def test_status_follows_precedence():
    assert gradebook.status_of([]) == ("graded", "")
    status, reason = gradebook.status_of([("crashed", "a"), ("integrity", "b"), ("timeout", "c"), ("integrity", "d")])
    assert status == "integrity" and reason == "b (and 1 more)"
    assert gradebook.status_of([("crashed", "x"), ("out-of-memory", "y")])[0] == "out-of-memory"


def test_rows_round_trip_sorted(tmp_path):
    path = tmp_path / "gradebook.csv"
    rows = {sid: gradebook.make_row(sid, {"SpringForce": 35.0}, "graded", "", 1.25) for sid in ("bob", "alice")}
    gradebook.write(path, rows)
    text = path.read_text().splitlines()
    assert text[0] == ",".join(gradebook.COLUMNS) and text[1].startswith("alice,35.00,35.00,0.00")
    assert gradebook.read(path) == rows
    assert not list(tmp_path.glob("*.partial"))


def test_reasons_are_one_safe_line():
    row = gradebook.make_row("x", {}, "crashed", "=HYPERLINK(\"evil\")\nsecond line" + "y" * 1000, 0)
    assert row["reason"].startswith("'=HYPERLINK") and "\n" not in row["reason"]
    assert len(row["reason"]) <= gradebook.REASON_LIMIT + 1


def test_an_unreadable_gradebook_is_empty(tmp_path):
    (tmp_path / "g.csv").write_bytes(b"\xff\xfe garbage")
    assert gradebook.read(tmp_path / "g.csv") == {} and gradebook.read(tmp_path / "none.csv") == {}


def test_any_id_round_trips_and_is_never_a_formula(tmp_path):
    ids = ["=2+3", "+1", "-x", "@SUM(A1)", "'quoted", "''", "\tx", "Zoë 李", 'a,"b"\nc\rd', "gradebook.csv",
           "bad-\udcff-bytes"]  # the last: a folder name that is not UTF-8 (os.fsdecode's surrogate)
    rows = {sid: gradebook.make_row(sid, {"SpringForce": 35.0}, "graded", "", 1.0) for sid in ids}
    gradebook.write(tmp_path / "g.csv", rows)
    assert gradebook.read(tmp_path / "g.csv") == rows
    import csv
    with open(tmp_path / "g.csv", encoding="utf-8", errors="surrogateescape", newline="") as f:
        cells = [row["id"] for row in csv.DictReader(f)]
    assert not [c for c in cells if c[:1] in ("=", "+", "-", "@", "\t", "\r")]
    assert "'=2+3" in cells and "''quoted" in cells
