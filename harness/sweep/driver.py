"""The `sweep` job: a grid (or a list) of drive speeds and FMU parameters for one
start, destination and initial tip, each run reduced to the figures of merit
of harness.motion.metrics, written to DIR/sweep.csv, its Pareto front of time against
vibration to DIR/pareto.csv, and heat maps beside them.

Axes: `--vP`, `--vB` and every `--set NAME=...` take a value, a list a,b,c or
a range start:stop:count (count points, ends included); the runs are their
Cartesian product, times the rows of `--list FILE` (a CSV whose columns are
v_P, v_B or FMU parameters). A motion whose mass can never reach the
destination (cases.motion_duration) is a row with status "unreachable", not an
error; an end stop is the end_stop figure of merit.

Everything the user can get wrong is checked before the first run: the grid,
the parameter names and values, the geometry, an existing sweep.csv of
another sweep, the scheduler address. The CSV is rewritten atomically after
every batch, so an interrupted sweep restarted with the same arguments runs
only what is missing (and the runs that failed).
"""

import csv
import io
import itertools
import json
import math
import os
import sys

from harness.motion.geometry import check_geometry, motion_duration
from harness.errors import HarnessError
from harness.motion.profiles import DEFAULT_RAMP, DEFAULT_SETTLE, plan_motion
from harness.io import write_text
from harness.motion.metrics import METRICS
from harness.master.simulate import check_step, load_fmu, parse_assignments, run_parameters

# The sweep's communication (output) step. The drives follow their table at
# any step; the step only sets how often the outputs are sampled: a coarser
# one lowers the sampled peaks of |a_tip| (modes at 34-54 Hz), 1 ms keeps
# every figure of merit (docs/performance.md#what-the-communication-step-does).
SWEEP_STEP = 1e-3  # s

SWEEP_CSV = "sweep.csv"
PARETO_CSV = "pareto.csv"
SETTINGS_JSON = "sweep.json"

OK, UNREACHABLE, ERROR = "ok", "unreachable", "error"
METRIC_KEYS = tuple(key for key, _, _, _ in METRICS)
TIME_KEY = "time_to_destination"
DEFAULT_VIBRATION = "u_dyn_peak_motion"
DRIVES = ("v_P", "v_B")
# Axes of the rest-to-rest profiles (harness.motion.rest_to_rest): with any of
# them the runs start and end at rest, with these ramps on both drives.
PROFILE_AXES = ("shape", "start_ramp", "stop_ramp")
TEXT_AXES = ("shape",)


# ------------------------------------------------------------------ the grid
def parse_axis(label, text):
    """Values of one axis from 'x', 'a,b,c' or 'start:stop:count'."""
    text = str(text).strip()
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise ValueError
            start, stop = float(parts[0]), float(parts[1])
            count = int(parts[2])
            if count < 1:
                raise HarnessError(f"empty grid: {label} range '{text}' has {count} points")
            if count == 1 and start != stop:
                raise HarnessError(f"{label} range '{text}': one point cannot span {start:g} to {stop:g}")
            values = [start + (stop - start) * k / (count - 1) for k in range(count)] if count > 1 else [start]
        else:
            values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise HarnessError(f"{label} expects a value, a list a,b,c or a range start:stop:count, "
                           f"got '{text}'") from None
    if not values:
        raise HarnessError(f"empty grid: no value for {label}")
    if not all(math.isfinite(v) for v in values):
        raise HarnessError(f"{label} values must be finite, got '{text}'")
    return values


def parse_set_axes(assignments):
    """{name: values} from repeated --set NAME=VALUES."""
    axes = {}
    for text in assignments or ():
        name, sep, values = text.partition("=")
        name = name.strip()
        if not sep or not name:
            raise HarnessError(f"--set expects NAME=VALUES, got '{text}'")
        if name in DRIVES:
            raise HarnessError(f"{name} is a drive: give it with --{name.replace('_', '')}")
        if name in PROFILE_AXES:
            raise HarnessError(f"{name} is a profile axis: give it with --{name.replace('_', '-')}")
        axes[name] = parse_axis(name, values)
    return axes


