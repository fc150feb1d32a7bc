"""bench/history.csv and its table in docs/performance.md: `make bench` appends
a row and rewrites only the marked part of the page (no timing here: the rows
are made up)."""

import pytest

from bench import history

OLD_LAYOUT = ("utc,commit,fmu_sha256,load_1min,ns_step_n4,ns_step_n6,ns_step_n8,ns_step_n12,init_ms_n6,"
              "init_ms_n12,table_10ms_s,reference_speedup\n"
              "2026-01-01 10:00,abc1234,00ff,0.10,600,900,1400,7000,13.0,42.0,0.45,40.0\n")


def _row(commit, machine):
    row = {c: "" for c in history.COLUMNS}
    row.update(utc="2026-01-02 10:00", commit=commit, machine=machine, sweep_runs_per_cpu_s="20.0")
    return row


def test_append_keeps_the_rows_of_an_older_layout(tmp_path):
    path = tmp_path / "history.csv"
    path.write_text(OLD_LAYOUT)
    rows = history.append(str(path), _row("def5678", "CPU X, 2 cores"))
    assert [r["commit"] for r in rows] == ["abc1234", "def5678"]
    again = history.read_rows(str(path))
    assert again == rows and again[0]["ns_step_n8"] == "1400" and again[0]["machine"] == ""
    assert path.read_text().splitlines()[0] == ",".join(history.COLUMNS)


def test_a_file_of_another_layout_is_refused(tmp_path):
    path = tmp_path / "history.csv"
    path.write_text("when,what\n1,2\n")
    with pytest.raises(ValueError, match="what, when"):
        history.read_rows(str(path))


def test_rendering_replaces_only_the_marked_part(tmp_path):
    doc = tmp_path / "performance.md"
    doc.write_text("# Performance\n\nText before.\n")
    rows = [_row("abc1234", "CPU X, 2 cores"), _row("def5678", "CPU Y, 8 cores")]
    history.render_into(str(doc), rows[:1], None)
    doc.write_text(doc.read_text() + "\nText after.\n")
    history.render_into(str(doc), rows, None)
    text = doc.read_text()
    assert text.startswith("# Performance\n\nText before.\n") and text.endswith("\nText after.\n")
    assert text.count(history.BEGIN) == 1 and text.count(history.END) == 1
    assert "| def5678 |" in text and "- M2: CPU Y, 8 cores" in text
