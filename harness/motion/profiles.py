"""The drive history of one run as an fmpy input table.

Both drives run at their set speed from t = 0 (the paper's constant velocities;
the FMU starts with the drives already at speed). At the arrival time, computed
with the ground-speed rule (cases.motion_duration), both drives decelerate
linearly to zero over `ramp` seconds and then stay at rest for `settle` seconds,
so that the residual vibration can be measured.

Arrival is when the ramp STARTS: the mass is at its destination then and keeps
moving during the ramp, by (ground speed x ramp / 2), 0.15 m for 1.5 m/s and
the default 0.2 s ramp. An extending telescopic beam keeps extending too; in
the Table 1 cases that end at the 20 m limit it is already at its end stop at
arrival, so its deceleration is the end stop of the model, not the ramp.

Optionally (`startup` > 0) both drives accelerate linearly from rest over
`startup` seconds instead of being at speed at t = 0. Both drive velocities
are then scaled by the same factor f(t), so the mass and the beam follow the
constant-speed path at the "drive time" tau = integral of f dt, and the
arrival comes S/2 later (or at sqrt(2 S T) if it falls inside the start-up).
With the drives at rest at t = 0 the initial state is the same physical state
in any basis; with them at speed, "q'(0) = 0" gives a basis-dependent initial
velocity field u_t(x, 0) = v_B dU/dL2e q(0) (see the report).
"""

from dataclasses import dataclass, field
import math

import numpy as np

from harness.motion.base import AXIAL_INPUTS, BASE_INPUTS, sample_base
from harness.motion.geometry import (check_geometry, configuration_parameters, extension_of_tip, joints_at,
                                     motion_duration, stage_offsets, start_position, tip_position)
from harness.errors import HarnessError

DEFAULT_RAMP = 0.2     # s
DEFAULT_SETTLE = 3.0   # s


@dataclass(frozen=True)
class Motion:
    """One run: the drives, the geometry it starts from and its time windows."""
    name: str
    v_P: float
    v_B: float
    start: float        # initial ground position given to the model (x_P0) [m]
    dest: float         # destination [m]
    tip0: float         # initial tip position L1 + L2e0 [m]
    t_arrival: float    # when the mass reaches dest and the ramp starts [s]
    ramp: float         # deceleration ramp [s]
    settle: float       # rest window after the ramp [s]
    startup: float = 0.0  # acceleration from rest at the start [s]; 0: at speed from t = 0
    parameters: dict = field(default_factory=dict)  # FMU start values of this run (L2e0, xP0, --set)
    # A rest-to-rest profile (harness.motion.rest_to_rest) brings its own drive
    # table as rows (t, v_P, v_B); then t_arrival is when both drives are at
    # rest with the mass at its destination, and ramp is 0.
    table: tuple = ()
    profile: str = ""   # what the table is, for titles and reports
    base: object = None   # the base's motion (a signal of harness.motion.base); None: at rest

    @property
    def t_end(self):
        return self.t_arrival + self.ramp + self.settle


def arrival_with_startup(duration, startup):
    """Arrival time when both drives ramp up from rest over `startup` seconds and
    the constant-speed motion takes `duration`: solve tau(t) = duration with
    tau = t^2 / (2 S) during the start-up and tau = t - S / 2 after it."""
    if startup <= 0:
        return duration
    if duration >= startup / 2:
        return duration + startup / 2
    return math.sqrt(2 * startup * duration)


