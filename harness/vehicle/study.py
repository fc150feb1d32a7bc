"""The `vehicle` job: Table 1 and a sweep strategy on the truck, and the communication-step study.

Every run goes through harness.vehicle.cosim at the chosen communication step
and coupling. The step study repeats one case at growing steps with both
couplings and compares the chassis roll with the finest coupled run, so that
where the explicit exchange goes unstable is measured, not guessed; the
added-mass ratio it is explained by is computed from the chassis and the boom's
rigid inertia (docs/vehicle.md).
"""

from dataclasses import asdict
import json
import os

import numpy as np

from harness.errors import HarnessError
from harness.io import write_text
from harness.master.simulate import load_fmu, run_parameters
from harness.motion.profiles import plan_motion
from harness.paper.cases import CASES
from harness.vehicle.chassis import FMU_PARAMETERS, Chassis, RigidBoom, chassis_inertia, rigid_boom_inertia
from harness.vehicle.cosim import COUPLINGS, LOADS, chassis_fmu_path, cosimulate, lag_ratios, one_step_response
from harness.workers import process_pool

SUMMARY = "summary.json"
DEFAULT_STEP = 1e-3       # s, the FMU's internal step
# The fastest corner of the demo's MOTB-PBM sweep grid (both drives backward at full speed)
DEFAULT_STRATEGIES = (("SWEEP-FASTEST", -2.0, -0.5, 18.5, 15.5, 18.5),)
STEP_STUDY_CASE = "MOCB-PFM-2"
STEP_STUDY_STEPS = (1e-3, 5e-3, 1e-2, 2e-2, 3e-2, 4e-2, 5e-2)
STEP_STUDY_END = 4.0      # s
UNSTABLE_DEVIATION = 1.0  # roll deviation from the finest run, in units of that run's roll swing
# The boom's modal damping in the vehicle runs. Undamped (the paper's zeta = 0) the one-step lag
# of the explicit exchange gives the boom's highest modes a little negative damping (docs/vehicle.md:
# MOTB-PBM-4 at 1 ms grows at about 3 /s at 109 Hz); 2 % of critical, a steel boom's order,
# outweighs it many times.
DEFAULT_ZETA = 0.02


def plan_runs(fmu, ramp, settle, strategies, zeta=DEFAULT_ZETA):
    overrides = {"zeta": zeta}
    parameters = run_parameters(fmu, overrides)
    motions = [plan_motion(c.name, c.v_P, c.v_B, c.z_P0, c.z_a, c.tip0, parameters, ramp, settle, overrides)
               for c in CASES]
    for name, v_P, v_B, start, dest, tip0 in strategies:
        motions.append(plan_motion(name, v_P, v_B, start, dest, tip0, parameters, ramp, settle, overrides))
    return motions


def added_mass_ratio(chassis, boom):
    """Spectral radius of M_chassis^-1 M_boom,rigid on (z, phi): how many times its own inertia
    the chassis meets, one step late, when the FMU's loads are applied as they are."""
    M = chassis_inertia(chassis, boom)
    return float(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(M, rigid_boom_inertia(chassis, boom))))))


def _summary_row(run, motion):
    s = run.series
    k = int(np.argmin(s["wheel_far"]))
    j = int(np.argmax(np.abs(s["phi"] - s["phi"][0])))
    return {"name": run.name, "v_P": motion.v_P, "v_B": motion.v_B, "diverged": run.diverged,
            "min_wheel_far": run.min_wheel, "t_min_wheel_far": float(s["time"][k]),
            "min_static_far": run.min_static, "max_wheel_boom": float(np.max(s["wheel_boom"])),
            "phi0": float(s["phi"][0]), "max_roll_swing": float(abs(s["phi"][j] - s["phi"][0])),
            "t_max_roll_swing": float(s["time"][j]),
            "max_F_dyn": float(np.max(np.abs(s["F_root"] - s["F_root"][0]))),
            "max_M_dyn": float(np.max(np.abs(s["M_root"] - s["M_root"][0])))}


def axial_change_row(run, rigid):
    """What the drives' axial force adds in `run` (the chassis given the boom's N_root) against
    `rigid` (the same case with the rigid-body N_x): the largest differences at the same points."""
    s, r = run.series, rigid.series
    n = min(len(s["time"]), len(r["time"]))

    def largest(key):
        return float(np.max(np.abs(s[key][:n] - r[key][:n])))

    return {"name": run.name, "max_N_drives": float(np.max(np.abs(s["N_root"] - s["N_rigid"]))),
            "max_N_rigid": float(np.max(np.abs(s["N_rigid"]))),
            "d_phi": largest("phi"), "roll_swing": float(np.max(np.abs(r["phi"] - r["phi"][0]))),
            "d_wheel_far": largest("wheel_far"), "d_wheel_boom": largest("wheel_boom"),
            "d_min_wheel_far": run.min_wheel - rigid.min_wheel}


