"""results/report.md: the Table 1 runs, the figures, the paper's claims and the validation."""

import os

from harness.motion.geometry import JOINT_OFFSET
from harness.paper.cases import BOOMS, CASES, THREE_STAGE_CASES, cases_of_figure
from harness.paper.claims import VIBRATION
from harness.paper.figures import FIGURES, U_DYN_FIGURE, figure_filename
from harness.planning.report import quiet_section
from harness.sweep.report import sweep_section
from harness.vehicle.report import vehicle_section
from harness.io import write_text
from harness.motion.metrics import METRICS
from harness.paper.validate import (CLAIM_VARIANTS, CONVERGENCE_CASE, CONVERGENCE_DT_MODES, CONVERGENCE_REFERENCE_DT,
                              CONVERGENCE_SETTLE, BASE_N_MODES, EXTRA_SETTLE, LOAD_CONVERGENCE_DEFAULT,
                              LOAD_CONVERGENCE_SETTLE, LOAD_MODES_RUN, LOAD_TOLERANCE, LOAD_WINDOW, PRINTED_SETTLE,
                              RAMP_AFTER, STARTUP, STARTUP_RUNS, STARTUP_SETTLE, THREE_STAGE_BOOM,
                              THREE_STAGE_SETTLE, TOLERANCE)

REPORT = "report.md"
SUMMARY_METRICS = ("time_to_destination", "u_dyn_p2p_motion", "u_dyn_peak_motion", "u_dyn_p2p_settle",
                   "u_dyn_peak_settle", "v_tip_rms_motion", "a_tip_peak_motion", "sag_start", "sag_end",
                   "end_stop")


def _row(cells):
    return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"


def _table(header, rows):
    lines = [_row(header), _row(["---"] * len(header))]
    lines += [_row(r) for r in rows]
    return "\n".join(lines)


def _metric_cell(key, value):
    if key == "end_stop":
        return "yes" if value else "no"
    if value != value:  # NaN: the window is empty
        return "n/a"
    factor = next(f for k, _, _, f in METRICS if k == key)
    return f"{value * factor:.3g}" if key != "time_to_destination" else f"{value:.3f}"


def _metrics_table(metrics, cases=CASES):
    header = ["case", "v_P, v_B"] + [f"{label} [{unit}]" if unit else label
                                     for k, label, unit, _ in METRICS if k in SUMMARY_METRICS]
    rows = []
    for case in cases:
        m = metrics[case.name]
        rows.append([case.name, f"{case.v_P:g}, {case.v_B:g}"] + [_metric_cell(k, m[k]) for k in
                                                                   SUMMARY_METRICS])
    return _table(header, rows)


def _verdict(claim):
    return "**holds**" if claim.holds else "**does not hold**"


def _claims_section(validation):
    variants = list(CLAIM_VARIANTS)
    first = validation.claims[variants[0]]
    rows = [[c.number, c.statement] + [_verdict(validation.claims[v][i]) for v in variants]
            for i, c in enumerate(first)]
    lines = ["## The paper's claims", "",
             "Vibration = peak-to-peak of u_dyn during the motion; a trend of the displacement is "
             "the change of the static sag u_static between the start and the arrival "
             "(docs/model.md#table-1). Started at speed on the moving static shape, the boom follows its "
             "static deflection closely during the motion: the vibration there is a fraction of a "
             "millimetre and some verdicts rest on differences of a few hundredths of a millimetre "
             "(see the numbers below). Two more columns show whether a verdict hangs on that: Table 1 "
             "with both drives accelerating from rest, and the reference solver's own runs in place "
             "of the FMU's.", "",
             _table(["#", "claim"] + [CLAIM_VARIANTS[v] for v in variants], rows), ""]
    for variant in variants:
        lines += [f"### The numbers, {CLAIM_VARIANTS[variant]}", ""]
        for claim in validation.claims[variant]:
            lines.append(f"{claim.number}. {_verdict(claim)}: {claim.evidence}")
        lines.append("")
    return lines


