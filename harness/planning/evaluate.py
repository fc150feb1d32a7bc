"""Where the planner's simulations run: the sweep's machinery (harness.sweep.cluster),
on a LocalCluster of worker processes, an existing dask scheduler, or serially
in this process (workers = 0). Each worker keeps its FMU instance across runs.

One call runs a whole set of Motions (a grid, or a compass iteration's
neighbours) and returns their figures of merit in order; a run the FMU
refuses comes back as None with its error, so the search can rank it last.
"""

import contextlib

from harness.errors import HarnessError
from harness.sweep import cluster


class Evaluator:
    """Context manager: .run(motions) -> [(metrics dict or None, error or None)]."""

    def __init__(self, fmu_path, workers=None, scheduler=None):
        self.payload = cluster.fmu_payload(fmu_path)
        self.workers = workers
        self.scheduler = scheduler
        self.client = None
        self.runs = 0
        self._stack = contextlib.ExitStack()

    def __enter__(self):
        if self.workers != 0 or self.scheduler:
            self.client = self._stack.enter_context(cluster.dask_client(self.scheduler, self.workers))
        return self

    def __exit__(self, *exc):
        self._stack.close()
        return False

    def run(self, motions):
        if not motions:
            return []
        results = [None] * len(motions)
        items = list(enumerate(motions))
        # Longest first, one run per task: runs last about a second, far more
        # than a task's scheduling, and short tasks balance the end.
        items.sort(key=lambda item: -item[1].t_end)
        batches = cluster.batches_of(items, 1)

        def on_batch(rows):
            for index, metrics, error in rows:
                results[index] = (metrics, error)

        if self.client is None:
            cluster.run_serial(self.payload, batches, on_batch)
        else:
            cluster.run_dask(self.client, self.payload, batches, on_batch)
        self.runs += len(motions)
        if any(r is None for r in results):
            raise HarnessError("a planner run returned no result")
        return results