# The masters' comparison (harness.vehicle.masters, docs/vehicle.md#the-masters-side-by-side): the SSP's
# own cases on the default truck, when the build has made the system beside the boom FMU.
MASTER_CASES = ("MOCB-PFM-2", "MOTB-PFM-4", "MOTB-PBM-3")
SSP_NAME, CONTAINER_NAME = "InspectionVehicle.ssp", "InspectionVehicle.fmu"


def _masters_job(args):
    fmu_path, ssp, container, motion, step = args
    from harness.vehicle.masters import compare_masters
    return compare_masters(load_fmu(fmu_path), ssp, container, motion, step)[1]


def masters_jobs(fmu_path, chassis, zeta):
    """The comparison's jobs, or [] when the system is not built or the run is not the SSP's
    (another truck or boom damping than its parameter sets')."""
    from harness.vehicle.ssp import MASTER_STEP, VEHICLE_ZETA, case_motions
    folder = os.path.dirname(os.path.abspath(fmu_path))
    ssp, container = os.path.join(folder, SSP_NAME), os.path.join(folder, CONTAINER_NAME)
    if not (os.path.isfile(ssp) and os.path.isfile(container)) or chassis != Chassis() or zeta != VEHICLE_ZETA:
        return []
    motions = {m.name: m for m in case_motions(dict(load_fmu(fmu_path).defaults))}
    return [(fmu_path, ssp, container, motions[c], MASTER_STEP) for c in MASTER_CASES]


def _job(args):
    fmu_path, truck_path, motion, chassis, step, coupling, t_end, axial = args
    return cosimulate(load_fmu(fmu_path), motion, chassis, step, coupling, t_end, load_fmu(truck_path, LOADS),
                      axial)


def check_chassis(chassis, truck_fmu):
    """HarnessError naming the first option outside the chassis FMU's range for it."""
    chassis.check()
    variables = {v.name: v for v in truck_fmu.model_description.modelVariables}
    for field, name in FMU_PARAMETERS.items():
        value, v = getattr(chassis, field), variables[name]
        lo = float(v.min) if v.min is not None else -np.inf
        hi = float(v.max) if v.max is not None else np.inf
        if not lo <= value <= hi:
            option = "--chassis-mass" if field == "mass" else "--" + field.replace("_", "-")
            raise HarnessError(f"{option} {value:g} is out of range [{lo:g}, {hi:g}] (the chassis FMU's {name})")
    return chassis


def step_study(runs_by_step, ratios=None):
    """Rows (coupling, step, deviation, diverged, min wheel) against the finest rigid-on-chassis run."""
    finest = runs_by_step[(COUPLINGS[0], min(s for _, s in runs_by_step))]   # direct at the finest step
    t_ref, phi_ref = finest.series["time"], finest.series["phi"]
    swing = float(np.max(np.abs(phi_ref - phi_ref[0])))
    rows = []
    for (coupling, step), run in sorted(runs_by_step.items()):
        t, phi = run.series["time"], run.series["phi"]
        deviation = float(np.max(np.abs(phi - np.interp(t, t_ref, phi_ref)))) / swing
        unstable = run.diverged or deviation > UNSTABLE_DEVIATION
        rows.append({"coupling": coupling, "step": step, "deviation": deviation, "diverged": run.diverged,
                     "unstable": unstable, "t_reached": float(t[-1]), "min_wheel_far": run.min_wheel,
                     "lag_ratio": (ratios or {}).get(step, {}).get(coupling, float("nan"))})
    return rows


