"""The harness's FMI 3.0 master: feeds piecewise-linear drive tables exactly
through the intermediate update.

FMI 3.0 co-simulation has no input derivatives; in their place the FMU asks
the master, before each internal step, for the inputs at the time that step
ends (intermediateUpdate with intermediateVariableSetRequested), and ramps the
drives to them over the step (docs/model.md#kinematics). This master answers
with the table's value there, value + slope * (t - times[k]) on the
communication step [times[k], times[k+1]], the very expression the FMI 2.0
FMU evaluates from its input derivatives (harness.master.profile_master). The
communication points include the table's corners, so the drives follow the
table at any communication step, and both standards see the same drives to
round-off.

The continuous inputs are the requiredIntermediateVariables: the only
variables set inside the callback. A status above fmi3Warning ends the run
with the FMU's last error message.
"""

import numpy as np

from harness.errors import HarnessError
from harness.master.profile_master import continuous_inputs, input_rows
from harness.master.session import FmuSession

FMI3_TYPES = {"Float64": np.float64, "Int32": np.int32, "Boolean": np.bool_}


def _outputs(model_description, names):
    by_name = {v.name: v for v in model_description.modelVariables}
    for name in names:
        v = by_name.get(name)
        if v is None or v.type not in FMI3_TYPES or v.dimensions:
            raise HarnessError(f"the FMU has no scalar Float64, Int32 or Boolean variable '{name}' to record")
    return [by_name[n] for n in names]


def run_profile3(unzipdir, model_description, profile, start_values, outputs, messages):
    """Simulate one run of an FMI 3.0 FMU on a new instance, feeding `profile`
    (an ExactProfile) exactly. The FMU's log messages, (status, text), are
    appended to `messages`.

    Returns a structured array: time (the profile's output times), then `outputs`."""
    times = profile.times
    vrs, values, slopes = input_rows(model_description, profile)
    vr_list = [int(r) for r in vrs]
    recorded = _outputs(model_description, outputs)
    series = np.empty(profile.outputs.size, dtype=[("time", np.float64)] +
                      [(v.name, FMI3_TYPES[v.type]) for v in recorded])
    series["time"] = times[profile.outputs]
    step = {"k": 0}

    def intermediate_update(environment, t, set_requested, get_allowed, step_finished, can_return_early,
                            early_return_requested, early_return_time):
        if set_requested:
            k = step["k"]
            fmu.setFloat64(vr_list, list(values[k] + slopes[k] * (t - times[k])))

    session = FmuSession(unzipdir, model_description,
                         on_message=lambda status, category, text: messages.append((status, text)),
                         intermediate_update=intermediate_update if vr_list else None,
                         required=[v.name for v in continuous_inputs(model_description)])
    fmu = session.fmu

    getters = {"Float64": fmu.getFloat64, "Int32": fmu.getInt32, "Boolean": fmu.getBoolean}
    groups = [(getters[kind], [v.name for v in recorded if v.type == kind],
               [v.valueReference for v in recorded if v.type == kind]) for kind in FMI3_TYPES]
    groups = [g for g in groups if g[1]]

    def record(j):
        for getter, names, refs in groups:
            for name, value in zip(names, getter(refs)):
                series[name][j] = value

    try:
        session.set(**start_values)
        session.enter_initialization(float(times[0]), float(times[-1]))
        if vr_list:
            fmu.setFloat64(vr_list, list(values[0]))  # the drives at t0: already at speed
        fmu.exitInitializationMode()
        record(0)
        output_index = np.zeros(times.size, dtype=np.int64)
        output_index[profile.outputs] = np.arange(profile.outputs.size)
        for k, (t, h, j) in enumerate(zip(times[:-1].tolist(), np.diff(times).tolist(),
                                          output_index[1:].tolist())):
            step["k"] = k
            if vr_list:
                fmu.setFloat64(vr_list, list(values[k]))
            fmu.doStep(t, h)
            if j:
                record(j)
        session.terminate()
    finally:
        session.free()
    return series

