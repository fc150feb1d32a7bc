"""Figures of the coupled runs: chassis roll and both wheel loads against time."""

import os

import numpy as np

from harness.io import atomic_path
from harness.paper.cases import CASES, FIGURE_TITLES

FAMILIES = {f"vehicle_fig{n}.png": (FIGURE_TITLES[n], [c.name for c in CASES if c.figure == n]) for n in (3, 4, 5, 6)}
STRATEGY_FIGURE = "vehicle_strategies.png"
STEP_FIGURE = "vehicle_step_study.png"


def _save(fig, path):
    with atomic_path(path, ".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")


def _draw(runs, title, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (roll, near, far) = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for i, run in enumerate(runs):
        s = run.series
        colour = f"C{i}"
        roll.plot(s["time"], np.degrees(s["phi"]), color=colour, label=run.name)
        near.plot(s["time"], s["wheel_boom"] / 1e3, color=colour)
        far.plot(s["time"], s["wheel_far"] / 1e3, color=colour)
        far.plot(s["time"], s["static_far"] / 1e3, color=colour, ls=":", lw=1)
    roll.set_ylabel("chassis roll [deg]\n(> 0: boom side up)")
    roll.set_title(title, fontsize=10)
    roll.legend(fontsize=8)
    near.set_ylabel("boom-side wheel\nload [kN]")
    far.set_ylabel("far-side wheel\nload [kN]")
    far.set_title("dotted: far side of a rigid boom from its static moment (the rigid-boom estimate)", fontsize=9)
    far.set_xlabel("time [s]")
    for ax in (roll, near, far):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def draw_runs(runs, out):
    by_name = {r.name: r for r in runs}
    names = []
    for filename, (title, cases) in FAMILIES.items():
        _draw([by_name[c] for c in cases if c in by_name], title, os.path.join(out, filename))
        names.append(filename)
    table = {c.name for c in CASES}
    others = [r for r in runs if r.name not in table]
    if others:
        _draw(others, "Sweep strategies", os.path.join(out, STRATEGY_FIGURE))
        names.append(STRATEGY_FIGURE)
    return names


def draw_step_study(study, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    couplings = sorted({r.coupling for r in study}, reverse=True)
    fig, axes = plt.subplots(len(couplings), 1, figsize=(9, 3.5 * len(couplings)), sharex=True)
    for ax, coupling in zip(np.atleast_1d(axes), couplings):
        for i, run in enumerate(sorted((r for r in study if r.coupling == coupling), key=lambda r: r.step)):
            s = run.series
            ax.plot(s["time"], np.degrees(s["phi"]), color=f"C{i}", lw=1,
                    label=f"H = {run.step * 1e3:g} ms" + (" (diverged)" if run.diverged else ""))
        ax.set_ylim(*_roll_limits(study))
        ax.set_ylabel("roll [deg]")
        ax.set_title(f"coupling: {coupling}", fontsize=10)
        ax.legend(fontsize=7, ncol=4)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("time [s]")
    fig.tight_layout()
    _save(fig, os.path.join(out, STEP_FIGURE))
    plt.close(fig)
    return STEP_FIGURE


def _roll_limits(study):
    """Three times the finest stable run's roll range, so a diverging run leaves the plot visibly."""
    finest = min((r for r in study if not r.diverged), key=lambda r: r.step)
    phi = np.degrees(finest.series["phi"])
    middle, half = 0.5 * (phi.max() + phi.min()), max(1.5 * np.ptp(phi), 0.05)
    return middle - half, middle + half
