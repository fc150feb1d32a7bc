"""Command line of the harness: parse, dispatch, and turn expected errors into one line.

Every HarnessError (bad input, missing FMU or results) prints `error: ...` on
stderr and exits with 2; a failed validation exits with 1 after writing its report.
"""

import argparse
import os
import sys

from harness.errors import HarnessError
from harness.motion.profiles import DEFAULT_RAMP, DEFAULT_SETTLE

DEFAULT_FMU = "build/TelescopicBeam.fmu"
DEFAULT_FMU3 = "build/TelescopicBeam-fmi3.fmu"
DEFAULT_OUT = "results"


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise HarnessError(message)


def _common(parser, fmu=True, out=True, windows=True):
    if fmu:
        parser.add_argument("--fmu", default=DEFAULT_FMU, help=f"FMU to simulate (default {DEFAULT_FMU})")
    if out:
        parser.add_argument("--out", default=DEFAULT_OUT, help=f"results directory (default {DEFAULT_OUT}/)")
    if windows:
        parser.add_argument("--ramp", type=float, default=DEFAULT_RAMP,
                            help=f"deceleration ramp after arrival [s] (default {DEFAULT_RAMP:g})")
        parser.add_argument("--settle", type=float, default=DEFAULT_SETTLE,
                            help=f"rest window after the ramp [s] (default {DEFAULT_SETTLE:g})")


def _step(parser, default=None):
    from harness.master.simulate import COMMUNICATION_STEP
    default = COMMUNICATION_STEP if default is None else default
    parser.add_argument("--step", type=_milliseconds, default=default, metavar="MS",
                        help=f"communication step: outputs every MS milliseconds (default {default * 1e3:g}); "
                             "the drives follow their table exactly at any step")


def _milliseconds(text):
    try:
        value = float(text) * 1e-3
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of milliseconds: '{text}'") from None
    from harness.master.simulate import check_step
    try:
        return check_step(value)
    except HarnessError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _boom(parser):
    from harness.paper.cases import BOOMS
    parser.add_argument("--boom", choices=tuple(BOOMS), default="paper",
                        help="a named boom and its scenario set: paper (two stages, Table 1, the default) or "
                             "three-stage (docs/model.md#more-stages, the three-stage cases)")


def _startup(parser):
    parser.add_argument("--startup", type=float, default=0.0,
                        help="accelerate both drives from rest over this time [s] "
                             "(default 0: at speed from t = 0, as docs/model.md#table-1)")


