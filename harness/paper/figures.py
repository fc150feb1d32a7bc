"""Figs. 3-6 of the paper redrawn from the Table 1 CSVs, plus one figure of u_dyn.

Each of Figs. 3-6 has the paper's two panels, a) tip displacement u_tip and
b) tip velocity v_tip against time, with the paper's line set (three or four
(v_P, v_B) pairs). The whole run is drawn: the motion, the deceleration ramp
and the settle window; a dot on each line marks its arrival (where the ramp
starts). The u_dyn figure shows the vibration alone, which the sag hides in
the u_tip panels.
"""

import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.paper.cases import FIGURE_TITLES, cases_of_figure  # noqa: E402
from harness.io import atomic_path  # noqa: E402

LINE_STYLES = ("-", "--", "-.", ":")
COLOURS = ("tab:blue", "tab:red", "tab:green", "tab:purple")
FIGURES = (3, 4, 5, 6)
U_DYN_FIGURE = "fig_u_dyn.png"


def figure_filename(number):
    return f"fig{number}.png"


def _arrival_index(t, motion):
    return int(np.searchsorted(t, motion.t_arrival - 1e-9))


def _draw_lines(ax, number, motions, series, quantity, factor):
    by_name = {m.name: m for m in motions}
    for k, case in enumerate(cases_of_figure(number)):
        s, motion = series[case.name], by_name[case.name]
        t, y = s["time"], s[quantity] * factor
        ax.plot(t, y, LINE_STYLES[k], color=COLOURS[k], lw=1.3, label=case.legend)
        i = min(_arrival_index(t, motion), len(t) - 1)
        ax.plot(t[i], y[i], "o", color=COLOURS[k], ms=5)
    ax.plot([], [], "o", color="0.3", ms=5, label="arrival: ramp starts")
    ax.grid(True, alpha=0.3)


def draw_paper_figure(number, motions, series, path):
    """Fig. `number` (3-6): u_tip [mm] and v_tip [mm/s] against t [s]."""
    fig, (ax_u, ax_v) = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True, layout="constrained")
    _draw_lines(ax_u, number, motions, series, "u_tip", 1e3)
    _draw_lines(ax_v, number, motions, series, "v_tip", 1e3)
    ax_u.set_ylabel("a) tip displacement u_tip [mm]")
    ax_v.set_ylabel("b) tip velocity v_tip [mm/s]")
    ax_v.set_xlabel("time t [s]")
    ax_u.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)  # outside: no line hidden
    fig.suptitle(FIGURE_TITLES[number] + "\n(u positive upward; ramp "
                 f"{motions[0].ramp:g} s, then settle {motions[0].settle:g} s)", fontsize=10)
    _save(fig, path)


def draw_u_dyn_figure(motions, series, path):
    """u_dyn = u_tip - u_static [mm] for all 14 cases, one panel per paper figure."""
    fig, axes = plt.subplots(4, 1, figsize=(10, 13), sharex=True, layout="constrained")
    for ax, number in zip(axes.flat, FIGURES):
        _draw_lines(ax, number, motions, series, "u_dyn", 1e3)
        ax.set_title(FIGURE_TITLES[number], fontsize=9)
        ax.set_ylabel("u_dyn [mm]")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle("Vibration u_dyn = u_tip - u_static about the static sag of the current configuration",
                 fontsize=11)
    _save(fig, path)


def _save(fig, path):
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def draw_all(motions, series, out):
    """Write fig3.png .. fig6.png and fig_u_dyn.png under `out`; return their paths."""
    paths = []
    for number in FIGURES:
        path = os.path.join(out, figure_filename(number))
        draw_paper_figure(number, motions, series, path)
        paths.append(path)
    path = os.path.join(out, U_DYN_FIGURE)
    draw_u_dyn_figure(motions, series, path)
    paths.append(path)
    return paths
