"""Figures of the planner: a planned profile against the naive 0.2 s ramps
(drives, u_tip, u_dyn, a_tip against time), the robustness curves, and the
Table 1 comparison of naive, period-timed and planned ramps.
"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.io import atomic_path  # noqa: E402

SHAPE_COLOURS = {"linear": "tab:blue", "scurve": "tab:green", "zv": "tab:red", "zvd": "tab:purple"}


# The runs of a comparison: the naive ramps (grey), the planned profile, the one-period ramps.
PROFILE_STYLES = (dict(color="0.55", lw=1.2), dict(color="tab:red", lw=1.3), dict(color="tab:blue", lw=1.1, ls="--"))
ARRIVAL_LABEL = "time [s] (dashed vertical: both drives at rest, mass at its destination)"


def _mark_arrival(axes, motion, style):
    for ax in axes:
        ax.axvline(motion.t_arrival, color=style["color"], lw=0.7, ls="--")


def _save(fig, path):
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path


def draw_comparison(runs, path, title):
    """runs: [(label, motion, series)], the first drawn as the reference (grey)."""
    fig, axes = plt.subplots(4, 1, figsize=(8.0, 9.0), sharex=True, constrained_layout=True)
    for (label, motion, s), style in zip(runs, PROFILE_STYLES):
        t = s["time"]
        axes[0].plot(t, s["v_P"], **style, label=f"{label}: v_P")
        axes[0].plot(t, s["v_B"], **dict(style, ls=":"), label=f"{label}: v_B")
        axes[1].plot(t, s["u_tip"] * 1e3, **style, label=label)
        axes[2].plot(t, s["u_dyn"] * 1e3, **style, label=label)
        axes[3].plot(t, s["a_tip"], **style, label=label)
        _mark_arrival(axes, motion, style)
    axes[0].set_ylabel("drive speed [m/s]")
    axes[1].set_ylabel("u_tip [mm]")
    axes[2].set_ylabel("u_dyn [mm]")
    axes[3].set_ylabel("a_tip [m/s^2]")
    axes[3].set_xlabel(ARRIVAL_LABEL)
    axes[0].legend(fontsize=7, ncol=2)
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].set_title(title, fontsize=9, wrap=True)
    return _save(fig, path)


def draw_drive_forces(runs, path, title):
    """runs as draw_comparison's: the force each drive pushes (docs/model.md#axial-load)
    and its power, force times the drive's speed relative to its beam."""
    fig, axes = plt.subplots(3, 1, figsize=(8.0, 7.5), sharex=True, constrained_layout=True)
    for (label, motion, s), style in zip(runs, PROFILE_STYLES):
        t = s["time"]
        F_P, F_B = np.asarray(s["F_drive_P"]), np.asarray(s["F_drive_B"])
        axes[0].plot(t, F_P, **style, label=f"{label}: peak {np.max(np.abs(F_P)):.0f} N")
        axes[1].plot(t, F_B, **style, label=f"{label}: peak {np.max(np.abs(F_B)):.0f} N")
        axes[2].plot(t, F_P * s["v_P"] * 1e-3, **style, label=f"{label}: mass drive")
        axes[2].plot(t, F_B * s["v_B"] * 1e-3, **dict(style, ls=":"), label=f"{label}: extension")
        _mark_arrival(axes, motion, style)
    axes[0].set_ylabel("F_drive_P [N]\n(trolley on the mass)")
    axes[1].set_ylabel("F_drive_B [N]\n(extension on its beam)")
    axes[2].set_ylabel("drive power [kW]")
    axes[2].set_xlabel(ARRIVAL_LABEL)
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2 if ax is axes[2] else 1)
    axes[0].set_title(title, fontsize=9, wrap=True)
    return _save(fig, path)


def draw_robustness(curves, path, title):
    """curves: {parameter: {shape: [(error %, residual m)]}}, one panel per parameter."""
    names = list(curves)
    fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 4.0), constrained_layout=True,
                             squeeze=False)
    for ax, name in zip(axes[0], names):
        for shape, points in curves[name].items():
            e = [p[0] for p in points]
            r = [p[1] * 1e3 for p in points]
            ax.plot(e, r, "o-", color=SHAPE_COLOURS.get(shape), label=shape, ms=3)
        ax.set_xlabel(f"error in {name} [%] (profile timed for the nominal boom)")
        ax.set_ylabel("peak-to-peak u_dyn after the stop [mm]")
        values = [p[1] for pts in curves[name].values() for p in pts if p[1] > 0]
        if values and max(values) > 10 * min(values):
            ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def _edges(values):
    v = np.asarray(values, dtype=float)
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[:-1] + v[1:]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


VARIANT_COLOURS = {"naive": "0.6", "one period": "tab:blue", "planned": "tab:red"}


def draw_cases(rows, path, title="Table 1"):
    """Grouped bars per case (of Table 1, or of the set `title` names): time to destination,
    vibration during the motion and after the stop, for each variant."""
    cases = list(dict.fromkeys(r["case"] for r in rows))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    by = {(r["case"], r["variant"]): r for r in rows}
    panels = (("time_to_destination", "time to destination [s]", 1.0, False),
              ("u_dyn_p2p_motion", "p-p u_dyn during the motion [mm]", 1e3, True),
              ("u_dyn_p2p_settle", "p-p u_dyn after the stop [mm]", 1e3, True))
    fig, axes = plt.subplots(3, 1, figsize=(9.5, 8.5), sharex=True, constrained_layout=True)
    x = np.arange(len(cases))
    width = 0.8 / max(1, len(variants))
    for ax, (key, label, factor, log) in zip(axes, panels):
        for k, variant in enumerate(variants):
            values = [by[(c, variant)][key] * factor for c in cases]
            ax.bar(x + (k - (len(variants) - 1) / 2) * width, values, width, label=variant,
                   color=VARIANT_COLOURS.get(variant))
        ax.set_ylabel(label)
        if log:
            ax.set_yscale("log")
        ax.grid(alpha=0.3, axis="y", which="both")
    axes[0].legend(fontsize=8, ncol=3)
    axes[-1].set_xticks(x)
    axes[-1].set_xticklabels(cases, rotation=45, ha="right", fontsize=8)
    axes[0].set_title(f"{title} from rest to rest: naive 0.2 s ramps, one-period ramps, planned profile",
                      fontsize=10)
    return _save(fig, path)
