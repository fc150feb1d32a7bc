"""The benchmark sweep of bench.bench_sweep, serial in this process, today's FMU
against this one alternated in one run: runs per second of CPU time and the
largest change of any figure of merit between the two FMUs' rows.

    .venv/bin/python -m bench.sweep_rate BEFORE.fmu AFTER.fmu [--n 10] [--rounds 2]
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

from bench.bench_sweep import _cpu_seconds  # noqa: E402
from bench.stats import show, summarize  # noqa: E402
from harness.sweep.driver import run_sweep  # noqa: E402


def one_sweep(fmu, n):
    with tempfile.TemporaryDirectory() as out:
        cpu = _cpu_seconds()
        result = run_sweep(fmu, out, vP=f"-2:-0.5:{n}", vB=f"-0.5:0.5:{n}", assignments=["m_P=300"],
                           start=18.5, dest=15.5, tip0=18.5, workers=0, progress=False, figures=False)
        cpu = _cpu_seconds() - cpu
    return result["executed"] / cpu, result["rows"]


def largest_change(rows_a, rows_b):
    """{column: largest |a - b|} over the numeric columns of two sweeps' rows."""
    worst = {}
    for ra, rb in zip(rows_a, rows_b):
        for key, va in ra.items():
            vb = rb.get(key)
            if isinstance(va, float) and isinstance(vb, float) and math.isfinite(va) and math.isfinite(vb):
                worst[key] = max(worst.get(key, 0.0), abs(va - vb))
    return worst


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bench.sweep_rate", description=__doc__.split("\n\n")[0])
    parser.add_argument("fmus", nargs=2)
    parser.add_argument("--n", type=int, default=10, help="points per axis (n x n runs)")
    parser.add_argument("--rounds", type=int, default=2)
    a = parser.parse_args(argv)
    load0 = os.getloadavg()[0]
    rates = {p: [] for p in a.fmus}
    rows = {}
    for k in range(a.rounds):
        for path in (a.fmus if k % 2 == 0 else list(reversed(a.fmus))):
            rate, rows[path] = one_sweep(path, a.n)
            rates[path].append(rate)
            print(f"round {k}: {rate:.1f} runs per CPU second  {path}", flush=True)
    before, after = (summarize(rates[p]) for p in a.fmus)
    print(f"\n{a.n} x {a.n} runs serial, {a.rounds} rounds alternated; load average {load0:.2f} -> "
          f"{os.getloadavg()[0]:.2f}")
    print(f"runs per CPU second: today's {show(before)}, this {show(after)}, ratio {after.median / before.median:.2f}")
    for key, d in sorted(largest_change(rows[a.fmus[0]], rows[a.fmus[1]]).items()):
        print(f"  largest change of {key}: {d:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
