"""Two FMUs at their own defaults (n_modes, dt not set), alternated in rounds in one run:
initialization and the cost of one simulated millisecond at 1 ms communication steps (the
internal steps and the outputs of each communication point), and the real-time factor that
follows. For a change of the defaults, measured against the FMU from before it.

    .venv/bin/python -m bench.default_cost BEFORE.fmu AFTER.fmu [rounds [communication step, s]]

The case is step_cost's (MOTB-PFM-2 for 5 s)."""

import os
import subprocess
import sys
import tempfile

from bench import native
from bench.fmu_snapshot import Snapshot
from bench.machine import BENCH_CORE
from bench.stats import show, summarize
from bench.step_cost import CASE, INPUTS, REPS, T_END, _specs

COMMUNICATION = 1e-3  # s


def one_round(driver, snapshot, reps=REPS, communication=COMMUNICATION, boom=None):
    """(init ms, ns per simulated ms), each as (wall, CPU) lists over the repetitions; boom: parameter
    values over the case (bench.step_instructions.boom_case)."""
    values = {**CASE, **(boom or {}), **INPUTS}
    specs = _specs(snapshot, values) + [f"o:{snapshot.value_reference('u_tip')}"]
    command = ["taskset", "-c", str(BENCH_CORE), driver, snapshot.shared_library, snapshot.guid,
               snapshot.resources_uri, str(reps), repr(T_END), repr(communication)] + specs
    done = subprocess.run(command, capture_output=True, text=True, check=True)
    rows = [line.split() for line in done.stdout.splitlines() if line.startswith("run ")]
    per_ms = T_END / 1e-3
    init = ([int(r[2]) * 1e-6 for r in rows], [int(r[3]) * 1e-6 for r in rows])
    return init, ([int(r[4]) / per_ms for r in rows], [int(r[5]) / per_ms for r in rows])


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    paths, rounds = argv[:2], int(argv[2]) if len(argv) > 2 else 5
    communication = float(argv[3]) if len(argv) > 3 else COMMUNICATION
    with tempfile.TemporaryDirectory() as work:
        driver = native.build_step_driver(os.path.join(work, "native"))
        snaps = [Snapshot(p, os.path.join(work, f"fmu{i}")) for i, p in enumerate(paths)]
        init = {(p, k): [] for p in paths for k in (0, 1)}   # k: 0 wall, 1 CPU
        cost = {(p, k): [] for p in paths for k in (0, 1)}
        for k in range(rounds):
            for path, snap in (zip(paths, snaps) if k % 2 == 0 else reversed(list(zip(paths, snaps)))):
                i, c = one_round(driver, snap, communication=communication)
                for k in (0, 1):
                    init[path, k].append(summarize(i[k]).median)
                    cost[path, k].append(summarize(c[k]).median)
        load = os.getloadavg()[0]
        print(f"load average {load:.2f}; communication step {communication * 1e3:g} ms; {rounds} rounds of "
              f"{REPS} runs, medians per round")
        for path in paths:
            for k, clock in ((0, "wall"), (1, "CPU")):
                c, i = summarize(cost[path, k]), summarize(init[path, k])
                print(f"{os.path.basename(path)} ({clock}): ns per simulated ms {show(c, 0)} "
                      f"[rounds: {', '.join(f'{x:.0f}' for x in cost[path, k])}]; init ms {show(i, 1)} "
                      f"[rounds: {', '.join(f'{x:.1f}' for x in init[path, k])}]; "
                      f"real-time factor {1e6 / c.median:.0f} ({1e6 / c.high:.0f}-{1e6 / c.low:.0f})")


if __name__ == "__main__":
    main()
