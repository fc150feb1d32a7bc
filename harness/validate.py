"""The `validate` job: the FMU against the independent finite-element reference.

Every Table 1 case and a few extra runs that cross the joint x = L1 and drive
the telescopic beam onto its end stops are simulated twice, through the FMU
(fmpy, modal basis of stepped-beam eigenfunctions) and through
harness.reference.simulate_reference (C1 Hermite finite elements on a
stretching mesh), with the same drive values at the same communication points.
The FMU passes when its u_tip agrees with the reference to TOLERANCE over the
whole history (motion, ramp and settle) at its default n_modes.

A convergence study on one case shows how the difference falls as n_modes
grows (same dt in both, so only the spatial discretisations differ) and as
dt shrinks (FMU at communication step = dt against a reference at the
finest dt). The paper's claims are judged on the FMU's runs under
formulation 1 (consistent) and formulation 2 (as printed).
"""

import dataclasses
from dataclasses import dataclass, field
import multiprocessing
import os

import numpy as np

from harness.cases import CASES
from harness.claims import evaluate_claims
from harness.inputs import DEFAULT_RAMP, DEFAULT_SETTLE, communication_times, drive_table, sample_drives
from harness.inputs import plan_motion
from harness.metrics import figures_of_merit
from harness.simulate import COMMUNICATION_STEP, load_fmu, run_parameters, simulate_motion
from harness.table import plan_table

TOLERANCE = 0.5e-3  # m, on u_tip over the whole history (issue 3)

# Extra runs: (name, v_P, v_B, start, dest, tip0, what it exercises)
EXTRA_RUNS = (
    ("CROSS-OUT", 1.5, 0.5, 8.0, 13.0, 17.0, "mass crosses x = L1 outward while the beam extends"),
    ("CROSS-IN", -1.5, -0.5, 14.0, 8.0, 18.5, "mass crosses x = L1 inward while the beam retracts"),
    ("STOP-EXTEND", 1.5, 0.5, 2.0, 8.0, 19.0, "extension reaches the 20 m stop at t = 2 s, mid-motion"),
    ("STOP-RETRACT", -1.5, -0.5, 8.0, 2.0, 12.0, "retraction reaches L2e_min = 0.5 m at t = 1.6 s, mid-motion"),
)
EXTRA_SETTLE = 1.0  # s

# Convergence study
CONVERGENCE_CASE = "MOTB-PFM-2"
CONVERGENCE_SETTLE = 0.5  # s
CONVERGENCE_MODES = (2, 4, 6, 8, 10, 12)
CONVERGENCE_STEPS = (4e-3, 2e-3, 1e-3, 5e-4)
CONVERGENCE_REFERENCE_DT = 2.5e-4
CONVERGENCE_DT_MODES = 12


@dataclass
class Comparison:
    """FMU minus reference over one run."""
    name: str
    formulation: int
    max_du_tip: float       # m
    t_max_du_tip: float     # s
    max_du_static: float    # m
    max_dx_P: float         # m
    max_dL2e: float         # m
    samples: int

    @property
    def passed(self):
        return bool(self.max_du_tip <= TOLERANCE)


@dataclass
class Validation:
    fmu_path: str
    n_modes: int
    ramp: float
    settle: float
    comparisons: list = field(default_factory=list)       # Comparison, Table 1 and extra runs
    extra_descriptions: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)           # formulation -> case -> figures of merit
    claims: dict = field(default_factory=dict)            # formulation -> [ClaimResult]
    convergence_modes: list = field(default_factory=list)  # (n_modes, max |du_tip|)
    convergence_steps: list = field(default_factory=list)  # (dt, max |du_tip|)
    reference_settings: str = ""

    @property
    def passed(self):
        return all(c.passed for c in self.comparisons)


def _with_parameters(motion, **values):
    """The same motion with more FMU start values."""
    return dataclasses.replace(motion, parameters={**motion.parameters, **values})


def compare(name, formulation, fmu_series, ref_series):
    """Comparison of two series sampled at the same times."""
    t = np.asarray(fmu_series["time"])
    t_ref = np.asarray(ref_series["time"])
    if t.shape != t_ref.shape or np.max(np.abs(t - t_ref)) > 1e-9:
        raise ValueError(f"{name}: the FMU and the reference were sampled at different times")
    du = np.abs(np.asarray(fmu_series["u_tip"]) - np.asarray(ref_series["u_tip"]))
    k = int(np.argmax(du))

    def worst(key):
        return float(np.max(np.abs(np.asarray(fmu_series[key]) - np.asarray(ref_series[key]))))

    return Comparison(name, formulation, float(du[k]), float(t[k]), worst("u_static"),
                      worst("x_P"), worst("L2e"), len(t))


