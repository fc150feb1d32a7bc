"""The `validate` job: the FMU against the independent finite-element reference.

Every Table 1 case and a few extra runs that cross the joint x = L1 and drive
the telescopic beam onto its end stops are simulated twice, through the FMU
(the harness's master, modal basis of stepped-beam eigenfunctions) and through
harness.reference.solver.simulate_reference (C1 Hermite finite elements on a
stretching mesh), both fed the drive table exactly (the same values and
slopes at the same communication points, harness.motion.profiles.exact_profile).
Each Table 1 run is also made with the FMU fed sample and hold (as fmpy's
input tables do), against the same exact reference: the difference on the
ramp is what a master that feeds the drives one step late costs.
The FMU passes when its u_tip agrees with the reference to TOLERANCE over the
whole history (motion, ramp and settle) at its default n_modes.

Formulation 2 (as printed) is checked on four cases with v_B != 0 (one per
figure; the formulations differ only in v_B terms).

Each Table 1 run that fails is repeated with both drives accelerating from
rest over STARTUP seconds (the start-up check, a diagnosis that does not count
towards the verdict). With the drives at speed at t = 0 the initial velocity
field depends on how each solver states it: the physical velocity is
u_t = U q' + v_B (dU/dL2e) q, and dU/dL2e belongs to the basis, so a rule
stated on q' alone (q'(0) = 0, the first reading of docs/model.md#time-integration) is a
different field in each basis. From rest the initial state is the same in
both, so the check separates a difference of initial condition from one of the
equations of motion.

The loads on the base, F_root and M_root (docs/model.md#base-coupling), are held
against the reference too, on every run, to LOAD_TOLERANCE. Base-motion runs
(group "base") put Table 1 drives on a moving base: a pitch oscillation near
the boom's first frequency (undamped and with zeta), a heave step, and a Table 1
case on a rocking base, the FMU at BASE_N_MODES (the heave step's long free
vibration needs more than the default modes for its loads; the study shows the
loads' convergence in n_modes beside). The reference's own convergence of the
loads in elements and dt on them is part of the study, and it is what
LOAD_TOLERANCE is chosen from.

A convergence study on one case shows how the difference falls as n_modes
grows (same dt in both, so only the spatial discretisations differ) and as dt
shrinks (FMU at communication step = dt against a reference at a finer dt).
The paper's claims are judged on the FMU's Table 1 runs under formulation 1
(consistent), formulation 2 (as printed) and formulation 1 with the drives
starting from rest.

With an FMU that takes n_stages, the three-stage set (the paper's 14 strategies
on the three-stage boom, docs/harness.md#three-stage-cases) runs too: all 14
through the FMU for the claims, three of them against the reference as well.
"""

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from harness.paper.cases import THREE_STAGE_CASES, boom_preset, case_by_name
from harness.paper.claims import evaluate_claims
import math

from harness.motion.base import AXIAL_INPUTS, BASE_INPUTS, HeaveStep, PitchOscillation
from harness.motion.profiles import DEFAULT_RAMP, DEFAULT_SETTLE, motion_profile
from harness.motion.profiles import communication_times, plan_motion
from harness.motion.metrics import figures_of_merit
from harness.master.simulate import COMMUNICATION_STEP, check_step, load_fmu, run_parameters, simulate_motion
from harness.paper.table import plan_case, plan_table
from harness.workers import process_pool

TOLERANCE = 0.5e-3  # m, on u_tip over the whole history

# The ramp window: from arrival to this long after the ramp ends, where the
# drives change and a master that feeds them late shows.
RAMP_AFTER = 0.05  # s

# The FMI 3.0 FMU wraps the same core, fed the same exact profile (through the
# intermediate update instead of input derivatives): its u_tip must be the FMI
# 2.0 FMU's to round-off.
STANDARDS_TOLERANCE = 1e-12  # m
# On the loads over the whole history, averaged over LOAD_WINDOW (a centred moving
# average: the band below about 1 / LOAD_WINDOW, which holds the chassis's and the
# boom's first modes). Unaveraged, the loads after an abrupt change of an input (the
# drives' deceleration ramps, an end stop) ring at frequencies that both solvers
# carry only as far as their modes and dt reach, so their raw maximum difference
# measures the truncation, not the boom; it is reported beside. The tolerance is
# chosen from the reference's own convergence of the averaged loads in elements:
# the two solvers are compared at the same dt with the same Newmark scheme, so
# their shared time-step error (the study's dt rows) is reported, not judged.
LOAD_WINDOW = 0.02                                   # s
LOAD_TOLERANCE = {"F_root": 25.0, "M_root": 250.0}   # N, N m
# N_root, F_drive_P, F_drive_B (docs/model.md#axial-load) are rigid-body balances of the
# drives' accelerations and the base's motion: the two solvers compute them from the same
# discrete kinematics (dx_P, dL2e), the FMU in one sum, the reference body by body, so
# they agree to rounding, velocity jumps included (both see the same jump / dt).
AXIAL_KEYS = ("N_root", "F_drive_P", "F_drive_B")
AXIAL_TOLERANCE = 1e-6                              # N