def read_list(path):
    """(column names, rows of floats) of a --list CSV."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as exc:
        raise HarnessError(f"cannot read the run list {path}: {exc.strerror}") from None
    if len(rows) < 2:
        raise HarnessError(f"empty grid: the run list {path} has no runs")
    names = [n.strip() for n in rows[0]]
    if len(set(names)) != len(names):
        raise HarnessError(f"the run list {path} repeats a column")
    values = []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(names):
            raise HarnessError(f"{path} line {line}: {len(row)} values for {len(names)} columns")
        try:
            values.append([float(c) for c in row])
        except ValueError:
            raise HarnessError(f"{path} line {line}: not a number in {row}") from None
        if not all(math.isfinite(v) for v in values[-1]):
            raise HarnessError(f"{path} line {line}: values must be finite")
    return names, values


def grid_points(axes, listed=None):
    """(column names, list of value tuples): the rows of the list (if any) times
    the Cartesian product of the axes the list does not give."""
    list_names, list_rows = listed if listed else ([], [()])
    axis_names = [n for n in axes if n not in list_names]
    names = list(list_names) + axis_names
    ordered = [n for n in DRIVES if n in names] + [n for n in names if n not in DRIVES]
    points = []
    for row in list_rows:
        for combo in itertools.product(*(axes[n] for n in axis_names)):
            values = dict(zip(list_names, row))
            values.update(zip(axis_names, combo))
            points.append(tuple(values[n] for n in ordered))
    if not points:
        raise HarnessError("empty grid: no runs to do")
    return ordered, points


# ------------------------------------------------------------------ planning
def _typed_overrides(fmu, names, values):
    """FMU start values of one point, checked by the harness's own --set parser."""
    texts = []
    for name, value in zip(names, values):
        if name in DRIVES or name in PROFILE_AXES:
            continue
        variable = fmu.parameters.get(name)
        integral = variable is not None and variable.type in ("Integer", "Enumeration", "Boolean")
        texts.append(f"{name}={int(value) if integral and float(value).is_integer() else repr(value)}")
    return parse_assignments(fmu, texts)


def plan_points(fmu, names, points, start, dest, tip0, ramp, settle, units=None):
    """[(Motion or None, unreachable reason or None)] for every point.
    A geometry off the boom is bad input (HarnessError); a destination the
    drives never reach is a result. With profile axes (`units` = (start unit,
    stop unit)) each point is a rest-to-rest motion over the distances of its
    constant-speed motion; a motion no rest-to-rest profile can do (the mass
    crossing the joint while the beam moves) is a result too."""
    plans = []
    frequency_maps = {}
    for values in points:
        point = dict(zip(names, values))
        overrides = _typed_overrides(fmu, names, values)
        parameters = run_parameters(fmu, overrides)
        x0 = parameters["xP0"] if start is None else start
        tip = parameters["L1"] + parameters["L2e0"] if tip0 is None else tip0
        label = run_label(point)
        try:
            check_geometry(x0, dest, tip, parameters)
        except HarnessError as exc:
            raise HarnessError(f"run {label}: {exc}") from None
        v_P, v_B = point.get("v_P", 0.0), point.get("v_B", 0.0)
        try:
            motion_duration(v_P, v_B, x0, dest, tip, parameters)
        except HarnessError as exc:
            plans.append((None, str(exc)))
            continue
        if units is None:
            motion = plan_motion(label, v_P, v_B, x0, dest, tip, parameters, ramp, settle, overrides)
        else:
            try:
                motion = _profile_motion(fmu, label, point, v_P, v_B, x0, dest, tip, parameters, settle,
                                         overrides, units, frequency_maps)
            except HarnessError as exc:
                plans.append((None, str(exc)))
                continue
        plans.append((motion, None))
    return plans


