"""The harness's co-simulation master: an FMI 2.0 loop that feeds piecewise-linear
drive tables exactly.

fmpy's simulate_fmu sets each input's value at a communication point and holds
it over the step; the FMU then ramps to it over its first internal step
(docs/model.md#kinematics), so the motion lags the table by one communication step.
Here every continuous Real input the FMU declares gets, at every communication
point, its value and its slope (fmi2SetRealInputDerivatives, order 1): the FMU
applies value + slope * (t - t_c) inside the step, and the communication points
include the table's corners (harness.motion.profiles.exact_profile), so the
drives follow the table at any communication step. Inputs the table does not
name stay at their start value with slope 0.

The loop calls the FMU's C functions with value-reference and value buffers
allocated once per run: the Python work per communication step is what bounds
the runs per second of a sweep (the FMU needs about 1.4 us per internal step).
A status above fmi2Warning ends the run with the FMU's last error message; a
warning (an end stop reached) is logged by the FMU and the run goes on.
"""

import ctypes

import numpy as np

from harness.errors import HarnessError
from harness.master import fmi2_log
from harness.master.session import FmuSession

FMI2_WARNING = 1
FMI2_TRUE = 1


# ------------------------------------------------------------------ instances
def instantiate(unzipdir, model_description, messages):
    """A new co-simulation instance (an FmuSession of FMI 2.0, state
    Instantiated) whose log messages, (status, text), are appended to `messages`
    (through the process's one logger, harness.master.fmi2_log)."""
    return FmuSession(unzipdir, model_description,
                      on_message=lambda status, category, text: messages.append((status, text)))


def release(session):
    """Free an instance made by instantiate (also from the Error state)."""
    session.free()


_VALUE_TYPES = {"Real": np.float64, "Integer": np.int32, "Enumeration": np.int32, "Boolean": np.bool_}


class _Functions:
    """The FMI functions of one instance with plain-address arguments (separate
    function objects from fmpy's own, so their argument types stay fmpy's)."""

    def __init__(self, instance):
        dll = instance.dll
        p, size, d = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double

        def bind(name, *argtypes):
            f = dll[name]
            f.argtypes, f.restype = (p,) + argtypes, ctypes.c_int
            return f

        self.set_real = bind("fmi2SetReal", p, size, p)
        self.set_integer = bind("fmi2SetInteger", p, size, p)
        self.set_boolean = bind("fmi2SetBoolean", p, size, p)
        self.set_derivatives = bind("fmi2SetRealInputDerivatives", p, size, p, p)
        self.get_real = bind("fmi2GetReal", p, size, p)
        self.get_integer = bind("fmi2GetInteger", p, size, p)
        self.get_boolean = bind("fmi2GetBoolean", p, size, p)
        self.do_step = bind("fmi2DoStep", d, d, ctypes.c_int)
        self.component = instance.component


def continuous_inputs(model_description):
    """The FMU's continuous Real (FMI 3.0: Float64) inputs, in the order of the model description."""
    return [v for v in model_description.modelVariables
            if v.causality == "input" and v.type in ("Real", "Float64") and v.variability == "continuous"]


def _start(variable):
    return float(variable.start) if variable.start is not None else 0.0


def input_rows(model_description, profile):
    """(value references, values[k, i], slopes[k, i]) of every continuous input."""
    inputs = continuous_inputs(model_description)
    names = [v.name for v in inputs]
    unknown = [n for n in profile.names if n not in names]
    if unknown:
        raise HarnessError(f"the drive table names {', '.join(unknown)}, not continuous inputs of the FMU "
                           f"(its continuous inputs: {', '.join(names) or 'none'})")
    n = profile.times.size
    values = np.empty((n, len(inputs)))
    slopes = np.zeros((n, len(inputs)))
    for i, v in enumerate(inputs):
        if v.name in profile.values:
            values[:, i] = profile.values[v.name]
            slopes[:, i] = profile.slopes[v.name]
        else:
            values[:, i] = _start(v)
    vrs = np.array([v.valueReference for v in inputs], dtype=np.uint32)
    return vrs, np.ascontiguousarray(values), np.ascontiguousarray(slopes)


def _output_groups(model_description, names):
    """[(FMI type, [names], value references)] of the outputs to record, by type."""
    by_name = {v.name: v for v in model_description.modelVariables}
    groups = {}
    for name in names:
        v = by_name.get(name)
        if v is None or v.type not in _VALUE_TYPES:
            raise HarnessError(f"the FMU has no Real, Integer or Boolean variable '{name}' to record")
        kind = "Integer" if v.type == "Enumeration" else v.type
        groups.setdefault(kind, []).append((name, v.valueReference))
    return [(kind, [n for n, _ in items], np.array([r for _, r in items], dtype=np.uint32))
            for kind, items in groups.items()]


