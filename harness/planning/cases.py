"""The `quiet` job: the 14 cases of Table 1 driven three ways, from rest to rest
over the same distances: the naive 0.2 s linear ramps, linear ramps of one
period of the local f1, and the planner's profile under the default limits.

Every case's start, destination and extension are Table 1's
(docs/model.md#table-1, the extension held 10 micrometres inside the 20 m end stop); the
cruise speeds are the case's. The planner searches the linear and the ZV
ramps with a small budget per case (CASE_BUDGET), enough to land near the
fastest quiet profile, not to polish it; `plan` with its default budget does
better on one case. Each row also holds the peak force and the peak power
of each drive (docs/model.md#axial-load). Writes quiet/quiet.csv, quiet/quiet.json and the
comparison figure quiet/quiet_cases.png.
"""

import csv
import io
import json
import os

from harness.io import write_text
from harness.master.simulate import load_fmu, run_parameters
from harness.paper.cases import boom_parameters, case_set
from harness.planning.evaluate import Evaluator
from harness.planning.plan import assess, make_problem, naive_candidate, plan, timed_candidate
from harness.planning.problem import Limits, case_travel
from harness.motion.metrics import DRIVE_METRICS

# The drives' peak forces and powers of the nominal run (docs/model.md#axial-load).
DRIVE_KEYS = tuple(key for key, *_ in DRIVE_METRICS)

QUIET_DIR = "quiet"
QUIET_CSV = "quiet.csv"
QUIET_JSON = "quiet.json"
QUIET_FIGURE = "quiet_cases.png"
CASE_SHAPES = ("linear", "zv")
CASE_BUDGET = 12
VARIANTS = ("naive", "one period", "planned")
COLUMNS = ("case", "v_P", "v_B", "variant", "profile", "feasible", "time_to_destination", "u_dyn_p2p_motion",
           "u_dyn_p2p_settle", "a_tip_peak", "accel_P", "accel_B") + DRIVE_KEYS


def _row(case, variant, c, feasible):
    v = c.values
    return {"case": case.name, "v_P": case.v_P, "v_B": case.v_B, "variant": variant,
            "profile": c.spec.label(), "feasible": int(bool(feasible)), "time_to_destination": c.time,
            "u_dyn_p2p_motion": v["u_dyn_p2p_motion"], "u_dyn_p2p_settle": v["u_dyn_p2p_settle"],
            "a_tip_peak": v["a_tip_peak"], "accel_P": v["accel_P"], "accel_B": v["accel_B"],
            **{key: c.metrics.get(key, float("nan")) for key in DRIVE_KEYS}}


def quiet_folder(boom="paper"):
    """Where `quiet` writes: quiet/ for Table 1 (which the report reads), quiet-<boom>/ for another set."""
    return QUIET_DIR if boom == "paper" else f"{QUIET_DIR}-{boom}"


def run_quiet_cases(fmu_path, out, workers=None, scheduler=None, budget=CASE_BUDGET, shapes=CASE_SHAPES,
                    limits=None, progress=True, boom="paper"):
    """Simulate the three variants of every case of the boom's scenario set (Table 1 for
    "paper", harness.paper.cases.CASE_SETS); returns the rows."""
    from tqdm import tqdm
    limits = limits or Limits()
    fmu = load_fmu(fmu_path)
    cases = case_set(boom)
    overrides = boom_parameters(fmu, boom)
    parameters = run_parameters(fmu, overrides)
    problems = [make_problem(c.name, fmu, case_travel(c, parameters, limits), parameters, overrides, limits)
                for c in cases]
    rows = []
    with Evaluator(fmu_path, workers, scheduler) as evaluator:
        for case, problem in tqdm(list(zip(cases, problems)), desc="quiet cases", unit="case",
                                  disable=not progress):
            naive, timed = naive_candidate(), timed_candidate(problem)
            assess(problem, evaluator, [naive, timed])
            result = plan(problem, evaluator, shapes, budget)
            rows += [_row(case, "naive", naive, not naive.violations(limits)),
                     _row(case, "one period", timed, not timed.violations(limits)),
                     _row(case, "planned", result.best, result.feasible)]
        runs = evaluator.runs
    folder = os.path.join(out, quiet_folder(boom))
    write_text(os.path.join(folder, QUIET_CSV), format_rows(rows))
    write_text(os.path.join(folder, QUIET_JSON),
               json.dumps({"limits": vars(limits), "shapes": list(shapes), "budget": budget, "runs": runs,
                           "boom": boom}, indent=2) + "\n")
    from harness.planning.figures import draw_cases
    draw_cases(rows, os.path.join(folder, QUIET_FIGURE), "Table 1" if boom == "paper" else f"The {boom} cases")
    return rows


def format_rows(rows):
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    return buffer.getvalue()


def read_quiet(out):
    """(rows, settings) from out/quiet, or (None, None) when the job has not run."""
    folder = os.path.join(out, QUIET_DIR)
    path = os.path.join(folder, QUIET_CSV)
    if not os.path.isfile(path):
        return None, None
    with open(path, newline="", encoding="utf-8") as f:
        rows = []
        for raw in csv.DictReader(f):
            rows.append({k: (v if k in ("case", "variant", "profile") else float(v)) for k, v in raw.items()})
    settings = {}
    if os.path.isfile(os.path.join(folder, QUIET_JSON)):
        with open(os.path.join(folder, QUIET_JSON), encoding="utf-8") as f:
            settings = json.load(f)
    return rows, settings
