"""The reference solver of two source trees on the same runs, alternated in one run: CPU seconds
per reference run (harness.paper.validate.reference_run, what `validate` computes for every
comparison) at the FMU's parameters, and the largest difference of their outputs.

    .venv/bin/python -m bench.reference_speed BEFORE_TREE AFTER_TREE [--fmu build/TelescopicBeam.fmu]
                                              [--cases MOCB-PFM-2,MOTB-PBM-3] [--rounds 3]
                                              [--instructions 300]

A tree is a checkout of this project (git worktree add /tmp/before <commit>); each run is a fresh
`python` with that tree first on its path, pinned to one core with one BLAS thread, so that the
two differ only in the solver's code. --instructions N counts instead (callgrind) the instructions
per communication step of N steps of 1 ms at dt = 0.5 ms, the drives at speed, outputs at every step:
a count that does not move with the machine's load, as CPU seconds on a shared machine do.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from bench.machine import BENCH_CORE, load_average
from bench.stats import show, summarize

# One reference run in the tree on sys.path[0]: its CPU seconds, and its outputs in a .npz.
ONE_RUN = """
import json, sys, time
import numpy as np
from harness.master.simulate import load_fmu, run_parameters
from harness.paper import validate
fmu_path, name, out = sys.argv[1:4]
fmu = load_fmu(fmu_path)
motion = next(m for m in validate.plan_table(fmu, validate.DEFAULT_RAMP, validate.DEFAULT_SETTLE) if m.name == name)
start = time.process_time()
ref = validate.reference_run(run_parameters(fmu, {}), motion)
cpu = time.process_time() - start
np.savez(out, **{k: np.asarray(v, float) for k, v in ref.items()})
print(json.dumps({"cpu": cpu, "outputs": len(ref["time"])}))
"""

DEFAULT_CASES = ("MOCB-PFM-2", "MOTB-PBM-3")

# N communication steps of the reference alone (the instruction count's run): the mass and the
# extension moving, so that every step assembles at a new configuration.
STEPS_ONLY = """
import sys
from harness.reference import solver
p = solver.resolve_parameters({"dt": 5e-4, "n_modes": 9})
run = solver.start_run(None, -1.0, 0.3, p=p)
solver.outputs(run)
for _ in range(int(sys.argv[1])):
    solver.advance(run, 1e-3, -1.0, 0.3)
    solver.outputs(run)
"""


def instructions(tree, steps):
    """Instructions (callgrind) of STEPS_ONLY with `steps` steps in the tree."""
    env = tree_env(tree)
    done = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable,
                           "-c", STEPS_ONLY, str(steps)], capture_output=True, text=True, env=env,
                          cwd=os.path.abspath(tree))
    counts = [line.split()[-1] for line in done.stderr.splitlines() if "Collected" in line]
    if done.returncode != 0 or not counts:
        raise SystemExit(f"callgrind of the reference in {tree} failed: {done.stderr.strip()[-300:]}")
    return int(counts[-1])


def instructions_per_step(trees, steps):
    for tree in trees:
        per = (instructions(tree, steps) - instructions(tree, 0)) / steps
        print(f"{tree}: {per / 1e6:.2f} M instructions per communication step (two internal steps and the outputs)")


def tree_env(tree):
    """The environment of a run of `tree`'s code: it first on the path, one BLAS thread."""
    return dict(os.environ, PYTHONPATH=os.path.abspath(tree), OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")


def one_run(tree, fmu, case, out):
    env = tree_env(tree)
    command = ["taskset", "-c", str(BENCH_CORE), sys.executable, "-c", ONE_RUN, os.path.abspath(fmu), case, out]
    done = subprocess.run(command, capture_output=True, text=True, env=env, cwd=os.path.abspath(tree))
    if done.returncode != 0:
        raise SystemExit(f"the reference run of {case} in {tree} failed: {done.stderr.strip().splitlines()[-1]}")
    return json.loads(done.stdout.strip().splitlines()[-1])["cpu"]


def largest_difference(a, b):
    """{output: max |a - b| / max |a|} over the outputs of two runs."""
    worst = {}
    for key in a.files:
        scale = float(np.max(np.abs(a[key])))
        worst[key] = float(np.max(np.abs(a[key] - b[key]))) / scale if scale > 0 else float(np.max(np.abs(b[key])))
    return worst


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bench.reference_speed", description=__doc__.split("\n\n")[0])
    parser.add_argument("trees", nargs=2)
    parser.add_argument("--fmu", default="build/TelescopicBeam.fmu", help="the FMU whose parameters the runs take")
    parser.add_argument("--cases", default=",".join(DEFAULT_CASES), help="Table 1 cases, comma-separated")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--instructions", type=int, metavar="N", help="count instructions of N steps instead")
    a = parser.parse_args(argv)
    for tree in a.trees:
        if not os.path.isfile(os.path.join(tree, "harness", "reference", "solver.py")):
            raise SystemExit(f"{tree} is no checkout of this project (no harness/reference/solver.py)")
    if a.instructions:
        instructions_per_step(a.trees, a.instructions)
        return 0
    if not os.path.isfile(a.fmu):
        raise SystemExit(f"no FMU at {a.fmu}: build it with make fmu")
    cases = [c for c in a.cases.split(",") if c]
    load0 = load_average()[0]
    cpu = {(tree, case): [] for tree in a.trees for case in cases}
    with tempfile.TemporaryDirectory() as work:
        for k in range(a.rounds):
            for case in cases:
                for i, tree in enumerate(a.trees if k % 2 == 0 else reversed(a.trees)):
                    index = a.trees.index(tree)
                    cpu[(tree, case)].append(one_run(tree, a.fmu, case, os.path.join(work, f"{case}-{index}.npz")))
        print(f"reference runs at {a.fmu}'s parameters, {a.rounds} rounds alternated, one core; "
              f"load average {load0:.2f} -> {load_average()[0]:.2f}")
        for case in cases:
            before, after = (summarize(cpu[(tree, case)]) for tree in a.trees)
            print(f"{case}: CPU s per run {show(before, 2)} before, {show(after, 2)} after: "
                  f"{before.median / after.median:.2f} times")
            worst = largest_difference(*(np.load(os.path.join(work, f"{case}-{i}.npz")) for i in (0, 1)))
            moved = {key: d for key, d in worst.items() if d > 0}
            print("  largest difference, relative to the output's largest value: "
                  + (", ".join(f"{key} {d:.1e}" for key, d in sorted(moved.items())) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
