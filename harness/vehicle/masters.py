"""One Table 1 case of the vehicle in each standard master at one communication step
(docs/vehicle.md#the-masters-side-by-side):

- "harness": harness.vehicle.cosim, the harness's own exchange of the boom and chassis FMUs;
- "container (fmpy)": build/InspectionVehicle.fmu through fmpy's simulate_fmu, the case's
  system-level set as start values;
- "SSP (fmpy)": build/InspectionVehicle.ssp through fmpy's simulate_ssp with the case's set;
- "SSP (libcosim)": the case's variant <case>.ssd of the same package through libcosim
  (libcosimpy), which applies the component-level bindings itself.

Each gives the series of the SSP's results on the grid t_k = k H it reports: u_tip, the wheel
loads, W_min and the roll. fmpy's SSP rows hold the values at the end of the step that starts
at their time (docs/vehicle.md#the-masters-side-by-side): here they carry that end
time, so fmpy's series starts at t = H.
"""

from dataclasses import dataclass
import os
import shutil
import tempfile
import zipfile

import numpy as np

from harness.errors import HarnessError

MASTERS = ("harness", "container (fmpy)", "SSP (fmpy)", "SSP (libcosim)")
SERIES = {"u_tip": ("boom", "u_tip"), "W_far": ("chassis", "W_far"), "W_boom": ("chassis", "W_boom"),
          "W_min": ("chassis", "W_min"), "phi": ("chassis", "phi")}
NS_PER_S = 1_000_000_000


@dataclass
class MasterRun:
    master: str
    case: str
    step: float
    series: dict   # "time" and SERIES's names -> arrays


def _grid(step, t_end):
    return int(round(t_end / step))


def run_harness(boom_fmu, motion, step, t_end):
    from harness.vehicle.chassis import Chassis
    from harness.vehicle.cosim import cosimulate
    s = cosimulate(boom_fmu, motion, Chassis(), step=step, t_end=t_end).series
    series = {"time": s["time"], "u_tip": s["u_tip"], "W_far": s["wheel_far"], "W_boom": s["wheel_boom"],
              "W_min": np.minimum(s["wheel_far"], s["wheel_boom"]), "phi": s["phi"]}
    return MasterRun("harness", motion.name, step, series)


def case_start_values(ssp, case, container):
    """The case's system-level set as the container's start values: its parameters (the set's
    input start values are fmpy's SSP master's, the container connects those inputs itself)."""
    from fmpy import read_model_description
    from fmpy.ssp.ssd import read_ssv
    parameters = {v.name for v in read_model_description(container).modelVariables if v.causality == "parameter"}
    ps = read_ssv(ssp, resource=f"resources/{case}.ssv")
    return {p.name: int(p.value) if p.type == "Integer" else float(p.value) for p in ps.parameters
            if p.name in parameters}


def run_container(container, ssp, case, step, t_end):
    from fmpy import simulate_fmu
    r = simulate_fmu(container, start_values=case_start_values(ssp, case, container), stop_time=_grid(step, t_end) * step,
                     step_size=step, output_interval=step, output=[".".join(SERIES[n]) for n in SERIES])
    series = {"time": r["time"]}
    series.update({n: r[".".join(SERIES[n])] for n in SERIES})
    return MasterRun("container (fmpy)", case, step, series)


def run_fmpy_ssp(ssp, case, step, t_end):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    r = simulate_ssp(ssp, stop_time=_grid(step, t_end) * step - step / 2, step_size=step,
                     parameter_set=read_ssv(ssp, resource=f"resources/{case}.ssv"))
    series = {"time": r["time"] + step}   # row k: the values at t_k + H
    series.update({n: r[".".join(SERIES[n])] for n in SERIES})
    return MasterRun("SSP (fmpy)", case, step, series)


def _libcosim_samples(observer, slave, vr, n):
    """Samples of steps 0..n of one Real (libcosimpy 0.0.6 drops samples of step number 0
    unless they are the first of two asked for)."""
    _, _, first = observer.time_series_real_samples(slave, vr, from_step=0, sample_count=2)
    _, steps, rest = observer.time_series_real_samples(slave, vr, from_step=1, sample_count=n + 1)
    if len(rest) != n or list(steps) != list(range(1, n + 1)):
        raise HarnessError(f"libcosim recorded {len(rest)} of {n} steps")
    return np.asarray(first[:1] + list(rest), float)


