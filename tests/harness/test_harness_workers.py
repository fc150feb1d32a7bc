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
