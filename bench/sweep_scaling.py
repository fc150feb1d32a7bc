"""Runs per second of the parameter sweep, serial against a LocalCluster of two
workers, by calling bench/bench_sweep.py (the sweep's own benchmark) when
it exists. It needs both cores, so it is the one benchmark not pinned to one;
and it runs once (its own cluster start-up is part of what it measures), so
its numbers are single runs, not medians.
"""

from dataclasses import dataclass
import os
import re
import subprocess
import sys
import tempfile

GRID = 4           # points per axis: 16 runs each way keeps it under a minute
TIMEOUT = 240      # s


@dataclass
class SweepResult:
    available: bool
    note: str
    lines: list        # bench_sweep.py's report without its title
    efficiency: str    # as printed, e.g. "45 %"
    serial_runs_per_cpu_s: float = None  # the serial sweep's runs per second of CPU time


def measure(root, fmu):
    script = os.path.join(root, "bench", "bench_sweep.py")
    if not os.path.isfile(script):
        return SweepResult(False, "bench/bench_sweep.py does not exist: skipped", [], "")
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        out = os.path.join(tmp, "bench_sweep.md")
        command = ["taskset", "-c", f"0-{max(0, (os.cpu_count() or 1) - 1)}", sys.executable, "-m",
                   "bench.bench_sweep", "--n", str(GRID), "--out", out,
                   "--fmu", fmu]
        try:
            done = subprocess.run(command, cwd=root, capture_output=True, text=True, timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            return SweepResult(False, f"bench/bench_sweep.py took more than {TIMEOUT} s: skipped", [], "")
        if done.returncode != 0 or not os.path.isfile(out):
            last = (done.stderr.strip().splitlines() or ["no output"])[-1]
            return SweepResult(False, f"bench/bench_sweep.py failed ({last}): skipped", [], "")
        with open(out, encoding="utf-8") as f:
            text = f.read()
    # bench_sweep.py's own report, under this file's heading: its layout is its owner's to change
    body = [line for line in text.splitlines() if not line.startswith("# ")]
    while body and not body[0].strip():
        body.pop(0)
    m = re.search(r"efficiency on 2 workers:\s*([0-9.]+\s*%)", text)
    if not any(line.startswith("|") for line in body) or m is None:
        return SweepResult(False, "bench/bench_sweep.py wrote a report this runner cannot read: skipped", [], "")
    return SweepResult(True, f"{GRID} x {GRID} runs each way, one run each (not a median)", body, m.group(1),
                       serial_rate(body))


def serial_rate(lines):
    """Runs per second of CPU time of bench_sweep's serial row
    (| serial | N of M | wall | runs/s | CPU |), None when absent."""
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[0] == "serial":
            try:
                runs, cpu = float(cells[1].split()[0]), float(cells[4])
            except (ValueError, IndexError):
                return None
            return runs / cpu if cpu > 0 else None
    return None