def reference_run(parameters, motion, step=COMMUNICATION_STEP, dt=None):
    """The reference solver on the drive values fmpy would set at each communication point."""
    from harness.reference import simulate_reference
    times = communication_times(motion, step)
    v_P, v_B = sample_drives(drive_table(motion), times)
    params = dict(parameters)
    params.update(motion.parameters)
    return simulate_reference(params, times, v_P, v_B, dt=dt)


def _job(args):
    """One run through both solvers (in a worker process): metrics of the FMU run and the comparison."""
    fmu_path, motion, formulation, with_reference = args
    fmu = load_fmu(fmu_path)
    motion = _with_parameters(motion, formulation=formulation)
    fmu_series = simulate_motion(fmu, motion)
    metrics = figures_of_merit(fmu_series, motion)
    comparison = None
    if with_reference:
        ref = reference_run(run_parameters(fmu, {}), motion)
        comparison = compare(motion.name, formulation, fmu_series, ref)
    return motion.name, formulation, metrics, comparison


def extra_motions(fmu, ramp):
    parameters = run_parameters(fmu, {})
    return [plan_motion(name, v_P, v_B, start, dest, tip0, parameters, ramp, EXTRA_SETTLE)
            for name, v_P, v_B, start, dest, tip0, _ in EXTRA_RUNS]


def _map(jobs, workers, progress, desc):
    from tqdm import tqdm
    if workers > 1:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            return list(tqdm(pool.imap(_job, jobs), total=len(jobs), desc=desc, unit="run",
                             disable=not progress))
    return [_job(j) for j in tqdm(jobs, desc=desc, unit="run", disable=not progress)]


def convergence(fmu, ramp):
    """max |u_tip FMU - u_tip reference| on CONVERGENCE_CASE as n_modes grows and as dt shrinks."""
    from harness.table import plan_case
    case = next(c for c in CASES if c.name == CONVERGENCE_CASE)
    base = run_parameters(fmu, {})
    motion = plan_case(case, base, ramp, CONVERGENCE_SETTLE)
    ref = reference_run(base, motion, COMMUNICATION_STEP)
    by_modes = []
    for n in CONVERGENCE_MODES:
        m = _with_parameters(motion, n_modes=n)
        by_modes.append((n, compare(case.name, 1, simulate_motion(fmu, m), ref).max_du_tip))
    fine = reference_run(base, motion, CONVERGENCE_REFERENCE_DT, dt=CONVERGENCE_REFERENCE_DT)
    fine_t = np.asarray(fine["time"])
    by_steps = []
    for dt in CONVERGENCE_STEPS:
        m = _with_parameters(motion, n_modes=CONVERGENCE_DT_MODES, dt=dt)
        s = simulate_motion(fmu, m, step=dt)
        # compare at the FMU's communication points, all of which are on the fine grid
        idx = np.rint(np.asarray(s["time"]) / CONVERGENCE_REFERENCE_DT).astype(int)
        assert np.max(np.abs(fine_t[idx] - s["time"])) < 1e-9
        du = np.abs(np.asarray(s["u_tip"]) - np.asarray(fine["u_tip"])[idx])
        by_steps.append((dt, float(du.max())))
    return by_modes, by_steps


def run_validation(fmu_path, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, workers=None, progress=True):
    """All comparisons, the claims under both formulations and the convergence study."""
    fmu = load_fmu(fmu_path)
    workers = workers or min(2, os.cpu_count() or 1)
    table = plan_table(fmu, ramp, settle)
    extras = extra_motions(fmu, ramp)
    jobs = [(fmu_path, m, 1, True) for m in table + extras]
    jobs += [(fmu_path, m, 2, True) for m in table]
    result = Validation(fmu_path, int(fmu.defaults["n_modes"]), ramp, settle)
    result.extra_descriptions = {r[0]: r[6] for r in EXTRA_RUNS}
    for name, formulation, metrics, comparison in _map(jobs, workers, progress, "validate"):
        result.metrics.setdefault(formulation, {})[name] = metrics
        if comparison is not None:
            result.comparisons.append(comparison)
    for formulation in (1, 2):
        table_metrics = {c.name: result.metrics[formulation][c.name] for c in CASES}
        result.claims[formulation] = evaluate_claims(table_metrics)
    result.convergence_modes, result.convergence_steps = convergence(fmu, ramp)
    return result
