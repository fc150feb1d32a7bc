"""Runs a motion through the FMU (FMI 2.0 or 3.0) on the harness's own master.

The master steps to every corner of the drive table and gives each drive's
value at every communication point with its slope: as an input derivative to
an FMI 2.0 FMU (harness.master.profile_master), as the value at the end of
each internal step through the intermediate update to an FMI 3.0 FMU
(harness.master.intermediate_master). Either way the FMU follows the table of
harness.motion.profiles exactly at any communication step (fmpy's input tables
are sample and hold: the FMU would see each change one step late). The step
then only says how often the outputs are sampled: COMMUNICATION_STEP, 1 ms,
equal to the FMU's default internal step dt, samples the fourth mode (34-54 Hz)
about 20 times per period, enough for peak |a_tip| (docs/performance.md has
what coarser steps do to the figures of merit and to the speed).

The FMU is extracted once per process and its model description read once;
each run instantiates it afresh unless given an instance (the sweep reuses one).
"""

import atexit
import math
import os
import shutil

import numpy as np

from harness.errors import HarnessError
from harness.master import fmi2_log
from harness.master.intermediate_master import run_profile3
from harness.master.profile_master import instantiate, release, run_profile
from harness.motion.base import AXIAL_INPUTS, BASE_INPUTS
from harness.motion.profiles import communication_times, drive_table, input_table, motion_profile, sample_drives

COMMUNICATION_STEP = 1e-3  # s
MAX_STEP = 0.1  # s: a tenth of the first period (about 1 s); coarser samples say nothing of the vibration
BUILD_HINT = "build it with: cmake -B build && cmake --build build"


class LoadedFmu:
    """An extracted FMU (FMI 2.0 or 3.0) with what the harness needs from its model description."""

    def __init__(self, path, unzipdir, model_description):
        self.path = path
        self.unzipdir = unzipdir
        self.model_description = model_description
        self.fmi_version = fmi_version(model_description)
        variables = model_description.modelVariables
        self.parameters = {v.name: v for v in variables if v.causality == "parameter"}
        self.inputs = [v.name for v in variables if v.causality == "input"]
        # The scalar outputs: the FMI 3.0 FMU's arrays (the deflection line) are read on request.
        self.outputs = [v.name for v in variables if v.causality == "output" and not v.dimensions]
        self.defaults = {name: _typed_start(v) for name, v in self.parameters.items()}


def fmi_version(model_description):
    """2 or 3: which standard the FMU follows (the harness drives both)."""
    version = str(model_description.fmiVersion)
    if version == "2.0":
        return 2
    if version.startswith("3."):
        return 3
    raise HarnessError(f"FMI version {version} is not supported (FMI 2.0 and 3.0 are)")


def message_logger3(messages):
    """An fmpy logger for an FMI 3.0 FMU that keeps (status, text) in messages
    (FMI 2.0's messages go through harness.master.fmi2_log instead)."""
    return lambda environment, status, category, message: messages.append(
        (status, message.decode("utf-8", "replace")))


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
        if variable.type in ("Integer", "Enumeration", "Int32", "UInt64"):
            return int(text)
        value = float(text)
    except ValueError:
        raise HarnessError(f"parameter {variable.name} ({variable.type}) cannot take the value '{text}'") from None
    if not np.isfinite(value):
        raise HarnessError(f"parameter {variable.name} must be finite, got '{text}'")
    return value


_LOADED = {}


