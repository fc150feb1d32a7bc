"""One line per `make bench` run in results/bench_history.csv, so that what a
change of the core bought can be read off successive runs (issue 5: measure
before and after each change). The file is rewritten whole, atomically."""

import csv
import io
import os
import subprocess

from harness.io import write_text

COLUMNS = ("utc", "commit", "fmu_sha256", "load_1min", "ns_step_n4", "ns_step_n6", "ns_step_n8", "ns_step_n12",
           "init_ms_n6", "init_ms_n12", "table_10ms_s", "reference_speedup")


def row_of(info, results, started, load):
    steps = {c.n_modes: c for c in results.get("step_costs") or []}
    table = [t for t in results.get("table") or [] if t.how.startswith("harness API") and abs(t.step - 1e-2) < 1e-12]
    acc = results.get("reference")

    def step(n):
        return f"{steps[n].ns_per_step.median:.0f}" if n in steps else ""

    def init(n):
        return f"{steps[n].init_ms.median:.1f}" if n in steps else ""

    speedup = ""
    if acc is not None and acc.matches:
        m = acc.matches[0]
        speedup = f"{m.reference_s.median / m.fmu_model_s.median:.1f}"
    return {"utc": started, "commit": info["commit"].split()[0], "fmu_sha256": info["fmu_sha256"],
            "load_1min": f"{load:.2f}", "ns_step_n4": step(4), "ns_step_n6": step(6), "ns_step_n8": step(8),
            "ns_step_n12": step(12), "init_ms_n6": init(6), "init_ms_n12": init(12),
            "table_10ms_s": f"{table[0].wall_s.median:.2f}" if table else "", "reference_speedup": speedup}


def read_rows(path):
    if not os.path.isfile(path):
        return []
    with open(path, encoding="utf-8", newline="") as f:
        reader = csv.DictReader(f)
        if tuple(reader.fieldnames or ()) != COLUMNS:
            return []  # another layout: start afresh rather than mix columns
        return list(reader)


def append(path, row):
    rows = read_rows(path) + [row]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_text(path, out.getvalue())
    return rows


def commit_subject(root, commit, width=72):
    """The first line of the commit's message, so that the table says what
    each measured change was (empty when git or the commit is not at hand)."""
    try:
        subject = subprocess.run(["git", "-C", root, "log", "-1", "--format=%s", commit.split()[0]],
                                 capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError, IndexError):
        return ""
    subject = subject.replace("|", "/")
    return subject if len(subject) <= width else subject[:width - 3].rstrip() + "..."


def table_lines(rows, root=None, last=12):
    lines = ["## All runs so far, this one last (results/bench_history.csv, wall medians)", "",
             "Each row measures the FMU built from the commit named; the change is that commit's subject "
             "(`git show <commit>` for the why and the numbers it quoted).", "",
             "| UTC | commit | change | FMU | load | ns/step n=4 | n=6 | n=8 | n=12 | init ms n=6 | n=12 | "
             "Table 1 at 10 ms [s] | speed-up vs reference |",
             "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows[-last:]:
        cells = [r.get(c, "") for c in COLUMNS]
        cells.insert(2, commit_subject(root, r.get("commit", "")) if root else "")
        lines.append("| " + " | ".join(cells) + " |")
    return lines + [""]
