"""Benchmark of the sweep: runs per second serial (in this process)
and on a LocalCluster of two single-threaded workers, for a 400-run sweep
(20 x 20 over MOTB-PBM ranges of v_P and v_B), and the scaling efficiency
rate(2 workers) / (2 rate(serial)). The two-worker time includes starting the
cluster and shipping the FMU, as a user would see it.

    .venv/bin/python -m bench.bench_sweep [--n 20] [--out results/bench_sweep.md]
"""

import argparse
import os
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from harness.io import write_text  # noqa: E402
from harness.sweep.driver import run_sweep  # noqa: E402


def _cpu_seconds():
    # This process and its ended, waited-for children (the LocalCluster's
    # nannies, which wait for their workers): all the CPU a sweep costs.
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def timed_sweep(fmu, n, workers):
    with tempfile.TemporaryDirectory() as out:
        began, cpu = time.perf_counter(), _cpu_seconds()
        result = run_sweep(fmu, out, vP=f"-2:-0.5:{n}", vB=f"-0.5:0.5:{n}", assignments=["m_P=300"],
                           start=18.5, dest=15.5, tip0=18.5, workers=workers, progress=False, figures=False)
        elapsed, cpu = time.perf_counter() - began, _cpu_seconds() - cpu
    simulated = result["executed"]
    return simulated, len(result["rows"]), elapsed, cpu


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=os.path.join(ROOT, "build", "TelescopicBeam.fmu"))
    parser.add_argument("--n", type=int, default=20, help="points per axis (n x n runs)")
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "bench_sweep.md"))
    a = parser.parse_args(argv)
    lines = ["# Sweep benchmark", "",
             f"{a.n} x {a.n} runs, MOTB-PBM geometry (18.5 m -> 15.5 m, tip at 18.5 m), m_P = 300 kg, "
             f"v_P -2..-0.5 m/s, v_B -0.5..0.5 m/s; {os.cpu_count()} cores.", "",
             "| execution | runs simulated | wall time [s] | runs/s | CPU time [s] |",
             "| --- | ---: | ---: | ---: | ---: |"]
    load_before = os.getloadavg()[0]
    rates, cpus = {}, {}
    for label, workers in (("serial", 0), ("LocalCluster, 2 workers", 2)):
        simulated, total, elapsed, cpus[workers] = timed_sweep(a.fmu, a.n, workers)
        rates[workers] = simulated / elapsed
        lines.append(f"| {label} | {simulated} of {total} | {elapsed:.1f} | {rates[workers]:.2f} | "
                     f"{cpus[workers]:.1f} |")
        print(lines[-1], flush=True)
    efficiency = rates[2] / (2 * rates[0])
    lines += ["", f"Scaling efficiency on 2 workers: {100 * efficiency:.0f} % (target 85 %).", "",
              f"Load average (1 min) before: {load_before:.1f}, after: {os.getloadavg()[0]:.1f}. "
              f"Above about 0.5 the machine was shared and the rates and the efficiency are not "
              f"the sweep's own.", "",
              f"CPU time of the 2-worker sweep against the serial one: {cpus[2] / cpus[0]:.2f} "
              f"(cluster start-up, imports, shipping and scheduling); this does not depend on "
              f"the load, and on an idle machine the efficiency cannot exceed "
              f"{100 * cpus[0] / cpus[2]:.0f} %."]
    print(lines[-1])
    write_text(a.out, "\n".join(lines) + "\n")
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