def _formulation_table(validation):
    m1, m2, m3, m4 = (validation.metrics[v] for v in CLAIM_VARIANTS)
    rows = []
    for case in CASES:
        a, b, c, d = (m[case.name]["u_dyn_p2p_motion"] for m in (m1, m2, m3, m4))
        change = f"{100 * (b - a) / a:+.1f} %" if a > 0 else "n/a"
        rows.append([case.name, f"{case.v_P:g}, {case.v_B:g}", f"{a * 1e3:.3f}", f"{d * 1e3:.3f}",
                     f"{b * 1e3:.3f}", change, f"{c * 1e3:.3f}",
                     f"{m1[case.name]['u_dyn_p2p_settle'] * 1e3:.2f}"])
    return _table(["case", "v_P, v_B", "formulation 1 [mm]", "reference, formulation 1 [mm]",
                   "formulation 2 [mm]", "2 vs 1", "formulation 1 from rest [mm]",
                   "formulation 1, settle window [mm]"], rows)


def _mm(value, digits=4):
    return "n/a" if value != value else f"{value * 1e3:.{digits}f}"


def _comparison_rows(comparisons, held=False):
    rows = []
    for c in comparisons:
        rows.append([c.name, c.formulation, f"{c.max_du_tip * 1e3:.4f}", f"{c.t_max_du_tip:.3f}", _mm(c.max_du_ramp)]
                    + ([f"{_mm(c.held_du_tip)} / {_mm(c.held_du_ramp)}"] if held else [])
                    + [f"{c.max_du_static * 1e3:.4f}", f"{c.max_dx_P:.1e}", f"{c.max_dL2e:.1e}",
                       f"{c.v_tip0_fmu * 1e3:.3f} / {c.v_tip0_ref * 1e3:.3f}",
                       f"{c.max_dF_root:.2f} / {c.raw_dF_root:.1f} / {c.range_F_root:.0f}",
                       f"{c.max_dM_root:.1f} / {c.raw_dM_root:.0f} / {c.range_M_root:.0f}"
                       + (" (velocity jump: not judged)" if c.velocity_jump else ""),
                       f"{c.max_daxial:.1e} / {c.range_N_root:.0f}",
                       "pass" if c.passed else "**FAIL**"])
    return rows


HELD_HEADER = "FMU fed sample and hold: max abs du_tip, whole / ramp [mm]"


def comparison_header(held=False):
    return (["run", "formulation", "max abs du_tip [mm]", "at t [s]", "max abs du_tip on the ramp [mm]"]
            + ([HELD_HEADER] if held else [])
            + ["max abs du_static [mm]", "max abs dx_P [m]", "max abs dL2e [m]", "v_tip(0) FMU / ref [mm/s]",
               "max abs dF_root averaged / raw / ref range [N]",
               "max abs dM_root averaged / raw / ref range [N m]",
               "max abs d(N_root, F_drive_P, F_drive_B) / ref N_root range [N]", "within tolerance"])


def _comparison_table(comparisons, held=False):
    return _table(comparison_header(held), _comparison_rows(comparisons, held))


def _held_summary(comparisons):
    """What sample and hold costs against what the exact profile leaves."""
    held = [c for c in comparisons if c.held_du_tip == c.held_du_tip]
    if not held:
        return []
    exact_ramp = max(held, key=lambda c: c.max_du_ramp)
    held_ramp = max(held, key=lambda c: c.held_du_ramp)
    exact_all = max(held, key=lambda c: c.max_du_tip)
    held_all = max(held, key=lambda c: c.held_du_tip)
    better = sum(1 for c in held if c.max_du_ramp < c.held_du_ramp)
    return [f"Both fed the table exactly, the FMU and the reference differ by at most "
            f"{exact_ramp.max_du_ramp * 1e3:.4f} mm on the ramps (arrival to {RAMP_AFTER:g} s after the drives "
            f"stop; {exact_ramp.name}) and {exact_all.max_du_tip * 1e3:.4f} mm over the whole history "
            f"({exact_all.name}). The column 'FMU fed sample and hold' runs the same FMU with each drive "
            "value set at a communication point and held over the step, as fmpy's input tables do (so the FMU "
            "sees every change of the table one step late), against the same reference: up to "
            f"{held_ramp.held_du_ramp * 1e3:.4f} mm on the ramps ({held_ramp.name}) and "
            f"{held_all.held_du_tip * 1e3:.4f} mm over the whole history ({held_all.name}), the lag shifting the "
            f"residual vibration by one step. The exact profile agrees better on the ramp in {better} of "
            f"{len(held)} cases.", ""]