# Extra runs: (name, v_P, v_B, start, dest, tip0, what it exercises)
EXTRA_RUNS = (
    ("CROSS-OUT", 1.5, 0.5, 8.0, 13.0, 17.0, "mass crosses x = L1 outward while the beam extends"),
    ("CROSS-IN", -1.5, -0.5, 14.0, 8.0, 18.5, "mass crosses x = L1 inward while the beam retracts"),
    ("STOP-EXTEND", 1.5, 0.5, 2.0, 8.0, 19.0, "extension reaches the 20 m stop mid-motion"),
    ("STOP-RETRACT", -1.5, -0.5, 8.0, 2.0, 12.0, "retraction reaches L2e_min = 0.5 m mid-motion"),
)
EXTRA_SETTLE = 1.0  # s

# Base-motion runs: (name, Table 1 case whose drives run, base signal, zeta, what it exercises).
# "f1" stands for the first frequency of the case's start configuration (with the mass).
PITCH_AMPLITUDE = math.radians(0.05)  # rad
PITCH_FREQUENCY_RATIO = 0.9           # of f1
PITCH_RISE = 0.5                      # s
BASE_ZETA = 0.02
# The base-motion runs hold the FMU at this n_modes: after the heave step the undamped free
# vibration of modes 2-6 runs for seconds, and their frequencies (converging from above in the
# modes, lengthened by Newmark's dt) drift the loads apart over the settle window. Measured on
# HEAVE-STEP against the reference at the same dt, 20 ms averages: 134 N at 6 modes and 1 ms, 73 N
# at the defaults (8 modes, 0.5 ms), 15 N at 12 modes and 0.5 ms; the 2.5 Hz heave and the pitch
# of harness/paper/load_accuracy.py, which the defaults were chosen on, ring less. The report shows
# that convergence in n_modes (LOAD_MODES) beside the verdict.
BASE_N_MODES = 12
LOAD_MODES = (6, 8, 12, 16)
LOAD_MODES_RUN = "HEAVE-STEP"
BASE_RUNS = (
    ("PITCH-F1", "MOCB-PFM-1", "f1", 0.0, "base pitching near the first frequency while the mass moves"),
    ("PITCH-F1-ZETA", "MOCB-PFM-1", "f1", BASE_ZETA, f"the same with zeta = {BASE_ZETA:g}"),
    ("HEAVE-STEP", "MOCB-PFM-3", HeaveStep(2.0, 0.5), 0.0,
     "a heave acceleration step of 2 m/s2 at 0.5 s while mass and beam move"),
    ("ROCKING-MOTB-PBM-3", "MOTB-PBM-3", PitchOscillation(math.radians(0.5), 0.8, 0.3), 0.0,
     "Table 1 MOTB-PBM-3 on a base rocking 0.5 deg at 0.8 Hz"),
)
# The reference's convergence of the loads: as validated (10 + 10 elements, at the FMU's default
# dt = 0.5 ms) against a mesh twice and four times as fine and a dt half and a quarter as long,
# over a shorter settle
LOAD_CONVERGENCE_RUNS = ("PITCH-F1", "HEAVE-STEP")
LOAD_CONVERGENCE_DEFAULT = (10, 5e-4)
LOAD_CONVERGENCE_GRID = ((20, 5e-4), (40, 5e-4), (10, 2.5e-4), (10, 1.25e-4))
LOAD_CONVERGENCE_SETTLE = 1.0   # s

# Formulation 2 against the reference
PRINTED_CASES = ("MOCB-PFM-2", "MOCB-PBM-3", "MOTB-PFM-2", "MOTB-PBM-3")
PRINTED_SETTLE = 0.5    # s

# Start-up check of the failing runs (the worst few): drives from rest
STARTUP = 0.2           # s
STARTUP_SETTLE = 0.5    # s
STARTUP_RUNS = 6        # at most this many, to bound the time a failing validation takes

# Convergence study
CONVERGENCE_CASE = "MOTB-PFM-2"
CONVERGENCE_SETTLE = 0.5  # s
CONVERGENCE_MODES = (2, 4, 6, 8, 12)
CONVERGENCE_STEPS = (4e-3, 2e-3, 1e-3, 5e-4)
CONVERGENCE_REFERENCE_DT = 2.5e-4
CONVERGENCE_DT_MODES = 12