def run_libcosim(ssp, case, step, t_end):
    """The case's variant <case>.ssd of the package, unzipped, in libcosim."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.WARNING)   # the FMUs' errors and warnings, not libcosim's trace
    n = _grid(step, t_end)
    folder = tempfile.mkdtemp(prefix="libcosim_")
    try:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(folder)
        ssd = os.path.join(folder, "SystemStructure.ssd" if case == "default" else f"{case}.ssd")
        execution = CosimExecution.from_ssp_file(ssd, step_size=int(round(step * NS_PER_S)))
        if execution is None:
            raise HarnessError(f"libcosim could not load {ssd}")
        observer = CosimObserver.create_time_series(buffer_size=n + 2)
        execution.add_observer(observer)
        index = {s.name.decode(): s.index for s in execution.slave_infos()}
        refs = {}
        for name, (element, variable) in SERIES.items():
            variables = {v.name.decode(): v.reference for v in execution.slave_variables(index[element])}
            refs[name] = (index[element], variables[variable])
            observer.start_time_series(index[element], variables[variable], CosimVariableType.REAL)
        if not execution.step(n):
            raise HarnessError(f"libcosim stopped before t = {n * step:g} s in {case}")
        series = {"time": np.arange(n + 1) * step}
        series.update({name: _libcosim_samples(observer, slave, vr, n) for name, (slave, vr) in refs.items()})
        del execution
        return MasterRun("SSP (libcosim)", case, step, series)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def run_masters(boom_fmu, ssp, container, motion, step, t_end):
    """The case `motion` in every master of MASTERS, in that order."""
    return [run_harness(boom_fmu, motion, step, t_end), run_container(container, ssp, motion.name, step, t_end),
            run_fmpy_ssp(ssp, motion.name, step, t_end), run_libcosim(ssp, motion.name, step, t_end)]


# --------------------------------------------------------------------- agreement
# Every master here exchanges explicitly at the communication step H: the harness and the container
# in one order (the chassis's turret motion answers the boom's loads of the same point), fmpy and
# libcosim in Jacobi order (it answers the loads of one step before), fmpy with every input at 0
# over its first step. Each order is first-order in H: a result y_X(H) = y + C_X H + O(H^2), y the
# coupled system's own. Run again at H / 2, y_X(H) - y_X(H / 2) = C_X H / 2 + O(H^2), so each
# master's own exchange error is e_X = 2 |y_X(H) - y_X(H / 2)| to first order (Richardson), and two
# masters agree within e_A + e_B. The same order gives the same numbers: the container is the
# harness to rounding, and its internal step is fixed at 1 ms, so its e is the harness's.
COMPARED = ("u_tip", "W_min")
SAME_ORDER = {"container (fmpy)": "harness"}


def on_grid(run, H, n):
    """The run's series at t = k H, k = 1..n (fmpy's SSP series starts at H)."""
    s = run.series
    first = int(round(s["time"][0] / run.step))
    stride = int(round(H / run.step))
    index = [k * stride - first for k in range(1, n + 1)]
    return {q: np.asarray(s[q])[index] for q in COMPARED}


def exchange_errors(runs, halves, H, n):
    """master -> {quantity: e_X}, the first-order exchange error over the run (module note above);
    halves: master -> its run at H / 2 (the container's is the harness's)."""
    errors = {}
    for run in runs:
        half = halves[SAME_ORDER.get(run.master, run.master)]
        a, b = on_grid(run, H, n), on_grid(half, H, n)
        errors[run.master] = {q: 2.0 * float(np.max(np.abs(a[q] - b[q]))) for q in COMPARED}
    return errors


def agreement(runs, halves, H, t_end):
    """One row per master: its W_min and final u_tip, its exchange error e, and its largest
    difference from the harness over the run with the tolerance e_master + e_harness."""
    n = int(round(t_end / H))
    errors = exchange_errors(runs, halves, H, n)
    reference = next(r for r in runs if r.master == "harness")
    ref = on_grid(reference, H, n)
    rows = []
    for run in runs:
        grid = on_grid(run, H, n)
        row = {"master": run.master, "case": run.case, "step": H, "W_min": float(np.min(run.series["W_min"])),
               "u_tip_end": float(run.series["u_tip"][-1]), "W_start": float(run.series["W_min"][0]),
               "start_time": float(run.series["time"][0])}
        for q in COMPARED:
            row[f"e_{q}"] = errors[run.master][q]
            row[f"d_{q}"] = float(np.max(np.abs(grid[q] - ref[q])))
            row[f"tol_{q}"] = errors[run.master][q] + errors["harness"][q] if run.master != "harness" else 0.0
        rows.append(row)
    return rows


def compare_masters(boom_fmu, ssp, container, motion, H):
    """Every master on `motion` over its whole run at H, and each order again at H / 2."""
    runs = run_masters(boom_fmu, ssp, container, motion, H, motion.t_end)
    halves = {"harness": run_harness(boom_fmu, motion, H / 2, motion.t_end),
              "SSP (fmpy)": run_fmpy_ssp(ssp, motion.name, H / 2, motion.t_end),
              "SSP (libcosim)": run_libcosim(ssp, motion.name, H / 2, motion.t_end)}
    return runs, agreement(runs, halves, H, motion.t_end)