def _diagnosis(validation):
    """What the failures have in common, when the start-up check explains them."""
    failed = [c for c in validation.checked if not c.passed]
    if not failed:
        return []
    startup = validation.group("startup")
    startup_ok = bool(startup) and all(c.passed for c in startup)
    moving = {c.name for c in CASES if c.v_B != 0}
    initial_velocity_gap = all(abs(c.v_tip0_fmu - c.v_tip0_ref) > 1e-4 for c in failed)
    lines = ["### Diagnosis of the disagreement", ""]
    if startup_ok and initial_velocity_gap and all(c.name in moving for c in failed):
        worst = max(startup, key=lambda c: c.max_du_tip)
        lines += [
            f"All {len(failed)} failing runs have the telescopic beam moving at t = 0, and in all of them "
            "the two solvers start with different tip velocities (column v_tip(0)). With a basis that "
            "depends on L2e the physical velocity is u_t = U q' + v_B (dU/dL2e) q, and dU/dL2e is a "
            "property of the basis (the FMU's eigenfunctions change with L2e differently from the "
            "reference's stretching mesh), so an initial rule stated on q' alone, such as q'(0) = 0, "
            "gives the two solvers different physical initial conditions; the free vibration this "
            "difference excites is the disagreement.", "",
            f"The start-up check confirms it: the {len(startup)} worst of these runs again, with both drives "
            f"accelerating from rest over {STARTUP:g} s (then the initial state is the same in both bases), "
            f"agree within {worst.max_du_tip * 1e3:.4f} mm ({worst.name}, formulation {worst.formulation}), "
            "so the equations of motion of the two solvers agree. Resolving it needs both solvers to start "
            "from the same physical velocity field (docs/model.md#time-integration); the tolerance is not widened to "
            "hide it.", ""]
    else:
        lines += ["The failures are not explained by the initial condition alone (the start-up check "
                  "does not pass, or the initial tip velocities agree): see the tables above.", ""]
    return lines