# The three-stage set (harness.paper.cases.THREE_STAGE_CASES, docs/model.md#more-stages) on the
# boom BOOMS["three-stage"]: all 14 through the FMU for the claims (group "three-stage-table", not
# compared), and THREE_STAGE_COMPARED against the reference (group "three-stage") over a shorter
# settle, to the same TOLERANCE, LOAD_TOLERANCE and AXIAL_TOLERANCE as Table 1. The compared three
# are chosen for what is new with a third stage, the mass on stage 3 (ground speed v_P + 2 v_B)
# while both stages move: both drives forward, both backward, and riding out with the extension
# from the joint X_2 (v_P = 0). The reference's runs are most of what the set adds to validate's
# time; 3S-MOCB-PFM-2 (the mass on the constant beam, both stages extending) agreed to 0.005 mm
# on u_tip when the set was made and costs as much as two of these, so it is not repeated.
THREE_STAGE_BOOM = "three-stage"
THREE_STAGE_COMPARED = ("3S-MOTB-PFM-2", "3S-MOTB-PBM-3", "3S-MOTB-PFM-4")
THREE_STAGE_SETTLE = 1.0  # s, of the compared runs (the claims' runs keep the validation's settle)

GROUPS = ("table", "extra", "printed", "base", "three-stage", "startup")  # the last diagnoses the others

# The claims are judged on the Table 1 runs of each variant: the FMU's, and the
# reference's own runs of the Table 1 comparisons (whether a verdict survives a
# change of solver).
CLAIM_VARIANTS = {
    "table": "formulation 1 (consistent)",
    "printed-table": "formulation 2 (as printed)",
    "from-rest": f"formulation 1, drives from rest over {STARTUP:g} s",
    "reference": "formulation 1, the FE reference instead of the FMU",
}


@dataclass
class Comparison:
    """FMU minus reference over one run."""
    name: str
    group: str              # one of GROUPS
    formulation: int
    max_du_tip: float       # m
    t_max_du_tip: float     # s
    max_du_static: float    # m
    max_dx_P: float         # m
    max_dL2e: float         # m
    v_tip0_fmu: float       # m/s, tip velocity at t = 0
    v_tip0_ref: float       # m/s
    max_du_ramp: float = float("nan")   # m, over the deceleration ramp (RAMP_WINDOW)
    held_du_ramp: float = float("nan")  # m, the same with the FMU fed sample and hold (Table 1 only)
    held_du_tip: float = float("nan")   # m, over the whole history, FMU fed sample and hold
    max_dF_root: float = math.nan   # N, loads averaged over LOAD_WINDOW
    max_dM_root: float = math.nan   # N m
    raw_dF_root: float = math.nan   # N, unaveraged
    raw_dM_root: float = math.nan   # N m
    range_F_root: float = math.nan  # N, the reference's F_root range over the run: what the loads do
    range_M_root: float = math.nan  # N m
    velocity_jump: bool = False     # a velocity jump within one internal step: loads shown, not judged
    max_daxial: float = math.nan    # N, largest of N_root, F_drive_P, F_drive_B (nan: an FMU without them)
    range_N_root: float = math.nan  # N, the reference's N_root range over the run
    max_dL3e: float = math.nan      # m, stage 3's exposed length (nan: a run or an FMU without it)
    stage_mismatches: int = -1      # samples where stage_P differs (-1: a run or an FMU without it)

    @property
    def loads_passed(self):
        """Within LOAD_TOLERANCE, or not judged: at an end stop a drive's velocity drops to 0
        within one internal step, and where the mass crosses x = L1 with v_B != 0 its ground speed
        jumps by v_B within one (docs/model.md#kinematics). There a_B or a = jump / dt, and the loads'
        spike (a u_x terms) scales with 1/dt in both solvers; only its impulse would converge."""
        if self.velocity_jump:
            return True
        return bool(self.max_dF_root <= LOAD_TOLERANCE["F_root"] and self.max_dM_root <= LOAD_TOLERANCE["M_root"])

    @property
    def passed(self):
        return bool(self.max_du_tip <= TOLERANCE) and self.loads_passed and self.axial_passed

    @property
    def axial_passed(self):
        """Within AXIAL_TOLERANCE; an FMU from before the axial outputs is not judged on them."""
        return bool(math.isnan(self.max_daxial) or self.max_daxial <= AXIAL_TOLERANCE)


@dataclass
class StandardsComparison:
    """FMI 3.0 FMU minus FMI 2.0 FMU over one Table 1 run."""
    name: str
    max_du_tip: float    # m
    t_max_du_tip: float  # s
    samples: int

    @property
    def passed(self):
        return bool(self.max_du_tip <= STANDARDS_TOLERANCE)


