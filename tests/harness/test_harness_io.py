"""CSV round trip in fmpy's layout and the atomic writes."""

import os

import numpy as np
import pytest
from fmpy.util import read_csv as fmpy_read_csv
from fmpy.util import write_csv as fmpy_write_csv

from harness.io import atomic_path, format_csv, read_csv, write_csv, write_text


def _series(n=50):
    rng = np.random.default_rng(7)
    s = np.empty(n, dtype=[("time", np.float64), ("u_tip", np.float64), ("f1", np.float64),
                           ("at_end_stop", np.bool_)])
    s["time"] = np.arange(n) * 1e-3
    s["u_tip"] = -0.27 + 1e-3 * rng.standard_normal(n)
    s["f1"] = 1.0 / 3.0 + rng.standard_normal(n) * 1e-17 + np.pi
    s["at_end_stop"] = np.arange(n) % 7 == 0
    return s


def test_round_trip_is_exact(tmp_path):
    s = _series()
    path = tmp_path / "case.csv"
    write_csv(path, s)
    back = read_csv(path)
    assert back.dtype.names == s.dtype.names
    for name in s.dtype.names:
        np.testing.assert_array_equal(back[name], s[name].astype(np.float64))


def test_layout_is_fmpys(tmp_path):
    s = _series(3)
    text = format_csv(s)
    assert text.splitlines()[0] == '"time","u_tip","f1","at_end_stop"'
    # fmpy's reader loads our file, and our reader loads fmpy's own (Booleans as True/False)
    path = tmp_path / "ours.csv"
    write_csv(path, s)
    np.testing.assert_array_equal(fmpy_read_csv(str(path))["u_tip"], s["u_tip"])
    theirs = tmp_path / "theirs.csv"
    fmpy_write_csv(str(theirs), s)
    back = read_csv(theirs)
    np.testing.assert_array_equal(back["at_end_stop"], s["at_end_stop"].astype(float))
    np.testing.assert_allclose(back["u_tip"], s["u_tip"], rtol=1e-15)


def test_time_must_come_first():
    s = np.zeros(2, dtype=[("u_tip", float), ("time", float)])
    with pytest.raises(ValueError, match="time"):
        format_csv(s)


def test_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "report.md"
    write_text(path, "old\n")
    with pytest.raises(RuntimeError):
        with atomic_path(path) as tmp:
            with open(tmp, "w") as f:
                f.write("half of the new")
            raise RuntimeError("interrupted")
    assert path.read_text() == "old\n"
    assert sorted(os.listdir(tmp_path)) == ["report.md"]  # no temporary left behind


def test_write_creates_the_directory(tmp_path):
    path = tmp_path / "a" / "b.csv"
    write_csv(path, _series(2))
    assert path.is_file()


def test_written_files_are_readable_by_all(tmp_path):
    """mkstemp's temporary is 0600; what the harness leaves behind is 0644, whatever wrote into it."""
    write_csv(tmp_path / "case.csv", _series(2))
    write_text(tmp_path / "report.md", "text\n")
    with atomic_path(tmp_path / "figure.png") as tmp:
        with open(tmp, "wb") as f:
            f.write(b"\x89PNG")
    for name in ("case.csv", "report.md", "figure.png"):
        assert (tmp_path / name).stat().st_mode & 0o777 == 0o644, name