def _validation_section(validation):
    checked = validation.checked
    verdict = "PASS" if all(c.passed for c in checked) else "FAIL"
    failed = [c for c in checked if not c.passed]
    worst = max(checked, key=lambda c: c.max_du_tip)
    judged = [c for c in checked if not c.velocity_jump] or checked
    worst_F = max(judged, key=lambda c: c.max_dF_root)
    worst_M = max(judged, key=lambda c: c.max_dM_root)
    lines = ["## Validation: FMU against the finite-element reference", "",
             f"**{verdict}**: {len(checked) - len(failed)} of {len(checked)} "
             f"runs (Table 1, the extra runs, formulation 2, the runs on a moving base"
             f"{' and the three-stage runs' if validation.group('three-stage') else ''}) agree within "
             f"{TOLERANCE * 1e3:g} mm on u_tip and {_load_tolerance_text()} over the whole "
             f"history (loads averaged over {LOAD_WINDOW * 1e3:g} ms, judged on the runs without a "
             f"velocity jump) at the FMU's default n_modes = {validation.n_modes} (the runs on a moving base at "
             f"{BASE_N_MODES}); the largest u_tip difference is "
             f"{worst.max_du_tip * 1e3:.4f} mm ({worst.name}, t = {worst.t_max_du_tip:.3f} s), the largest load "
             f"differences {worst_F.max_dF_root:.2f} N ({worst_F.name}) and {worst_M.max_dM_root:.1f} N m "
             f"({worst_M.name}).", "",
             "The reference (harness/reference/) solves the same equation of motion with C1 Hermite "
             "cubic finite elements on a mesh whose telescopic part stretches with L2e, so it shares "
             "no eigenfunction, root or modal integral with the FMU. Both follow the drive table exactly "
             "(the harness's master gives the FMU each drive's value and slope at every communication "
             f"point, every {validation.step * 1e3:g} ms and at the table's corners, and the reference "
             "gets the same) and implement the same discrete kinematics: dx_P and dL2e show that they "
             "moved the mass and the beam identically. du_static compares the static tip sag of the "
             "current configuration.", "",
             f"### Table 1 cases (settle {validation.settle:g} s)", "",
             _comparison_table(validation.group("table"), held=True), ""]
    lines += _held_summary(validation.group("table"))
    lines += [f"### Extra runs (settle {EXTRA_SETTLE:g} s)", ""]
    lines += [f"- {name}: {text}" for name, text in validation.extra_descriptions.items()]
    lines += ["", _comparison_table(validation.group("extra")), "",
              f"### Formulation 2 (as printed), settle {PRINTED_SETTLE:g} s", "",
              _comparison_table(validation.group("printed")), ""]
    lines += _base_section(validation)
    lines += _three_stage_validation(validation)
    if validation.group("startup"):
        lines += [f"### Start-up check of the failing runs: drives accelerating from rest over {STARTUP:g} s "
                  f"(settle {STARTUP_SETTLE:g} s)", "",
                  f"The worst failing runs (up to {STARTUP_RUNS}) again, with the only change that both "
                  "drives ramp up from rest, so that "
                  "the initial state (static equilibrium, at rest) is the same physical state in both bases. "
                  "This check diagnoses; it does not count towards the verdict.", "",
                  _comparison_table(validation.group("startup")), ""]
    lines += _diagnosis(validation)
    lines += ["### Convergence", "",
              f"{CONVERGENCE_CASE} as in Table 1 with a {CONVERGENCE_SETTLE:g} s settle window. As n_modes "
              "grows, FMU and reference run at the same dt (the FMU's default), so the difference is that of the two "
              "spatial discretisations:", "",
              _table(["n_modes", "max abs du_tip [mm]"],
                     [[n, f"{d * 1e3:.4f}"] for n, d in validation.convergence_modes]), "",
              f"As dt shrinks (FMU at n_modes = {CONVERGENCE_DT_MODES}, communication step = dt; "
              f"reference at dt = {CONVERGENCE_REFERENCE_DT * 1e3:g} ms), the FMU's time-stepping "
              "error falls until the basis difference remains:", "",
              _table(["dt [ms]", "max abs du_tip [mm]"],
                     [[f"{dt * 1e3:g}", f"{d * 1e3:.4f}"] for dt, d in validation.convergence_steps]), ""]
    return lines


THREE_STAGE_TITLE = "## Three stages: do the paper's claims carry over?"


def _boom_text(name):
    b = BOOMS[name]
    d = b["L3e0"] - b["L2e0"]
    return (f"L = {b['L1']:g} / {b['L2']:g} / {b['L3']:g} m, rhoA = {b['rhoA1']:g} / {b['rhoA2']:g} / "
            f"{b['rhoA3']:g} kg/m, EI = {b['EI1'] / 1e6:g} / {b['EI2'] / 1e6:g} / {b['EI3'] / 1e6:g} MN m2, "
            f"m_P = {b['m_P']:g} kg, L3e = L2e {'-' if d < 0 else '+'} {abs(d):g} m")