@dataclass
class Validation:
    fmu_path: str
    n_modes: int
    ramp: float
    settle: float
    step: float = COMMUNICATION_STEP                       # s, between outputs
    comparisons: list = field(default_factory=list)        # Comparison of every group
    extra_descriptions: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)            # CLAIM_VARIANTS key -> case -> figures of merit
    claims: dict = field(default_factory=dict)             # CLAIM_VARIANTS key -> [ClaimResult]
    convergence_modes: list = field(default_factory=list)  # (n_modes, max |du_tip|)
    convergence_steps: list = field(default_factory=list)  # (dt, max |du_tip|)
    fmu3_path: str = None
    standards: list = field(default_factory=list)          # StandardsComparison per Table 1 run
    base_descriptions: dict = field(default_factory=dict)
    # (run, elements, dt, max |dF|, max |dM| averaged, the same raw, max |du_tip|)
    load_convergence: list = field(default_factory=list)
    load_modes: list = field(default_factory=list)        # (n_modes, du_tip, dF, dM averaged, dF raw)
    three_stage_metrics: dict = field(default_factory=dict)  # three-stage case -> figures of merit (FMU)
    three_stage_claims: list = field(default_factory=list)   # [ClaimResult] on the three-stage set
    three_stage_note: str = ""                               # why the three-stage set was not run

    def group(self, name):
        return [c for c in self.comparisons if c.group == name]

    @property
    def checked(self):
        """The comparisons the verdict rests on (the start-up check only diagnoses)."""
        return [c for c in self.comparisons if c.group != "startup"]

    @property
    def passed(self):
        return all(c.passed for c in self.checked) and all(c.passed for c in self.standards)


def _with_parameters(motion, **values):
    """The same motion with more FMU start values."""
    return dataclasses.replace(motion, parameters={**motion.parameters, **values})


def ramp_window(series, motion):
    """The samples from arrival to RAMP_AFTER past the end of the ramp."""
    t = np.asarray(series["time"])
    return (t >= motion.t_arrival - 1e-9) & (t <= motion.t_arrival + motion.ramp + RAMP_AFTER + 1e-9)


def ramp_difference(fmu_series, ref_series, motion):
    """max |u_tip FMU - u_tip reference| over the ramp window."""
    window = ramp_window(fmu_series, motion)
    du = np.abs(np.asarray(fmu_series["u_tip"]) - np.asarray(ref_series["u_tip"]))[window]
    return float(du.max()) if du.size else float("nan")


def compare(name, formulation, fmu_series, ref_series, group="table", motion=None):
    """Comparison of two series sampled at the same times (with the ramp
    window's difference when the motion is given)."""
    t = np.asarray(fmu_series["time"])
    t_ref = np.asarray(ref_series["time"])
    if t.shape != t_ref.shape or np.max(np.abs(t - t_ref)) > 1e-9:
        raise ValueError(f"{name}: the FMU and the reference were sampled at different times")
    du = np.abs(np.asarray(fmu_series["u_tip"]) - np.asarray(ref_series["u_tip"]))
    k = int(np.argmax(du))

    def worst(key, smooth=lambda x: x):
        return float(np.max(np.abs(smooth(np.asarray(fmu_series[key])) - smooth(np.asarray(ref_series[key])))))

    def averaged(x):
        return band_average(t, x)

    ramp = ramp_difference(fmu_series, ref_series, motion) if motion is not None else float("nan")
    has_axial = all(k in fmu_series.dtype.names for k in AXIAL_KEYS)
    axial = max(worst(k) for k in AXIAL_KEYS) if has_axial else math.nan
    staged = "stage_P" in fmu_series.dtype.names and "stage_P" in ref_series
    dL3e = worst("L3e") if staged else math.nan
    mismatches = int(np.count_nonzero(np.asarray(fmu_series["stage_P"]) != np.asarray(ref_series["stage_P"]))) \
        if staged else -1
    return Comparison(name, group, formulation, float(du[k]), float(t[k]), worst("u_static"),
                      worst("x_P"), worst("L2e"), float(fmu_series["v_tip"][0]), float(ref_series["v_tip"][0]),
                      ramp, max_dF_root=worst("F_root", averaged), max_dM_root=worst("M_root", averaged),
                      raw_dF_root=worst("F_root"), raw_dM_root=worst("M_root"),
                      range_F_root=float(np.ptp(ref_series["F_root"])),
                      range_M_root=float(np.ptp(ref_series["M_root"])),
                      velocity_jump=_has_velocity_jump(fmu_series, ref_series), max_daxial=axial,
                      range_N_root=float(np.ptp(ref_series["N_root"])), max_dL3e=dL3e,
                      stage_mismatches=mismatches)


