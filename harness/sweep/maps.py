"""Heat maps of a sweep: one PNG per figure of merit over (v_P, v_B), with
the Pareto front of time against vibration marked, and the front itself
(time against vibration, every run grey, the front joined).

Unreachable runs and failed runs have no figures of merit: their cells are
left grey and marked. When the sweep also varies FMU parameters, a map shows
the runs at the first value of each of them (named in the title), where the
front runs of that slice are marked.
"""

import math
import os

import numpy as np

from harness.io import atomic_path
from harness.motion.metrics import METRICS

DRIVES = ("v_P", "v_B")


def _slice(rows, names):
    """Rows at the first value of every axis other than v_P, v_B, and a title note."""
    others = [n for n in names if n not in DRIVES]
    if not others:
        return rows, ""
    first = {n: rows[0][n] for n in others}
    picked = [r for r in rows if all(r[n] == first[n] for n in others)]
    varying = [n for n in others if len({r[n] for r in rows}) > 1]
    note = ", ".join(f"{n} = {first[n]:g}" if isinstance(first[n], float) else f"{n} = {first[n]}"
                     for n in others)
    return picked, (f" ({note})" if varying or note else "")


def _edges(values):
    """Cell edges around sorted axis values (midpoints, ends mirrored)."""
    v = np.asarray(values, dtype=float)
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[:-1] + v[1:]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _grid(rows, key, factor):
    vP = sorted({r["v_P"] for r in rows})
    vB = sorted({r["v_B"] for r in rows})
    grid = np.full((len(vB), len(vP)), np.nan)
    for r in rows:
        value = r[key]
        grid[vB.index(r["v_B"]), vP.index(r["v_P"])] = value * factor if math.isfinite(value) else np.nan
    return vP, vB, grid


def draw_map(rows, names, key, label, unit, factor, front, vibration_key, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = {k: text for k, text, _, _ in METRICS}
    rows, note = _slice(rows, names)
    vP, vB, grid = _grid(rows, key, factor)
    fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.8")
    mesh = ax.pcolormesh(_edges(vP), _edges(vB), np.ma.masked_invalid(grid), cmap=cmap, shading="flat")
    bar = fig.colorbar(mesh, ax=ax)
    bar.set_label(f"{label} [{unit}]" if unit else label)
    if len(vP) * len(vB) <= 400:  # values in the cells while they stay readable
        for i, b in enumerate(vB):
            for j, p in enumerate(vP):
                if np.isfinite(grid[i, j]):
                    light = mesh.norm(grid[i, j]) > 0.6  # viridis turns yellow: dark text there
                    ax.text(p, b, f"{grid[i, j]:.3g}", ha="center", va="center", fontsize=6,
                            color="k" if light else "w")
    for status, marker in (("unreachable", "x"), ("error", "!")):
        hit = [r for r in rows if r["status"] == status]
        if hit:
            ax.scatter([r["v_P"] for r in hit], [r["v_B"] for r in hit], marker="x" if marker == "x" else "$!$",
                       color="0.3", s=30, label=status)
    in_slice = {(r["v_P"], r["v_B"]) for r in rows}
    marked = [r for r in front if (r["v_P"], r["v_B"]) in in_slice and r in rows]
    if marked:
        ax.scatter([r["v_P"] for r in marked], [r["v_B"] for r in marked], marker="o", s=260,
                   facecolors="none", edgecolors="red", linewidths=1.2,
                   label=f"Pareto front, time against {labels[vibration_key]}")
    ax.set_xlabel("v_P [m/s] (mass on its beam)")
    ax.set_ylabel("v_B [m/s] (extension)")
    ax.set_title(f"{label}{note}", fontsize=10)
    if marked or any(r["status"] != "ok" for r in rows):
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8, frameon=False)
    _save(fig, path)
    return path


def draw_front(rows, front, time_key, vibration_key, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = {key: (label, unit, factor) for key, label, unit, factor in METRICS}
    t_label, t_unit, t_factor = labels[time_key]
    v_label, v_unit, v_factor = labels[vibration_key]
    ok = [r for r in rows if r["status"] == "ok"]
    fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
    ax.scatter([r[time_key] * t_factor for r in ok], [r[vibration_key] * v_factor for r in ok],
               s=12, color="0.6", label="runs")
    ax.plot([r[time_key] * t_factor for r in front], [r[vibration_key] * v_factor for r in front],
            "o-", color="red", label="Pareto front")
    # Vibrations span decades: a log axis keeps the front readable. Labels only
    # where they do not run into the previous one (axes-fraction distance).
    values = [r[vibration_key] * v_factor for r in ok if r[vibration_key] > 0]
    if values and max(values) > 20 * min(values):
        ax.set_yscale("log")
    times = [r[time_key] * t_factor for r in ok] or [0.0, 1.0]
    t_span = (max(times) - min(times)) or 1.0
    logy = ax.get_yscale() == "log"
    ys = [math.log10(v) if logy else v for v in values] or [0.0, 1.0]
    y_span = (max(ys) - min(ys)) or 1.0
    last = None
    for r in front:
        x, y = r[time_key] * t_factor, r[vibration_key] * v_factor
        if logy and y <= 0:
            continue
        here = ((x - min(times)) / t_span, ((math.log10(y) if logy else y) - min(ys)) / y_span)
        if last is not None and math.hypot(here[0] - last[0], here[1] - last[1]) < 0.08:
            continue
        ax.annotate(f"({r['v_P']:g}, {r['v_B']:g})", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
        last = here
    ax.set_xlabel(f"{t_label} [{t_unit}]")
    ax.set_ylabel(f"{v_label} [{v_unit}]")
    ax.set_title("time against vibration; labels (v_P, v_B) in m/s", fontsize=10)
    ax.legend(fontsize=8)
    _save(fig, path)
    return path


def _save(fig, path):
    import matplotlib.pyplot as plt
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def draw_sweep(rows, names, front, vibration_key, out, time_key="time_to_destination", f1_stop=None):
    """Every map and the front figure; returns their paths. A sweep over stop
    ramps also gets the residual against the stop ramp (harness.sweep.ramp_maps)."""
    rows = [r for r in rows if r is not None]
    paths = []
    if not rows:
        return paths
    if "stop_ramp" in names and len({r["stop_ramp"] for r in rows}) > 1 and f1_stop:
        from harness.sweep.ramp_maps import STOP_RAMP_MAP, draw_stop_ramp_map
        paths.append(draw_stop_ramp_map(rows, names, f1_stop, os.path.join(out, STOP_RAMP_MAP)))
    one_cell = len({r["v_P"] for r in rows}) == 1 and len({r["v_B"] for r in rows}) == 1
    for key, label, unit, factor in METRICS:
        if one_cell:
            break  # one (v_P, v_B) cell: a map of it says nothing (a ramp sweep, say)
        paths.append(draw_map(rows, names, key, label, unit, factor, front, vibration_key,
                              os.path.join(out, f"sweep_map_{key}.png")))
    paths.append(draw_front(rows, front, time_key, vibration_key, os.path.join(out, "sweep_pareto.png")))
    return paths
