"""The vehicle system in every standard master that installs here (docs/vehicle.md#the-masters-side-by-side):
the SSP in libcosim (libcosimpy) and in fmpy's simulate_ssp, the container FMU through fmpy, and the
harness's own exchange, on three Table 1 cases over their whole runs at 1 ms.

The references are independent of the masters: the truck's statics in closed form (docs/vehicle.md, the
start) for the start, and for the agreement each master's own first-order exchange error, measured by
running its order again at half the step (harness.vehicle.masters: e = 2 |y(H) - y(H/2)|; two masters
agree within the sum of theirs). The same order gives the same numbers: the container is the harness to
rounding.
"""

import os
import stat
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import BUILD

SSP = BUILD / "InspectionVehicle.ssp"
CONTAINER = BUILD / "InspectionVehicle.fmu"
CASES_DIR = BUILD / "InspectionVehicle-cases"
CASES = ("MOCB-PFM-2", "MOTB-PFM-4", "MOTB-PBM-3")   # extending, beam only, retracting
STEP = 1e-3
RTOL = 1e-9   # rounding: equal order
# docs/vehicle.md's truck, typed in here independently of the FMU and the harness
TRUCK = {"m_c": 26000.0, "k": 1.2e6, "b": 1.25, "e": 0.5, "h": 1.2, "g": 9.81}


@pytest.fixture(scope="module")
def system(fmu_path):
    """build/InspectionVehicle.ssp: fmu_path builds the target fmus, which makes the vehicle system too
    (the SSP, the per-case packages, the container), as `make fmu` does."""
    return str(SSP)


@pytest.fixture(scope="module")
def boom_fmu(fmu_path):
    from harness.master.simulate import load_fmu
    return load_fmu(fmu_path)


@pytest.fixture(scope="module")
def compared(system, boom_fmu):
    """case -> (runs, agreement rows) of harness.vehicle.masters.compare_masters."""
    from harness.vehicle.masters import compare_masters
    from harness.vehicle.ssp import case_motions
    motions = {m.name: m for m in case_motions(dict(boom_fmu.defaults))}
    return {case: compare_masters(boom_fmu, system, str(CONTAINER), motions[case], STEP) for case in CASES}


def _static_far_wheel_load(F, M, m_boom):
    """The truck at rest under F and M at the turret: 2 k z = -F, (2 k b^2 - h m_boom g) phi = -(M + e F),
    the boom's axial weight on the turret height counted once; the far side carries m_c g / 2 - k (z - b phi)."""
    t = TRUCK
    z = -F / (2 * t["k"])
    phi = -(M + t["e"] * F) / (2 * t["k"] * t["b"] ** 2 - t["h"] * m_boom * t["g"])
    return t["m_c"] * t["g"] / 2 - t["k"] * (z - t["b"] * phi)


@pytest.mark.parametrize("case", CASES)
def test_every_master_starts_the_truck_in_its_equilibrium_under_the_booms_start_loads(system, compared, case):
    """At t = 0 (fmpy: its first row, t = H, the truck still at rest over its first step) every master's
    far-side wheel load is the truck's statics under the boom's start loads of the case's set."""
    from harness.vehicle.masters import MASTERS, case_start_values
    start = case_start_values(system, case, str(CONTAINER))
    expected = _static_far_wheel_load(start["chassis.start_F_root"], start["chassis.start_M_root"],
                                      start["chassis.start_m_boom"])
    runs, _ = compared[case]
    assert [r.master for r in runs] == list(MASTERS)
    for run in runs:
        assert run.series["W_far"][0] == pytest.approx(expected, rel=1e-12), run.master
        assert run.series["time"][0] == (STEP if run.master == "SSP (fmpy)" else 0.0)


@pytest.mark.parametrize("case", CASES)
def test_the_container_gives_the_harness_numbers_its_order_being_the_same(compared, case):
    runs, _ = compared[case]
    harness, container = runs[0].series, runs[1].series
    assert len(harness["time"]) == len(container["time"])
    for q in ("u_tip", "W_far", "W_boom", "phi"):
        scale = max(1.0, float(np.max(np.abs(harness[q]))))
        assert np.max(np.abs(container[q] - harness[q])) <= RTOL * scale, q