def plan_motion(name, v_P, v_B, start, dest, tip0, geometry, ramp=DEFAULT_RAMP,
                settle=DEFAULT_SETTLE, overrides=None, startup=0.0):
    """A Motion for drives v_P, v_B taking the mass from `start` to `dest`.

    `geometry` holds L1, L2, L_max, L2e_min of the run (FMU defaults with any
    override applied; with more stages every stage's parameters, and tip0 is the
    tip X_N of the synchronous path). Raises HarnessError for a run that cannot be done."""
    for label, value in (("v_P", v_P), ("v_B", v_B), ("start", start), ("destination", dest),
                         ("tip0", tip0), ("ramp", ramp), ("settle", settle), ("startup", startup)):
        if not math.isfinite(value):
            raise HarnessError(f"{label} must be a finite number, got {value}")
    if ramp <= 0:
        raise HarnessError(f"ramp must be positive, got {ramp:g} s")
    if settle < 0:
        raise HarnessError(f"settle must not be negative, got {settle:g} s")
    if startup < 0:
        raise HarnessError(f"startup must not be negative, got {startup:g} s")
    L1 = geometry["L1"]
    check_geometry(start, dest, tip0, geometry)
    t_arrival = arrival_with_startup(motion_duration(v_P, v_B, start, dest, tip0, geometry), startup)
    L2e0 = extension_of_tip(geometry, tip0)
    x0 = min(start_position(start, dest, L1, joints_at(L1, stage_offsets(geometry), L2e0)), tip0)
    parameters = dict(overrides or {})
    parameters.update(configuration_parameters(geometry, L2e0))   # L2e0 (and L3e0, L4e0 with more stages)
    parameters["xP0"] = min(x0, tip_position(geometry, L2e0))  # guard the rounding of tip0 - L1
    return Motion(name, v_P, v_B, x0, dest, tip0, t_arrival, ramp, settle, startup, parameters)


def drive_table(motion):
    """Structured array (time, v_P, v_B) that fmpy interpolates linearly."""
    dtype = [("time", np.float64), ("v_P", np.float64), ("v_B", np.float64)]
    if motion.table:
        rows = [tuple(r) for r in motion.table]
        if motion.t_end > rows[-1][0]:
            rows.append((motion.t_end, 0.0, 0.0))
        return np.array(rows, dtype=dtype)
    t_a, S = motion.t_arrival, motion.startup
    if S > 0:
        f = min(1.0, t_a / S)  # share of full speed reached at arrival
        rows = [(0.0, 0.0, 0.0)]
        if S < t_a:
            rows.append((S, motion.v_P, motion.v_B))
        rows.append((t_a, f * motion.v_P, f * motion.v_B))
    else:
        rows = [(0.0, motion.v_P, motion.v_B), (t_a, motion.v_P, motion.v_B)]
    if t_a == 0.0:
        rows = rows[-1:]  # already there: only the ramp and the rest
    rows.append((t_a + motion.ramp, 0.0, 0.0))
    if motion.settle > 0:
        rows.append((motion.t_end, 0.0, 0.0))
    return np.array(rows, dtype=dtype)


def input_table(motion, times, base_inputs=False, axial_inputs=False):
    """The fmpy input table of a run: the drive table with the base at rest (with
    zero columns for the base inputs when the FMU has them, base_inputs, and for
    ax_base, theta_base, axial_inputs: fmpy warns of an input it lacks); with a
    base motion, every input sampled at the communication points (fmpy then sets
    exactly these values there)."""
    table = drive_table(motion)
    held = AXIAL_INPUTS if axial_inputs else ()
    if motion.base is None:
        zeros = (BASE_INPUTS if base_inputs else ()) + held
        if not zeros:
            return table
        padded = np.zeros(len(table), dtype=table.dtype.descr + [(n, np.float64) for n in zeros])
        for name in table.dtype.names:
            padded[name] = table[name]
        return padded
    v_P, v_B = sample_drives(table, times)
    a, omega, alpha = sample_base(motion.base, times)
    names = ("time", "v_P", "v_B") + BASE_INPUTS + held
    dense = np.zeros(len(times), dtype=[(n, np.float64) for n in names])
    for name, column in zip(names, (times, v_P, v_B, a, omega, alpha)):
        dense[name] = column
    return dense


def communication_times(motion, step):
    """The communication points fmpy steps through: k * step up to the first
    point at or after t_end (fmpy computes them as start + k * interval too)."""
    n = max(1, math.ceil(motion.t_end / step - 1e-9))
    return np.arange(n + 1) * step