def _has_velocity_jump(fmu_series, ref_series):
    """An end stop reached, or the mass crossing a joint (x = L1, or any joint of more stages:
    the reference's stage_P) while the telescopic stages move."""
    if np.any(np.asarray(ref_series["at_end_stop"])):
        return True
    side = np.asarray(ref_series["stage_P"] if "stage_P" in ref_series else ref_series["on_telescopic"])
    crossing = np.nonzero(side[1:] != side[:-1])[0]
    return bool(np.any(np.abs(np.asarray(fmu_series["v_B"])[crossing]) > 0))


def band_average(t, x, window=LOAD_WINDOW):
    """Centred moving average of x over `window` seconds on the uniform grid t, where the
    whole window fits (its ends dropped)."""
    step = float(t[1] - t[0]) if len(t) > 1 else window
    n = max(1, int(round(window / step)))
    n += 1 - n % 2          # odd, so that it is centred
    if len(x) < n:
        return np.asarray(x, float)
    return np.convolve(np.asarray(x, float), np.ones(n) / n, mode="valid")


def reference_run(parameters, motion, step=COMMUNICATION_STEP, dt=None, n_elements=None, like_step=None,
                  every=1):
    """The reference solver on the same exact profile the harness's master
    feeds the FMU (drive and base values and slopes at the same communication
    points), sampled at the same output times.

    like_step: the base's samples are those of a run at communication step
    like_step (>= step, a multiple of it), joined linearly as the master feeds
    them; a finer `step` then follows the same input history, and only dt
    differs between the two runs. every: keep only every every-th output time
    (the run still steps through all of them); the reference computes its
    outputs only at the times kept."""
    from harness.reference.solver import DEFAULT_ELEMENTS, simulate_reference
    profile = motion_profile(motion, step, base_step=like_step)
    params = dict(parameters)
    params.update(motion.parameters)
    values, slopes = profile.values, profile.slopes
    base = {name: values.get(name, 0.0) for name in BASE_INPUTS + AXIAL_INPUTS}
    rates = {"d" + name: slopes.get(name, 0.0) for name in BASE_INPUTS + AXIAL_INPUTS}
    return simulate_reference(params, profile.times, values["v_P"], values["v_B"], n_elements or DEFAULT_ELEMENTS,
                              dt=dt, dv_P=slopes["v_P"], dv_B=slopes["v_B"], **base, **rates,
                              keep=profile.outputs[::every])


def _job(args):
    """One run (in a worker process): the FMU's figures of merit and, when asked,
    its comparison with the reference, and the study that shares its reference
    (_shared_study: its name and rows, or None)."""
    fmu_path, motion, formulation, group, step = args
    fmu = load_fmu(fmu_path)
    motion = _with_parameters(motion, formulation=formulation)
    fmu_series = simulate_motion(fmu, motion, step)
    metrics = figures_of_merit(fmu_series, motion)
    comparison = ref_metrics = study = None
    if group in GROUPS:
        ref = reference_run(run_parameters(fmu, {}), motion, step)
        comparison = compare(motion.name, formulation, fmu_series, ref, group, motion)
        if group == "table":
            ref_metrics = figures_of_merit(ref, motion)
            held = simulate_motion(fmu, motion, step, sample_and_hold=True)
            comparison.held_du_ramp = ramp_difference(held, ref, motion)
            comparison.held_du_tip = float(np.max(np.abs(np.asarray(held["u_tip"]) - np.asarray(ref["u_tip"]))))
        study = _shared_study(fmu, motion, formulation, group, step, fmu_series, ref)
    return motion.name, formulation, group, metrics, comparison, ref_metrics, study


# Two studies are made on a run's own reference instead of computing the same reference again
# (the reference solver, the same inputs, the same output times): the loads' convergence in
# n_modes on LOAD_MODES_RUN's base run, and u_tip's convergence in n_modes on the first
# CONVERGENCE_SETTLE seconds of CONVERGENCE_CASE's Table 1 run (a run's start does not depend on
# how long it goes on, and its drives are the same up to there).
SHARED_STUDIES = {("base", LOAD_MODES_RUN): "load_modes", ("table", CONVERGENCE_CASE): "convergence_modes"}


def _shared_study(fmu, motion, formulation, group, step, fmu_series, ref):
    """(Validation field, rows) of the study SHARED_STUDIES gives this run, or None."""
    name = SHARED_STUDIES.get((group, motion.name)) if formulation == 1 else None
    if name == "load_modes":
        return name, load_modes_convergence(fmu, motion, ref, step, {BASE_N_MODES: fmu_series})
    if name == "convergence_modes":
        return name, convergence_in_modes(fmu, motion.ramp, step, longer_ref=ref)
    return None


