"""`python -m bench`: build the native parts, run every benchmark on one core,
write results/bench.md, append a row to bench/history.csv and render the
history into docs/performance.md (each file atomically).

    python -m bench [--fmu build/TelescopicBeam.fmu] [--out results/bench.md]
                    [--history bench/history.csv] [--doc docs/performance.md] [--skip-sweep]
                    [--skip-long-runs]

A benchmark that fails is reported in bench.md and on stderr, the others
still run, and the exit status is 1.
"""

import argparse
import datetime
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from bench import (fast_start, fmpy_rtf, history, long_runs, machine, native, reference_ratio, step_cost,  # noqa: E402
                   sweep_scaling, table_time)
from harness.io import write_text  # noqa: E402
from bench.fmu_snapshot import Snapshot  # noqa: E402
from bench.native import BenchError  # noqa: E402
from bench.report import render  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bench", description="The FMU's and the harness's benchmarks.")
    parser.add_argument("--fmu", default=os.path.join(ROOT, "build", "TelescopicBeam.fmu"))
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "bench.md"))
    parser.add_argument("--history", default=os.path.join(ROOT, history.HISTORY),
                        help="one line per run is appended here (default bench/history.csv, kept in git)")
    parser.add_argument("--doc", default=os.path.join(ROOT, history.PERFORMANCE_DOC),
                        help="the page whose bench-history part is rewritten (default docs/performance.md)")
    parser.add_argument("--skip-sweep", action="store_true", help="leave out the sweep scaling (needs 2 cores)")
    parser.add_argument("--baseline", default=None,
                        help="an FMU to compare with in the same run (today's FMU before a change): a second "
                             "instance's initialization, the instructions per internal step and the real-time "
                             "factor at the defaults, each beside it, in bench.md and docs/performance.md")
    parser.add_argument("--skip-long-runs", action="store_true",
                        help="leave out the 12 h and 3 h runs of the FMU's clock (minutes)")
    a = parser.parse_args(argv)

    began = time.perf_counter()
    started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")
    load_start = machine.load_average()
    machine.pin_to_bench_core()
    results, failures = {}, []
    with tempfile.TemporaryDirectory(prefix="bench-") as work:
        try:
            snapshot = Snapshot(a.fmu, os.path.join(work, "fmu"))
            info = machine.describe(ROOT, snapshot.fmu)
            driver = native.build_step_driver(os.path.join(work, "native"))
            null_fmu = native.build_null_fmu(snapshot.fmu, os.path.join(work, "native"))
        except BenchError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 1

        def section(name, key, call):
            t0 = time.perf_counter()
            try:
                results[key] = call()
            except (BenchError, RuntimeError, OSError, ValueError) as exc:
                failures.append((name, str(exc).splitlines()[0] if str(exc) else type(exc).__name__))
                print(f"bench: {name} FAILED: {exc}", file=sys.stderr, flush=True)
                return
            print(f"bench: {name} done in {time.perf_counter() - t0:.1f} s", flush=True)

        def steps():
            costs, direct = step_cost.measure_all(driver, snapshot)
            results["direct"] = direct
            return costs

        section("internal-step cost and initialization", "step_costs", steps)
        section("real-time factor through fmpy", "fmpy", lambda: fmpy_rtf.measure_all(snapshot, null_fmu))
        section("Table 1 wall time", "table", lambda: table_time.measure_all(ROOT, snapshot.fmu))
        section("reference solver at matched accuracy", "reference",
                lambda: reference_ratio.measure(snapshot, driver))
        if not a.skip_sweep:
            section("sweep scaling", "sweep", lambda: sweep_scaling.measure(ROOT, snapshot.fmu))
        if not a.skip_long_runs:
            section("hours-long runs with the master's points", "long_runs",
                    lambda: long_runs.measure_all(snapshot, os.path.join(work, "native")))

        if a.baseline:
            def compared():
                try:
                    result, loads = fast_start.measure([a.baseline, snapshot.fmu])
                except subprocess.CalledProcessError as exc:
                    raise BenchError(f"the step-cost driver failed: {exc.stderr.strip()[-300:]}") from None
                return fast_start.table(result, [a.baseline, snapshot.fmu], loads)
            section("against the baseline FMU", "fast_start", compared)

        load_end = machine.load_average()
        try:
            past = history.append(a.history, history.row_of(info, results, started, load_end[0]))
        except ValueError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 1
        text = render(info, results, failures, started, time.perf_counter() - began, load_start, load_end)
        text += "\n" + "\n".join(history.table_lines(past, root=ROOT, last=12,
                                                      heading="## The last runs, this one last"))
    if "fast_start" in results:
        stamp = f"`make bench` of {started} UTC, commit {info['commit']}, {info['cpu']}, {info['cores']} cores:"
        text += "\n\n## Against the baseline FMU\n\n" + results["fast_start"] + "\n"
        fast_start.render_into(a.doc, stamp + "\n\n" + results["fast_start"])
    write_text(a.out, text)
    history.render_into(a.doc, past, ROOT)
    print(a.out)
    print(a.history)
    print(a.doc)
    return 1 if failures else 0
