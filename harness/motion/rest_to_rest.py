"""A motion as an operator drives it: both drives from rest to rest, each with
its own start and stop ramp, ramps of one shape (harness.motion.ramps).

The drives cover the distances of the constant-speed motion of Table 1 and
`run` (`drive_distances`): the extension changes by what v_B does until the
mass arrives, the mass's own drive by the rest of the way to the destination.
The motion ends when the last drive stops, with the mass at its destination.

Ramps timed to the boom. A ramp duration can be given in seconds or in periods
of the boom's first mode, and the zv and zvd shapers are timed to that mode.
The frequency f1 changes during a ramp, because the mass and the beam move
while the drives change speed. A shaper cancels the vibration when the mode
turns through half a cycle between its impulses, that is when the integral of
f1 over the time between them is 1/2; with f1 nearly linear in time over one
ramp, that is the mean of f1 over the ramp, and the mean of its values at the
two ends of the ramp is this mean to second order. The ends depend on the
ramp's duration, which depends on f1: two passes of a fixed-point iteration
(start from f1 at rest before the start and after the stop) settle it to well
below a millisecond. The f1 values come from a callable frequency_at(L2e, x_P),
which the master side provides (harness.master.frequency); motion knows no FMU.
"""

from dataclasses import dataclass
import math

from harness.errors import HarnessError
from harness.motion.geometry import (check_geometry, configuration_parameters, extension_limits, extension_of_tip,
                                     joints_at, motion_duration, stage_offsets, start_position)
from harness.motion.stages import stage_at
from harness.motion.moves import combined_table, drive_move, travelled
from harness.motion.profiles import DEFAULT_SETTLE, Motion
from harness.motion.ramps import SHAPED, SHAPES, reversed_transition, transition

UNITS = ("s", "period")
# The planned extension stays this far inside an end stop, so that the
# discrete kinematics (trapezoidal positions, docs/model.md#kinematics) never land
# on the stop itself; 10 micrometres changes nothing that is measured.
STOP_MARGIN = 1e-5  # m
FREQUENCY_PASSES = 2


@dataclass(frozen=True)
class RampSpec:
    """The ramps of one profile. Durations in `unit` ("s", or "period" of the
    local f1); for zv and zvd they are the base ramps the shaper is applied to."""
    shape: str = "linear"
    start_P: float = 0.2
    stop_P: float = 0.2
    start_B: float = 0.2
    stop_B: float = 0.2
    unit: str = "s"
    start_unit: str = None   # unit of the start ramps when not `unit`

    def unit_of(self, which):
        return (self.start_unit or self.unit) if which == "start" else self.unit

    def label(self):
        us = " periods" if self.unit_of("start") == "period" else " s"
        u = " periods" if self.unit == "period" else " s"
        kind = f"{self.shape}-shaped ramps, base" if self.shape in SHAPED else f"{self.shape} ramps,"
        same = self.start_P == self.start_B and self.stop_P == self.stop_B
        if same:
            return f"{kind} start {self.start_P:.3g}{us}, stop {self.stop_P:.3g}{u}"
        return (f"{kind} start v_P {self.start_P:.3g}{us}, v_B {self.start_B:.3g}{us}; "
                f"stop v_P {self.stop_P:.3g}{u}, v_B {self.stop_B:.3g}{u}")

    def needs_frequency(self):
        return self.shape in SHAPED or "period" in (self.unit, self.unit_of("start"))


def check_spec(spec):
    if spec.shape not in SHAPES:
        raise HarnessError(f"unknown ramp shape '{spec.shape}' (known: {', '.join(SHAPES)})")
    for unit in (spec.unit, spec.unit_of("start")):
        if unit not in UNITS:
            raise HarnessError(f"unknown ramp unit '{unit}' (known: {', '.join(UNITS)})")
    for name in ("start_P", "stop_P", "start_B", "stop_B"):
        value = getattr(spec, name)
        if not (value > 0 and math.isfinite(value)):
            raise HarnessError(f"ramp {name} must be positive and finite, got {value:g}")


