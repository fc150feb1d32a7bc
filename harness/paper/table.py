"""The `table` job: the 14 cases of Table 1 through the FMU, one CSV each.

Beside the CSVs, table.json records each run's Motion (arrival time, ramp,
settle, the start values given to the FMU), which `figures` reads to mark the
windows. Every file is written atomically, so a failure part-way leaves the
cases already written complete and the others as they were.
"""

import json
import os

from harness.paper.cases import CASES
from harness.motion.profiles import DEFAULT_RAMP, DEFAULT_SETTLE, Motion, plan_motion
from harness.io import read_csv, write_csv, write_text
from harness.errors import HarnessError
from harness.workers import process_pool
from harness.master.simulate import COMMUNICATION_STEP, check_step, load_fmu, run_parameters, simulate_motion

MANIFEST = "table.json"


def plan_case(case, parameters, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, overrides=None, startup=0.0):
    """Motion of a Table 1 case under the run's parameters (FMU defaults + overrides)."""
    return plan_motion(case.name, case.v_P, case.v_B, case.z_P0, case.z_a, case.tip0,
                       parameters, ramp, settle, overrides, startup)


def plan_table(fmu, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, overrides=None, startup=0.0):
    overrides = dict(overrides or {})
    parameters = run_parameters(fmu, overrides)
    return [plan_case(c, parameters, ramp, settle, overrides, startup) for c in CASES]


def csv_path(out, name):
    return os.path.join(out, f"{name}.csv")


def _simulate_case(args):
    """One case in a worker process: simulate and write its CSV."""
    fmu_path, motion, out, step = args
    write_csv(csv_path(out, motion.name), simulate_motion(load_fmu(fmu_path), motion, step))
    return motion.name


def run_table(fmu_path, out, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, startup=0.0, progress=True,
              workers=None, step=COMMUNICATION_STEP, overrides=None):
    """Simulate the 14 cases and write out/<case>.csv (a row every `step` seconds) and out/table.json;
    overrides: parameter values over the FMU's defaults (plan_table)."""
    from tqdm import tqdm
    step = check_step(step)
    fmu = load_fmu(fmu_path)
    motions = plan_table(fmu, ramp, settle, overrides, startup)  # every plan checked before the first run
    jobs = [(fmu_path, m, out, step) for m in sorted(motions, key=lambda m: -m.t_end)]  # longest first
    with process_pool(workers) as pool:
        for _ in tqdm(pool.imap_unordered(_simulate_case, jobs), total=len(jobs), desc="Table 1",
                      unit="case", disable=not progress):
            pass
    manifest = {m.name: _motion_record(m) for m in motions}
    write_text(os.path.join(out, MANIFEST), json.dumps(manifest, indent=2) + "\n")
    return motions


def _motion_record(motion):
    return {k: getattr(motion, k) for k in Motion.__dataclass_fields__}


def load_table(out):
    """(motions, series) of every case, read back from out/; HarnessError when missing."""
    manifest_path = os.path.join(out, MANIFEST)
    if not os.path.isfile(manifest_path):
        raise HarnessError(f"no Table 1 results in {out} (run: python -m harness table --out {out})")
    with open(manifest_path, encoding="utf-8") as f:
        manifest = json.load(f)
    motions, series = [], {}
    for case in CASES:
        path = csv_path(out, case.name)
        if case.name not in manifest or not os.path.isfile(path):
            raise HarnessError(f"missing results of {case.name} in {out} (run the table job again)")
        motions.append(Motion(**manifest[case.name]))
        series[case.name] = read_csv(path)
    return motions, series