def load_fmu(path, required_inputs=("v_P", "v_B")):
    """Extract the FMU once per process (keyed by its real path) and read its interface;
    required_inputs: what makes it the FMU the caller expects (the boom's drives by default)."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise HarnessError(f"FMU not found: {path} ({BUILD_HINT})")
    key = os.path.realpath(path)
    if key in _LOADED:
        return _check_inputs(_LOADED[key], required_inputs)
    import fmpy
    from fmpy.model_description import read_model_description
    try:
        model_description = read_model_description(path)
        unzipdir = fmpy.extract(path)
    except Exception as exc:  # a damaged or foreign archive: report it, do not crash
        raise HarnessError(f"cannot read FMU {path}: {exc}") from None
    atexit.register(shutil.rmtree, unzipdir, True)
    fmu = LoadedFmu(path, unzipdir, model_description)
    _LOADED[key] = fmu
    return _check_inputs(fmu, required_inputs)


def _check_inputs(fmu, required_inputs):
    for name in required_inputs:
        if name not in fmu.inputs:
            raise HarnessError(f"FMU {fmu.path} has no input '{name}'")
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


def check_step(step):
    """The communication step a user may give: positive, finite, at most MAX_STEP."""
    if not (isinstance(step, (int, float)) and math.isfinite(step) and 0 < step <= MAX_STEP):
        raise HarnessError(f"the communication step must be in (0, {MAX_STEP * 1e3:g}] ms, got {step * 1e3:g} ms"
                           if isinstance(step, (int, float)) else f"the communication step must be a number, got {step!r}")
    return float(step)


def simulate_motion(fmu, motion, step=COMMUNICATION_STEP, instance=None, messages=None, sample_and_hold=False,
                    outputs=None):
    """One run through the harness's master (harness.master.profile_master):
    structured array with time, the commanded drive velocities v_P, v_B at
    each time, then the FMU's outputs.

    `instance`: an instance from profile_master.instantiate in the
    Instantiated state to run on (kept afterwards, terminated), logging to
    `messages`; by default a new instance is made and freed.
    `sample_and_hold`: feed the table as fmpy's input tables do (each change
    seen one step late), to show what the exact profile changes; an FMI 3.0
    FMU then runs through fmpy's simulate_fmu.

    An FMI 3.0 FMU runs on a fresh instance of its own master, which feeds the
    exact profile through the intermediate update: it gets the FMI 2.0 FMU's
    drives to round-off.

    `outputs`: the names to record, those of them the FMU has (default: all its scalar outputs)."""
    wanted = None if outputs is None else set(outputs)
    recorded = fmu.outputs if wanted is None else [n for n in fmu.outputs if n in wanted]
    if motion.base is not None and not set(BASE_INPUTS) <= set(fmu.inputs):
        raise HarnessError(f"run {motion.name} moves the base, but FMU {fmu.path} has no inputs "
                           f"{', '.join(BASE_INPUTS)}")
    if fmu.fmi_version == 3:
        if instance is not None:
            raise HarnessError("an FMI 3.0 FMU runs on fresh instances only")
        if sample_and_hold:
            return _simulate_sample_and_hold(fmu, motion, step, recorded)
        return _simulate_intermediate(fmu, motion, step, recorded)
    profile = motion_profile(motion, step, sample_and_hold)
    own = instance is None
    if own:
        messages = []

    def errors():
        return [m for s, m in messages if s >= 3]

    try:
        if own:
            instance = instantiate(fmu.unzipdir, fmu.model_description, messages)
        result = run_profile(instance, fmu.model_description, profile, dict(motion.parameters), recorded,
                             errors)
    except Exception as exc:  # fmpy raises plain Exceptions for FMI errors
        logged = errors()
        detail = logged[-1] if logged else str(exc) or type(exc).__name__
        raise HarnessError(f"FMU failed in run {motion.name}: {detail}") from None
    finally:
        if own and instance is not None:
            try:
                release(instance)
            except Exception:  # an instance in the Error state: freeing is all that is left
                pass
    return _with_drives(result, motion)


def _with_drives(result, motion):
    """The run's outputs behind time and the commanded drive velocities."""
    names = ["time", "v_P", "v_B"] + [n for n in result.dtype.names if n != "time"]
    dtype = [(n, result.dtype[n] if n in result.dtype.names else np.float64) for n in names]
    series = np.empty(len(result), dtype=dtype)
    for n in result.dtype.names:
        series[n] = result[n]
    series["v_P"], series["v_B"] = sample_drives(drive_table(motion), result["time"])
    return series


def _simulate_intermediate(fmu, motion, step, outputs):
    """One run of an FMI 3.0 FMU through the intermediate-update master."""
    messages = []
    try:
        result = run_profile3(fmu.unzipdir, fmu.model_description, motion_profile(motion, step),
                              dict(motion.parameters), outputs, messages)
    except Exception as exc:  # fmpy raises plain Exceptions for FMI errors
        errors = [m for s, m in messages if s >= 3]
        detail = errors[-1] if errors else str(exc) or type(exc).__name__
        raise HarnessError(f"FMU failed in run {motion.name}: {detail}") from None
    return _with_drives(result, motion)


def _simulate_sample_and_hold(fmu, motion, step, outputs):
    """One run through fmpy.simulate_fmu with the drive table as its input table."""
    from fmpy import simulate_fmu
    times = communication_times(motion, step)
    messages = []
    # FMI 2.0: no logger for fmpy to hand its native proxy (the process's one logger would be
    # left calling a freed one, harness.master.fmi2_log); the default callbacks' messages are captured.
    logger = message_logger3(messages) if fmu.fmi_version == 3 else None
    try:
        with fmi2_log.capture(lambda status, category, text: messages.append((status, text))):
            result = simulate_fmu(fmu.unzipdir, model_description=fmu.model_description,
                                  start_time=0.0, stop_time=float(times[-1]), output_interval=step,
                                  input=input_table(motion, times, base_inputs=set(BASE_INPUTS) <= set(fmu.inputs),
                                                    axial_inputs=set(AXIAL_INPUTS) <= set(fmu.inputs)),
                                  start_values=dict(motion.parameters),
                                  output=outputs, logger=logger)
    except Exception as exc:  # fmpy raises plain Exceptions for FMI errors
        errors = [m for s, m in messages if s >= 3]
        detail = errors[-1] if errors else str(exc)
        raise HarnessError(f"FMU failed in run {motion.name}: {detail}") from None
    return _with_drives(result, motion)