def _profile_motion(fmu, label, point, v_P, v_B, x0, dest, tip, parameters, settle, overrides, units,
                    frequency_maps):
    from harness.motion.rest_to_rest import drive_distances, rest_to_rest_motion, uniform_spec
    travel = drive_distances(v_P, v_B, x0, dest, tip, parameters)
    spec = uniform_spec(point.get("shape", "linear"), point["start_ramp"], point["stop_ramp"], units[1], units[0])
    frequency_at = None
    if spec.needs_frequency():
        frequency_at = frequency_map(fmu, overrides, travel, frequency_maps)
    motion, _, _ = rest_to_rest_motion(label, spec, travel, parameters, frequency_at, settle, overrides,
                                       float(parameters.get("zeta", 0.0) or 0.0))
    return motion


def frequency_map(fmu, overrides, travel, cache):
    """The f1 map of one travel and one set of parameters, made once."""
    from harness.master.frequency import FrequencyLookup, travel_map
    key = (tuple(sorted(overrides.items())), travel)
    if key not in cache:
        lookup = FrequencyLookup(fmu, overrides)
        try:
            cache[key] = travel_map(lookup, travel)
        finally:
            lookup.close()
    return cache[key]


def run_label(point):
    return " ".join(f"{n}={v}" if n in TEXT_AXES else f"{n}={v:g}" for n, v in point.items())


# ------------------------------------------------------------------ rows and files
def columns(names):
    return list(names) + ["status"] + list(METRIC_KEYS) + ["error"]


def _axis_literal(name, value):
    return str(value) if name in TEXT_AXES else repr(float(value))


def point_key(names, row):
    """Identity of a run for resuming: its axis values, exactly as written."""
    return tuple(_axis_literal(n, row[n]) for n in names)


def result_row(names, values, status, metrics=None, error=""):
    row = {n: (str(v) if n in TEXT_AXES else float(v)) for n, v in zip(names, values)}
    row["status"] = status
    for key in METRIC_KEYS:
        row[key] = float(metrics[key]) if metrics else float("nan")
    row["error"] = error or ""
    return row


def format_rows(header, rows):
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([repr(row[c]) if isinstance(row[c], float) else row[c] for c in header])
    return buffer.getvalue()


def read_rows(path):
    """Rows of a sweep.csv or pareto.csv: numbers as floats, status and error as text."""
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        rows = []
        for raw in reader:
            rows.append({k: (v if k in ("status", "error") + TEXT_AXES else float(v)) for k, v in raw.items()})
        return reader.fieldnames or [], rows


def _settings(fmu_digest, names, start, dest, tip0, ramp, settle, step):
    return {"fmu_sha256": fmu_digest, "columns": list(names), "start": start, "dest": dest,
            "tip0": tip0, "ramp": ramp, "settle": settle, "step": step}


def load_previous(out, settings, keys):
    """{key: row} of the finished runs of an earlier, interrupted run of this
    same sweep in `out`; HarnessError when `out` holds another sweep."""
    csv_path = os.path.join(out, SWEEP_CSV)
    if not os.path.isfile(csv_path):
        return {}
    settings_path = os.path.join(out, SETTINGS_JSON)
    try:
        with open(settings_path, encoding="utf-8") as f:
            previous = json.load(f)
    except (OSError, ValueError):
        previous = None
    if previous != settings:
        differs = ("no " + SETTINGS_JSON if previous is None else
                   ", ".join(k for k in settings if previous.get(k) != settings[k]))
        raise HarnessError(f"{csv_path} holds another sweep ({differs} differs): "
                           f"give another --out or remove it")
    header, rows = read_rows(csv_path)
    if header != columns(settings["columns"]):
        raise HarnessError(f"{csv_path} has other columns than this sweep: give another --out or remove it")
    done = {}
    for row in rows:
        key = point_key(settings["columns"], row)
        if key not in keys:
            raise HarnessError(f"{csv_path} holds runs outside this grid: give another --out or remove it")
        if row["status"] in (OK, UNREACHABLE):
            done[key] = row
    return done