def run_vehicle(fmu_path, out, chassis=Chassis(), step=DEFAULT_STEP, coupling=COUPLINGS[0],
                strategies=DEFAULT_STRATEGIES, ramp=0.2, settle=3.0, steps=STEP_STUDY_STEPS,
                workers=None, progress=True, zeta=DEFAULT_ZETA, truck_path=None):
    """All runs, the step study, figures and out/summary.json; returns the summary.
    truck_path: the chassis FMU (default: TruckChassis.fmu beside fmu_path)."""
    from tqdm import tqdm
    from harness.vehicle.figures import draw_runs, draw_step_study
    truck_path = truck_path or chassis_fmu_path(fmu_path)
    check_chassis(chassis, load_fmu(truck_path, LOADS))
    fmu = load_fmu(fmu_path)
    motions = plan_runs(fmu, ramp, settle, strategies, zeta)
    by_name = {m.name: m for m in motions}
    if STEP_STUDY_CASE not in by_name:
        raise HarnessError(f"step study case {STEP_STUDY_CASE} missing")
    jobs = [(fmu_path, truck_path, m, chassis, step, coupling, None, "fmu") for m in motions]
    # Table 1 again with the rigid-body N_x in place of the boom's N_root: what the drives add
    table_1 = [c.name for c in CASES]
    rigid_jobs = [(fmu_path, truck_path, by_name[n], chassis, step, coupling, None, "rigid") for n in table_1]
    study_jobs = [(fmu_path, truck_path, by_name[STEP_STUDY_CASE], chassis, H, c, STEP_STUDY_END, "fmu")
                  for c in COUPLINGS for H in steps]
    with process_pool(workers) as pool:
        # The masters' comparison goes to the pool first: its few cases run far longer than the
        # many vehicle runs, which then fill the workers around them, so that the workers finish
        # together instead of the comparison starting on the last vehicle run's heels.
        comparison = masters_jobs(fmu_path, chassis, zeta)
        compared = pool.imap(_masters_job, comparison)
        all_jobs = jobs + rigid_jobs + study_jobs
        results = list(tqdm(pool.imap(_job, all_jobs), total=len(all_jobs),
                            desc="vehicle", unit="run", disable=not progress))
        masters = [row for rows in tqdm(compared, total=len(comparison),
                                        desc="masters", unit="case", disable=not progress) for row in rows]
    runs, rigid_runs = results[:len(jobs)], results[len(jobs):len(jobs) + len(rigid_jobs)]
    study = results[len(jobs) + len(rigid_jobs):]
    runs_by_name = {r.name: r for r in runs}
    ratios = {}
    for H in steps:
        R, rigid = one_step_response(fmu, by_name[STEP_STUDY_CASE], H)
        ratios[H] = lag_ratios(chassis, R, rigid)
    start = runs[0].series
    boom0 = RigidBoom(start["m_boom"][0], start["S_root"][0], start["J_root"][0])
    os.makedirs(out, exist_ok=True)
    summary = {"chassis": asdict(chassis), "step": step, "coupling": coupling, "zeta": zeta,
               "strategies": [list(s) for s in strategies],
               "added_mass_ratio": added_mass_ratio(chassis, boom0),
               "added_mass_ratio_case": runs[0].name,
               "rows": [_summary_row(r, by_name[r.name]) for r in runs],
               "axial_rows": [axial_change_row(runs_by_name[r.name], r) for r in rigid_runs],
               "step_study_case": STEP_STUDY_CASE, "step_study_end": STEP_STUDY_END,
               "step_study": step_study({(r.coupling, r.step): r for r in study}, ratios),
               "masters": masters,
               "figures": draw_runs(runs, out) + [draw_step_study(study, out)]}
    write_text(os.path.join(out, SUMMARY), json.dumps(summary, indent=2) + "\n")
    return summary


def parse_strategy(text):
    """NAME,vP,vB,START,DEST,TIP0 -> a strategy tuple; HarnessError naming what is wrong."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 6 or not parts[0]:
        raise HarnessError(f"--strategy expects NAME,vP,vB,START,DEST,TIP0, got '{text}'")
    try:
        return (parts[0],) + tuple(float(p) for p in parts[1:])
    except ValueError:
        raise HarnessError(f"--strategy '{text}': vP, vB, START, DEST and TIP0 must be numbers") from None


def vehicle_command(a):
    """The CLI's vehicle job: parse the chassis and strategies, run, print the summary's path."""
    from dataclasses import fields
    values = {f.name: getattr(a, f"chassis_{f.name}") for f in fields(Chassis) if hasattr(a, f"chassis_{f.name}")}
    try:
        chassis = Chassis(**values)
        check_chassis(chassis, load_fmu(a.chassis_fmu or chassis_fmu_path(a.fmu), LOADS))
    except ValueError as exc:
        raise HarnessError(str(exc)) from None
    if not (np.isfinite(a.step) and a.step > 0):
        raise HarnessError(f"--step must be a positive number of seconds, got {a.step:g}")
    strategies = tuple(parse_strategy(t) for t in a.strategy) if a.strategy else DEFAULT_STRATEGIES
    if not (np.isfinite(a.zeta) and 0 <= a.zeta < 1):
        raise HarnessError(f"--zeta must be in [0, 1), got {a.zeta:g}")
    summary = run_vehicle(a.fmu, a.out, chassis, a.step, a.coupling, strategies, a.ramp, a.settle,
                          workers=a.workers, zeta=a.zeta, truck_path=a.chassis_fmu)
    worst = min(summary["rows"], key=lambda r: r["min_wheel_far"])
    print(os.path.join(a.out, SUMMARY))
    print(f"smallest far-side wheel load {worst['min_wheel_far'] / 1e3:.2f} kN ({worst['name']}), "
          f"rigid-boom estimate {worst['min_static_far'] / 1e3:.2f} kN")
    return 0
