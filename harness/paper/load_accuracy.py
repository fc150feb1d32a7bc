"""The loads on the base at the FMU's defaults against the reference converged in mesh and dt.

Three runs on a moving base (docs/model.md#base-coupling), each judged on F_root and M_root
averaged over validate.LOAD_WINDOW (20 ms), as a fraction of the reference's range over the run:

- HEAVE-ABOVE-F1: the base heaving at 2.5 Hz (above the boom's f1 of about 1.1 Hz) while the
  mass runs out at 1.5 m/s and the beam extends at 0.5 m/s for 2 s, then the drives' 0.2 s
  ramp and 2.8 s of settle. The ramp's corners (the drives' accelerations jump) ring the
  modes; undamped, the ringing at 15-90 Hz drifts in phase between two solvers
  whose frequencies differ (the Galerkin basis converges from above, Newmark's period
  lengthens with dt), and a 20 ms average keeps a third of a 33 Hz ringing. So the error
  grows over the settle, and this is the run that decides n_modes and dt.
- PITCH-NEAR-F1: the base pitching at 0.9 f1 while the mass runs out on the constant beam.
- HEAVE-PARKED: the base heaving 2 m/s2 at 2.5 Hz from t = 0 at full amplitude (no rise: a_base
  starts at 0, its rate jumps to 31 m/s3 and rings the higher modes) while the beam extends at
  0.5 m/s for the whole 4 s, the mass parked on the constant beam.

The reference is the finite-element solver at REFERENCE_ELEMENTS elements per beam and
REFERENCE_DT; docs/verification.md shows its own convergence in both (20 against 40 elements,
0.5, 0.25 against 0.125 ms), which says how far from converged it is: its 20 ms averages converge
only about first order in dt once the ringing starts, and 0.125 ms (or 40 elements) costs a test
more than it can afford; the 0.25 ms run is about 0.08 % of the range from the 0.125 ms one.
On HEAVE-PARKED the reference converges faster: 20 elements at 0.25 ms are 0.025 % of the range
from 40 elements at 0.0625 ms. run_study (python -m harness loads) runs the study of n_modes and
dt against a finer yardstick; docs/verification.md shows its tables.
"""

import dataclasses
import math
import os
import time

import numpy as np

from harness.master.simulate import run_parameters, simulate_motion
from harness.motion.base import HeaveOscillation, PitchOscillation
from harness.motion.geometry import extension_limits, extension_of_tip
from harness.motion.profiles import Motion, plan_motion
from harness.paper.validate import band_average, reference_run

TARGET = 0.1e-2               # of the reference's range of each load, on the averages: all three runs
REFERENCE_ELEMENTS = 20       # per beam
REFERENCE_DT = 2.5e-4         # s
OUTPUT_STEP = 1e-3            # s, both solvers' outputs

HEAVE = HeaveOscillation(1.0, 2.5, 0.3)
PITCH_AMPLITUDE = math.radians(0.05)
PITCH_RATIO = 0.9             # of f1 of the start configuration, with the mass


def heave_motion(geometry, settle=2.8):
    """HEAVE-ABOVE-F1: mass 2 -> 5 m at 1.5 m/s, beam extending at 0.5 m/s from a tip at 18.5 m."""
    m = plan_motion("HEAVE-ABOVE-F1", 1.5, 0.5, 2.0, 5.0, 18.5, geometry, 0.2, settle)
    return dataclasses.replace(m, base=HEAVE)


def pitch_motion(geometry, settle=0.0):
    """PITCH-NEAR-F1: mass 2 -> 3.7 m at 1.5 m/s on the constant beam, tip at 19 m, the base
    pitching 0.05 deg at 0.9 f1."""
    from harness.reference.solver import natural_frequencies
    m = plan_motion("PITCH-NEAR-F1", 1.5, 0.0, 2.0, 3.7, 19.0, geometry, 0.2, settle)
    params = {**geometry, **m.parameters}
    f1 = natural_frequencies(params, params["L2e0"], params["xP0"], n=1)[0]
    return dataclasses.replace(m, base=PitchOscillation(PITCH_AMPLITUDE, PITCH_RATIO * f1, 0.5))


PARKED_HEAVE = HeaveOscillation(2.0, 2.5, 0.0)
PARKED_AT = 5.0               # m, x_P on the constant beam (v_P = 0)
PARKED_TIP0 = 17.0            # m
PARKED_V_B = 0.5              # m/s, from t = 0 to the end of the run
PARKED_DURATION = 4.0         # s


def parked_heave_motion(geometry, duration=PARKED_DURATION):
    """HEAVE-PARKED: the mass parked at 5 m, the beam extending at 0.5 m/s from a tip at 17 m for
    the whole run (no deceleration: the run ends with the drive at speed), the base heaving
    2 m/s2 at 2.5 Hz from t = 0, undamped. The drive table is given as rows, since plan_motion
    plans a run to a destination of the mass (with the mass parked it would have none)."""
    L2e0 = extension_of_tip(geometry, PARKED_TIP0)
    if not PARKED_AT < geometry["L1"] or L2e0 + PARKED_V_B * duration > extension_limits(geometry)[1]:
        raise ValueError("HEAVE-PARKED needs the mass on the constant beam and the extension inside its stop")
    return Motion("HEAVE-PARKED", 0.0, PARKED_V_B, PARKED_AT, PARKED_AT, PARKED_TIP0, duration, 0.0, 0.0,
                  parameters={"L2e0": L2e0, "xP0": PARKED_AT, "zeta": 0.0},
                  table=((0.0, 0.0, PARKED_V_B), (duration, 0.0, PARKED_V_B)),
                  profile=f"extension at {PARKED_V_B:g} m/s throughout", base=PARKED_HEAVE)