def sample_drives(table, times):
    """Drive values of the table at `times` (linear interpolation, ends held)."""
    t = table["time"]
    return np.interp(times, t, table["v_P"]), np.interp(times, t, table["v_B"])


BREAKPOINT_MERGE = 1e-9  # s: a table corner this close to an output time is taken at it


@dataclass(frozen=True)
class ExactProfile:
    """A piecewise-linear drive table as a master sets it, value and slope.

    times: the communication points, the output times and every corner of the
    table between them; values[name][k] and slopes[name][k]: the drive at
    times[k] and its slope on [times[k], times[k+1]] (0 after the last point);
    outputs: the indices of the output times in times. An FMU that applies
    value + slope * (t - times[k]) inside each step (FMI input derivatives of
    order 1, docs/model.md#kinematics) then follows the table exactly, whatever the
    output step: no corner falls inside a step."""
    times: np.ndarray
    values: dict
    slopes: dict
    outputs: np.ndarray

    @property
    def names(self):
        return tuple(self.values)


def exact_profile(table, output_times):
    """ExactProfile of `table` (structured array: time, then one column per
    drive, times strictly increasing) over the increasing `output_times`."""
    output_times = np.asarray(output_times, dtype=float)
    t_table = np.asarray(table["time"], dtype=float)
    if t_table.size == 0 or np.any(np.diff(t_table) <= 0):
        raise HarnessError("a drive table needs strictly increasing times (a drive cannot jump)")
    if output_times.ndim != 1 or output_times.size < 1 or np.any(np.diff(output_times) <= 0):
        raise HarnessError("output times must be a non-empty increasing sequence")
    t0, t1 = output_times[0], output_times[-1]
    inside = t_table[(t_table > t0) & (t_table < t1)]
    gap = np.abs(inside[:, None] - output_times[None, :]).min(axis=1) if inside.size else inside
    corners = inside[gap > BREAKPOINT_MERGE]
    times = np.union1d(output_times, corners)
    outputs = np.searchsorted(times, output_times)
    values, slopes = {}, {}
    for name in table.dtype.names:
        if name == "time":
            continue
        v = np.interp(times, t_table, np.asarray(table[name], dtype=float))
        values[name] = v
        # no corner inside a step: the chord is the table's slope on it
        slopes[name] = np.append(np.diff(v) / np.diff(times), 0.0)
    return ExactProfile(times, values, slopes, outputs)


def held_profile(table, output_times):
    """The table as fmpy's input tables feed it: each value set at an output
    time and held over the step (slope 0, corners not stepped to), so the FMU
    reaches it one internal step later. For comparison with the exact profile."""
    output_times = np.asarray(output_times, dtype=float)
    t_table = np.asarray(table["time"], dtype=float)
    values = {n: np.interp(output_times, t_table, np.asarray(table[n], dtype=float))
              for n in table.dtype.names if n != "time"}
    slopes = {n: np.zeros_like(v) for n, v in values.items()}
    return ExactProfile(output_times, values, slopes, np.arange(output_times.size))


def motion_profile(motion, step, sample_and_hold=False, base_step=None):
    """The run's drive table as a master feeds it: outputs every `step` seconds
    up to t_end; exactly (value and slope at every communication point,
    corners stepped to) unless `sample_and_hold`.

    A moving base (motion.base) comes as its three inputs sampled every
    `base_step` seconds (default `step`) and joined linearly between the
    samples: that curve is fed exactly like the drives (or, sample and hold,
    its samples at the output times), so both solvers get the same base
    history whatever the output step."""
    build = held_profile if sample_and_hold else exact_profile
    profile = build(drive_table(motion), communication_times(motion, step))
    if motion.base is None:
        return profile
    grid = communication_times(motion, base_step or step)
    samples = sample_base(motion.base, grid)
    for name, column in zip(BASE_INPUTS, samples):
        v = np.interp(profile.times, grid, column)
        profile.values[name] = v
        profile.slopes[name] = (np.zeros_like(v) if sample_and_hold
                                else np.append(np.diff(v) / np.diff(profile.times), 0.0))
    return profile
