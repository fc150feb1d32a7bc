"""Sweeps through the FMU: the reused instance against fresh fmpy runs, the
closed-form times, and the same numbers serial, on a LocalCluster and through
a scheduler address; a dying worker; resuming an interrupted sweep."""

import math
import os
import socket
import subprocess
import sys
import time

import cloudpickle
import pytest

from harness.errors import HarnessError
from harness.motion.profiles import plan_motion
from harness.motion.metrics import figures_of_merit
from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.sweep.driver import ERROR, OK, UNREACHABLE, read_rows, run_sweep
from harness.sweep.cluster import fmu_payload, run_batch

# Workers import this module's batch functions by value, not from a path.
cloudpickle.register_pickle_by_value(sys.modules[__name__])

# MOTB-PBM geometry (Table 1), 1 m of travel and a short rest: fast runs.
GEOMETRY = dict(start=18.5, dest=17.5, tip0=18.5, settle=0.5)
GRID = dict(vP="-2,-1", vB="-0.5,0.5", assignments=["m_P=300"])


def sweep(fmu_path, out, **kw):
    args = dict(GEOMETRY, **GRID)
    args.update(kw)
    return run_sweep(fmu_path, str(out), progress=False, figures=False, **args)


def numbers(result):
    return [{k: v for k, v in r.items()} for r in result["rows"]]


@pytest.fixture(scope="module")
def serial(fmu_path, tmp_path_factory):
    return sweep(fmu_path, tmp_path_factory.mktemp("serial"), workers=0, batch=3)


def test_reused_instance_gives_the_numbers_of_fresh_fmpy_runs(fmu_path):
    # harness.master.simulate.simulate_motion instantiates the FMU afresh for each run;
    # the sweep's worker keeps one instance and resets it between runs (at the
    # default step and at a coarser one).
    fmu = load_fmu(fmu_path)
    motions = []
    for v_P, v_B, m_P in ((-2.0, -0.5, 300.0), (-0.6, 0.5, 400.0), (-1.0, 0.5, 250.0)):
        parameters = run_parameters(fmu, {"m_P": m_P})
        motions.append(plan_motion("r", v_P, v_B, 18.5, 17.5, 18.5, parameters, settle=0.5,
                                   overrides={"m_P": m_P}))
    digest, data = fmu_payload(fmu_path)
    for step in (1e-3, 5e-3):
        expected = [figures_of_merit(simulate_motion(fmu, m, step), m) for m in motions]
        for _ in range(2):  # the second pass starts from a used instance
            got = run_batch(digest, data, list(enumerate(motions)), step)
            assert [g[2] for g in got] == [None] * 3
            assert [g[1] for g in got] == expected


def test_times_against_closed_form_and_unreachable_is_a_row(fmu_path, tmp_path):
    result = sweep(fmu_path, tmp_path, vP="-2,-0.6,0", vB="-0.5,0,0.5", assignments=[], workers=0)
    rows = {(r["v_P"], r["v_B"]): r for r in result["rows"]}
    # On the telescopic beam the ground speed is v_P + v_B (docs/model.md#kinematics).
    assert rows[(-2.0, -0.5)]["time_to_destination"] == pytest.approx(1.0 / 2.5, abs=1e-9)
    # Arrival at 2/3 s falls between samples and the mass decelerates right after
    # it (the drives follow the ramp from its first instant), so the linear
    # interpolation of x_P between the two samples around it is late by at most
    # 2 a h^2 / (27 v): a = 1.5 / 0.2 m/s^2, h = 1 ms, v = 1.5 m/s.
    a, h, v = 1.5 / 0.2, 1e-3, 1.5
    assert rows[(-2.0, 0.5)]["time_to_destination"] == pytest.approx(1.0 / 1.5 + a * h * h / (27 * v),
                                                                      abs=a * h * h / (27 * v) + 1e-9)
    # -0.6 + 0.5: 0.1 m/s until the extension stops at L2e_max = 9.3 m after
    # (9.3 - 7.8) / 0.5 = 3 s, 0.3 m done; then 0.7 m at 0.6 m/s.
    stopped = rows[(-0.6, 0.5)]
    assert stopped["status"] == OK and stopped["end_stop"] == 1.0
    assert stopped["time_to_destination"] == pytest.approx(3.0 + 0.7 / 0.6, abs=2e-3)
    assert rows[(-2.0, 0.0)]["end_stop"] == 0.0
    # v_P = 0 and v_B = 0: the mass never moves; v_P = 0, v_B = 0.5 carries it outward.
    for key in ((0.0, 0.0), (0.0, 0.5)):
        assert rows[key]["status"] == UNREACHABLE
        assert "never reached" in rows[key]["error"]
        assert math.isnan(rows[key]["time_to_destination"])
    assert rows[(0.0, -0.5)]["time_to_destination"] == pytest.approx(2.0, abs=1e-9)
    _, written = read_rows(tmp_path / "sweep.csv")
    assert len(written) == 9 and {r["status"] for r in written} == {OK, UNREACHABLE}
    _, front = read_rows(tmp_path / "pareto.csv")
    assert front and all(r["status"] == OK for r in front)


