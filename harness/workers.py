"""How many runs go at once: one worker process per core this process may run
on, for the jobs that fan their runs out over a process pool (table, validate,
vehicle) and for the sweep's LocalCluster.

Each run is simulated whole in one process from its own inputs, so which
worker runs it, and how many there are, changes when its result arrives, not
what it is; the jobs put the results back in their own order.
"""

import multiprocessing
import os

from harness.errors import HarnessError


def default_workers():
    """The cores this process may use (its CPU affinity: a container's or a
    taskset's share, not the machine's count)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # no affinity on this platform
        return os.cpu_count() or 1


def start_method():
    """How worker processes start: forked where the platform can (they inherit the loaded modules),
    spawned where it cannot (Windows), which imports the harness again in each worker."""
    return "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"


def process_pool(workers=None, method=None):
    """A pool of `workers` processes (None: one per core; 0: the runs in
    this process, one after the other, as the sweep's and the planner's
    --workers 0 do), started by `method` (None: start_method())."""
    if workers is None:
        workers = default_workers()
    if workers < 0:
        raise HarnessError(f"--workers must be 0 (serial) or more, got {workers}")
    if workers == 0:
        return SerialPool()
    return multiprocessing.get_context(method or start_method()).Pool(workers)


class _Done:
    """What apply_async returns: the result, computed already."""

    def __init__(self, value):
        self._value = value

    def get(self, timeout=None):
        return self._value


class SerialPool:
    """The part of multiprocessing.Pool the jobs use, run in this process."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def imap(self, func, iterable):
        return map(func, iterable)

    imap_unordered = imap

    def apply_async(self, func, args=(), kwds=None):
        return _Done(func(*args, **(kwds or {})))
