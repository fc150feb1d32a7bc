"""Figures of merit of one run, from its output series and its Motion.

Windows: the motion is 0 <= t <= t_arrival (drives at speed); the settle window
is t >= t_arrival + ramp (drives at rest). A rest-to-rest profile has ramp 0 and
t_arrival at the stop of its last drive: its motion window holds the whole
motion with both ramps, its time to destination is that stop (the profile is
built to end with the mass at the destination). "Vibration" is u_dyn = u_tip -
u_static (docs/model.md#outputs), so the slow change of the sag as the mass and
the beam move does not count as vibration. Values are SI; METRICS says how
each one is shown.
"""

import numpy as np

# key, label, unit shown, factor from SI to the unit shown
METRICS = (
    ("time_to_destination", "time to destination", "s", 1.0),
    ("u_dyn_p2p_motion", "u_dyn peak-to-peak, motion", "mm", 1e3),
    ("u_dyn_peak_motion", "peak |u_dyn|, motion", "mm", 1e3),
    ("u_dyn_p2p_settle", "u_dyn peak-to-peak, settle", "mm", 1e3),
    ("u_dyn_peak_settle", "peak |u_dyn|, settle", "mm", 1e3),
    ("v_tip_rms_motion", "RMS v_tip, motion", "mm/s", 1e3),
    ("a_tip_peak_motion", "peak |a_tip|, motion", "m/s^2", 1.0),
    ("a_tip_peak_settle", "peak |a_tip|, settle", "m/s^2", 1.0),
    ("sag_start", "sag at start", "mm", 1e3),
    ("sag_end", "sag at end (static)", "mm", 1e3),
    ("sag_change_motion", "sag change during motion", "mm", 1e3),
    ("end_stop", "end stop reached", "", 1.0),
)

# The drives (docs/model.md#axial-load), over the whole run: what sizes the
# trolley's motor and the extension's cylinder. A drive's power is its force
# times its speed relative to the beam it drives on: v_P for the trolley, v_B
# for the extension. Apart from METRICS (the sweep's columns and maps); NaN
# for an FMU without the drive forces.
DRIVE_METRICS = (
    ("F_drive_P_peak", "peak |F_drive_P|", "N", 1.0),
    ("F_drive_B_peak", "peak |F_drive_B|", "N", 1.0),
    ("power_P_peak", "peak |F_drive_P v_P|", "kW", 1e-3),
    ("power_B_peak", "peak |F_drive_B v_B|", "kW", 1e-3),
)

WINDOW_SLACK = 1e-9  # s, so that a sample exactly at a window edge belongs to it

# The FMU outputs figures_of_merit reads, besides time and the commanded drives: a run made for
# its figures alone records only these (harness.sweep.cluster), one fmi2GetReal and one
# fmi2GetBoolean per communication step instead of every output's.
METRIC_OUTPUTS = ("u_tip", "v_tip", "a_tip", "u_static", "u_dyn", "x_P", "at_end_stop", "F_drive_P", "F_drive_B")


def arrival_time_measured(time, x_P, start, dest):
    """First time x_P reaches dest (linear interpolation between samples), NaN if never."""
    direction = 1.0 if dest >= start else -1.0
    gap = direction * (np.asarray(x_P) - dest)   # >= 0 once there
    reached = np.nonzero(gap >= -1e-9)[0]
    if reached.size == 0:
        return float("nan")
    k = reached[0]
    if k == 0:
        return float(time[0])
    g0, g1 = gap[k - 1], gap[k]
    return float(time[k - 1] + (time[k] - time[k - 1]) * (-g0) / (g1 - g0))


def _p2p(values):
    return float(values.max() - values.min()) if values.size else float("nan")


def _peak_abs(values):
    return float(np.abs(values).max()) if values.size else float("nan")


def _rms(values):
    return float(np.sqrt(np.mean(values ** 2))) if values.size else float("nan")


def _names(series):
    return series.dtype.names if hasattr(series, "dtype") else tuple(series)


def drive_figures(series):
    """Dict of the DRIVE_METRICS keys: peak |F| and peak |F v| of each drive
    (the velocities are the series' commanded v_P, v_B)."""
    if not {"F_drive_P", "F_drive_B", "v_P", "v_B"} <= set(_names(series)):
        return {key: float("nan") for key, *_ in DRIVE_METRICS}
    F_P, F_B = np.asarray(series["F_drive_P"]), np.asarray(series["F_drive_B"])
    return {"F_drive_P_peak": _peak_abs(F_P), "F_drive_B_peak": _peak_abs(F_B),
            "power_P_peak": _peak_abs(F_P * np.asarray(series["v_P"])),
            "power_B_peak": _peak_abs(F_B * np.asarray(series["v_B"]))}


def figures_of_merit(series, motion):
    """Dict of the METRICS keys for one run. `series` maps output names to arrays
    (a structured array from fmpy or the reference solver's dict)."""
    t = np.asarray(series["time"])
    u_dyn = np.asarray(series["u_dyn"])
    u_static = np.asarray(series["u_static"])
    in_motion = t <= motion.t_arrival + WINDOW_SLACK
    # no settle window: its figures are NaN rather than those of the last sample
    settling = (t >= motion.t_arrival + motion.ramp - WINDOW_SLACK) & (motion.settle > 0)
    k_arrival = int(np.nonzero(in_motion)[0][-1])
    v_tip = np.asarray(series["v_tip"])
    a_tip = np.asarray(series["a_tip"])
    arrival = (motion.t_arrival if motion.table else
               arrival_time_measured(t, series["x_P"], motion.start, motion.dest))
    return {
        "time_to_destination": arrival,
        "u_dyn_p2p_motion": _p2p(u_dyn[in_motion]),
        "u_dyn_peak_motion": _peak_abs(u_dyn[in_motion]),
        "u_dyn_p2p_settle": _p2p(u_dyn[settling]),
        "u_dyn_peak_settle": _peak_abs(u_dyn[settling]),
        "v_tip_rms_motion": _rms(v_tip[in_motion]),
        "a_tip_peak_motion": _peak_abs(a_tip[in_motion]),
        "a_tip_peak_settle": _peak_abs(a_tip[settling]),
        "sag_start": float(-series["u_tip"][0]),
        # The tip still vibrates at the end; the static sag of the final
        # configuration is the sag it vibrates about.
        "sag_end": float(-u_static[-1]),
        # Positive when the sag grows (u is negative downward): the paper's
        # "displacement tends to increase" read on the static part.
        "sag_change_motion": float(-(u_static[k_arrival] - u_static[0])),
        "end_stop": float(np.any(np.asarray(series["at_end_stop"]) > 0.5)),
        **drive_figures(series),
    }


def format_metrics(values):
    """Aligned text lines 'label  value unit' for the terminal."""
    shown = METRICS + tuple(m for m in DRIVE_METRICS if m[0] in values)
    width = max(len(label) for _, label, _, _ in shown)
    lines = []
    for key, label, unit, factor in shown:
        value = values[key]
        if key == "end_stop":
            text = "yes" if value else "no"
        elif np.isnan(value):
            text = "n/a"
        else:
            text = f"{value * factor:.4g} {unit}"
        lines.append(f"{label:<{width}}  {text}")
    return "\n".join(lines)
