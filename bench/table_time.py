"""Wall time of the whole Table 1 (14 cases with their ramp and settle windows).

Two ways:
- the command line `python -m harness table --out TMP`, as `make demo` runs it
  (interpreter start, imports, the harness's worker pool, CSV writing), at the
  harness's default communication step (1 ms);
- the harness's Python API in one process, one case after the other
  (plan_table + simulate_motion) at 10 ms communication steps: the fmpy runs
  alone, which is what the 2 s target for Table 1 is about. (The same at 1 ms
  would repeat the CLI's figure less its ~1 s of start-up and CSV writing,
  and cost another minute of `make bench`.)
Everything is pinned to the benchmark core, so the CLI's two workers share it.
"""

from dataclasses import dataclass
import os
import resource
import subprocess
import sys
import tempfile
import time

from bench.machine import BENCH_CORE
from bench.native import BenchError
from bench.stats import summarize

API_STEPS = (1e-2,)
REPS = 5


@dataclass
class TableTime:
    how: str
    step: float
    wall_s: object  # Summary
    cpu_s: object


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def time_cli(root, fmu, reps=REPS):
    walls, cpus = [], []
    env = dict(os.environ)
    for _ in range(reps):
        with tempfile.TemporaryDirectory(prefix="bench-table-") as out:
            command = ["taskset", "-c", str(BENCH_CORE), sys.executable, "-m", "harness", "table",
                       "--fmu", fmu, "--out", out]
            c0, t0 = _children_cpu(), time.perf_counter()
            done = subprocess.run(command, cwd=root, env=env, capture_output=True, text=True)
            walls.append(time.perf_counter() - t0)
            cpus.append(_children_cpu() - c0)
            if done.returncode != 0:
                raise BenchError(f"python -m harness table failed: {done.stderr.strip().splitlines()[-1:]}")
            written = [f for f in os.listdir(out) if f.endswith(".csv")]
            if len(written) != 14:
                raise BenchError(f"python -m harness table wrote {len(written)} CSVs, expected 14")
    return TableTime("CLI `python -m harness table`", 1e-3, summarize(walls), summarize(cpus))


def time_api(fmu_path, step, reps=REPS):
    from harness.master.simulate import load_fmu, simulate_motion
    from harness.paper.table import plan_table
    fmu = load_fmu(fmu_path)
    motions = plan_table(fmu)
    if len(motions) != 14:
        raise BenchError(f"the harness plans {len(motions)} Table 1 cases, expected 14")
    walls, cpus = [], []
    for _ in range(reps):
        c0, t0 = time.process_time(), time.perf_counter()
        for motion in motions:
            simulate_motion(fmu, motion, step=step)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return TableTime("harness API, serial, one process", step, summarize(walls), summarize(cpus))


def measure_all(root, fmu_path):
    results = [time_cli(root, fmu_path)]
    results += [time_api(fmu_path, step) for step in API_STEPS]
    return results