def run_profile(session, model_description, profile, start_values, outputs, errors):
    """Simulate one run on an instance made by instantiate (state Instantiated),
    feeding `profile` (an ExactProfile) exactly. `errors()` returns the FMU's
    error messages logged so far (for the message of a failed call).

    Returns a structured array: time (the profile's output times), then `outputs`."""
    from fmpy.fmi1 import FMICallException
    fmi2_log.install()  # the proxy's logger is the harness's again, whatever code ran since
    instance = session.fmu
    f = _Functions(instance)
    times = profile.times
    vrs, values, slopes = input_rows(model_description, profile)
    n_in = vrs.size
    orders = np.ones(n_in, dtype=np.int32)
    groups = _output_groups(model_description, outputs)
    recorded = [np.empty((profile.outputs.size, len(names)), dtype=np.float64 if kind == "Real" else np.int32)
                for kind, names, _ in groups]
    getters = {"Real": f.get_real, "Integer": f.get_integer, "Boolean": f.get_boolean}

    def check(status, what):
        if status > FMI2_WARNING:
            logged = errors()
            raise HarnessError(logged[-1] if logged else f"{what} returned status {status}")

    comp = f.component
    set_real, set_derivatives, do_step = f.set_real, f.set_derivatives, f.do_step
    vr_address, order_address = vrs.ctypes.data, orders.ctypes.data
    value_address, slope_address = values.ctypes.data, slopes.ctypes.data
    row_bytes = values.strides[0]
    # An FMI input keeps its value until set again: a point where every input
    # keeps its value and its slope stays 0 needs no call.
    unchanged = np.zeros(times.size, dtype=bool)
    unchanged[1:] = (np.all(values[1:] == values[:-1], axis=1) & ~np.any(slopes[1:], axis=1)
                     & ~np.any(slopes[:-1], axis=1))
    record_plan = [(getters[kind], vr.ctypes.data, vr.size, rec.ctypes.data, rec.strides[0])
                   for (kind, _, vr), rec in zip(groups, recorded)]

    def set_inputs(k):
        offset = k * row_bytes
        check(set_real(comp, vr_address, n_in, value_address + offset), "fmi2SetReal")
        check(set_derivatives(comp, vr_address, n_in, order_address, slope_address + offset),
              "fmi2SetRealInputDerivatives")

    def record(j):
        for getter, vr_addr, n, rec_addr, stride in record_plan:
            check(getter(comp, vr_addr, n, rec_addr + j * stride), "fmi2Get*")

    instance.setupExperiment(startTime=float(times[0]), stopTime=float(times[-1]))
    for name, value in start_values.items():
        try:
            session.set(**{name: value})
        except FMICallException as e:
            logged = errors()
            raise HarnessError(logged[-1] if logged else f"setting {name} returned status {e.status}") from None
    instance.enterInitializationMode()
    if n_in:
        set_inputs(0)  # the drives at t0: already at speed when the table starts there
    instance.exitInitializationMode()
    record(0)
    # The loop proper, with its calls bound to locals (it runs once per millisecond simulated).
    output_index = np.zeros(times.size, dtype=np.int64)
    output_index[profile.outputs] = np.arange(profile.outputs.size)
    steps = np.diff(times).tolist()
    plan = zip(times[:-1].tolist(), steps, (unchanged[:-1] | (n_in == 0)).tolist(), output_index[1:].tolist())
    for k, (t, h, skip, j) in enumerate(plan):
        if not skip:
            set_inputs(k)
        status = do_step(comp, t, h, FMI2_TRUE)
        if status > FMI2_WARNING:
            check(status, "fmi2DoStep")
        if j:
            record(j)
    instance.terminate()

    kinds = {n: kind for kind, group_names, _ in groups for n in group_names}
    series = np.empty(profile.outputs.size, dtype=[("time", np.float64)] +
                      [(n, _VALUE_TYPES[kinds[n]]) for n in outputs])
    series["time"] = times[profile.outputs]
    for (kind, group_names, _), rec in zip(groups, recorded):
        for i, n in enumerate(group_names):
            series[n] = rec[:, i] != 0 if kind == "Boolean" else rec[:, i]
    return series