# ------------------------------------------------------------------ the driver
def run_sweep(fmu_path, out, vP="0", vB="0", assignments=(), list_path=None, start=None, dest=None,
              tip0=None, ramp=DEFAULT_RAMP, settle=DEFAULT_SETTLE, scheduler=None, workers=None,
              batch=None, vibration=DEFAULT_VIBRATION, progress=True, batch_function=None, figures=True,
              shapes=None, start_ramps=None, stop_ramps=None, start_unit="s", stop_unit="s", step=SWEEP_STEP):
    """Run (or finish) one sweep and write its files, each run's outputs
    sampled every `step` seconds. Returns a summary dict with the rows, the
    Pareto rows and the paths written.

    Any of shapes, start_ramps, stop_ramps (texts like the other axes; shapes
    a list of ramp shapes) makes the runs rest-to-rest profiles with those
    ramps on both drives; units "s" or "period" (of the local f1)."""
    from harness.sweep import cluster, pareto
    if dest is None:
        raise HarnessError("give the destination of the mass with --dest")
    if vibration not in METRIC_KEYS or vibration in (TIME_KEY, "end_stop"):
        raise HarnessError(f"--vibration must be one of the figures of merit, got '{vibration}'")
    if workers is not None and workers < 0:
        raise HarnessError(f"--workers must be 0 (serial) or more, got {workers}")
    if batch is not None and batch < 1:
        raise HarnessError(f"--batch must be at least 1, got {batch}")
    check_step(step)
    axes = {"v_P": parse_axis("--vP", vP), "v_B": parse_axis("--vB", vB)}
    axes.update(parse_set_axes(assignments))
    units = None
    if shapes is not None or start_ramps is not None or stop_ramps is not None:
        units = _profile_axes(axes, shapes, start_ramps, stop_ramps, start_unit, stop_unit, ramp)
    listed = read_list(list_path) if list_path else None
    names, points = grid_points(axes, listed)

    fmu = load_fmu(fmu_path)
    plans = plan_points(fmu, names, points, start, dest, tip0, ramp, settle, units)
    payload = cluster.fmu_payload(fmu_path)
    settings = _settings(payload[0], names, start, dest, tip0, ramp, settle, step)
    if units is not None:
        settings["ramp_units"] = list(units)
    keys = [tuple(_axis_literal(n, v) for n, v in zip(names, values)) for values in points]
    if len(set(keys)) != len(keys):
        raise HarnessError("the grid repeats a run (the same values twice)")
    done = load_previous(out, settings, set(keys))

    rows = [None] * len(points)
    pending = []
    for index, (values, (motion, reason)) in enumerate(zip(points, plans)):
        if keys[index] in done:
            rows[index] = done[keys[index]]
        elif motion is None:
            rows[index] = result_row(names, values, UNREACHABLE, error=reason)
        else:
            pending.append((index, motion))
    # Longest runs first (their simulated time is known from the plan): the
    # last tasks are then short, and no worker waits long for the slowest one.
    pending.sort(key=lambda item: -item[1].t_end)
    header = columns(names)
    csv_path = os.path.join(out, SWEEP_CSV)

    def write_sweep():
        write_text(csv_path, format_rows(header, [r for r in rows if r is not None]))

    def on_batch(results):
        for index, metrics, error in results:
            status = OK if error is None else ERROR
            rows[index] = result_row(names, points[index], status, metrics, error)
        write_sweep()
        bar.update(len(results))

    from tqdm import tqdm
    if pending:
        client_context = (cluster.dask_client(scheduler, workers) if (scheduler or workers != 0)
                          else _no_client())
        with client_context as client:  # connecting fails before any run
            write_text(os.path.join(out, SETTINGS_JSON), json.dumps(settings, indent=2) + "\n")
            write_sweep()
            n_workers = cluster.worker_count(client) if client is not None else 1
            size = batch or cluster.default_batch_size(len(pending), n_workers)
            batches = cluster.batches_of(pending, size)
            with tqdm(total=len(pending), desc="sweep", unit="run", disable=not progress) as bar:
                if client is None:
                    cluster.run_serial(payload, batches, on_batch, batch_function, step)
                else:
                    cluster.run_dask(client, payload, batches, on_batch, batch_function, step)
    else:
        write_text(os.path.join(out, SETTINGS_JSON), json.dumps(settings, indent=2) + "\n")
        write_sweep()

    front = pareto.front_rows(rows, TIME_KEY, vibration, OK)
    pareto_path = os.path.join(out, PARETO_CSV)
    write_text(pareto_path, format_rows(header, front))
    drawn = []
    if figures:
        from harness.sweep.maps import draw_sweep
        f1_stop = _f1_at_stop(fmu, plans) if units is not None else None
        drawn = draw_sweep(rows, names, front, vibration, out, f1_stop=f1_stop,
                           workers=None if scheduler else workers)
    return {"rows": rows, "front": front, "names": names, "paths": [csv_path, pareto_path] + drawn,
            "executed": len(pending)}