def compare_standards(fmu2_path, fmu3_path, motion):
    """The same run through both FMUs, each fed the exact profile the way its
    standard allows: the largest difference of u_tip."""
    a = simulate_motion(load_fmu(fmu2_path), motion)
    b = simulate_motion(load_fmu(fmu3_path), motion)
    if a.shape != b.shape or np.max(np.abs(a["time"] - b["time"])) > 0.0:
        raise ValueError(f"{motion.name}: the two FMUs were sampled at different times")
    du = np.abs(np.asarray(a["u_tip"]) - np.asarray(b["u_tip"]))
    k = int(np.argmax(du))
    return StandardsComparison(motion.name, float(du[k]), float(a["time"][k]), int(len(du)))


def _standards_job(args):
    return compare_standards(*args)
def base_motions(fmu, ramp, settle):
    """The base-motion runs of BASE_RUNS, each a Table 1 case's drives with its base signal."""
    from harness.reference.solver import natural_frequencies
    base = run_parameters(fmu, {})
    motions = []
    for name, case_name, signal, zeta, _ in BASE_RUNS:
        motion = plan_case(case_by_name(case_name), base, ramp, settle)
        if signal == "f1":
            params = {**base, **motion.parameters}
            f1 = natural_frequencies(params, params["L2e0"], params["xP0"], n=1)[0]
            signal = PitchOscillation(PITCH_AMPLITUDE, PITCH_FREQUENCY_RATIO * f1, PITCH_RISE)
        motions.append(dataclasses.replace(_with_parameters(motion, zeta=zeta, n_modes=BASE_N_MODES), name=name,
                                           base=signal))
    return motions


def load_convergence(fmu, ramp, names=LOAD_CONVERGENCE_RUNS):
    """The reference's own convergence of F_root and M_root (and u_tip) on LOAD_CONVERGENCE_RUNS:
    the default discretisation against each finer one of LOAD_CONVERGENCE_GRID (a finer mesh at
    the same dt, or a shorter dt on the same mesh), compared at the default's points (every dt). A
    shorter dt runs at communication step = dt on the default's input history (reference_run's
    like_step: with a longer communication step an input's change would all be applied in its
    first internal step, docs/model.md#kinematics), so that only dt differs. The change to the finest
    of each kind estimates the default's own error."""
    parameters = run_parameters(fmu, {})
    by_name = {m.name: m for m in base_motions(fmu, ramp, LOAD_CONVERGENCE_SETTLE)}
    rows = []
    for name in names:
        motion = by_name[name]
        n, dt = LOAD_CONVERGENCE_DEFAULT
        default = reference_run(parameters, motion, step=dt, dt=dt, n_elements=n)
        t = np.asarray(default["time"])
        like = LOAD_CONVERGENCE_DEFAULT[1]
        for n, dt in LOAD_CONVERGENCE_GRID:
            # sampled at the default's points only: the outputs cost more than the steps between them
            r = reference_run(parameters, motion, step=dt, dt=dt, n_elements=n, like_step=like,
                              every=int(round(like / dt)))
            if len(r["time"]) != len(t) or np.max(np.abs(np.asarray(r["time"]) - t)) > 1e-9:
                raise ValueError("load convergence grids do not nest")

            def on_default(key):
                return np.asarray(r[key])

            rows.append((name, n, dt)
                        + tuple(float(np.max(np.abs(band_average(t, on_default(k)) - band_average(t, default[k]))))
                                for k in ("F_root", "M_root"))
                        + tuple(float(np.max(np.abs(on_default(k) - default[k]))) for k in ("F_root", "M_root", "u_tip")))
    return rows


def takes_stages(fmu):
    """Whether the FMU models more than two stages (its parameter n_stages)."""
    return "n_stages" in fmu.parameters


def three_stage_motions(fmu, ramp, settle, names=None):
    """The three-stage cases (or those of `names`) as Motions on BOOMS["three-stage"]: the boom's
    values ride in every motion's parameters, so the FMU and the reference get them."""
    preset = boom_preset(THREE_STAGE_BOOM)
    parameters = run_parameters(fmu, preset)
    return [plan_case(c, parameters, ramp, settle, preset) for c in THREE_STAGE_CASES
            if names is None or c.name in names]


def extra_motions(fmu, ramp):
    parameters = run_parameters(fmu, {})
    return [plan_motion(name, v_P, v_B, start, dest, tip0, parameters, ramp, EXTRA_SETTLE)
            for name, v_P, v_B, start, dest, tip0, _ in EXTRA_RUNS]


