"""The FMI 3.0 FMU's deflection line (n_stations, x_line, u_line) against the reference."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


U_TIP_TOLERANCE = 0.5e-3  # m: the FMU against the FE reference (harness validate)


def test_n_stations_is_a_structural_parameter(new_slave3):
    s = new_slave3()
    s.fmu.enterConfigurationMode()
    s.set(n_stations=5)
    s.fmu.exitConfigurationMode()
    s.initialize(v_P=0.5, v_B=0.2)
    s.step(0.0, 0.1)
    x, u = s.line("x_line", 5), s.line("u_line", 5)
    u_tip, L_tip = s.real("u_tip", "L_tip")
    assert x[-1] == L_tip and u[-1] == u_tip  # exactly: the tip is evaluated as u_tip is
    assert np.allclose(x, np.linspace(0.0, L_tip, 5), rtol=0, atol=1e-12)
    assert abs(u[0]) < 1e-12  # clamped root
    with pytest.raises(FMICallException):
        s.set(n_stations=7)
    assert s.errors()[-1] == ("fmi3SetUInt64: n_stations is a structural parameter: it can be set only before "
                              "fmi3EnterInitializationMode")


def test_n_stations_out_of_range_is_refused(new_slave3):
    s = new_slave3()
    with pytest.raises(FMICallException):
        s.set(n_stations=1)
    assert s.errors() == ["fmi3SetUInt64: n_stations = 1 is out of range [2, 1001]"]


def test_wrong_number_of_values_is_refused(new_slave3):
    s = new_slave3()
    s.initialize()
    with pytest.raises(FMICallException):
        s.line("u_line", 20)
    assert s.errors() == ["fmi3GetFloat64: nValues = 20 does not match the 21 values of the variables given"]


def test_u_line_matches_the_reference_along_the_boom(fmu3_path):
    """MOTB-PBM-3 (mass and telescopic beam both moving; the mass on the
    telescopic beam) through the FMI 3.0 FMU and the FE reference with the same
    drive values at the same communication points; u along the boom at the
    FMU's stations at four times, against the tolerance the harness holds
    u_tip to."""
    from fmpy import simulate_fmu
    from harness.master.simulate import COMMUNICATION_STEP, load_fmu, run_parameters
    from harness.motion.profiles import communication_times, drive_table, sample_drives
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    from harness.reference.matrices import point_basis
    from harness.reference.solver import advance, resolve_parameters, start_run

    fmu = load_fmu(fmu3_path)
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(fmu, {}), settle=0.2)
    table = drive_table(motion)
    times = communication_times(motion, COMMUNICATION_STEP)
    result = simulate_fmu(fmu.unzipdir, model_description=fmu.model_description, start_time=0.0,
                          stop_time=float(times[-1]), output_interval=COMMUNICATION_STEP, input=table,
                          start_values=dict(motion.parameters), output=["u_tip", "x_line", "u_line", "L2e"])
    assert np.allclose(result["time"], times, rtol=0, atol=1e-9)
    checks = sorted({int(f * (len(times) - 1)) for f in (0.2, 0.45, 0.7, 1.0)})
    v_P, v_B = sample_drives(table, times)
    p = resolve_parameters({**run_parameters(fmu, {}), **motion.parameters})
    run = start_run(None, v_P[0], v_B[0], p=p)
    worst = 0.0
    for k in range(len(times)):
        if k > 0:
            advance(run, times[k] - times[k - 1], v_P[k - 1], v_B[k - 1])
            run.time = times[k]
        if k not in checks:
            continue
        assert run.drive.L2e == pytest.approx(result["L2e"][k], abs=1e-12)
        u_ref = []
        for x in result["x_line"][k]:
            dofs, N = point_basis(run.ops.mesh, run.drive.L2e, min(x, p["L1"] + run.drive.L2e))[:2]
            u_ref.append(float(N @ run.q[dofs]))
        du = np.abs(result["u_line"][k] - np.array(u_ref))
        assert du.max() <= U_TIP_TOLERANCE, (times[k], du.max())
        assert result["u_line"][k][-1] == result["u_tip"][k]
        worst = max(worst, du.max())
    assert worst > 0.0  # two different discretisations: some difference is expected
