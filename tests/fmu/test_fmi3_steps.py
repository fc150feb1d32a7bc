"""The FMI 3.0 FMU gives the FMI 2.0 FMU's numbers: Table 1 and validate."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


SAME_HISTORY = 1e-12   # m: same core, same inputs

def test_every_table1_case_gives_the_fmi2_u_tip_history(fmu_path, fmu3_path):
    """Table 1 through both FMUs with the harness's drive tables (motion, ramp,
    3 s settle), both fed the exact profile: the FMI 2.0 FMU through input
    derivatives, the FMI 3.0 FMU through the intermediate update. Fed sample
    and hold, the FMI 3.0 FMU (fmpy's simulate_fmu) gets the same history as
    the FMI 2.0 FMU fed so; the exact profile moves it by more than that."""
    from harness.master.simulate import load_fmu, simulate_motion
    from harness.paper.table import plan_table
    fmu2, fmu3 = load_fmu(fmu_path), load_fmu(fmu3_path)
    assert (fmu2.fmi_version, fmu3.fmi_version) == (2, 3)
    motions = plan_table(fmu2)
    assert len(motions) == 14
    for motion in motions:
        a, b = simulate_motion(fmu2, motion), simulate_motion(fmu3, motion)
        assert np.array_equal(a["time"], b["time"]), motion.name
        assert np.max(np.abs(a["u_tip"] - b["u_tip"])) <= SAME_HISTORY, motion.name
        assert np.max(np.abs(a["u_tip"])) > 0.05, motion.name  # a real history, not two empty ones
    motion = motions[0]
    held2, held3 = (simulate_motion(f, motion, sample_and_hold=True) for f in (fmu2, fmu3))
    assert np.max(np.abs(held2["u_tip"] - held3["u_tip"])) <= SAME_HISTORY
    exact = simulate_motion(fmu3, motion)
    assert np.max(np.abs(held3["u_tip"] - exact["u_tip"])) > 1e3 * SAME_HISTORY


def test_validate_reports_the_largest_difference_between_the_standards(fmu_path, fmu3_path):
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    from harness.paper.validate import STANDARDS_TOLERANCE, Validation, compare_standards
    from harness.master.simulate import load_fmu, run_parameters
    from harness.report import _standards_section
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(load_fmu(fmu_path), {}), settle=0.2)
    c = compare_standards(fmu_path, fmu3_path, motion)
    assert c.passed and c.max_du_tip <= STANDARDS_TOLERANCE and c.samples == round(motion.t_end / 1e-3) + 1
    v = Validation(fmu_path, 6, 0.2, 0.2, fmu3_path=fmu3_path, standards=[c])
    text = "\n".join(_standards_section(v))
    assert "## FMI 2.0 and FMI 3.0 FMUs" in text and "MOTB-PBM-3" in text and f"{c.max_du_tip:.3e}" in text


def test_three_stages_give_the_fmi2_numbers(new_slave, new_slave3):
    """docs/model.md#more-stages through both standards, held inputs: the mass driven out over both
    joints of the three-stage boom while it extends, then back while it retracts. One core: every
    output the same to rounding, stage_P and L3e included."""
    from harness.paper.cases import boom_preset
    values = {**boom_preset("three-stage"), "L2e0": 3.0, "L3e0": 2.5, "xP0": 6.5}
    two, three = new_slave(), new_slave3()
    for s in (two, three):
        s.initialize(**values, v_P=2.0, v_B=0.5)
    names = ("u_tip", "u_static", "x_P", "L2e", "L3e", "L_tip", "f1", "F_root", "M_root", "N_root")
    stages = set()
    for k in range(500):
        t, h = k * 0.01, 0.01
        if k == 250:  # the mass on stage 3 since 2.125 s
            for s in (two, three):
                s.set(v_P=-2.0, v_B=-0.5)
        two.step(t, h)
        three.step(t, h)
        a = two.real(*names)
        b = three.real(*names)
        assert a == pytest.approx(b, rel=1e-12, abs=SAME_HISTORY), t
        p2 = two.fmu.getInteger([two.vr["stage_P"]])[0]
        assert p2 == three.fmu.getInt32([three.vr["stage_P"]])[0]
        stages.add(p2)
    assert stages == {1, 2, 3}
