"""The benchmark history: one row per `make bench` run in bench/history.csv,
kept in the repository, so that what a change bought can be read off
successive rows (measure before and after each change), each with the machine
it was measured on. The file is rewritten whole, atomically, and its table is
rendered into docs/performance.md between two marker lines."""

import csv
import io
import os
import subprocess

from harness.io import write_text

COLUMNS = ("utc", "commit", "machine", "fmu_sha256", "load_1min", "ns_step_n4", "ns_step_n6", "ns_step_n8",
           "ns_step_n12", "init_ms_n6", "init_ms_n12", "table_10ms_s", "reference_speedup",
           "sweep_runs_per_cpu_s")

HISTORY = os.path.join("bench", "history.csv")
PERFORMANCE_DOC = os.path.join("docs", "performance.md")
BEGIN = "<!-- begin bench history: `make bench` writes this part from bench/history.csv -->"
END = "<!-- end bench history -->"


def machine_text(info):
    return f"{info['cpu']}, {info['cores']} cores, Linux {info['kernel']}, Python {info['python']}"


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
    sweep = results.get("sweep")
    sweep_rate = getattr(sweep, "serial_runs_per_cpu_s", None) if sweep is not None else None
    return {"utc": started, "commit": info["commit"].split()[0], "machine": machine_text(info),
            "fmu_sha256": info["fmu_sha256"], "load_1min": f"{load:.2f}", "ns_step_n4": step(4), "ns_step_n6": step(6), "ns_step_n8": step(8),
            "ns_step_n12": step(12), "init_ms_n6": init(6), "init_ms_n12": init(12),
            "table_10ms_s": f"{table[0].wall_s.median:.2f}" if table else "", "reference_speedup": speedup,
            "sweep_runs_per_cpu_s": f"{sweep_rate:.1f}" if sweep_rate else ""}


def read_rows(path):
    """The rows so far; a file of an older layout (a subset of COLUMNS) is
    read with the new columns empty, one of another layout is refused."""
    if not os.path.isfile(path):
        return []
    with open(path, encoding="utf-8", newline="") as f:
        reader = csv.DictReader(f)
        names = tuple(reader.fieldnames or ())
        if not set(names) <= set(COLUMNS):
            raise ValueError(f"{path} has columns this runner does not know: "
                             f"{', '.join(sorted(set(names) - set(COLUMNS)))}")
        return [{c: row.get(c) or "" for c in COLUMNS} for row in reader]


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


def table_lines(rows, root=None, last=None, heading="## Bench history"):
    """The history as a Markdown table (the last `last` rows, all by default),
    each machine named once under the table."""
    rows = rows if last is None else rows[-last:]
    machines = []
    for r in rows:
        if r.get("machine") and r["machine"] not in machines:
            machines.append(r["machine"])
    lines = ([heading, ""] if heading else []) + [
             "One row per `make bench` run (bench/history.csv), oldest first: wall medians on one core, "
             "the sweep's serial runs per second of CPU time (load independent). Each row measures the FMU "
             "built from the commit named; the change is that commit's subject (`git show <commit>` for "
             "the why). Compare rows of the same machine only, and mind the load column: above the number "
             "of cores, other processes shared the machine.", "",
             "| UTC | commit | change | machine | load | ns/step n=4 | n=6 | n=8 | n=12 | init ms n=6 | n=12 | "
             "Table 1 at 10 ms [s] | speed-up vs reference | sweep runs/s per core (CPU) |",
             "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        label = f"M{machines.index(r['machine']) + 1}" if r.get("machine") else ""
        cells = [r.get("utc", ""), r.get("commit", ""),
                 commit_subject(root, r.get("commit", "")) if root else "", label]
        cells += [r.get(c, "") for c in COLUMNS if c not in ("utc", "commit", "machine", "fmu_sha256")]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines += [f"- M{i + 1}: {m}" for i, m in enumerate(machines)]
    return lines + [""]


def render_into(doc_path, rows, root):
    """Put the history table into doc_path between BEGIN and END (appended
    with them when the page has none yet), atomically."""
    text = ""
    if os.path.isfile(doc_path):
        with open(doc_path, encoding="utf-8") as f:
            text = f.read()
    block = "\n".join([BEGIN] + table_lines(rows, root, heading=None) + [END])
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        text = head + block + tail
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    write_text(doc_path, text)
    return doc_path