@pytest.mark.parametrize("case", CASES)
def test_the_masters_agree_within_their_exchange_errors_over_the_whole_run(compared, case):
    """u_tip and W_min at every communication point, and the run's smallest W_min: within the sum of
    the two masters' first-order exchange errors. Each error is small against what it bounds."""
    _, rows = compared[case]
    by_master = {r["master"]: r for r in rows}
    harness = by_master["harness"]
    for row in rows[1:]:
        for q in ("u_tip", "W_min"):
            assert row[f"d_{q}"] <= row[f"tol_{q}"], (row["master"], q, row[f"d_{q}"], row[f"tol_{q}"])
        assert abs(row["W_min"] - harness["W_min"]) <= row["tol_W_min"], row["master"]
    # the exchange errors at 1 ms: a few per cent of the wheel load's margin at most
    for row in rows:
        assert row["e_W_min"] < 0.1 * row["W_min"], row["master"]
        assert row["e_u_tip"] < 0.05, row["master"]


def test_the_comparison_can_fail_a_master_without_the_cases_parameters(compared, system, boom_fmu):
    """libcosim as shipped before (no component-level binding: the default system, mass at 2 m and
    drives at rest, whatever case): its W_min lies far outside the tolerance of the case's."""
    from harness.vehicle.masters import run_libcosim
    _, rows = compared["MOTB-PBM-3"]
    libcosim = next(r for r in rows if r["master"] == "SSP (libcosim)")
    default = run_libcosim(system, "default", STEP, 0.5)
    assert abs(float(np.min(default.series["W_min"])) - libcosim["W_min"]) > 10 * libcosim["tol_W_min"]


# In a process of its own: libcosim ends the process (std::terminate, rc 134) when an FMU fails in its
# stepping thread, after logging the FMU's message.
BAD_SET_RUN = """
import sys
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimExecution import CosimExecution
log_output_level(CosimLogLevel.WARNING)
execution = CosimExecution.from_ssp_file(sys.argv[1], step_size=1000000)
sys.exit(0 if execution.step(10) else 1)
"""


def test_an_out_of_range_value_in_a_components_set_ends_the_libcosim_run_with_the_fmus_message(system, tmp_path):
    with zipfile.ZipFile(system) as z:
        z.extractall(tmp_path)
    ssv = tmp_path / "resources" / "MOTB-PBM-3" / "chassis.ssv"
    text = ssv.read_text()
    start = text.index('name="spring"><ssv:Real value="') + len('name="spring"><ssv:Real value="')
    ssv.write_text(text[:start] + "-5.0" + text[text.index('"', start):])
    done = subprocess.run([sys.executable, "-c", BAD_SET_RUN, str(tmp_path / "MOTB-PBM-3.ssd")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode != 0
    assert "fmi2SetReal: spring = -5 is out of range [1000, 1000000000]" in done.stdout + done.stderr


def test_make_fmu_builds_the_system_and_every_package_is_readable_by_all(system):
    """The target fmus (make fmu, make demo): the FMUs, the SSP with its per-case packages and the
    container, each world-readable and no temporary file left beside them."""
    from harness.paper.cases import CASES as TABLE_1
    names = ["TelescopicBeam.fmu", "TelescopicBeam-fmi3.fmu", "TruckChassis.fmu", "DriveProfile.fmu",
             "InspectionVehicle.ssp", "InspectionVehicle.fmu"]
    paths = [BUILD / n for n in names] + [CASES_DIR / f"{c.name}.ssp" for c in TABLE_1]
    for path in paths:
        assert path.is_file(), path
        assert stat.S_IMODE(os.stat(path).st_mode) & 0o444 == 0o444, path
    assert not [p for p in os.listdir(BUILD) if p.endswith(".tmp")]
    assert not [p for p in os.listdir(CASES_DIR) if not p.endswith(".ssp")]


def test_each_case_package_runs_that_case_as_its_system_structure(system):
    """OMSimulator's command line runs SystemStructure.ssd: a case's own package holds that case's
    variant under that name, with the sets it binds and the three FMUs."""
    with zipfile.ZipFile(system) as z:
        variant = z.read("MOTB-PBM-3.ssd")
    with zipfile.ZipFile(CASES_DIR / "MOTB-PBM-3.ssp") as z:
        names = set(z.namelist())
        assert z.read("SystemStructure.ssd") == variant
    assert names == {"SystemStructure.ssd", "resources/MOTB-PBM-3.ssv", "resources/TruckChassis.fmu",
                     "resources/TelescopicBeam.fmu", "resources/DriveProfile.fmu"} | \
        {f"resources/MOTB-PBM-3/{e}.ssv" for e in ("chassis", "boom", "drive")}
