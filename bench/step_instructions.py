"""Instructions per internal step of two FMUs, counted by valgrind's callgrind on
the step-cost driver (bench/step_cost.cpp, bench.step_cost's case and inputs).

On a machine shared with other jobs the wall and even the CPU time of a step
swing by tens of per cent from round to round, which hides a change of a few
per cent; the instruction count does not depend on the load. It is not the
time (cache misses and branch mispredictions are not counted), so it sits
beside bench.step_cost's timings, not in their place. Each FMU runs t_end and
2 t_end of simulated time: the difference over the internal steps between
them is the step's count without initialization.

    .venv/bin/python -m bench.step_instructions OLD.fmu NEW.fmu [--modes 8] [--communication 1.0]
    .venv/bin/python -m bench.step_instructions NEW.fmu NEW.fmu --second-boom three-stage

--second-boom runs the second FMU on a named boom of harness.paper.cases.BOOMS instead (the same
inputs, the mass started at the first joint): the cost of more stages beside two, in one run.
"""

import argparse
import os
import subprocess
import sys
import tempfile

from bench import step_cost
from bench.fmu_snapshot import Snapshot
from bench.native import BenchError, build_step_driver
from harness.errors import HarnessError

T_END = 1.0  # s


def boom_case(name):
    """The step-cost case on a named boom: its parameters, the mass at its first joint X_1 = L1 (as
    the two-stage case starts it at the paper's joint), its start extension."""
    from harness.paper.cases import boom_preset
    values = boom_preset(name)
    values["xP0"] = values.get("L1", step_cost.CASE["xP0"])
    return values


def _instructions(driver, snapshot, n_modes, t_end, communication, boom=None):
    values = {**step_cost.CASE, **(boom or {}), "n_modes": n_modes, "dt": step_cost.DT, "tabulate": 1,
              **step_cost.INPUTS}
    specs = step_cost._specs(snapshot, values) + [f"o:{snapshot.value_reference('u_tip')}"]
    command = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", driver, snapshot.shared_library,
               snapshot.guid, snapshot.resources_uri, "1", repr(t_end), repr(communication)] + specs
    try:
        done = subprocess.run(command, capture_output=True, text=True)
    except OSError as exc:
        raise BenchError(f"cannot run valgrind: {exc}") from None
    collected = [line for line in done.stderr.splitlines() if "Collected" in line]
    if done.returncode != 0 or not collected:
        raise BenchError(f"callgrind failed on {snapshot.fmu}: {done.stderr.strip()[-300:]}")
    return int(collected[0].split(":")[1].strip())


# The driver runs a warm-up run before its repetitions (bench/step_cost.cpp):
# with one repetition, each count covers two runs.
RUNS_PER_CALL = 2


def per_step(driver, snapshot, n_modes, communication, boom=None):
    steps = RUNS_PER_CALL * round(T_END / step_cost.DT)
    longer = _instructions(driver, snapshot, n_modes, 2 * T_END, communication, boom)
    return (longer - _instructions(driver, snapshot, n_modes, T_END, communication, boom)) / steps


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bench.step_instructions", description=__doc__.split("\n\n")[0])
    parser.add_argument("fmus", nargs=2, help="the FMU before and after a change")
    parser.add_argument("--modes", type=int, default=8)
    parser.add_argument("--communication", type=float, default=step_cost.COMMUNICATION, help="[s]")
    parser.add_argument("--second-boom", default=None, help="run the second FMU on this named boom")
    a = parser.parse_args(argv)
    try:
        with tempfile.TemporaryDirectory() as work:
            driver = build_step_driver(work)
            booms = [None, boom_case(a.second_boom) if a.second_boom else None]
            counts = [per_step(driver, Snapshot(path, os.path.join(work, str(k))), a.modes, a.communication, boom)
                      for k, (path, boom) in enumerate(zip(a.fmus, booms))]
    except (BenchError, HarnessError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    for path, count, name in zip(a.fmus, counts, ("", a.second_boom or "")):
        print(f"{count:9.0f} instructions per internal step  {path} {name}".rstrip())
    print(f"change {100 * (counts[1] / counts[0] - 1):+.2f} %  ({a.modes} modes, communication {a.communication:g} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
