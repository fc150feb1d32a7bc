"""The FMU against the harness's Python reference solver on one case at
matched accuracy.

Case: MOTB-PFM-2 of Table 1 (drives at speed from t = 0, arrival at 1.5 s,
0.2 s ramp) cut to its motion window, t_end = 2.0 s (0.3 s of the settle).
Both solvers run with the same dt (1 ms) on the same 1 ms communication grid
with the same drive values.

Accuracy: each solver's max |u_tip - u_conv| over the window, u_conv being
the reference on a mesh of CONVERGED_ELEMENTS elements per beam (the same dt,
so this measures the space discretisation, modes or elements; the two solvers
share the time discretisation). For each solver the cheapest setting (fewest
elements, fewest modes) within TOLERANCE is chosen; a second, strict match
takes the cheapest FMU setting at least as accurate as the chosen reference
mesh. Time: the reference's simulate_reference call; the FMU once through
fmpy (simulate_motion, what the harness runs) and once as the model alone
(the dlopen driver: instantiate to the end of the last step).
"""

from dataclasses import dataclass
import time

import numpy as np

from bench import step_cost
from bench.native import BenchError
from bench.stats import summarize

CASE_NAME = "MOTB-PFM-2"
RAMP, SETTLE = 0.2, 0.3      # s: t_end = 1.5 + 0.2 + 0.3 = 2.0 s
STEP = 1e-3                  # s, communication step and dt of both solvers
CONVERGED_ELEMENTS = 40      # per beam; 20 and 40 differ by ~3e-8 m on this window
REFERENCE_ELEMENTS = (1, 2, 4, 10)
FMU_MODES = (2, 3, 4, 6, 8, 12)
TOLERANCE = 1e-4             # m on u_tip
REPS = 5


@dataclass
class Match:
    label: str
    elements: int
    reference_error: float
    n_modes: int
    fmu_error: float
    reference_s: object      # Summary (wall)
    reference_cpu_s: object
    fmu_fmpy_s: object
    fmu_fmpy_cpu_s: object
    fmu_model_s: object
    fmu_model_cpu_s: object
    fmu_steps_s: object      # the model's steps alone, without the initialization


@dataclass
class Accuracy:
    t_end: float
    reference_errors: dict   # elements -> m
    fmu_errors: dict         # n_modes -> m
    matches: list


def _motion(fmu):
    from harness.paper.cases import case_by_name
    from harness.master.simulate import run_parameters
    from harness.paper.table import plan_case
    parameters = run_parameters(fmu, {})
    motion = plan_case(case_by_name(CASE_NAME), parameters, RAMP, SETTLE)
    return parameters, motion


def _reference(parameters, motion, elements):
    from harness.motion.profiles import motion_profile
    from harness.reference.solver import simulate_reference
    # the exact drive profile the harness's master feeds the FMU
    p = motion_profile(motion, STEP)
    params = {**parameters, **motion.parameters, "dt": STEP}
    out = simulate_reference(params, p.times, p.values["v_P"], p.values["v_B"], n_elements=elements,
                             dv_P=p.slopes["v_P"], dv_B=p.slopes["v_B"])
    return {key: value[p.outputs] for key, value in out.items()}


def _fmu(fmu, motion, n_modes):
    import dataclasses
    from harness.master.simulate import simulate_motion
    run = dataclasses.replace(motion, parameters={**motion.parameters, "n_modes": n_modes, "dt": STEP})
    return simulate_motion(fmu, run, step=STEP)


def _error(series, converged):
    u, u_conv = np.asarray(series["u_tip"]), np.asarray(converged["u_tip"])
    if u.shape != u_conv.shape:
        raise BenchError("the FMU and the reference were sampled on different grids")
    return float(np.max(np.abs(u - u_conv)))


def _timed(call, reps=REPS):
    walls, cpus = [], []
    for _ in range(reps):
        c0, t0 = time.process_time(), time.perf_counter()
        call()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return summarize(walls), summarize(cpus)


def _cheapest(errors, tolerance):
    fits = [k for k in sorted(errors) if errors[k] <= tolerance]
    return fits[0] if fits else None


def measure(snapshot, driver):
    from harness.master.simulate import load_fmu
    fmu = load_fmu(snapshot.fmu)
    parameters, motion = _motion(fmu)
    converged = _reference(parameters, motion, CONVERGED_ELEMENTS)
    reference_errors = {e: _error(_reference(parameters, motion, e), converged) for e in REFERENCE_ELEMENTS}
    fmu_errors = {n: _error(_fmu(fmu, motion, n), converged) for n in FMU_MODES}
    elements = _cheapest(reference_errors, TOLERANCE)
    choices = []
    loose = _cheapest(fmu_errors, TOLERANCE)
    if elements is not None and loose is not None:
        choices.append((f"both within {TOLERANCE * 1e3:g} mm", elements, loose))
    strict = _cheapest(fmu_errors, reference_errors[elements]) if elements is not None else None
    if strict is not None and strict != loose:
        choices.append(("FMU at least as accurate as the reference", elements, strict))
    matches = []
    for label, e, n in choices:
        ref_wall, ref_cpu = _timed(lambda: _reference(parameters, motion, e))
        fmpy_wall, fmpy_cpu = _timed(lambda: _fmu(fmu, motion, n))
        model = step_cost.measure(driver, snapshot, n, t_end=motion.t_end, communication=1.0, reps=REPS)
        matches.append(Match(label, e, reference_errors[e], n, fmu_errors[n], ref_wall, ref_cpu,
                             fmpy_wall, fmpy_cpu, model.run_ms.scaled(1e-3), model.run_ms_cpu.scaled(1e-3),
                             model.ns_per_step.scaled(model.steps_per_run * 1e-9)))
    return Accuracy(motion.t_end, reference_errors, fmu_errors, matches)