def _three_stage_section(validation):
    """The seven claims on the three-stage set beside their Table 1 verdicts, with the numbers."""
    lines = [THREE_STAGE_TITLE, ""]
    if not validation.three_stage_claims:
        return lines + [f"Not run: {validation.three_stage_note or 'no three-stage runs'}.", ""]
    two = validation.claims["table"]
    three = validation.three_stage_claims
    lines += [f"The paper's 14 strategies on the illustrative three-stage boom of docs/model.md#more-stages "
              f"(`--boom {THREE_STAGE_BOOM}`: {_boom_text(THREE_STAGE_BOOM)}), with synchronous telescoping: "
              "every stage extends out of the one before at v_B, so the tip moves at 2 v_B and the mass on "
              "stage 3 at v_P + 2 v_B. The cases (harness/paper/cases.py, THREE_STAGE_CASES; chosen in "
              "docs/harness.md#three-stage-cases) keep each motion inside the boom's limits: the 3S-MOCB cases "
              "move the mass 3 m on the constant beam with the tip at 16 m, the 3S-MOTB cases 1.5 m on "
              "stage 3 (forward from the joint X_2 with the tip at 18 m, backward from the tip at 16 m). "
              "Judged like Table 1 on the FMU's runs (formulation 1, drives at speed from t = 0), each claim "
              "reading 'the telescopic beam' as stage 3. The two-stage column is the Table 1 verdict "
              "(formulation 1) of the section above.", "",
              _table(["#", "claim", "two stages (Table 1)", "three stages"],
                     [[c.number, c.statement, _verdict(c), _verdict(t)] for c, t in zip(two, three)]), "",
              "### The numbers, three stages", ""]
    lines += [f"{c.number}. {_verdict(c)}: {c.evidence}" for c in three]
    lines += ["", "How firm the vibration verdicts are: the strongest case's peak-to-peak u_dyn in the motion "
              "over the next strongest's, and the next weakest's over the weakest's, per figure: "
              + "; ".join(_margins(validation.three_stage_metrics, f) for f in (3, 4, 5, 6)) + "."]
    lines += ["", "### Figures of merit, three stages", "",
              _metrics_table(validation.three_stage_metrics, THREE_STAGE_CASES), ""]
    return lines


def _margins(metrics, figure):
    values = sorted(metrics[c.name][VIBRATION] for c in cases_of_figure(figure, THREE_STAGE_CASES))
    return (f"Fig. {figure} strategies {(values[-1] - values[-2]) * 1e3:.2f} mm and "
            f"{(values[1] - values[0]) * 1e3:.2f} mm")


def _three_stage_validation(validation):
    compared = validation.group("three-stage")
    if not compared:
        return []
    staged = ", ".join(f"{c.name} {c.max_dL3e:.1e} m / {c.stage_mismatches}" for c in compared)
    return [f"### Three stages, {THREE_STAGE_BOOM} boom (settle {THREE_STAGE_SETTLE:g} s)", "",
            f"{', '.join(c.name for c in compared)} (see the three-stage claims section) against the reference, "
            "which solves N stages on a mesh whose every exposed part stretches with its own L_ke, to the "
            "same tolerances as Table 1.", "",
            _comparison_table(compared), "",
            f"Stage 3's exposed length L3e, max abs difference, and samples where the stage the mass is on "
            f"(stage_P) differs: {staged}.", ""]


def _standards_section(validation):
    """Table 1 through the FMI 2.0 and the FMI 3.0 FMU, side by side."""
    from harness.paper.validate import STANDARDS_TOLERANCE
    if not validation.standards:
        return []
    worst = max(validation.standards, key=lambda c: c.max_du_tip)
    verdict = "PASS" if all(c.passed for c in validation.standards) else "FAIL"
    rows = [[c.name, c.samples, f"{c.max_du_tip:.3e}", f"{c.t_max_du_tip:.3f}", "yes" if c.passed else "NO"]
            for c in validation.standards]
    return ["## FMI 2.0 and FMI 3.0 FMUs", "",
            f"**{verdict}**: every Table 1 case through {validation.fmu3_path} against {validation.fmu_path}, "
            f"both fed the drive table exactly at the same communication points (FMI 2.0 through input "
            f"derivatives, FMI 3.0 through the intermediate update, the table's value before each internal "
            f"step); the largest difference of u_tip is "
            f"{worst.max_du_tip:.3e} m ({worst.name}), tolerance {STANDARDS_TOLERANCE:g} m.", "",
            _table(["case", "samples", "max abs du_tip [m]", "at t [s]", "within"], rows), ""]
def _load_tolerance_text():
    return (f"{LOAD_TOLERANCE['F_root']:g} N on F_root and {LOAD_TOLERANCE['M_root']:g} N m on M_root")