def _longest_first(jobs):
    """So that the workers finish together."""
    return sorted(jobs, key=lambda j: -j[1].t_end)


def run_jobs(pool, jobs, progress=False, desc="validate"):
    """The outcomes of _job for every job, in the order of `jobs` whichever
    worker ran each and when (longest first, so that the workers finish together)."""
    from tqdm import tqdm
    done = {o[:3]: o for o in tqdm(pool.imap_unordered(_job, _longest_first(jobs)), total=len(jobs), desc=desc,
                                   unit="run", disable=not progress)}
    return [done[(j[1].name, j[2], j[3])] for j in jobs]


# The studies that have no run of their own to share, each split into tasks of a few runs so that
# none of them holds back the end of the validation when there are many workers.
def _steps_study_job(fmu_path, ramp):
    return convergence_in_steps(load_fmu(fmu_path), ramp)


def _load_convergence_job(fmu_path, ramp, name):
    return load_convergence(load_fmu(fmu_path), ramp, names=(name,))


def start_studies(pool, fmu_path, ramp):
    """The convergence studies of their own as tasks on the pool; returns a function that
    waits for them: (convergence_steps, load_convergence)."""
    steps = pool.apply_async(_steps_study_job, (fmu_path, ramp))
    loads = [pool.apply_async(_load_convergence_job, (fmu_path, ramp, n)) for n in LOAD_CONVERGENCE_RUNS]
    return lambda: (steps.get(), [row for r in loads for row in r.get()])


def load_modes_convergence(fmu, motion, ref, step=COMMUNICATION_STEP, made=None):
    """LOAD_MODES_RUN's motion through the FMU at each n_modes of LOAD_MODES against its reference
    run `ref`: rows (n_modes, max |du_tip|, averaged max |dF_root|, |dM_root|, raw max |dF_root|).
    made: {n_modes: series} of the runs already made."""
    made = made or {}
    rows = []
    for n in LOAD_MODES:
        series = made[n] if n in made else simulate_motion(fmu, _with_parameters(motion, n_modes=n), step)
        c = compare(motion.name, 1, series, ref, "base")
        rows.append((n, c.max_du_tip, c.max_dF_root, c.max_dM_root, c.raw_dF_root))
    return rows


# The convergence study: max |u_tip FMU - u_tip reference| on CONVERGENCE_CASE (as
# Table 1, drives at speed from t = 0) as n_modes grows and as dt shrinks.
def _convergence_motion(fmu, ramp):
    base = run_parameters(fmu, {})
    return base, plan_case(case_by_name(CONVERGENCE_CASE), base, ramp, CONVERGENCE_SETTLE)


def convergence_in_modes(fmu, ramp, step=COMMUNICATION_STEP, longer_ref=None):
    """[(n_modes, max |du_tip|)] against the reference at its default discretisation; longer_ref:
    the reference of the same case with a settle window at least as long (its Table 1 run),
    whose first samples are this run's."""
    base, motion = _convergence_motion(fmu, ramp)
    samples = len(communication_times(motion, step))
    if longer_ref is not None and len(longer_ref["time"]) >= samples:
        ref = {key: np.asarray(value)[:samples] for key, value in longer_ref.items()}
    else:
        ref = reference_run(base, motion, step)
    return [(n, compare(motion.name, 1, simulate_motion(fmu, _with_parameters(motion, n_modes=n), step),
                        ref).max_du_tip) for n in CONVERGENCE_MODES]


def convergence_in_steps(fmu, ramp):
    """[(dt, max |du_tip|)]: the FMU at communication step = dt against a reference at a finer dt."""
    base, motion = _convergence_motion(fmu, ramp)
    # the fine run's outputs at the shortest FMU step's points only (the others would go unread)
    every = int(round(min(CONVERGENCE_STEPS) / CONVERGENCE_REFERENCE_DT))
    fine = reference_run(base, motion, CONVERGENCE_REFERENCE_DT, dt=CONVERGENCE_REFERENCE_DT, every=every)
    fine_t = np.asarray(fine["time"])
    by_steps = []
    for dt in CONVERGENCE_STEPS:
        s = simulate_motion(fmu, _with_parameters(motion, n_modes=CONVERGENCE_DT_MODES, dt=dt), step=dt)
        # compare at the FMU's communication points, all of which lie on the fine run's sampled grid
        idx = np.rint(np.asarray(s["time"]) / (every * CONVERGENCE_REFERENCE_DT)).astype(int)
        if np.max(np.abs(fine_t[idx] - s["time"])) > 1e-9:
            raise ValueError("convergence grids do not nest")
        du = np.abs(np.asarray(s["u_tip"]) - np.asarray(fine["u_tip"])[idx])
        by_steps.append((dt, float(du.max())))
    return by_steps


