"""Table 1 at n_stages = 2 held to numbers recorded before the core became general
in the number of stages (docs/model.md#more-stages: two stages are sections 1-10
exactly). data/table1_two_stage.json holds, for each of the 14 cases of
docs/model.md#table-1 at the FMU's defaults of then (8 modes, dt = 0.5 ms: RECORDED_AT), every
100th row of the harness's 1 ms Table 1 CSV and its last row, written by the FMI 2.0 FMU of commit
3e39050. The FMU runs at RECORDED_AT here, whatever its defaults are now."""

import json
import os

import numpy as np
import pytest

from harness.paper.table import run_table, load_table

RECORDED = os.path.join(os.path.dirname(__file__), "data", "table1_two_stage.json")
DISPLACEMENTS = ("u_tip", "u_static", "u_P")  # [m], to 1e-12 m
LOADS = ("F_root", "M_root")                  # to 1e-12 of their size (round-off of the step's sums)
RECORDED_AT = {"n_modes": 8, "dt": 5e-4}


@pytest.fixture(scope="module")
def recorded():
    with open(RECORDED, encoding="utf-8") as f:
        return json.load(f)


@pytest.mark.parametrize("which", ["fmu_path", "fmu3_path"])
def test_table1_is_the_recorded_one(which, recorded, request, tmp_path):
    run_table(request.getfixturevalue(which), str(tmp_path), progress=False, workers=1, overrides=RECORDED_AT)
    _, series = load_table(str(tmp_path))
    columns = recorded["columns"]
    assert sorted(series) == sorted(recorded["cases"])
    for name, rows in recorded["cases"].items():
        want = np.array(rows)
        got = series[name]
        t = np.asarray(got["time"])
        index = np.searchsorted(t, want[:, 0] - 1e-9)
        assert np.allclose(t[index], want[:, 0], rtol=0, atol=1e-12), name
        for c in DISPLACEMENTS:
            diff = np.abs(np.asarray(got[c])[index] - want[:, columns.index(c)])
            assert diff.max() <= 1e-12, (name, c, diff.max())
        for c in LOADS:
            ref = want[:, columns.index(c)]
            diff = np.abs(np.asarray(got[c])[index] - ref)
            assert diff.max() <= 1e-12 * np.abs(ref).max(), (name, c, diff.max())