def _base_section(validation):
    """The base-motion runs and the reference's own convergence of the loads."""
    lines = [f"### On a moving base (settle {validation.settle:g} s)", "",
             "Table 1 drives with the base's motion as inputs (docs/model.md#base-coupling), sampled at the "
             "communication points and given to both solvers alike, the FMU at "
             f"n_modes = {BASE_N_MODES} (its default below: see the n_modes table after the load convergence):", ""]
    lines += [f"- {name}: {text}" for name, text in validation.base_descriptions.items()]
    lines += ["", _comparison_table(validation.group("base")), ""]
    if validation.load_convergence:
        n, dt = LOAD_CONVERGENCE_DEFAULT
        mesh = [r for r in validation.load_convergence if r[2] == dt] or validation.load_convergence
        steps = [r for r in validation.load_convergence if r[2] != dt] or mesh
        mesh_F, mesh_M = max(r[3] for r in mesh), max(r[4] for r in mesh)
        dt_F, dt_M = max(r[3] for r in steps), max(r[4] for r in steps)
        lines += ["### The reference's own convergence of the loads", "",
                  f"The default reference ({n} + {n} elements, dt = {dt * 1e3:g} ms) against finer meshes at "
                  "the same dt and shorter steps on the same mesh (each at communication step = dt on the "
                  "default's input history), compared at the default's points (every dt) "
                  f"(settle {LOAD_CONVERGENCE_SETTLE:g} s). The change to the finest of each kind "
                  "estimates the default's own error:", "",
                  _table(["run", "elements per beam", "dt [ms]", "dF_root averaged [N]", "dM_root averaged [N m]",
                          "dF_root raw [N]", "dM_root raw [N m]", "du_tip [mm]"],
                         [[r[0], r[1], f"{r[2] * 1e3:g}", f"{r[3]:.2f}", f"{r[4]:.1f}", f"{r[5]:.1f}",
                           f"{r[6]:.0f}", f"{r[7] * 1e3:.4f}"] for r in validation.load_convergence]), "",
                  f"The verdict on the loads compares them averaged over {LOAD_WINDOW * 1e3:g} ms (a centred "
                  f"moving average, the band below about {1 / LOAD_WINDOW:g} Hz, which holds the chassis's "
                  "modes and the boom's first two or three). Unaveraged, the loads after an abrupt change "
                  "of an input (the drives' deceleration ramp) ring at frequencies that each solver carries "
                  "only as far as its modes and dt reach, so a raw tolerance would measure truncation, not "
                  "the boom; the raw differences are shown beside the averaged ones in the tables. "
                  "Runs with a velocity jump within one internal step show their loads but are not judged "
                  "on them: an end stop takes a drive's velocity to 0, and the mass crossing x = L1 while "
                  "the beam moves changes its ground speed by v_B, within one internal step (docs/model.md#kinematics"
                  "), so a_B or a = jump / dt and the loads' spike there grows as dt shrinks, in "
                  "both solvers alike.", "",
                  "The FMU and the reference are compared at the same dt with the same Newmark scheme, so "
                  "what the comparison can tell apart is the spatial discretisation; the tolerance is set "
                  f"against the reference's own spatial error, the mesh rows: at most {mesh_F:.1f} N and "
                  f"{mesh_M:.0f} N m averaged. The tolerance, {_load_tolerance_text()} averaged, is "
                  f"{LOAD_TOLERANCE['F_root'] / mesh_F:.0f} and {LOAD_TOLERANCE['M_root'] / mesh_M:.0f} times that, "
                  "so a failure is the FMU's and not the reference's. It is 0.14 % of the boom's weight "
                  "(17.7 kN) and 0.2 % of its moment with the tip at 19 m and the mass at 2 m (121 kN m).", "",
                  f"The dt rows are the time-step error at dt = {dt * 1e3:g} ms, which both solvers share: Newmark's "
                  "period error on modes 2 to 4, (omega dt)^2 / 12, accumulating over seconds of undamped "
                  "ringing; the rows fall as dt^2. Up to "
                  f"{dt_F:.0f} N and {dt_M:.0f} N m averaged against dt = {min(r[2] for r in steps) * 1e3:g} ms; "
                  f"the whole error at {dt * 1e3:g} ms is about 4/3 of that. The validation does not see it. A user who "
                  "needs the loads after a hard base input closer than that needs a smaller dt. These runs "
                  f"use the default's input history (each input reached linearly one {dt * 1e3:g} ms step after it is "
                  f"set, as both solvers do at a {dt * 1e3:g} ms communication step). Fed a finer sampling of the inputs "
                  "themselves, they would measure that one-step lag of the co-simulation instead, which is "
                  "first order in the step.", ""]
    if validation.load_modes:
        lines += [f"### The FMU's loads on a moving base against n_modes ({LOAD_MODES_RUN})", "",
                  _table(["n_modes", "max abs du_tip [mm]", "dF_root averaged [N]", "dM_root averaged [N m]",
                          "dF_root raw [N]"],
                         [[n, f"{du * 1e3:.4f}", f"{dF:.2f}", f"{dM:.1f}", f"{raw:.1f}"]
                          for n, du, dF, dM, raw in validation.load_modes]), "",
                  "After the heave step the boom rings for seconds without damping. The loads weigh modes "
                  "2 to 4 by their accelerations, so the small errors of those modes' frequencies (the "
                  "modal basis converges from above) drift the loads apart over the settle window. This "
                  "is the FMU's modal convergence, not the reference's: the difference falls to a few N "
                  f"at 16 modes. The base-motion runs are therefore judged at n_modes = {BASE_N_MODES}; "
                  "the Table 1 and extra runs, with far weaker vibration, at the default.", ""]
    return lines


