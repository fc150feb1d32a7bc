"""Figures of the planner: a planned profile against the naive 0.2 s ramps
(drives, u_tip, u_dyn, a_tip against time), the robustness curves, and the
residual vibration against the stop ramp for a sweep with the lines R = k / f1.
"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.io import atomic_path  # noqa: E402

SHAPE_COLOURS = {"linear": "tab:blue", "scurve": "tab:green", "zv": "tab:red", "zvd": "tab:purple"}


def _save(fig, path):
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path


def draw_comparison(runs, path, title):
    """runs: [(label, motion, series)], the first drawn as the reference (grey)."""
    fig, axes = plt.subplots(4, 1, figsize=(8.0, 9.0), sharex=True, constrained_layout=True)
    styles = [dict(color="0.55", lw=1.2), dict(color="tab:red", lw=1.3), dict(color="tab:blue", lw=1.1, ls="--")]
    for (label, motion, s), style in zip(runs, styles):
        t = s["time"]
        axes[0].plot(t, s["v_P"], **style, label=f"{label}: v_P")
        axes[0].plot(t, s["v_B"], **dict(style, ls=":"), label=f"{label}: v_B")
        axes[1].plot(t, s["u_tip"] * 1e3, **style, label=label)
        axes[2].plot(t, s["u_dyn"] * 1e3, **style, label=label)
        axes[3].plot(t, s["a_tip"], **style, label=label)
        for ax in axes:
            ax.axvline(motion.t_arrival, color=style["color"], lw=0.7, ls="--")
    axes[0].set_ylabel("drive speed [m/s]")
    axes[1].set_ylabel("u_tip [mm]")
    axes[2].set_ylabel("u_dyn [mm]")
    axes[3].set_ylabel("a_tip [m/s^2]")
    axes[3].set_xlabel("time [s] (dashed vertical: both drives at rest, mass at its destination)")
    axes[0].legend(fontsize=7, ncol=2)
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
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


def draw_stop_ramp_map(rows, key, f1_stop, path, title, ks=(1, 2, 3)):
    """Residual against the stop ramp R, one line per (shape, other axis
    values) group, with vertical lines at R = k / f1 of the stop."""
    fig, ax = plt.subplots(figsize=(7.0, 4.6), constrained_layout=True)
    groups = {}
    for r in rows:
        groups.setdefault(r["group"], []).append(r)
    for label, members in groups.items():
        members.sort(key=lambda r: r["stop_ramp"])
        shape = label.split()[0]
        ax.plot([r["stop_ramp"] for r in members], [max(r[key], 1e-7) * 1e3 for r in members], "o-", ms=3,
                label=label, color=SHAPE_COLOURS.get(shape))
    R_max = max(r["stop_ramp"] for r in rows)
    for k in ks:
        R = k / f1_stop
        if R <= R_max * 1.05:
            ax.axvline(R, color="k", lw=0.8, ls=":")
            ax.text(R, 1.0, f" R = {k}/f1", transform=ax.get_xaxis_transform(), va="top", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel(f"stop ramp R [s] (f1 at the stop = {f1_stop:.3f} Hz)")
    ax.set_ylabel("peak-to-peak u_dyn after the stop [mm]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=10)
    return _save(fig, path)


def draw_stop_ramp_heatmap(R_values, y_values, grid, f1_stop, path, title, y_label, ks=(1, 2, 3)):
    """grid[i, j]: residual [m] at y_values[i], R_values[j]; lines R = k / f1."""
    fig, ax = plt.subplots(figsize=(7.0, 4.6), constrained_layout=True)
    R = np.asarray(R_values)
    Y = np.asarray(y_values)
    data = np.log10(np.maximum(np.asarray(grid) * 1e3, 1e-4))
    mesh = ax.pcolormesh(_edges(R), _edges(Y), np.ma.masked_invalid(data), cmap="viridis", shading="flat")
    bar = fig.colorbar(mesh, ax=ax)
    bar.set_label("log10 peak-to-peak u_dyn after the stop [mm]")
    for k in ks:
        if k / f1_stop <= R.max() * 1.05:
            ax.axvline(k / f1_stop, color="w", lw=1.0, ls="--")
            ax.text(k / f1_stop, 1.0, f" {k}/f1", transform=ax.get_xaxis_transform(), va="bottom", fontsize=8)
    ax.set_xlabel("stop ramp R [s]")
    ax.set_ylabel(y_label)
    ax.set_title(title, fontsize=10)
    return _save(fig, path)


def _edges(values):
    v = np.asarray(values, dtype=float)
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[:-1] + v[1:]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])