def test_local_cluster_gives_the_serial_numbers(fmu_path, tmp_path, serial):
    local = sweep(fmu_path, tmp_path, workers=2, batch=1)
    assert numbers(local) == numbers(serial)
    assert local["front"] == serial["front"]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_scheduler_address_gives_the_serial_numbers(fmu_path, tmp_path, serial):
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    # Workers started elsewhere, without this repository on their path: the FMU
    # and the harness reach them through the scheduler only.
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    work = tmp_path / "workers"
    work.mkdir()
    procs = []
    try:
        procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                                       "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                                      cwd=work, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        for _ in range(2):
            procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address,
                                           "--host", "127.0.0.1", "--nthreads", "1", "--nworkers", "1",
                                           "--no-dashboard", "--local-directory", str(work)],
                                          cwd=work, env=env, stdout=subprocess.DEVNULL,
                                          stderr=subprocess.DEVNULL))
        from distributed import Client
        deadline = time.monotonic() + 30
        while True:
            try:
                with Client(address, timeout=2) as client:
                    client.wait_for_workers(2, timeout=30)
                break
            except (OSError, TimeoutError):
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.2)
        remote = sweep(fmu_path, tmp_path / "out", scheduler=address, batch=1)
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
    assert numbers(remote) == numbers(serial)


def crash_on_run_zero(digest, data, batch, step):
    """A batch function whose process dies on run 0, as a crashing FMU would."""
    if any(index == 0 for index, _ in batch):
        os._exit(3)
    return run_batch(digest, data, batch)


def test_dying_worker_loses_only_its_batch(fmu_path, tmp_path, serial):
    result = sweep(fmu_path, tmp_path, workers=2, batch=2, batch_function=crash_on_run_zero)
    rows = result["rows"]
    lost = [k for k, r in enumerate(rows) if r["status"] == ERROR]
    assert len(lost) == 2 and 0 in lost  # run 0 and its batch-mate
    assert all("worker died" in rows[k]["error"] for k in lost)
    assert all(math.isnan(rows[k]["time_to_destination"]) for k in lost)
    assert [r for k, r in enumerate(rows) if k not in lost] == \
        [r for k, r in enumerate(serial["rows"]) if k not in lost]
    _, written = read_rows(tmp_path / "sweep.csv")
    assert [r["status"] for r in written] == [r["status"] for r in rows]


class Interrupt:
    """Batch function that counts the runs it simulates and stops the sweep at
    the given call, as Ctrl-C would."""

    def __init__(self, stop_at=None):
        self.calls, self.runs, self.stop_at = 0, 0, stop_at

    def __call__(self, digest, data, batch, step):
        self.calls += 1
        if self.calls == self.stop_at:
            raise KeyboardInterrupt
        self.runs += len(batch)
        return run_batch(digest, data, batch, step)


def test_interrupted_sweep_resumes_from_the_rows_written(fmu_path, tmp_path, serial):
    first = Interrupt(stop_at=2)
    with pytest.raises(KeyboardInterrupt):
        sweep(fmu_path, tmp_path, workers=0, batch=1, batch_function=first)
    _, partial = read_rows(tmp_path / "sweep.csv")
    assert len(partial) == 1 and partial[0] in serial["rows"]
    second = Interrupt()
    resumed = sweep(fmu_path, tmp_path, workers=0, batch=1, batch_function=second)
    assert second.runs == 3 and resumed["executed"] == 3
    assert numbers(resumed) == numbers(serial)
    third = Interrupt()
    again = sweep(fmu_path, tmp_path, workers=0, batch=1, batch_function=third)
    assert third.runs == 0 and numbers(again) == numbers(serial)


def test_another_sweep_in_the_same_directory_is_refused(fmu_path, tmp_path, serial):
    sweep(fmu_path, tmp_path, workers=0, vP="-2", vB="0.5")
    before = (tmp_path / "sweep.csv").read_text()
    with pytest.raises(HarnessError, match="holds another sweep"):
        sweep(fmu_path, tmp_path, workers=0, vP="-2", vB="0.5", settle=0.4)
    with pytest.raises(HarnessError, match="step differs"):
        sweep(fmu_path, tmp_path, workers=0, vP="-2", vB="0.5", step=5e-3)
    with pytest.raises(HarnessError, match="outside this grid"):
        sweep(fmu_path, tmp_path, workers=0, vP="-1", vB="0.5")
    assert (tmp_path / "sweep.csv").read_text() == before