def _figures_section(out):
    lines = ["## Figures", ""]
    for number in FIGURES:
        name = figure_filename(number)
        if os.path.isfile(os.path.join(out, name)):
            lines += [f"![Fig. {number} redrawn]({name})", ""]
        else:
            lines += [f"(Fig. {number}: {name} not found; run `python -m harness figures`)", ""]
    if os.path.isfile(os.path.join(out, U_DYN_FIGURE)):
        lines += [f"![u_dyn of all cases]({U_DYN_FIGURE})", ""]
    return lines


def _summary(validation):
    checked = validation.checked
    failed = [c for c in checked if not c.passed]
    worst = max(checked, key=lambda c: c.max_du_tip)
    if failed:
        groups = sorted({c.group for c in failed})
        verdict = (f"**FAIL**: {len(failed)} of {len(checked)} runs differ from the reference by more than "
                   f"{TOLERANCE * 1e3:g} mm on u_tip or {_load_tolerance_text()} (worst u_tip "
                   f"{worst.max_du_tip * 1e3:.3f} mm, {worst.name}; failing: "
                   f"{', '.join(c.name for c in failed[:6])}; groups: {', '.join(groups)}). "
                   "See the validation section.")
    else:
        verdict = (f"**PASS**: all {len(checked)} runs agree with the reference within {TOLERANCE * 1e3:g} mm "
                   f"on u_tip (worst {worst.max_du_tip * 1e3:.4f} mm, {worst.name}) and within "
                   f"{_load_tolerance_text()}.")
    lines = ["## Summary", "", f"- Validation of the FMU: {verdict}"]
    if validation.standards:
        worst = max(validation.standards, key=lambda c: c.max_du_tip)
        lines.append(f"- FMI 3.0 FMU against FMI 2.0 FMU, Table 1: largest u_tip difference "
                     f"{worst.max_du_tip:.3e} m ({worst.name}).")
    for variant, name in CLAIM_VARIANTS.items():
        claims = validation.claims[variant]
        holding = [c.number for c in claims if c.holds]
        failing = [c.number for c in claims if not c.holds]
        text = f"{len(holding)} of {len(claims)} hold"
        if failing:
            text += f" (not: {', '.join(str(n) for n in failing)})"
        lines.append(f"- The paper's claims, {name}: {text}.")
    if validation.three_stage_claims:
        holding = [c.number for c in validation.three_stage_claims if c.holds]
        failing = [c.number for c in validation.three_stage_claims if not c.holds]
        lines.append(f"- The paper's claims on the three-stage boom: {len(holding)} of "
                     f"{len(validation.three_stage_claims)} hold"
                     + (f" (not: {', '.join(str(n) for n in failing)})" if failing else "") + ".")
    return lines + [""]