def _f1_at_stop(fmu, plans):
    """f1 where the first planned run stops (the map's lines R = k / f1)."""
    from harness.master.frequency import FrequencyLookup
    motion = next((m for m, _ in plans if m is not None), None)
    if motion is None:
        return None
    t = [r[0] for r in motion.table]
    v_B = [r[2] for r in motion.table]
    D_B = sum(0.5 * (v_B[k] + v_B[k + 1]) * (t[k + 1] - t[k]) for k in range(len(t) - 1))
    overrides = {k: v for k, v in motion.parameters.items() if k not in ("L2e0", "xP0")}
    lookup = FrequencyLookup(fmu, overrides)
    try:
        return lookup(motion.parameters["L2e0"] + D_B, motion.dest)
    finally:
        lookup.close()


def _profile_axes(axes, shapes, start_ramps, stop_ramps, start_unit, stop_unit, ramp):
    from harness.motion.ramps import SHAPES
    from harness.motion.rest_to_rest import UNITS
    for option, unit in (("--start-unit", start_unit), ("--stop-unit", stop_unit)):
        if unit not in UNITS:
            raise HarnessError(f"{option} must be one of {', '.join(UNITS)}, got '{unit}'")
    names = [s.strip() for s in str(shapes or "linear").split(",") if s.strip()]
    for name in names:
        if name not in SHAPES:
            raise HarnessError(f"unknown ramp shape '{name}' in --shape (known: {', '.join(SHAPES)})")
    if not names:
        raise HarnessError("empty grid: no value for --shape")
    axes["shape"] = names
    for key, option, text in (("start_ramp", "--start-ramp", start_ramps), ("stop_ramp", "--stop-ramp", stop_ramps)):
        values = parse_axis(option, text if text is not None else repr(ramp))
        if any(v <= 0 for v in values):
            raise HarnessError(f"{option} values must be positive, got '{text}'")
        axes[key] = values
    return start_unit, stop_unit


class _no_client:
    def __enter__(self):
        return None

    def __exit__(self, *exc):
        return False


def summary_text(result):
    rows = result["rows"]
    count = {s: sum(1 for r in rows if r["status"] == s) for s in (OK, UNREACHABLE, ERROR)}
    lines = list(result["paths"])
    lines.append(f"{len(rows)} runs ({result['executed']} simulated now): {count[OK]} ok, "
                 f"{count[UNREACHABLE]} unreachable, {count[ERROR]} failed; "
                 f"Pareto front: {len(result['front'])} runs")
    return "\n".join(lines), count[ERROR]


def sweep_command(a):
    """CLI entry: exit 0, or 1 when some runs failed (they are in sweep.csv)."""
    result = run_sweep(a.fmu, a.out, a.vP, a.vB, a.set, a.list, a.start, a.dest, a.tip0, a.ramp, a.settle,
                       a.scheduler, a.workers, a.batch, a.vibration, shapes=a.shape, start_ramps=a.start_ramp,
                       stop_ramps=a.stop_ramp, start_unit=a.start_unit, stop_unit=a.stop_unit, step=a.step)
    text, failed = summary_text(result)
    print(text)
    if failed:
        print(f"sweep finished with {failed} failed runs (status 'error' in sweep.csv)", file=sys.stderr)
        return 1
    return 0
