"""Today's FMU against this one, in one run, interleaved round by round
(docs/performance.md#fast-start-and-fast-step): a second instance's
initialization at the defaults (a first instance of the same parameters held
alive), a first instance's, the instructions per internal step (callgrind,
bench.step_instructions) and the real-time factor at 1 ms communication steps
(bench.default_cost's case) at each FMU's defaults and at 8 modes and 0.5 ms, the defaults before
they became 9 modes: the step's own gain beside what the defaults spend of it.

    .venv/bin/python -m bench.fast_start BEFORE.fmu AFTER.fmu [--rounds 5] [--skip-instructions]
    .venv/bin/python -m bench.fast_start FMU FMU --second-boom three-stage

--second-boom runs the second FMU on a named boom (bench.step_instructions.boom_case): the cost of
more stages beside two, measured the same way in the same run.
"""

import argparse
import os
import subprocess
import sys
import tempfile

from bench import default_cost, native, step_instructions
from bench.fmu_snapshot import Snapshot
from bench.machine import BENCH_CORE, load_average
from bench.stats import show, summarize
from bench.step_cost import CASE, INPUTS, REPS, _specs
from harness.errors import HarnessError


# The defaults before they became 9 modes for the loads (docs/model.md#defaults): both FMUs
# at one setting show the step's own gain.
EARLIER_DEFAULTS = {"n_modes": 8, "dt": 5e-4}


def init_round(driver, snapshot, second, reps=REPS, boom=None):
    """Initialization [ms, wall] of reps instances at the defaults; second: while a first one lives."""
    specs = _specs(snapshot, {**CASE, **(boom or {}), **INPUTS}) + [f"o:{snapshot.value_reference('u_tip')}"]
    command = ["taskset", "-c", str(BENCH_CORE), driver, snapshot.shared_library, snapshot.guid,
               snapshot.resources_uri, str(reps), "0.01", "0.01"] + specs
    env = dict(os.environ, STEP_COST_HOLD="1" if second else "0")
    done = subprocess.run(command, capture_output=True, text=True, check=True, env=env)
    return [int(line.split()[2]) * 1e-6 for line in done.stdout.splitlines() if line.startswith("run ")]


def measure(paths, rounds=5, instructions=True, second_boom=None):
    """{measure: {path: Summary of the round medians}} and the load averages at start and end; with
    second_boom the second of paths runs on that boom (the keys stay the paths: pass two names)."""
    booms = dict(zip(paths, [None, step_instructions.boom_case(second_boom) if second_boom else None]))
    load0 = load_average()[0]
    with tempfile.TemporaryDirectory() as work:
        driver = native.build_step_driver(os.path.join(work, "native"))
        snaps = [Snapshot(p.split("#")[0], os.path.join(work, f"fmu{i}")) for i, p in enumerate(paths)]
        rounds_of = {key: {p: [] for p in paths} for key in ("second", "first", "rtf", "rtf_before")}
        for k in range(rounds):
            order = list(zip(paths, snaps)) if k % 2 == 0 else list(reversed(list(zip(paths, snaps))))
            for path, snap in order:
                boom = booms[path]
                rounds_of["second"][path].append(summarize(init_round(driver, snap, True, boom=boom)).median)
                rounds_of["first"][path].append(summarize(init_round(driver, snap, False, boom=boom)).median)
                for key, setting in (("rtf", {}), ("rtf_before", EARLIER_DEFAULTS)):
                    _, cost = default_cost.one_round(driver, snap, boom={**(boom or {}), **setting})
                    per_ms = summarize(cost[0]).median  # ns of wall per simulated ms
                    rounds_of[key][path].append(1e6 / per_ms)
        result = {key: {p: summarize(v) for p, v in per.items()} for key, per in rounds_of.items()}
        if instructions:
            result["instructions"] = {
                p: step_instructions.per_step(driver, s, 8, 1.0, booms[p]) for p, s in zip(paths, snaps)}
    return result, (load0, load_average()[0])


def table(result, paths, loads, names=("today's FMU", "this FMU")):
    lines = ["| measure | " + " | ".join(names) + " |", "| --- | ---: | ---: |"]
    rows = [("second instance's initialization at the defaults [ms]", "second", 2),
            ("first instance's initialization at the defaults [ms]", "first", 1),
            ("real-time factor at the defaults, 1 ms communication steps", "rtf", 0),
            ("real-time factor at 8 modes, dt = 0.5 ms, 1 ms communication steps", "rtf_before", 0)]
    for label, key, digits in rows:
        lines.append(f"| {label} | " + " | ".join(show(result[key][p], digits) for p in paths) + " |")
    if "instructions" in result:
        lines.append("| instructions per internal step, 8 modes, dt = 1 ms, 1 s communication steps (callgrind) | " +
                     " | ".join(f"{result['instructions'][p]:.0f}" for p in paths) + " |")
    lines.append("")
    lines.append(f"Medians of the round medians (min-max over the rounds, n rounds), the FMUs alternated round "
                 f"by round; load average {loads[0]:.2f} at the start, {loads[1]:.2f} at the end.")
    return "\n".join(lines)


BEGIN = "<!-- begin fast start: `make bench BASELINE_FMU=...` writes this part -->"
END = "<!-- end fast start -->"


def render_into(doc, text):
    """Replaces the part of doc between BEGIN and END with text (atomically)."""
    from harness.io import write_text
    with open(doc, encoding="utf-8") as f:
        page = f.read()
    if BEGIN not in page or END not in page:
        raise ValueError(f"{doc} has no fast-start part ({BEGIN} ... {END})")
    head, rest = page.split(BEGIN, 1)
    write_text(doc, head + BEGIN + "\n" + text + "\n" + END + rest.split(END, 1)[1])


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bench.fast_start", description=__doc__.split("\n\n")[0])
    parser.add_argument("fmus", nargs=2, help="today's FMU and this one")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--skip-instructions", action="store_true", help="leave out callgrind (minutes)")
    parser.add_argument("--second-boom", default=None, help="run the second FMU on this named boom")
    a = parser.parse_args(argv)
    paths = list(a.fmus)
    if a.second_boom and paths[0] == paths[1]:
        paths[1] = paths[1] + "#" + a.second_boom  # two keys for the one file
    try:
        result, loads = measure(paths, a.rounds, not a.skip_instructions, a.second_boom)
    except (native.BenchError, subprocess.CalledProcessError, HarnessError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    names = ("two stages", a.second_boom) if a.second_boom else ("today's FMU", "this FMU")
    print(table(result, paths, loads, names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