def render_report(validation, out):
    lines = ["# TelescopicBeam: the paper's Table 1 through the FMU", "",
             "Generated by `python -m harness validate` (after `table`, `figures` and, for its section, "
             "`sweep --out results/sweep`; `make demo` runs all four). Sections: a summary, how the cases are "
             "run, the figures, the figures of merit, the paper's claims under both formulations with two "
             "cross-checks, a strategy sweep when one was run, and the validation of the FMU against the "
             "independent finite-element reference.", ""]
    lines += _summary(validation)
    lines += ["## How the cases are run", "",
              f"- FMU: `{validation.fmu_path}`, default parameters (the paper's values), n_modes = "
              f"{validation.n_modes}; the harness's master (harness/master/profile_master.py, on fmpy's "
              "FMU2Slave) feeds each drive's value and slope (fmi2SetRealInputDerivatives) at every "
              "communication point and at the drive table's corners, so the FMU follows the table "
              f"exactly; outputs every {validation.step * 1e3:g} ms.",
              "- Table 1 as docs/model.md#table-1 reads it: the column printed L2e is the tip position "
              "L1 + L2e; z_P0 and z_a are ground positions; the motion lasts until the mass reaches z_a, "
              "with ground speed v_P on the constant beam and v_P + v_B on the telescopic beam.",
              "- Start: the FMU's initial state (initial_state = 1: static equilibrium of the initial "
              "configuration) with both drives already at speed; the tip velocity this gives at t = 0 is "
              "the column v_tip(0) of the validation tables. At arrival both drives decelerate "
              f"linearly to zero over {validation.ramp:g} s, then rest for {validation.settle:g} s. "
              "Arrival is when the ramp starts: the mass moves on during the ramp by half its ground "
              f"speed times the ramp ({1.5 * validation.ramp / 2:g} m at 1.5 m/s).",
              "- MOTB-PFM starts the mass at the joint x = L1. The model counts x_P = L1 as the constant "
              "beam, where the ground speed is v_P alone, so MOTB-PFM-4 (v_P = 0) would never move; the "
              f"harness starts these cases {JOINT_OFFSET * 1e6:g} micrometre past the joint, on the "
              "telescopic beam.",
              "- Four cases extend to exactly the 20 m limit at arrival (MOCB-PFM-2, MOCB-PBM-2, "
              "MOTB-PFM-4, MOTB-PBM-2): their telescopic drive stops on the model's end stop, within "
              "one internal step, not over the ramp, which shows in the settle window (column 'end stop "
              "reached'). The paper's reading says every extending case ends at the limit; with the ground-speed "
              "rule MOTB-PFM-2 (1.5 s at 0.5 m/s from 17 m) ends at 17.75 m.", ""]
    lines += _figures_section(out)
    lines += ["## Figures of merit, formulation 1", "",
              "Motion: 0 <= t <= arrival. Settle: from the end of the ramp to the end of the run. "
              "Sag = -u (positive downward); 'sag at end' is the static sag of the final configuration.",
              "", _metrics_table(validation.metrics["table"]), ""]
    lines += _claims_section(validation)
    lines += _three_stage_section(validation)
    lines += ["## Vibration during the motion, variant by variant", "",
              "Peak-to-peak u_dyn during the motion in each variant of the claims table, and for "
              "comparison in the settle window after the stop (formulation 1):", "",
              _formulation_table(validation), ""]
    lines += sweep_section(out)
    lines += quiet_section(out)
    lines += vehicle_section(out)
    lines += _validation_section(validation)
    lines += _standards_section(validation)
    return "\n".join(lines) + "\n"


def write_report(validation, out):
    path = os.path.join(out, REPORT)
    write_text(path, render_report(validation, out))
    return path
