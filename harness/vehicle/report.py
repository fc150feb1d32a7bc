"""The vehicle section of results/report.md, from the vehicle job's summary.json."""

import json
import os

from harness.vehicle.figures import STEP_FIGURE
from harness.vehicle.study import SUMMARY

VEHICLE_DIR = "vehicle"


def _row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _table(header, rows):
    return "\n".join([_row(header), _row(["---"] * len(header))] + [_row(r) for r in rows])


def _stability_text(summary):
    study = summary["step_study"]
    lines = []
    for coupling in sorted({r["coupling"] for r in study}):
        rows = sorted((r for r in study if r["coupling"] == coupling), key=lambda r: r["step"])
        stable = [r["step"] for r in rows if not r["unstable"]]
        unstable = [r["step"] for r in rows if r["unstable"]]
        largest = max((s for s in stable if not unstable or s < min(unstable)), default=None)
        if unstable:
            lines.append(f"- {coupling}: stable up to H = {largest * 1e3:g} ms, unstable from "
                         f"{min(unstable) * 1e3:g} ms on." if largest else
                         f"- {coupling}: unstable already at H = {min(unstable) * 1e3:g} ms.")
        else:
            lines.append(f"- {coupling}: stable at every step tried (up to {max(stable) * 1e3:g} ms).")
    return lines


def _axial_text(summary):
    """What the drives' axial force adds to the roll and the wheel loads over Table 1."""
    rows = summary.get("axial_rows")
    if not rows:
        return []
    deg = 57.29578
    table = [[r["name"], f"{r['max_N_drives'] / 1e3:.2f}", f"{r['max_N_rigid'] / 1e3:.2f}",
              f"{r['d_phi'] * deg:.3g}", f"{100 * r['d_phi'] / r['roll_swing']:.1f} %" if r["roll_swing"] else "-",
              f"{r['d_wheel_far'] / 1e3:.3f}", f"{r['d_wheel_boom'] / 1e3:.3f}",
              f"{r['d_min_wheel_far'] / 1e3:+.3f}"] for r in rows]
    roll = max(rows, key=lambda r: r["d_phi"])
    wheel = max(rows, key=lambda r: max(r["d_wheel_far"], r["d_wheel_boom"]))
    return ["### What the drives add to the roll and the wheel loads", "",
            "The chassis takes the boom's axial force N_root (docs/model.md#axial-load) at the turret "
            "height and gives the boom ax_base = -h phi'' and theta_base = phi. Each Table 1 case is run "
            "a second time with the rigid-body N_x = m_boom (g phi - h phi'') at the same held motion in "
            "its place (the chassis of before, which knew no drives); the columns are the largest "
            "differences between the two runs at the same communication points. N_root - N_x is what the "
            "drives push (m_2 a_B + m_P a_m) with the centripetal and the beyond-first-order gravity terms. "
            "N_root is the mean of the boom's axial balance over each communication step, so the chassis "
            "holding it over the step gets the drives' ramps (the held drive speeds are reached within the "
            "step's first internal step) and an end stop's impulse m v whatever the step: a stop shows as "
            "m v / H over the step in which it falls (MOCB-PFM-2: m_2 v_B / H = 246 kN at H = 1 ms, 246 N s).",
            "",
            _table(["run", "max abs N_root - N_x [kN]", "max abs N_x [kN]", "largest roll change [deg]",
                    "of the roll swing", "largest far-side load change [kN]", "largest boom-side load change [kN]",
                    "min far-side load, change [kN]"], table), "",
            f"Largest change over Table 1: roll {roll['d_phi'] * deg:.4f} deg ({roll['name']}), wheel load "
            f"{max(wheel['d_wheel_far'], wheel['d_wheel_boom']) / 1e3:.3f} kN ({wheel['name']}).", ""]


