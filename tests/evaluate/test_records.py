"""runs.jsonl: appended lines, a torn last line dropped and repaired, other defects named."""
import pytest

from lamp_pddl.errors import InputError
from lamp_pddl.evaluate.records import append, read_runs, repair, run_key

from eval_rows import row


def test_appended_rows_read_back_in_order(tmp_path):
    path = tmp_path / "runs.jsonl"
    append(path, [row(task="a"), row(task="b", success=False)])
    append(path, [row(model="expert", task="a")])
    got = read_runs(path)
    assert [run_key(r) for r in got] == [("learned", 40, 0, "a"), ("learned", 40, 0, "b"), ("expert", None, 0, "a")]
    assert got[1]["success"] is False


def test_a_torn_last_line_is_dropped_and_repair_removes_it(tmp_path):
    path = tmp_path / "runs.jsonl"
    append(path, [row(task="a"), row(task="b")])
    with open(path, "a") as fh:
        fh.write('{"schema": "lamp_pddl.eval/1", "dom')  # the process died mid-line
    assert [r["task"] for r in read_runs(path)] == ["a", "b"]
    assert [r["task"] for r in repair(path)] == ["a", "b"]
    assert path.read_text().endswith("}\n") and path.read_text().count("\n") == 2
    append(path, [row(task="c")])
    assert [r["task"] for r in read_runs(path)] == ["a", "b", "c"]


def test_a_bad_line_before_the_end_names_file_and_line(tmp_path):
    path = tmp_path / "runs.jsonl"
    append(path, [row(task="a")])
    with open(path, "a") as fh:
        fh.write("not json\n")
    append(path, [row(task="b")])
    with pytest.raises(InputError) as e:
        read_runs(path)
    assert "runs.jsonl" in str(e.value) and "line 2" in str(e.value) and "delete the line" in str(e.value)


def test_another_schema_or_a_missing_field_is_refused(tmp_path):
    path = tmp_path / "runs.jsonl"
    path.write_text('{"schema": "other/2"}\n')
    with pytest.raises(InputError, match="line 1.schema"):
        read_runs(path)
    r = row()
    del r["success"]
    path.write_text("")
    append(path, [r])
    with pytest.raises(InputError, match="line 1.success: missing"):
        read_runs(path)


def test_no_file_is_no_rows(tmp_path):
    assert read_runs(tmp_path / "none.jsonl") == [] and repair(tmp_path / "none.jsonl") == []
