"""The `plan` job: the fastest rest-to-rest profile that meets the limits, and
what it buys against the naive 0.2 s ramps.

Writes into the output directory:
- plan_drive_table.csv: time, v_P, v_B of the planned profile (piecewise
  linear: a controller replays it by linear interpolation);
- plan_comparison.png: drives, u_tip, u_dyn and a_tip against time, the
  planned profile against the naive ramps and the ramps of one period;
- plan_drive_forces.png: the drive forces F_drive_P, F_drive_B and their
  powers against time for the same three profiles (docs/model.md#axial-load);
- plan.json and plan.txt: the request, the chosen profile (shape, ramps in
  periods and seconds, the f1 each ramp is timed to) and the figures of merit;
- with robustness: plan_robustness.png and the curves in plan.json.
An infeasible request still writes its best profile; the command then says
which limit cannot be met and the best value any candidate reached, and
exits with 1.
"""

import json
import math
import os
import sys

from harness.errors import HarnessError
from harness.io import write_text
from harness.master.simulate import load_fmu, parse_assignments, run_parameters, simulate_motion
from harness.motion.ramps import SHAPES
from harness.motion.moves import TABLE_DTYPE
from harness.planning.evaluate import Evaluator
from harness.planning.plan import (DEFAULT_BUDGET, assess, make_problem, naive_candidate, plan,
                                   timed_candidate)
from harness.planning.problem import (DRIVE_LIMITS, VIBRATION_LIMITS, Limits, case_travel, check_limits,
                                      custom_travel, parse_range)

TABLE_CSV = "plan_drive_table.csv"
FIGURE = "plan_comparison.png"
ROBUSTNESS_FIGURE = "plan_robustness.png"
FORCES_FIGURE = "plan_drive_forces.png"
SUMMARY_JSON = "plan.json"
SUMMARY_TXT = "plan.txt"


def parse_shapes(text):
    shapes = tuple(s.strip() for s in str(text).split(",") if s.strip())
    if not shapes:
        raise HarnessError("--shapes needs at least one of " + ", ".join(SHAPES))
    for s in shapes:
        if s not in SHAPES:
            raise HarnessError(f"unknown ramp shape '{s}' in --shapes (known: {', '.join(SHAPES)})")
    return shapes


def limits_from_args(a):
    mm = lambda v: None if v is None else v * 1e-3
    limits = Limits(a.vP_max, a.vB_max, a.aP_max, a.aB_max, mm(a.residual), mm(a.motion_vibration), a.a_tip,
                    a.max_force_P, a.max_force_B)
    check_limits(limits)
    return limits


def build_problem(fmu, a, limits):
    from harness.motion.geometry import tip_position
    from harness.paper.cases import boom_parameters, case_by_name, case_set
    overrides = {**boom_parameters(fmu, a.boom), **parse_assignments(fmu, a.set)}
    parameters = run_parameters(fmu, overrides)
    m_P_range = parse_range(a.mP_range, "--mP-range") if a.mP_range else None
    if a.case:
        if any(v is not None for v in (a.start, a.dest, a.tip0, a.tip1)):
            raise HarnessError("give a case name or a custom motion (--start --dest --tip0 --tip1), not both")
        travel = case_travel(case_by_name(a.case, case_set(a.boom)), parameters, limits)
        name = a.case
    else:
        if a.dest is None:
            raise HarnessError("give a case name or a custom motion with at least --dest")
        start = parameters["xP0"] if a.start is None else a.start
        tip0 = tip_position(parameters, parameters["L2e0"]) if a.tip0 is None else a.tip0
        tip1 = tip0 if a.tip1 is None else a.tip1
        travel = custom_travel(start, a.dest, tip0, tip1, parameters, limits)
        name = "custom"
    return make_problem(name, fmu, travel, parameters, overrides, limits, m_P_range)


def final_tip(problem):
    """The tip at the end of the travel: L1 + L2e, the last stage's tip X_N with more stages
    (it moves (N - 1) times as far as L2e)."""
    from harness.motion.geometry import tip_position
    return tip_position(problem.geometry, problem.travel.L2e0 + problem.travel.D_B)


def _series(fmu, candidate):
    return simulate_motion(fmu, candidate.motion)


def _summary(problem, result, naive, timed, curves):
    def describe(c):
        return {"profile": c.spec.label(), "time_to_destination": c.time,
                "ramp_frequencies_Hz": {f"{d}_{w}": f for (d, w), f in sorted(c.frequencies.items())},
                "limited_values": c.values, "figures_of_merit": c.metrics}
    best = result.best
    out = {"request": {"name": problem.name, "start": problem.travel.start, "dest": problem.travel.dest,
                       "tip0": problem.travel.tip0, "tip1": final_tip(problem),
                       "D_P": problem.travel.D_P, "D_B": problem.travel.D_B,
                       "limits": vars(problem.limits), "m_P_values": list(problem.m_P_values),
                       "overrides": problem.overrides, "settle": problem.settle},
           "feasible": result.feasible,
           "shortfalls": [{"limit": n, "best_achievable": v, "limit_value": l} for n, v, l in result.shortfalls],
           "planned": describe(best), "naive": describe(naive), "one_period": describe(timed),
           "best_of_shape": {s: describe(c) for s, c in result.best_of_shape.items()},
           "runs": len(result.candidates)}
    if curves:
        out["robustness"] = {p: {s: pts for s, pts in v.items()} for p, v in curves.items()}
    return out