def _masters_text(summary):
    """The table of masters (harness.vehicle.masters): each case in each master at one step."""
    rows = summary.get("masters")
    if not rows:
        return ["### The system in each master", "",
                "(not run: the comparison needs build/InspectionVehicle.ssp and build/InspectionVehicle.fmu "
                "beside the boom FMU, the default truck and the sets' boom damping; `make fmu` builds them)", ""]
    step = rows[0]["step"]
    table = []
    for r in rows:
        reference = r["master"] == "harness"
        table.append([r["case"], r["master"], f"{r['W_start'] / 1e3:.3f} (t = {r['start_time'] * 1e3:g} ms)",
                      f"{r['W_min'] / 1e3:.3f}", f"{r['u_tip_end']:.4f}",
                      f"{r['e_W_min']:.0f}", f"{r['e_u_tip'] * 1e3:.2f}",
                      "-" if reference else f"{r['d_W_min']:.0f} / {r['tol_W_min']:.0f}",
                      "-" if reference else f"{r['d_u_tip'] * 1e3:.2f} / {r['tol_u_tip'] * 1e3:.2f}"])
    return ["### The system in each master", "",
            f"The SSP's cases on the default truck at a {step * 1e3:g} ms communication step, each over its "
            "whole run: the harness's own exchange (`harness.vehicle.cosim`), the container FMU "
            "build/InspectionVehicle.fmu through fmpy, build/InspectionVehicle.ssp through fmpy's "
            "`simulate_ssp` with the case's set, and the case's variant of the same package in libcosim "
            "(libcosimpy), which applies its component-level bindings itself (docs/vehicle.md#the-masters-side-by-side). "
            "Start: the smallest wheel load at the first point the master reports (fmpy's first row is at "
            "t = H). Exchange error e: each master's own first-order error, 2 |y(H) - y(H/2)| over the run "
            "(its order run again at half the step; the container's is the harness's, its order being the "
            "same and its internal step fixed at 1 ms). Two masters agree within the sum of their e: the last "
            "two columns give the largest difference from the harness over the run against that sum.", "",
            _table(["case", "master", "W_min at the start [kN]", "smallest W_min [kN]", "final u_tip [m]",
                    "e of W_min [N]", "e of u_tip [mm]", "W_min vs harness: largest difference / tolerance [N]",
                    "u_tip vs harness [mm]"], table), ""]