def build_parser():
    parser = _Parser(prog="python -m harness",
                     description="Table 1 of the telescopic-boom paper through the TelescopicBeam FMU.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("table", help="simulate the 14 cases of Table 1, one CSV each")
    _common(p)
    _startup(p)
    _step(p)
    p = sub.add_parser("figures", help="redraw Figs. 3-6 and the u_dyn figure from the CSVs")
    _common(p, fmu=False, windows=False)
    p = sub.add_parser("validate", help="FMU against the reference solver and the paper's claims; writes report.md")
    _common(p)
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: one per core; 0: serial)")
    _step(p)
    p.add_argument("--fmu3", default=DEFAULT_FMU3,
                   help=f"FMI 3.0 FMU whose Table 1 runs are compared with --fmu's (default {DEFAULT_FMU3}; "
                        "'none' skips the comparison)")
    p = sub.add_parser("run", help="one case or a custom motion; prints the figures of merit")
    _common(p, out=False)
    _startup(p)
    _step(p)
    p.add_argument("case", nargs="?", help="a Table 1 case name, e.g. MOTB-PBM-3")
    p.add_argument("--vP", type=float, help="mass velocity relative to its beam [m/s]")
    p.add_argument("--vB", type=float, help="extension velocity [m/s]")
    p.add_argument("--start", type=float, help="initial ground position of the mass [m] (default: FMU xP0)")
    p.add_argument("--dest", type=float, help="destination of the mass [m]")
    p.add_argument("--tip0", type=float, help="initial tip position L1 + L2e [m] (default: FMU L1 + L2e0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="an FMU parameter (repeatable)")
    p.add_argument("--csv", help="also write the run's series to this CSV")
    _sweep_parser(sub)
    _plan_parser(sub)
    p = sub.add_parser("quiet", help="Table 1 from rest to rest: naive 0.2 s ramps, one-period ramps and the "
                                     "planner's profile per case; out/quiet/ (read by validate's report)")
    _common(p, windows=False)
    p.add_argument("--budget", type=int, help="planner runs per case (default 12)")
    p.add_argument("--max-force-P", type=float, help="the planner's limit on peak |F_drive_P| [N] (default: none)")
    p.add_argument("--max-force-B", type=float, help="the planner's limit on peak |F_drive_B| [N] (default: none)")
    p.add_argument("--scheduler", help="address of an existing dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core; 0: serial)")
    _boom(p)
    _vehicle_parser(sub)
    _loads_parser(sub)
    return parser


def _loads_parser(sub):
    from harness.paper.load_accuracy import MOTIONS
    p = sub.add_parser("loads", help="the loads study of docs/verification.md: F_root, M_root and u_tip of the FMU "
                                     "over n_modes x dt and of the reference over elements x dt, against the "
                                     "reference at --yardstick; one CSV and one table per motion under --out")
    _common(p, windows=False)
    p.set_defaults(out=f"{DEFAULT_OUT}/loads")
    p.add_argument("--motion", action="append", choices=tuple(MOTIONS), default=None,
                   help="a run of the study (repeatable; default all three)")
    p.add_argument("--modes", type=_integers, default=(8, 9, 10, 12, 16), metavar="N,N,...",
                   help="the FMU's n_modes (default 8,9,10,12,16)")
    p.add_argument("--dt", type=_millisecond_list, default=(1e-3, 5e-4, 4e-4, 2.5e-4), metavar="MS,MS,...",
                   help="the FMU's dt [ms] (default 1,0.5,0.4,0.25)")
    p.add_argument("--references", type=_discretisations, default=(), metavar="EL:MS,...",
                   help="reference discretisations to compare, elements per beam:dt [ms] (default none)")
    p.add_argument("--yardstick", type=_discretisation, default=(40, 6.25e-5), metavar="EL:MS",
                   help="the reference everything is judged against (default 40:0.0625)")


def _integers(text):
    try:
        return tuple(int(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a list of integers: '{text}'") from None


def _millisecond_list(text):
    return tuple(_positive_ms(x) for x in text.split(","))


def _positive_ms(text):
    try:
        value = float(text) * 1e-3
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of milliseconds: '{text}'") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"a time step must be positive, got {text} ms")
    return value


def _discretisation(text):
    elements, sep, ms = text.partition(":")
    try:
        n = int(elements)
    except ValueError:
        n = 0
    if not sep or n < 1:
        raise argparse.ArgumentTypeError(f"not ELEMENTS:MS: '{text}'")
    return n, _positive_ms(ms)


def _discretisations(text):
    return tuple(_discretisation(x) for x in text.split(","))


def _plan_parser(sub):
    from harness.planning.problem import Limits
    DEFAULTS = vars(Limits())
    p = sub.add_parser("plan", help="the fastest rest-to-rest drive profile that meets drive and vibration "
                                    "limits (simulated search on dask); drive table CSV, figure, figures of merit")
    _common(p, windows=False)
    p.set_defaults(out="results/plan")
    p.add_argument("case", nargs="?", help="a case name of the boom's set (Table 1, or the three-stage cases "
                                           "with --boom three-stage): its start, destination and extension")
    _boom(p)
    p.add_argument("--start", type=float, help="initial ground position of the mass [m] (default: FMU xP0)")
    p.add_argument("--dest", type=float, help="destination of the mass [m]")
    p.add_argument("--tip0", type=float, help="initial tip position L1 + L2e [m], the last stage's tip with more "
                                              "stages (default: the start configuration of the FMU or --boom)")
    p.add_argument("--tip1", type=float, help="final tip position [m] (default: tip0, no extension)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="an FMU parameter (repeatable)")
    for option, key, unit in (("--vP-max", "v_P", "m/s"), ("--vB-max", "v_B", "m/s"),
                              ("--aP-max", "a_P", "m/s^2"), ("--aB-max", "a_B", "m/s^2")):
        p.add_argument(option, type=float, default=DEFAULTS[key],
                       help=f"limit [{unit}] (default {DEFAULTS[key]:g})")
    p.add_argument("--residual", type=float, default=DEFAULTS["residual"] * 1e3,
                   help=f"peak-to-peak u_dyn after the stop [mm] (default {DEFAULTS['residual'] * 1e3:g})")
    p.add_argument("--motion-vibration", type=float, help="peak-to-peak u_dyn during the motion [mm] (default: none)")
    p.add_argument("--a-tip", type=float, help="peak |a_tip| [m/s^2] (default: none)")
    p.add_argument("--max-force-P", type=float,
                   help="peak |F_drive_P|, the mass drive's force [N] (default: none)")
    p.add_argument("--max-force-B", type=float,
                   help="peak |F_drive_B|, the extension drive's force [N] (default: none)")
    p.add_argument("--shapes", default="linear,scurve,zv,zvd", help="ramp shapes to search (default all four)")
    p.add_argument("--mP-range", help="plan for every m_P in LO:HI [kg] (worst of LO, middle, HI)")
    p.add_argument("--budget", type=int, help="simulations the search may spend (default 40)")
    p.add_argument("--robustness", action="store_true",
                   help="also the residual against m_P -30..+30 %% and EI1, EI2 -10..+10 %% per shape")
    p.add_argument("--scheduler", help="address of an existing dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core; 0: serial)")


def _vehicle_parser(sub):
    from harness.vehicle.chassis import Chassis
    from harness.vehicle.cosim import COUPLINGS
    from harness.vehicle.study import DEFAULT_STEP, DEFAULT_ZETA
    p = sub.add_parser("vehicle", help="the FMU on a truck that rolls on its suspension (Table 1 and a sweep "
                                       "strategy), wheel loads and the explicit exchange's stability")
    _common(p)
    p.set_defaults(out=f"{DEFAULT_OUT}/vehicle")
    p.add_argument("--step", type=_milliseconds, default=DEFAULT_STEP, metavar="MS",
                   help=f"communication step of the explicit exchange [ms] (default {DEFAULT_STEP * 1e3:g}), "
                        "in milliseconds like the other commands' --step")
    p.add_argument("--coupling", choices=COUPLINGS, default=COUPLINGS[0],
                   help=f"how the boom's loads reach the chassis (default {COUPLINGS[0]}; see docs/vehicle.md)")
    p.add_argument("--chassis-fmu", default=None,
                   help="the chassis FMU (default: TruckChassis.fmu beside --fmu); its model description "
                        "holds the allowed range of each option below")
    chassis = Chassis()
    for name, unit, text in (("mass", "kg", "chassis mass, everything but the boom"),
                             ("roll_inertia", "kg m2", "roll inertia about the centre of mass"),
                             ("half_track", "m", "lateral position of the suspension either side"),
                             ("spring", "N/m", "suspension stiffness, each side"),
                             ("damper", "N s/m", "suspension damping, each side"),
                             ("turret_height", "m", "the boom's root above the centre of mass"),
                             ("turret_offset", "m", "the root from the centre of mass towards the boom side")):
        option = "--" + ("chassis-mass" if name == "mass" else name.replace("_", "-"))
        p.add_argument(option, dest=f"chassis_{name}", type=float, default=getattr(chassis, name),
                       help=f"{text} [{unit}] (default {getattr(chassis, name):g})")
    p.add_argument("--strategy", action="append", default=None, metavar="NAME,vP,vB,START,DEST,TIP0",
                   help="a strategy to run besides Table 1 (repeatable; default the fastest corner of the "
                        "demo's sweep grid, SWEEP-FASTEST,-2,-0.5,18.5,15.5,18.5)")
    p.add_argument("--zeta", type=float, default=DEFAULT_ZETA,
                   help=f"the boom's modal damping ratio in these runs (default {DEFAULT_ZETA:g}; see docs/vehicle.md)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: one per core; 0: serial)")


def _sweep_parser(sub):
    from harness.sweep.driver import DEFAULT_VIBRATION, SWEEP_STEP
    p = sub.add_parser("sweep", help="a grid of v_P, v_B and FMU parameters on dask.distributed; "
                                     "sweep.csv, pareto.csv and heat maps")
    _common(p)
    p.add_argument("--vP", default="0", help="v_P [m/s]: a value, a,b,c or start:stop:count (write --vP=-2:-0.5:7)")
    p.add_argument("--vB", default="0", help="v_B [m/s]: a value, a,b,c or start:stop:count")
    p.add_argument("--start", type=float, help="initial ground position of the mass [m] (default: FMU xP0)")
    p.add_argument("--dest", type=float, help="destination of the mass [m] (required)")
    p.add_argument("--tip0", type=float, help="initial tip position L1 + L2e [m] (default: FMU L1 + L2e0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUES",
                   help="an FMU parameter: a value, a list or a range (repeatable)")
    p.add_argument("--list", help="CSV of runs, columns v_P, v_B and/or FMU parameters")
    p.add_argument("--scheduler", help="address of an existing dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core; 0: serial)")
    p.add_argument("--batch", type=int, help="runs per task (default: about four tasks per worker)")
    p.add_argument("--vibration", default=DEFAULT_VIBRATION,
                   help=f"figure of merit for the Pareto front against time (default {DEFAULT_VIBRATION})")
    p.add_argument("--shape", help="ramp shapes, a list of linear, scurve, zv, zvd: rest-to-rest runs "
                                   "with these ramps on both drives")
    p.add_argument("--start-ramp", help="start ramps (a value, a,b,c or start:stop:count): rest-to-rest runs")
    p.add_argument("--stop-ramp", help="stop ramps (a value, a,b,c or start:stop:count): rest-to-rest runs")
    p.add_argument("--start-unit", default="s", help="unit of --start-ramp: s or period (of the local f1)")
    p.add_argument("--stop-unit", default="s", help="unit of --stop-ramp: s or period (of the local f1)")
    _step(p, SWEEP_STEP)


def _table(a):
    from harness.paper.table import run_table
    run_table(a.fmu, a.out, a.ramp, a.settle, a.startup, step=a.step)
    return 0


def _figures(a):
    from harness.paper.figures import draw_all
    from harness.paper.table import load_table
    motions, series = load_table(a.out)
    for path in draw_all(motions, series, a.out):
        print(path)
    return 0


def _validate(a):
    from harness.report import write_report
    from harness.paper.validate import LOAD_TOLERANCE, STANDARDS_TOLERANCE, TOLERANCE, run_validation
    fmu3 = None if a.fmu3 == "none" else a.fmu3
    if fmu3 == DEFAULT_FMU3 and not os.path.isfile(fmu3):
        print(f"note: {fmu3} not built, Table 1 is not compared with the FMI 3.0 FMU", file=sys.stderr)
        fmu3 = None
    result = run_validation(a.fmu, a.ramp, a.settle, a.workers, step=a.step, fmu3_path=fmu3)
    print(write_report(result, a.out))
    if result.standards:
        worst = max(result.standards, key=lambda c: c.max_du_tip)
        print(f"FMI 3.0 against FMI 2.0, Table 1: largest u_tip difference {worst.max_du_tip:.3e} m ({worst.name})")
        if not all(c.passed for c in result.standards):
            print(f"validation FAILED: the FMI 3.0 FMU differs from the FMI 2.0 FMU by more than "
                  f"{STANDARDS_TOLERANCE:g} m on u_tip", file=sys.stderr)
            return 1
    if not result.passed:
        worst = max(result.checked, key=lambda c: c.max_du_tip)
        failed = [c for c in result.checked if not c.passed]
        print(f"validation FAILED: {len(failed)} runs ({', '.join(c.name for c in failed[:4])}); worst u_tip "
              f"{worst.name}, {worst.max_du_tip * 1e3:.3f} mm (tolerance {TOLERANCE * 1e3:g} mm; loads "
              f"{LOAD_TOLERANCE['F_root']:g} N, {LOAD_TOLERANCE['M_root']:g} N m)", file=sys.stderr)
        return 1
    return 0


def _run(a):
    from harness.run import run_one
    custom = {k: getattr(a, k) for k in ("vP", "vB", "start", "dest", "tip0") if getattr(a, k) is not None}
    if a.case and custom:
        raise HarnessError("give a case name or a custom motion (--vP --vB --start --dest --tip0), not both")
    if not a.case and "dest" not in custom:
        raise HarnessError("give a case name or a custom motion with at least --dest")
    print(run_one(a.fmu, a.case, a.vP or 0.0, a.vB or 0.0, a.start, a.dest, a.tip0,
                  a.ramp, a.settle, a.set, a.csv, a.startup, a.step))
    return 0


def _sweep(a):
    from harness.sweep.driver import sweep_command
    return sweep_command(a)


def _vehicle(a):
    from harness.vehicle.study import vehicle_command
    return vehicle_command(a)


def _quiet(a):
    from harness.planning.cases import CASE_BUDGET, QUIET_CSV, quiet_folder, run_quiet_cases
    import os
    if a.budget is not None and a.budget < 8:
        raise HarnessError(f"--budget must be at least 8 runs per case, got {a.budget}")
    if a.workers is not None and a.workers < 0:
        raise HarnessError(f"--workers must be 0 (serial) or more, got {a.workers}")
    from harness.planning.problem import Limits, check_limits
    limits = Limits(F_P=a.max_force_P, F_B=a.max_force_B)
    check_limits(limits)
    run_quiet_cases(a.fmu, a.out, a.workers, a.scheduler, a.budget or CASE_BUDGET, limits=limits, boom=a.boom)
    print(os.path.join(a.out, quiet_folder(a.boom), QUIET_CSV))
    return 0


def _loads(a):
    from harness.paper.load_accuracy import MOTIONS, run_study
    settings = [(0, 0.0)] + [(n, dt) for n in a.modes for dt in a.dt]
    for path in run_study(a.fmu, a.out, a.motion or list(MOTIONS), settings, a.references, a.yardstick):
        print(path)
    return 0


def _plan(a):
    from harness.planning.job import plan_command
    return plan_command(a)


COMMANDS = {"table": _table, "figures": _figures, "validate": _validate, "run": _run, "sweep": _sweep,
            "plan": _plan, "quiet": _quiet, "vehicle": _vehicle, "loads": _loads}


def main(argv=None):
    try:
        args = build_parser().parse_args(argv)
        return COMMANDS[args.command](args)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
