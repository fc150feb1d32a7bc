"""--workers means the same in every command: None one process per core, 0 the
runs in this process one after the other, below 0 an error naming the value."""

import os

import pytest

from harness.errors import HarnessError
from harness.workers import SerialPool, process_pool


def _square(x):
    return x * x


def _pid(_):
    return os.getpid()


def test_zero_workers_run_in_this_process_in_order():
    with process_pool(0) as pool:
        assert isinstance(pool, SerialPool)
        assert list(pool.imap(_square, range(5))) == [0, 1, 4, 9, 16]
        assert set(pool.imap_unordered(_pid, range(3))) == {os.getpid()}
        assert pool.apply_async(_square, (7,)).get() == 49


def test_one_worker_is_another_process():
    with process_pool(1) as pool:
        assert set(pool.imap(_pid, range(2))) != {os.getpid()}


def test_negative_workers_are_refused():
    with pytest.raises(HarnessError, match="--workers must be 0 .* got -1"):
        process_pool(-1)


def test_spawned_workers_run_a_table_case_as_forked_ones_do(fmu_path, tmp_path):
    # Windows has no fork: its workers are spawned and import the harness again. A Table 1 case
    # run in a spawned worker writes the same CSV as in a forked one.
    from harness.master.simulate import load_fmu
    from harness.paper.table import _simulate_case, csv_path, plan_table
    from harness.workers import start_method
    assert start_method() == "fork"  # this platform; the spawn branch is what Windows takes
    motion = next(m for m in plan_table(load_fmu(fmu_path)) if m.name == "MOTB-PFM-2")
    written = {}
    for method in ("fork", "spawn"):
        out = tmp_path / method
        out.mkdir()
        with process_pool(1, method=method) as pool:
            assert pool.apply_async(_simulate_case, ((fmu_path, motion, str(out), 0.01),)).get() == motion.name
        written[method] = open(csv_path(str(out), motion.name), "rb").read()
    assert written["spawn"] == written["fork"]


def test_a_spawned_worker_importing_the_harness_main_does_not_run_the_command_line():
    # multiprocessing's spawn imports `python -m harness`'s main module as __mp_main__.
    import runpy
    runpy.run_module("harness", run_name="__mp_main__")  # returns: no command line, no exit
