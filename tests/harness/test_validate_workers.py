"""validate's runs give the same numbers whichever worker runs them and however
many there are: two short runs of its kinds (one as a Table 1 run, against the
reference and with its sample-and-hold run; one as an extra run, the mass
crossing x = L1 while the beam extends) made in this process one after the
other, and on a pool of two workers.

Bit for bit (repr of every float): each run is simulated whole in one process
from its own inputs, with the same FMU binary and the same libraries (the
workers are forks of this process), so nothing about the pool may change a
digit; the report's printed digits are a consequence."""

from harness.master.simulate import load_fmu, run_parameters
from harness.motion.profiles import plan_motion
from harness.paper import validate
from harness.workers import process_pool

# Short runs (the pool is under test, not the physics): (name, v_P, v_B, start, dest, tip0), ramp, settle
MOVE = ("MOVE", 1.5, 0.0, 8.0, 9.0, 18.5)
CROSS = ("CROSS", 1.5, 0.5, 10.0, 11.0, 17.0)
RAMP, SETTLE = 0.2, 0.2  # s


def test_validate_runs_are_the_same_on_one_worker_and_on_two(fmu_path):
    fmu = load_fmu(fmu_path)
    base = run_parameters(fmu, {})
    table, extra = (plan_motion(*run, base, RAMP, SETTLE) for run in (MOVE, CROSS))
    jobs = [(fmu_path, table, 1, "table", 1e-3), (fmu_path, extra, 1, "extra", 1e-3)]
    serial = [validate._job(j) for j in jobs]
    with process_pool(2) as pool:
        pooled = validate.run_jobs(pool, jobs)
    assert [o[:3] for o in pooled] == [("MOVE", 1, "table"), ("CROSS", 1, "extra")]
    assert serial[0][4] is not None and serial[0][5] is not None  # a comparison and the reference's metrics
    assert repr(pooled) == repr(serial)
