"""What the communication step does to a sweep: the benchmark sweep of
bench_sweep (n x n runs over the MOTB-PBM example ranges, m_P = 300 kg) run
serially at each step, with its runs per second of wall and of CPU time (this
process only; the machine may be shared, CPU time is the figure that does not
depend on the load), and the largest change of every figure of merit against
the finest step over the runs that reach their destination.

    .venv/bin/python -m bench.step_study [--n 20] [--steps 1,2,5,10] [--out results/step_study.md]
"""

import argparse
import math
import os
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from harness.io import write_text  # noqa: E402
from harness.motion.metrics import METRICS  # noqa: E402
from harness.sweep.driver import OK, run_sweep  # noqa: E402

# The figures of merit compared, and the absolute change below which a change
# is not worth a digit of the report (SI units).
COMPARED = {"time_to_destination": 1e-4, "u_dyn_p2p_motion": 1e-6, "u_dyn_peak_motion": 1e-6,
            "u_dyn_p2p_settle": 1e-6, "u_dyn_peak_settle": 1e-6, "v_tip_rms_motion": 1e-6,
            "a_tip_peak_motion": 1e-4, "a_tip_peak_settle": 1e-4, "sag_end": 1e-6}


def timed_sweep(fmu, n, step):
    with tempfile.TemporaryDirectory() as out:
        wall, cpu = time.perf_counter(), time.process_time()
        result = run_sweep(fmu, out, vP=f"-2:-0.5:{n}", vB=f"-0.5:0.5:{n}", assignments=["m_P=300"],
                           start=18.5, dest=15.5, tip0=18.5, workers=0, progress=False, figures=False,
                           step=step)
        return result, time.perf_counter() - wall, time.process_time() - cpu


def largest_change(rows, base_rows, key, with_end_stop=True):
    """(largest |change|, the same relative to the finest step's value) over the
    runs ok in both (and, unless with_end_stop, that reach no end stop)."""
    worst = (0.0, 0.0)
    for r, b in zip(rows, base_rows):
        if r["status"] != OK or b["status"] != OK or not math.isfinite(b[key]):
            continue
        if not with_end_stop and (r["end_stop"] or b["end_stop"]):
            continue
        change = abs(r[key] - b[key])
        relative = change / abs(b[key]) if b[key] else 0.0
        if change > worst[0]:
            worst = (change, relative)
    return worst


def study(fmu, n, steps):
    """{step: (result, wall, cpu)} for each step, the finest first."""
    return {step: timed_sweep(fmu, n, step) for step in sorted(steps)}


def render(n, measured):
    steps = sorted(measured)
    base = measured[steps[0]][0]["rows"]
    lines = [f"{n} x {n} runs (bench_sweep's sweep), serial in one process, {os.cpu_count()} cores; "
             f"load average (1 min) at the end {os.getloadavg()[0]:.1f}.", "",
             "| step [ms] | runs | wall [s] | CPU [s] | runs/s (wall) | runs/s per core (CPU) |",
             "| ---: | ---: | ---: | ---: | ---: | ---: |"]
    for step in steps:
        result, wall, cpu = measured[step]
        runs = result["executed"]
        lines.append(f"| {step * 1e3:g} | {runs} | {wall:.1f} | {cpu:.1f} | {runs / wall:.1f} | {runs / cpu:.1f} |")
    units = {k: (unit, factor) for k, _, unit, factor in METRICS}
    for with_end_stop, which in ((False, "the runs that reach their destination without an end stop"),
                                 (True, "all the runs that reach their destination, end stops included")):
        count = sum(1 for b in base if b["status"] == OK and (with_end_stop or not b["end_stop"]))
        lines += ["", f"Largest change of each figure of merit against {steps[0] * 1e3:g} ms over {which} "
                  f"({count} runs; absolute, and relative to the value at the finest step):", "",
                  "| figure of merit | " + " | ".join(f"{s * 1e3:g} ms" for s in steps[1:]) + " |",
                  "| --- |" + " ---: |" * (len(steps) - 1)]
        for key in COMPARED:
            unit, factor = units[key]
            cells = []
            for step in steps[1:]:
                change, relative = largest_change(measured[step][0]["rows"], base, key, with_end_stop)
                cells.append(f"{change * factor:.3g} {unit} ({100 * relative:.1f} %)")
            lines.append(f"| {key} | " + " | ".join(cells) + " |")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=os.path.join(ROOT, "build", "TelescopicBeam.fmu"))
    parser.add_argument("--n", type=int, default=20, help="points per axis (n x n runs)")
    parser.add_argument("--steps", default="1,2,5,10", help="communication steps [ms]")
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "step_study.md"))
    a = parser.parse_args(argv)
    steps = [float(s) * 1e-3 for s in a.steps.split(",")]
    lines = ["# Communication step of a sweep", ""] + render(a.n, study(a.fmu, a.n, steps))
    text = "\n".join(lines) + "\n"
    write_text(a.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