def reference(fmu, motion, n_elements=REFERENCE_ELEMENTS, dt=REFERENCE_DT):
    return reference_run(run_parameters(fmu, {}), motion, step=OUTPUT_STEP, dt=dt, n_elements=n_elements)


def fmu_run(fmu, motion, **parameters):
    """The FMU on the motion, at its defaults unless parameters (n_modes, dt) are given."""
    motion = dataclasses.replace(motion, parameters={**motion.parameters, **parameters})
    return simulate_motion(fmu, motion, step=OUTPUT_STEP)


def load_errors(series, ref):
    """{load: max |average(series) - average(ref)| / range(ref)} for F_root and M_root."""
    t = np.asarray(ref["time"])
    if np.max(np.abs(np.asarray(series["time"]) - t)) > 1e-9:
        raise ValueError("the two runs were sampled at different times")
    out = {}
    for key in ("F_root", "M_root"):
        a, b = np.asarray(series[key], float), np.asarray(ref[key], float)
        out[key] = float(np.max(np.abs(band_average(t, a) - band_average(t, b))) / np.ptp(b))
    return out


MOTIONS = {"HEAVE-ABOVE-F1": heave_motion,
           "PITCH-NEAR-F1": lambda geometry: pitch_motion(geometry, settle=2.8),   # 4.1 s in the study
           "HEAVE-PARKED": parked_heave_motion}


@dataclasses.dataclass(frozen=True)
class StudyRow:
    """One run of the study against the yardstick of its motion."""
    motion: str
    solver: str       # "reference" (n: elements per beam) or "FMU" (n: n_modes; 0 with dt 0: its defaults)
    n: int
    dt: float         # s
    F_root: float     # max |difference of the 20 ms averages| / the yardstick's range
    M_root: float
    du_tip: float     # m, max |u_tip - the yardstick's u_tip|, unaveraged
    seconds: float    # wall time of the run

    @property
    def label(self):
        if self.solver == "FMU" and self.n == 0:
            return "FMU defaults"
        unit = "el" if self.solver == "reference" else "modes"
        return f"{self.solver} {self.n} {unit}, {self.dt * 1e3:g} ms"


def tip_difference(series, ref):
    return float(np.max(np.abs(np.asarray(series["u_tip"], float) - np.asarray(ref["u_tip"], float))))


def study(fmu, motions, settings, references, best, progress=None):
    """StudyRows, one at a time, of every reference discretisation (elements, dt) in `references`
    and every FMU setting (n_modes, dt; (0, 0): its defaults) in `settings` against the reference
    at `best` (elements, dt), for each motion name of MOTIONS in `motions`. progress(text): told
    of each run as it ends."""
    geometry = run_parameters(fmu, {})
    for name in motions:
        motion = MOTIONS[name](geometry)
        start = time.perf_counter()
        ref = reference(fmu, motion, *best)
        if progress:
            progress(f"{name}: yardstick {best[0]} el, {best[1] * 1e3:g} ms in {time.perf_counter() - start:.1f} s")
        runs = [("reference", n, dt) for n, dt in references] + [("FMU", n, dt) for n, dt in settings]
        for solver, n, dt in runs:
            start = time.perf_counter()
            if solver == "reference":
                series = reference(fmu, motion, n, dt)
            else:
                series = fmu_run(fmu, motion, **({} if n == 0 else {"n_modes": n, "dt": dt}))
            e = load_errors(series, ref)
            row = StudyRow(name, solver, n, dt, e["F_root"], e["M_root"], tip_difference(series, ref),
                           time.perf_counter() - start)
            if progress:
                progress(f"{name}: {row.label}: F_root {row.F_root * 100:.3f} %, M_root {row.M_root * 100:.3f} %, "
                         f"u_tip {row.du_tip * 1e6:.2f} um ({row.seconds:.1f} s)")
            yield row


STUDY_COLUMNS = ("motion", "solver", "n", "dt", "F_root", "M_root", "du_tip", "seconds")


def format_rows(rows, best):
    """A markdown table of the rows of one motion: % of range and micrometres."""
    lines = [f"{rows[0].motion}, against the reference at {best[0]} el, {best[1] * 1e3:g} ms "
             "(20 ms averages, % of its range; u_tip unaveraged)", "",
             "| run | F_root [%] | M_root [%] | max abs du_tip [um] | wall [s] |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {r.label} | {r.F_root * 100:.3f} | {r.M_root * 100:.3f} | {r.du_tip * 1e6:.2f} | {r.seconds:.1f} |"
              for r in rows]
    return "\n".join(lines) + "\n"


def run_study(fmu_path, out, motions, settings, references, best, progress=print):
    """The study, one CSV (loads-MOTION.csv, fractions and metres) and one markdown table
    (loads-MOTION.md) per motion under `out`, each written when its motion is done; returns the
    paths."""
    from harness.io import write_text
    from harness.master.simulate import load_fmu
    fmu = load_fmu(fmu_path)
    paths = []
    for name in motions:
        rows = list(study(fmu, [name], settings, references, best, progress))
        csv = os.path.join(out, f"loads-{name}.csv")
        write_text(csv, ",".join(STUDY_COLUMNS) + "\n" + "".join(
            ",".join(repr(v) if isinstance(v, float) else str(v) for v in dataclasses.astuple(r)) + "\n"
            for r in rows))
        md = os.path.join(out, f"loads-{name}.md")
        write_text(md, format_rows(rows, best))
        paths += [csv, md]
    return paths