def _row(label, c):
    v, m = c.values, c.metrics
    return (f"{label:<12} {c.time:7.3f} s  after stop {v['u_dyn_p2p_settle'] * 1e3:8.3f} mm  "
            f"motion {v['u_dyn_p2p_motion'] * 1e3:8.3f} mm  peak a_tip {v['a_tip_peak']:6.3f} m/s^2  "
            f"drive accel {v['accel_P']:.3g} / {v['accel_B']:.3g} m/s^2  "
            f"drive force {v['F_drive_P_peak']:.0f} / {v['F_drive_B_peak']:.0f} N  "
            f"power {m['power_P_peak'] * 1e-3:.3g} / {m['power_B_peak'] * 1e-3:.3g} kW")


def shortfall_text(problem, result):
    names = {**VIBRATION_LIMITS, **DRIVE_LIMITS}
    parts = []
    for name, achievable, limit in result.shortfalls:
        _, what, unit, factor = names[name]
        parts.append(f"{what} <= {limit * factor:.4g} {unit} cannot be met; "
                     f"best achievable {achievable * factor:.4g} {unit}")
    return "; ".join(parts)


def plan_command(a):
    limits = limits_from_args(a)
    shapes = parse_shapes(a.shapes)
    if a.budget is not None and a.budget < 1:
        raise HarnessError(f"--budget must be a positive number of runs, got {a.budget}")
    if a.workers is not None and a.workers < 0:
        raise HarnessError(f"--workers must be 0 (serial) or more, got {a.workers}")
    fmu = load_fmu(a.fmu)
    if (limits.F_P is not None or limits.F_B is not None) and "F_drive_P" not in fmu.outputs:
        raise HarnessError(f"--max-force-P and --max-force-B need an FMU with the drive forces F_drive_P, "
                           f"F_drive_B; {fmu.path} has none")
    problem = build_problem(fmu, a, limits)
    curves = None
    with Evaluator(a.fmu, a.workers, a.scheduler) as evaluator:
        result = plan(problem, evaluator, shapes, a.budget or DEFAULT_BUDGET)
        naive, timed = naive_candidate(), timed_candidate(problem)
        assess(problem, evaluator, [naive, timed])
        if a.robustness:
            from harness.planning.robustness import robustness_curves
            profiles = {s: c.motion for s, c in result.best_of_shape.items()}
            curves = robustness_curves(profiles, problem.geometry, evaluator)
        runs = evaluator.runs
    best = result.best
    os.makedirs(a.out, exist_ok=True)
    paths = [_write_table(os.path.join(a.out, TABLE_CSV), best.motion)]
    from harness.planning.figures import draw_comparison, draw_drive_forces, draw_robustness
    runs_drawn = [("naive 0.2 s ramps", naive.motion, _series(fmu, naive)),
                  (f"planned ({best.spec.shape})", best.motion, _series(fmu, best)),
                  ("one-period linear ramps", timed.motion, _series(fmu, timed))]
    title = (f"{problem.name}: x_P {problem.travel.start:g} -> {problem.travel.dest:g} m, tip "
             f"{problem.travel.tip0:g} -> {final_tip(problem):g} m\nplanned: "
             f"{best.spec.label()}, {best.time:.3f} s")
    paths.append(draw_comparison(runs_drawn, os.path.join(a.out, FIGURE), title))
    paths.append(draw_drive_forces(runs_drawn, os.path.join(a.out, FORCES_FIGURE), title))
    if curves:
        paths.append(draw_robustness(curves, os.path.join(a.out, ROBUSTNESS_FIGURE),
                                     f"{problem.name}: residual of each shape's planned profile"))
    summary = _summary(problem, result, naive, timed, curves)
    write_text(os.path.join(a.out, SUMMARY_JSON), json.dumps(summary, indent=2, default=_json) + "\n")
    lines = [f"{problem.name}: {best.spec.label()} ({'meets the limits' if result.feasible else 'INFEASIBLE'}); "
             f"{len(result.candidates)} candidates, {runs} runs",
             _row("planned", best), _row("one period", timed), _row("naive 0.2 s", naive)]
    write_text(os.path.join(a.out, SUMMARY_TXT), "\n".join(lines) + "\n")
    paths += [os.path.join(a.out, SUMMARY_JSON), os.path.join(a.out, SUMMARY_TXT)]
    print("\n".join(paths + lines))
    if not result.feasible:
        print(f"error: infeasible: {shortfall_text(problem, result)} (best profile written to {a.out})",
              file=sys.stderr)
        return 1
    return 0


def _json(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def _write_table(path, motion):
    import numpy as np
    from harness.io import write_csv
    table = np.array([tuple(r) for r in motion.table], dtype=TABLE_DTYPE)
    write_csv(path, table)
    return path
