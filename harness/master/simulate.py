"""Runs through the FMU with fmpy.simulate_fmu and the drive table of inputs.py.

Communication step: 1 ms, equal to the FMU's default internal step dt. Then
every internal step starts at a communication point, so the linear ramp the
FMU applies to a changed input over the first internal step reproduces the
drive table's piecewise-linear deceleration exactly; at 10 ms the 0.2 s ramp
would arrive as 20 one-millisecond jumps (ten times the drive acceleration of
the table, in the a_B and a terms of K), and the outputs would be sampled only
3 to 5 times per period of the fourth mode (34-54 Hz), too few for peak |a_tip|.
The price, one fmpy round trip per millisecond, is a few seconds for Table 1.

The FMU is extracted once per process and its model description read once;
each run instantiates it afresh (cheap next to the run).
"""

import atexit
import os
import shutil

import numpy as np

from harness.errors import HarnessError
from harness.motion.base import BASE_INPUTS
from harness.motion.profiles import communication_times, input_table, sample_drives

COMMUNICATION_STEP = 1e-3  # s
BUILD_HINT = "build it with: cmake -B build && cmake --build build"


class LoadedFmu:
    """An extracted FMU with what the harness needs from its model description."""

    def __init__(self, path, unzipdir, model_description):
        self.path = path
        self.unzipdir = unzipdir
        self.model_description = model_description
        variables = model_description.modelVariables
        self.parameters = {v.name: v for v in variables if v.causality == "parameter"}
        self.inputs = [v.name for v in variables if v.causality == "input"]
        self.outputs = [v.name for v in variables if v.causality == "output"]
        self.defaults = {name: _typed_start(v) for name, v in self.parameters.items()}


def _typed_start(variable):
    if variable.start is None:
        return None
    return parse_value(variable, variable.start)


def parse_value(variable, text):
    """A parameter value from text, after the variable's FMI type."""
    text = str(text).strip()
    try:
        if variable.type == "Boolean":
            lowered = text.lower()
            if lowered in ("true", "1"):
                return True
            if lowered in ("false", "0"):
                return False
            raise ValueError(text)
        if variable.type in ("Integer", "Enumeration"):
            return int(text)
        value = float(text)
    except ValueError:
        raise HarnessError(f"parameter {variable.name} ({variable.type}) cannot take the value '{text}'") from None
    if not np.isfinite(value):
        raise HarnessError(f"parameter {variable.name} must be finite, got '{text}'")
    return value


_LOADED = {}


def load_fmu(path):
    """Extract the FMU once per process (keyed by its real path) and read its interface."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise HarnessError(f"FMU not found: {path} ({BUILD_HINT})")
    key = os.path.realpath(path)
    if key in _LOADED:
        return _LOADED[key]
    import fmpy
    from fmpy.model_description import read_model_description
    try:
        model_description = read_model_description(path)
        unzipdir = fmpy.extract(path)
    except Exception as exc:  # a damaged or foreign archive: report it, do not crash
        raise HarnessError(f"cannot read FMU {path}: {exc}") from None
    atexit.register(shutil.rmtree, unzipdir, True)
    fmu = LoadedFmu(path, unzipdir, model_description)
    for name in ("v_P", "v_B"):
        if name not in fmu.inputs:
            raise HarnessError(f"FMU {path} has no input '{name}'")
    _LOADED[key] = fmu
    return fmu


# The motion sets these from --tip0 and --start.
MOTION_PARAMETERS = ("L2e0", "xP0")


def parse_assignments(fmu, assignments):
    """{name: value} from 'NAME=VALUE' texts, checked against the FMU's own parameters."""
    values = {}
    for text in assignments or ():
        name, sep, value = text.partition("=")
        name = name.strip()
        if not sep or not name:
            raise HarnessError(f"--set expects NAME=VALUE, got '{text}'")
        if name not in fmu.parameters:
            known = ", ".join(sorted(fmu.parameters))
            raise HarnessError(f"unknown parameter '{name}' (the FMU's parameters: {known})")
        if name in MOTION_PARAMETERS:
            raise HarnessError(f"parameter {name} is set by the motion: use --tip0 and --start")
        values[name] = parse_value(fmu.parameters[name], value)
    return values


def run_parameters(fmu, overrides):
    """The FMU's defaults with the overrides applied: what a run actually uses."""
    values = dict(fmu.defaults)
    values.update(overrides)
    return values


def simulate_motion(fmu, motion, step=COMMUNICATION_STEP):
    """One run through fmpy: structured array with time, the commanded drive
    velocities v_P, v_B at each time, then the FMU's outputs."""
    from fmpy import simulate_fmu
    times = communication_times(motion, step)
    table = input_table(motion, times, base_inputs=set(BASE_INPUTS) <= set(fmu.inputs))
    if motion.base is not None and not set(BASE_INPUTS) <= set(fmu.inputs):
        raise HarnessError(f"run {motion.name} moves the base, but FMU {fmu.path} has no inputs "
                           f"{', '.join(BASE_INPUTS)}")
    messages = []

    def logger(component, instance, status, category, message):
        messages.append((status, message.decode("utf-8", "replace")))

    try:
        result = simulate_fmu(fmu.unzipdir, model_description=fmu.model_description,
                              start_time=0.0, stop_time=float(times[-1]), output_interval=step,
                              input=table, start_values=dict(motion.parameters),
                              output=fmu.outputs, logger=logger)
    except Exception as exc:  # fmpy raises plain Exceptions for FMI errors
        errors = [m for s, m in messages if s >= 3]
        detail = errors[-1] if errors else str(exc)
        raise HarnessError(f"FMU failed in run {motion.name}: {detail}") from None
    v_P, v_B = sample_drives(table, result["time"])
    names = ["time", "v_P", "v_B"] + [n for n in result.dtype.names if n != "time"]
    dtype = [(n, result.dtype[n] if n in result.dtype.names else np.float64) for n in names]
    series = np.empty(len(result), dtype=dtype)
    for n in result.dtype.names:
        series[n] = result[n]
    series["v_P"], series["v_B"] = v_P, v_B
    return series
