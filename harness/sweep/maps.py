"""Heat maps of a sweep: one PNG per figure of merit over (v_P, v_B), with
the Pareto front of time against vibration marked, and the front itself
(time against vibration, every run grey, the front joined).

Unreachable runs and failed runs have no figures of merit: their cells are
left grey and marked. On the maps of the vibration (u_dyn, v_tip, a_tip),
runs that reach an end stop are set apart too: their cells are hatched, with
their value written in them but left off the colour scale: the abrupt stop
shakes the boom far more than any strategy does (up to 20 mm of u_dyn
against 0.01-1.7 mm in the demo sweep), and on one scale with them the
differences between the strategies would all be one colour. A scale whose values span more than
LOG_SPAN is logarithmic. When the sweep also varies FMU parameters, a map
shows the runs at the first value of each of them (named in the title),
where the front runs of that slice are marked.
"""

import math
import os

import numpy as np

from harness.io import atomic_path
from harness.workers import default_workers, process_pool
from harness.motion.metrics import METRICS

DRIVES = ("v_P", "v_B")
LOG_SPAN = 20.0          # max / min of a positive colour scale above which it is logarithmic
END_STOP_KEY = "end_stop"
# The figures of merit of the vibration, which an end stop blows up; time and
# the static sags are not distorted by it and keep every run on their scale.
SET_APART = ("u_dyn_", "v_tip_", "a_tip_")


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
    """(v_P values, v_B values, the figure of merit on the grid, the cells of runs at an end stop)."""
    vP = sorted({r["v_P"] for r in rows})
    vB = sorted({r["v_B"] for r in rows})
    grid = np.full((len(vB), len(vP)), np.nan)
    stopped = np.zeros(grid.shape, dtype=bool)
    for r in rows:
        value = r[key]
        i, j = vB.index(r["v_B"]), vP.index(r["v_P"])
        grid[i, j] = value * factor if math.isfinite(value) else np.nan
        stopped[i, j] = r["status"] == "ok" and bool(r.get(END_STOP_KEY)) and r[END_STOP_KEY] > 0.5
    return vP, vB, grid, stopped


def _norm(values):
    """The colour scale of the finite values: logarithmic when positive and spanning more than LOG_SPAN."""
    from matplotlib.colors import LogNorm, Normalize
    v = values[np.isfinite(values)]
    if v.size and v.min() > 0 and v.max() > LOG_SPAN * v.min():
        return LogNorm(v.min(), v.max())
    return Normalize(v.min(), v.max()) if v.size else Normalize(0.0, 1.0)


def draw_map(rows, names, key, label, unit, factor, front, vibration_key, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = {k: text for k, text, _, _ in METRICS}
    rows, note = _slice(rows, names)
    vP, vB, grid, stopped = _grid(rows, key, factor)
    if not key.startswith(SET_APART):
        stopped[:] = False
    scaled = np.where(stopped, np.nan, grid)
    fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
    cmap = plt.get_cmap("viridis").with_extremes(bad="0.8")
    norm = _norm(scaled)
    x_edges, y_edges = _edges(vP), _edges(vB)
    mesh = ax.pcolormesh(x_edges, y_edges, np.ma.masked_invalid(scaled), cmap=cmap, norm=norm, shading="flat")
    bar = fig.colorbar(mesh, ax=ax)
    bar.set_label((f"{label} [{unit}]" if unit else label) + (", log scale" if norm.__class__.__name__ == "LogNorm"
                                                              else ""))
    extra_handles = []
    if stopped.any():
        # light cells, hatched: set apart from the colour scale, value still written
        ax.pcolor(x_edges, y_edges, np.ma.masked_where(~stopped, np.ones(grid.shape)), cmap="Greys",
                  vmin=0.0, vmax=8.0, hatch="///", edgecolor="0.55", linewidth=0.0, shading="flat")
        from matplotlib.patches import Patch
        extra_handles.append(Patch(facecolor="0.92", hatch="///", edgecolor="0.55",
                                   label="end stop reached (off the colour scale)"))
    if len(vP) * len(vB) <= 400:  # values in the cells while they stay readable
        for i, b in enumerate(vB):
            for j, p in enumerate(vP):
                if not np.isfinite(grid[i, j]):
                    continue
                if stopped[i, j]:
                    color = "0.15"
                else:
                    color = "k" if norm(grid[i, j]) > 0.6 else "w"  # viridis turns yellow: dark text there
                ax.text(p, b, f"{grid[i, j]:.3g}", ha="center", va="center", fontsize=6, color=color)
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
    handles = ax.get_legend_handles_labels()[0] + extra_handles
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=8, frameon=False)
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


def _draw(task):
    """One figure of draw_sweep's (in a worker process): its function and arguments."""
    function, arguments = task
    return function(*arguments)


def draw_sweep(rows, names, front, vibration_key, out, time_key="time_to_destination", f1_stop=None,
               workers=None):
    """Every map and the front figure; returns their paths. A sweep over stop
    ramps also gets the residual against the stop ramp (harness.sweep.ramp_maps).
    The figures are drawn on `workers` processes (harness.workers.process_pool: None, one per
    core; 0, one after the other here): each is its own file, written whole by one process
    (docs/performance.md#make-demos-time)."""
    rows = [r for r in rows if r is not None]
    tasks = []
    if not rows:
        return []
    if "stop_ramp" in names and len({r["stop_ramp"] for r in rows}) > 1 and f1_stop:
        from harness.sweep.ramp_maps import STOP_RAMP_MAP, draw_stop_ramp_map
        tasks.append((draw_stop_ramp_map, (rows, names, f1_stop, os.path.join(out, STOP_RAMP_MAP))))
    one_cell = len({r["v_P"] for r in rows}) == 1 and len({r["v_B"] for r in rows}) == 1
    for key, label, unit, factor in METRICS:
        if one_cell:
            break  # one (v_P, v_B) cell: a map of it says nothing (a ramp sweep, say)
        tasks.append((draw_map, (rows, names, key, label, unit, factor, front, vibration_key,
                                 os.path.join(out, f"sweep_map_{key}.png"))))
    tasks.append((draw_front, (rows, front, time_key, vibration_key, os.path.join(out, "sweep_pareto.png"))))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401  imported once here, not in every worker
    with process_pool(min(workers if workers is not None else default_workers(), len(tasks))) as pool:
        return list(pool.imap(_draw, tasks))