def run_validation(fmu_path, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, workers=None, progress=True,
                   step=COMMUNICATION_STEP, fmu3_path=None):
    """All comparisons, the claims under both formulations and the convergence study,
    outputs sampled every `step` seconds (the convergence study keeps its own steps);
    with fmu3_path, Table 1 through the FMI 3.0 FMU against the FMI 2.0 one too."""
    step = check_step(step)
    fmu = load_fmu(fmu_path)
    base = run_parameters(fmu, {})
    table = plan_table(fmu, ramp, settle)
    extras = extra_motions(fmu, ramp)
    printed = [plan_case(case_by_name(n), base, ramp, PRINTED_SETTLE) for n in PRINTED_CASES]
    bases = base_motions(fmu, ramp, settle)
    jobs = [(fmu_path, m, 1, "table", step) for m in table]
    jobs += [(fmu_path, m, 1, "extra", step) for m in extras]
    jobs += [(fmu_path, m, 1, "base", step) for m in bases]
    jobs += [(fmu_path, m, 2, "printed", step) for m in printed]
    jobs += [(fmu_path, m, 2, "printed-table", step) for m in table]
    jobs += [(fmu_path, m, 1, "from-rest", step) for m in plan_table(fmu, ramp, settle, startup=STARTUP)]
    result = Validation(fmu_path, int(fmu.defaults["n_modes"]), ramp, settle, step, fmu3_path=fmu3_path)
    if takes_stages(fmu):
        jobs += [(fmu_path, m, 1, "three-stage", step)
                 for m in three_stage_motions(fmu, ramp, THREE_STAGE_SETTLE, THREE_STAGE_COMPARED)]
        jobs += [(fmu_path, m, 1, "three-stage-table", step) for m in three_stage_motions(fmu, ramp, settle)]
    else:
        result.three_stage_note = f"{fmu_path} has no parameter n_stages: it models two stages only"
    result.extra_descriptions = {r[0]: r[6] for r in EXTRA_RUNS}
    result.base_descriptions = {m.name: f"{r[4]}: drives of {r[1]}, {m.base.describe()}"
                                + (f", zeta = {r[3]:g}" if r[3] else "") for r, m in zip(BASE_RUNS, bases)}
    with process_pool(workers) as pool:
        # the convergence studies run on workers beside the others
        studies = start_studies(pool, fmu_path, ramp)
        outcomes = run_jobs(pool, jobs, progress, "validate")
        # the start-up check of the worst failing Table 1 runs, same drives and formulation, from rest
        by_name = {m.name: m for m in table}
        failing = sorted((o[4] for o in outcomes if o[4] is not None and o[4].group == "table" and not o[4].passed),
                         key=lambda c: -c.max_du_tip)[:STARTUP_RUNS]
        diagnostics = [(fmu_path, restarted(by_name[c.name], base), c.formulation, "startup", step)
                       for c in failing]
        if diagnostics:
            outcomes += run_jobs(pool, diagnostics, progress, "start-up check")
        if fmu3_path is not None:
            from tqdm import tqdm
            standards = [(fmu_path, fmu3_path, m) for m in table]
            result.standards = list(tqdm(pool.imap(_standards_job, standards), total=len(standards),
                                         desc="FMI 2.0 vs 3.0", unit="run", disable=not progress))
        result.convergence_steps, result.load_convergence = studies()
    for name, formulation, group, metrics, comparison, ref_metrics, study in outcomes:
        if study is not None:
            setattr(result, *study)
        if group in CLAIM_VARIANTS:
            result.metrics.setdefault(group, {})[name] = metrics
        if group == "three-stage-table":
            result.three_stage_metrics[name] = metrics
        if ref_metrics is not None:
            result.metrics.setdefault("reference", {})[name] = ref_metrics
        if comparison is not None:
            result.comparisons.append(comparison)
    for variant in CLAIM_VARIANTS:
        result.claims[variant] = evaluate_claims(result.metrics[variant])
    if result.three_stage_metrics:
        result.three_stage_claims = evaluate_claims(result.three_stage_metrics, THREE_STAGE_CASES)
    return result


def restarted(motion, parameters):
    """The same run with the drives accelerating from rest over STARTUP seconds."""
    return plan_motion(motion.name, motion.v_P, motion.v_B, motion.start, motion.dest, motion.tip0,
                       {**parameters, **motion.parameters}, motion.ramp, STARTUP_SETTLE,
                       motion.parameters, startup=STARTUP)