def uniform_spec(shape, start, stop, unit="s", start_unit=None):
    """The same start ramp and the same stop ramp for both drives."""
    return RampSpec(shape, start, stop, start, stop, unit, start_unit)


@dataclass(frozen=True)
class Travel:
    """What the two drives must do: distances and cruise speeds, from a start."""
    start: float      # x_P0 given to the model [m]
    dest: float       # destination [m]
    tip0: float       # initial tip L1 + L2e0 [m]
    D_P: float        # travel of the mass on its beam [m]
    D_B: float        # change of L2e [m]
    V_P: float        # cruise speed of the mass drive [m/s], > 0 when D_P != 0
    V_B: float        # cruise speed of the extension [m/s]
    stage: int        # the stage the mass is on, 1: the constant beam (docs/model.md#more-stages)
    L2e0: float       # the start configuration (tip0 - L1 for two stages)

    @property
    def telescopic(self):
        """The mass is on a telescopic stage (its ground speed includes v_B)."""
        return self.stage > 1

    @property
    def carried(self):
        """How many v_B the mass's ground speed holds: stage k's material moves at (k - 1) v_B."""
        return self.stage - 1


def crossing_check(x0, dest, stage, X0, X1, D_B, what):
    """HarnessError when the mass would end on another stage than it starts on while the
    beam moves (its ground speed changes at the joint: no single drive distance describes
    it). X0, X1: the joints at the start and the end configuration."""
    end = stage_at(X1, dest)
    if end != stage and D_B != 0:
        joint = X0[min(stage, end) - 1]
        raise HarnessError(f"the mass crosses the joint x = {joint:g} m while the beam moves: {what}")


def drive_distances(v_P, v_B, start, dest, tip0, geometry):
    """The Travel of the constant-speed motion (v_P, v_B) from start to dest:
    the extension changes by v_B times the motion's duration (held inside the
    end stops), the mass's own drive covers the rest. A mass that would cross
    the joint x = L1 while the beam moves is refused: its ground speed changes
    there, and no single drive distance describes it."""
    check_geometry(start, dest, tip0, geometry)
    L1, d = geometry["L1"], stage_offsets(geometry)
    lo, hi = extension_limits(geometry)
    T = motion_duration(v_P, v_B, start, dest, tip0, geometry)
    L2e0 = extension_of_tip(geometry, tip0)
    X0 = joints_at(L1, d, L2e0)
    x0 = min(start_position(start, dest, L1, X0), tip0)
    L2e1 = min(max(L2e0 + v_B * T, lo + STOP_MARGIN), hi - STOP_MARGIN)
    if (L2e0 + v_B * T) == L2e0:
        L2e1 = L2e0
    D_B = L2e1 - L2e0
    stage = stage_at(X0, x0)
    crossing_check(x0, dest, stage, X0, joints_at(L1, d, L2e1), D_B,
                   "a rest-to-rest profile needs it on one beam (or v_B = 0)")
    D_P = dest - x0 - (stage - 1) * D_B
    if abs(D_P) < 1e-9:
        D_P = 0.0
    if v_P == 0 and abs(D_P) <= 2 * STOP_MARGIN:
        # The mass rides with the telescopic beam (MOTB-PFM-4, MOTB-PBM-4); it
        # arrives where the beam takes it, the stop margin (and the start just
        # past the joint) short of the destination.
        dest, D_P = x0 + D_B, 0.0
    if D_P != 0 and v_P == 0:
        raise HarnessError(f"the mass must travel {D_P:g} m on its beam but v_P = 0")
    if D_P * v_P < 0:
        raise HarnessError(f"the mass must travel {D_P:g} m on its beam, against v_P = {v_P:g} m/s")
    return Travel(x0, dest, tip0, D_P, D_B, abs(v_P), abs(v_B), stage, L2e0)


def _configuration(travel, L1, move_P, move_B, t):
    """(L2e, x_P) at time t."""
    b = travelled(move_B, t)
    return travel.L2e0 + b, travel.start + travelled(move_P, t) + travel.carried * b


