"""Residual vibration against the stop ramp, for a sweep with ramp axes.

One line per ramp shape (and start ramp, when that varies too), at the first
value of every other axis, with vertical lines at R = k / f1, f1 at the
configuration where the motion stops. For a linear ramp the residual of the
first mode vanishes there (|sin(pi f1 R) / (pi f1 R)|), for the S-curve at
every second line; a ZV or ZVD stop is timed to f1 whatever its base ramp,
so its line stays low, and what remains is the higher modes.
"""

import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from harness.io import atomic_path  # noqa: E402

STOP_RAMP_MAP = "sweep_residual_vs_stop_ramp.png"
KEY = "u_dyn_p2p_settle"
COLOURS = {"linear": "tab:blue", "scurve": "tab:green", "zv": "tab:red", "zvd": "tab:purple"}
RAMP_AXES = ("shape", "start_ramp", "stop_ramp")


def slice_rows(rows, names):
    """The ok rows at the first value of every axis that is not a ramp axis."""
    others = [n for n in names if n not in RAMP_AXES]
    first = {n: rows[0][n] for n in others}
    return [r for r in rows if r["status"] == "ok" and all(r[n] == first[n] for n in others)], first


def draw_stop_ramp_map(rows, names, f1_stop, path, ks=(1, 2, 3, 4)):
    picked, first = slice_rows(rows, names)
    fig, ax = plt.subplots(figsize=(7.2, 4.6), constrained_layout=True)
    groups = {}
    starts = sorted({r["start_ramp"] for r in picked})
    for r in picked:
        label = r["shape"] + (f", start {r['start_ramp']:g}" if len(starts) > 1 else "")
        groups.setdefault(label, []).append(r)
    for label, members in groups.items():
        members.sort(key=lambda r: r["stop_ramp"])
        ax.plot([r["stop_ramp"] for r in members], [max(r[KEY], 1e-7) * 1e3 for r in members], "o-", ms=3,
                label=label, color=COLOURS.get(label.split(",")[0]))
    R_max = max((r["stop_ramp"] for r in picked), default=1.0)
    for k in ks:
        R = k / f1_stop
        if R <= R_max * 1.02:
            ax.axvline(R, color="k", lw=0.8, ls=":")
            ax.text(R, 0.98, f" R = {k}/f1", transform=ax.get_xaxis_transform(), va="top", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel(f"stop ramp R [s] (base ramp for zv, zvd); f1 at the stop = {f1_stop:.3f} Hz")
    ax.set_ylabel("peak-to-peak u_dyn after the stop [mm]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    note = ", ".join(f"{n} = {v:g}" if isinstance(v, float) else f"{n} = {v}" for n, v in first.items())
    ax.set_title(f"residual vibration against the stop ramp ({note})", fontsize=9)
    directory = os.path.dirname(path) or "."
    os.makedirs(directory, exist_ok=True)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path
