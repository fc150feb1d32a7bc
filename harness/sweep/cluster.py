"""Where the runs of a sweep execute: in this process, on a LocalCluster, or on
an existing dask.distributed cluster given by its scheduler address.

The FMU travels as bytes (scattered once to every worker), so no shared file
system is assumed. Each worker process extracts it once and keeps ONE FMU
instance, reset with fmi2Reset between runs (instantiating the model and
building its L2e table is part of what a run costs). Runs are grouped into
batches, one task each, to amortise the scheduling overhead. A worker that
dies (a run that crashes the process) loses only the batch it was running:
its runs come back as error rows and the sweep goes on.

On the LocalCluster the scheduler holds every task back until a worker thread
is free (worker-saturation 1.0) and fails a task at the first death of its
worker (allowed-failures 0), so a death takes exactly the one running batch.
A cluster given by address keeps its own scheduler's settings.
"""

import atexit
import contextlib
import hashlib
import os
import shutil
import tempfile
import zipfile

from harness.errors import HarnessError
from harness.workers import default_workers
from harness.motion.metrics import METRIC_OUTPUTS, figures_of_merit
from harness.master.profile_master import instantiate, release
from harness.master.simulate import COMMUNICATION_STEP, load_fmu, simulate_motion

CONNECT_TIMEOUT = 5  # s, for a scheduler address

# Per process: digest -> _Worker. A worker process keeps its FMU across tasks.
_WORKERS = {}


class _Worker:
    """The FMU extracted in this process and its one reusable instance."""

    def __init__(self, digest, data):
        self.tempdir = tempfile.mkdtemp(prefix="tb-sweep-")
        atexit.register(shutil.rmtree, self.tempdir, True)
        path = os.path.join(self.tempdir, f"{digest[:16]}.fmu")
        with open(path, "wb") as f:
            f.write(data)
        self.fmu = load_fmu(path)
        self.instance = None
        self.fresh = False
        self.messages = []

    def _ready_instance(self):
        """The instance, reset to the Instantiated state (fmi2Reset) unless new."""
        if self.instance is None:
            self.instance = instantiate(self.fmu.unzipdir, self.fmu.model_description, self.messages)
        elif not self.fresh:
            self.instance.reset()
        self.fresh = False
        return self.instance

    def _discard_instance(self):
        # After a failed call the instance may be in the Error state, where only
        # fmi2FreeInstance is allowed: start the next run on a new one.
        if self.instance is not None:
            with contextlib.suppress(Exception):
                release(self.instance)
        self.instance = None

    def simulate(self, motion, step=COMMUNICATION_STEP):
        """Output series of one run, as harness.master.simulate.simulate_motion gives
        them (the same master, the same exact drive profile), on the reused instance:
        the outputs its figures of merit read (METRIC_OUTPUTS)."""
        self.messages.clear()
        try:
            instance = self._ready_instance()
            return simulate_motion(self.fmu, motion, step, instance=instance, messages=self.messages,
                                   outputs=METRIC_OUTPUTS)
        except HarnessError:
            self._discard_instance()
            raise


def _worker(digest, data):
    worker = _WORKERS.get(digest)
    if worker is None:
        worker = _WORKERS[digest] = _Worker(digest, data)
    return worker


def run_batch(digest, data, batch, step=COMMUNICATION_STEP):
    """Run [(index, Motion), ...] on this process's instance, outputs every `step` seconds.
    Returns [(index, metrics dict or None, error text or None), ...]: a run
    whose FMU call fails is an error row, the others of the batch go on."""
    worker = _worker(digest, data)
    results = []
    for index, motion in batch:
        try:
            series = worker.simulate(motion, step)
            results.append((index, figures_of_merit(series, motion), None))
        except HarnessError as exc:
            results.append((index, None, str(exc)))
    return results


def fmu_payload(path):
    """(sha256 hex digest, bytes) of the FMU file."""
    with open(path, "rb") as f:
        data = f.read()
    return hashlib.sha256(data).hexdigest(), data


def batches_of(items, size):
    return [items[k:k + size] for k in range(0, len(items), size)]


def default_batch_size(n_runs, n_workers):
    """About four batches per worker (for balance at the end), at most 20 runs each."""
    return max(1, min(20, -(-n_runs // max(1, 4 * n_workers))))


def run_serial(payload, batches, on_batch, batch_function=None, step=COMMUNICATION_STEP):
    """Every batch in this process, in order; on_batch(results) after each."""
    function = batch_function or run_batch
    digest, data = payload
    for batch in batches:
        on_batch(function(digest, data, batch, step))


@contextlib.contextmanager
def dask_client(scheduler=None, workers=None):
    """A connected distributed.Client: to `scheduler` if given, else to a new
    LocalCluster of `workers` single-threaded processes (default: one per core).
    Unreachable addresses and missing workers raise HarnessError."""
    import dask
    import logging
    from distributed import Client, LocalCluster
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            raise HarnessError(f"cannot reach the dask scheduler at {scheduler}: "
                               f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") from None
        try:
            client.wait_for_workers(1, timeout=CONNECT_TIMEOUT)
        except (TimeoutError, OSError):
            client.close()
            raise HarnessError(f"the dask scheduler at {scheduler} has no workers") from None
        # The harness's own code goes with the tasks too (no shared file system):
        # a zip of the package, put on the workers' sys.path.
        with tempfile.TemporaryDirectory() as tmp:
            client.upload_file(_package_zip(tmp), load=True)
    else:
        n = workers or default_workers()
        with dask.config.set({"distributed.scheduler.worker-saturation": 1.0,
                              "distributed.scheduler.allowed-failures": 0}):
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None, silence_logs=logging.CRITICAL)
        client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _package_zip(directory):
    import harness
    package = os.path.dirname(os.path.abspath(harness.__file__))
    path = os.path.join(directory, "harness.zip")
    with zipfile.ZipFile(path, "w") as z:
        for folder, dirs, files in os.walk(package):
            dirs[:] = sorted(d for d in dirs if d != "__pycache__")
            for name in sorted(files):
                if name.endswith(".py"):
                    full = os.path.join(folder, name)
                    z.write(full, os.path.join("harness", os.path.relpath(full, package)))
    return path


def worker_count(client):
    return max(1, sum(client.nthreads().values()))


def run_dask(client, payload, batches, on_batch, batch_function=None, step=COMMUNICATION_STEP):
    """Every batch as one task on the cluster; on_batch(results) as each ends.
    A batch whose task fails (its worker died) comes back as error rows."""
    from distributed import as_completed
    function = batch_function or run_batch
    digest, data = payload
    shipped = client.scatter(data, broadcast=True, hash=False)
    futures = {client.submit(function, digest, shipped, batch, step, pure=False, retries=0): batch
               for batch in batches}
    try:
        for future in as_completed(futures):
            batch = futures[future]
            if future.status == "finished":
                results = future.result()
            else:
                exc = future.exception()
                reason = f"worker died running this batch ({type(exc).__name__}: {exc})"
                results = [(index, None, reason.splitlines()[0]) for index, _ in batch]
            on_batch(results)
    finally:
        for future in futures:
            future.cancel()