def vehicle_section(out):
    """Markdown lines of the coupled vehicle example, or a pointer when it has not run."""
    folder = os.path.join(out, VEHICLE_DIR)
    path = os.path.join(folder, SUMMARY)
    if not os.path.isfile(path):
        return ["## The boom on a rolling truck", "",
                f"(not run: `python -m harness vehicle --out {folder}` writes it)", ""]
    with open(path, encoding="utf-8") as f:
        s = json.load(f)
    ch = s["chassis"]
    lines = ["## The boom on a rolling truck (`python -m harness vehicle`)", "",
             "The boom FMU co-simulated through fmpy with the chassis FMU (build/TruckChassis.fmu), a rigid "
             "chassis in heave and roll on a spring and a damper each side, the boom pointing sideways "
             "(docs/vehicle.md derives the frame and the "
             f"signs). Chassis: {ch['mass'] / 1e3:g} t, roll inertia {ch['roll_inertia'] / 1e3:g} t m2, "
             f"track {2 * ch['half_track']:g} m, {ch['spring'] / 1e6:g} MN/m and {ch['damper'] / 1e3:g} kN s/m "
             f"each side, turret {ch['turret_height']:g} m above the centre of mass and {ch['turret_offset']:g} m "
             f"towards the boom side. Boom modal damping zeta = {s['zeta']:g} (undamped, the boom's highest "
             "modes pick up a little negative damping from the exchange's lag: docs/vehicle.md). "
             f"Communication step {s['step'] * 1e3:g} ms, coupling `{s['coupling']}`, "
             "explicit exchange: the chassis gives a_base, omega_base, alpha_base, ax_base, theta_base, the FMU "
             "gives F_root, M_root and N_root back one step later.", "",
             "The smallest far-side wheel load of each run is its overturning margin (the wheels lift at 0). "
             "The rigid-boom estimate is the far-side load of a rigid truck under the boom's static weight "
             "g m_boom and moment g S_root, the smallest over the run's configurations: the statics a vehicle "
             "engineer does without the boom's dynamics.", ""]
    rows = []
    for r in s["rows"]:
        dyn, rigid = r["min_wheel_far"], r["min_static_far"]
        rows.append([r["name"], f"{r['v_P']:g}, {r['v_B']:g}", f"{dyn / 1e3:.2f}", f"{r['t_min_wheel_far']:.2f}",
                     f"{rigid / 1e3:.2f}", f"{(dyn - rigid) / 1e3:+.2f}", f"{100 * (dyn - rigid) / rigid:+.1f} %",
                     f"{r['max_wheel_boom'] / 1e3:.1f}", f"{r['phi0'] * 57.29578:.3f}",
                     f"{r['max_roll_swing'] * 57.29578:.3f}", f"{r['max_F_dyn'] / 1e3:.2f}",
                     f"{r['max_M_dyn'] / 1e3:.1f}", "yes" if r["diverged"] else "no"])
    lines += [_table(["run", "v_P, v_B", "min far-side wheel load [kN]", "at t [s]", "rigid-boom estimate [kN]",
                      "dynamic - rigid [kN]", "relative", "max boom-side load [kN]", "static roll [deg]",
                      "max roll swing [deg]", "max abs F_root change [kN]", "max abs M_root change [kN m]",
                      "diverged"], rows), ""]
    lines += _axial_text(s)
    lines += _masters_text(s)
    for name in s["figures"]:
        if name != STEP_FIGURE:
            lines += [f"![{name}]({VEHICLE_DIR}/{name})", ""]
    study = s["step_study"]
    lines += ["### The explicit exchange as the communication step grows", "",
              f"{s['step_study_case']} on the truck for {s['step_study_end']:g} s at growing communication steps H, "
              "with both couplings: `direct` applies F_root and M_root as the FMU gives them; "
              "`rigid-on-chassis` carries the boom's rigid inertia (m_boom, S_root, J_root) in the chassis's "
              "own mass matrix and takes from the FMU only the rest. Deviation: the largest roll difference "
              "from the direct run at the smallest step, in units of that run's roll swing; a run counts as "
              "unstable when it exceeds 1 or the roll leaves 0.2 rad.", "",
              _table(["coupling", "H [ms]", "one-step lag ratio", "roll deviation", "unstable", "reached t [s]",
                      "min far-side wheel load [kN]"],
                     [[r["coupling"], f"{r['step'] * 1e3:g}", f"{r['lag_ratio']:.3f}", f"{r['deviation']:.3g}",
                       "**yes**" if r["unstable"] else "no", f"{r['t_reached']:.2f}",
                       f"{r['min_wheel_far'] / 1e3:.1f}"] for r in sorted(study, key=lambda r: (r["coupling"],
                                                                                               r["step"]))]), "",
              "One-step lag ratio: the FMU is probed at rest in the case's start configuration with a unit "
              "a_base and a unit alpha_base for one step H. Its load response R, mapped to (z, phi), is the "
              "inertia the boom answers with within the step. The ratio is the spectral radius of that "
              "inertia (direct), or of the rigid inertia minus it (rigid-on-chassis), against the inertia "
              "the chassis carries at once: the factor by which a step-to-step alternating error is fed "
              "back.", ""]
    lines += _stability_text(s)
    lines += ["", f"The rigid boom's inertia is {s['added_mass_ratio']:.2f} times the chassis's on (z, phi) "
              f"(spectral radius of M_chassis^-1 M_boom at the start of {s['added_mass_ratio_case']}). "
              "An exchange that fed that inertia back one step late would be unstable at any step. "
              "The FMU's loads do not carry it that way (the lag-ratio column): a change of a_base or "
              "alpha_base over one step "
              "reaches the root's shear only through the boom's modes, which cannot change their absolute "
              "acceleration within the step. So F_root and M_root answer it at once only with the small "
              "inertia that no mode carries. `direct` is therefore stable while H is short against the "
              "coupled boom-chassis modes. It fails once H stops being short against them, as the one-step "
              "lag turns into negative damping. `rigid-on-chassis` subtracts the whole rigid inertia at the "
              "previous step's acceleration. That puts back, one step late, the modal part the boom would "
              "not have transmitted, so the lagged term is nearly the full inertia, and it fails at smaller "
              "steps. Moving inertia to the master pays only for the part that does answer at once, the "
              "residual inertia beyond the FMU's modes. m_boom, S_root and J_root alone do not give that "
              "part. docs/vehicle.md has the derivation.", "",
              f"![step study]({VEHICLE_DIR}/{STEP_FIGURE})", ""]
    return lines
