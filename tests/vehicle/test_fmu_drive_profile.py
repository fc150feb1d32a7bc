"""The drive-profile FMU (fmu_src/drive_profile): the boom's drive speeds from a table of
parameters, as the harness samples its drive tables (numpy's interp, ends held)."""

import numpy as np
import pytest

from conftest import BUILD, _build_fmu, _slaves

TABLE = [(0.2, 1.5, 0.5), (1.0, 1.5, -0.25), (1.3, -0.5, 0.0), (2.0, 0.0, 0.0)]   # (time, v_P, v_B)


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    from fmpy import extract, read_model_description
    _build_fmu()
    path = str(BUILD / "DriveProfile.fmu")
    unzipdir = extract(path, unzipdir=str(tmp_path_factory.mktemp("drive")))
    return unzipdir, read_model_description(path)


@pytest.fixture
def new_drive(drive):
    yield from _slaves(drive[0], drive[1], "drive")


def table_values(rows):
    values = {"n_points": len(rows)}
    for i, (t, p, b) in enumerate(rows, start=1):
        values.update({f"time_{i}": t, f"v_P_{i}": p, f"v_B_{i}": b})
    return values


def test_the_speeds_are_the_tables_interpolation_at_each_communication_point(new_drive):
    s = new_drive()
    s.initialize(**table_values(TABLE))
    t, p, b = (np.array(c) for c in zip(*TABLE))
    h = 0.07   # points between and on the corners, before the first and after the last
    for k in range(40):
        assert s.real("v_P", "v_B") == pytest.approx([np.interp(k * h, t, p), np.interp(k * h, t, b)],
                                                     abs=1e-12)   # the FMU sums h
        s.fmu.doStep(k * h, h)


def test_times_that_do_not_increase_are_refused_with_both_times_named(new_drive):
    from fmpy.fmi1 import FMICallException
    s = new_drive()
    rows = [TABLE[0], TABLE[1], (0.9, 0.0, 0.0)]
    with pytest.raises(FMICallException):
        s.initialize(**table_values(rows))
    assert "time_3 = 0.900000 s is not after time_2 = 1.000000 s" in s.text()


def test_points_beyond_n_points_do_not_count(new_drive):
    s = new_drive()
    values = table_values(TABLE[:2])
    values.update({"time_3": 0.0, "v_P_3": 9.0})   # not in use: neither checked nor played
    s.initialize(**values)
    s.fmu.doStep(0.0, 3.0)
    assert s.real("v_P") == pytest.approx(TABLE[1][1])


def test_a_saved_state_continues_the_same_way(new_drive):
    s = new_drive()
    s.initialize(**table_values(TABLE))
    s.fmu.doStep(0.0, 0.6)
    state = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    s.fmu.doStep(0.6, 0.5)
    later = s.real("v_P", "v_B")
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(state))
    s.fmu.doStep(0.6, 0.5)
    assert s.real("v_P", "v_B") == later