def _moves(spec, travel, frequencies, zeta):
    moves = {}
    for drive, D, V in (("P", travel.D_P, travel.V_P), ("B", travel.D_B, travel.V_B)):
        if D == 0:
            moves[drive] = drive_move(0.0, 1.0, None, None)
            continue
        ends = []
        for which in ("start", "stop"):
            value = getattr(spec, f"{which}_{drive}")
            f = frequencies.get((drive, which))
            duration = value / f if spec.unit_of(which) == "period" else value
            ends.append(transition(spec.shape, duration, f, zeta))
        moves[drive] = drive_move(D, V, ends[0], reversed_transition(ends[1]))
    return moves


def _windows(move, spec, frequencies, drive, zeta):
    """(start window, stop window) of a move's two transitions."""
    first = _moves_window_length(spec, frequencies, drive, "start", zeta)
    last = _moves_window_length(spec, frequencies, drive, "stop", zeta)
    return (0.0, first), (move.duration - last, move.duration)


def _moves_window_length(spec, frequencies, drive, which, zeta):
    value = getattr(spec, f"{which}_{drive}")
    f = frequencies.get((drive, which))
    duration = value / f if spec.unit_of(which) == "period" else value
    return transition(spec.shape, duration, f, zeta)[-1][0]


def ramp_frequencies(spec, travel, L1, frequency_at, zeta=0.0):
    """{(drive, 'start'|'stop'): f1 [Hz]} each ramp is timed to: the mean of
    f1 at the configurations at the ramp's two ends (see the module text)."""
    c0 = (travel.L2e0, travel.start)
    c1 = (travel.L2e0 + travel.D_B, travel.start + travel.D_P + travel.carried * travel.D_B)
    f0, f1 = frequency_at(*c0), frequency_at(*c1)
    frequencies = {(d, "start"): f0 for d in "PB"}
    frequencies.update({(d, "stop"): f1 for d in "PB"})
    for _ in range(FREQUENCY_PASSES):
        moves = _moves(spec, travel, frequencies, zeta)
        updated = {}
        for drive in "PB":
            if not moves[drive].corners:
                continue
            for which, (ta, tb) in zip(("start", "stop"),
                                       _windows(moves[drive], spec, frequencies, drive, zeta)):
                fa = frequency_at(*_configuration(travel, L1, moves["P"], moves["B"], ta))
                fb = frequency_at(*_configuration(travel, L1, moves["P"], moves["B"], tb))
                updated[(drive, which)] = 0.5 * (fa + fb)
        frequencies.update(updated)
    return frequencies


def rest_to_rest_motion(name, spec, travel, geometry, frequency_at=None, settle=DEFAULT_SETTLE,
                        overrides=None, zeta=0.0, frequencies=None):
    """The Motion of `travel` driven with the ramps of `spec`, its table built
    in. Returns (motion, frequencies used for the ramps, {drive: DriveMove})."""
    check_spec(spec)
    if not (settle >= 0 and math.isfinite(settle)):
        raise HarnessError(f"settle must be a non-negative number, got {settle:g} s")
    L1 = geometry["L1"]
    if frequencies is None:
        frequencies = {}
        if spec.needs_frequency():
            if frequency_at is None:
                raise HarnessError(f"{spec.label()} need the boom's f1: no frequency source given")
            frequencies = ramp_frequencies(spec, travel, L1, frequency_at, zeta)
    moves = _moves(spec, travel, frequencies, zeta)
    t_stop = max(moves["P"].duration, moves["B"].duration)
    table = combined_table(moves["P"], moves["B"], t_stop)
    rows = tuple((float(r["time"]), float(r["v_P"]), float(r["v_B"])) for r in table)
    parameters = dict(overrides or {})
    parameters.update(configuration_parameters(geometry, travel.L2e0))
    parameters["xP0"] = travel.start
    motion = Motion(name, travel.V_P * _sign(travel.D_P), travel.V_B * _sign(travel.D_B), travel.start,
                    travel.dest, travel.tip0, t_stop, 0.0, settle, 0.0, parameters, rows, spec.label())
    return motion, frequencies, moves


def _sign(x):
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)
