"""What the numbers were measured on: CPU, cores, load, the FMU and the source tree.

The load average is recorded at the start and the end of the run because the
machine is shared: a load above 1 per core means other processes competed for
the pinned core, and wall times are then longer than the model's cost (the
process CPU times printed beside them are less affected).
"""

import hashlib
import os
import platform
import subprocess

BENCH_CORE = 0  # every single-core benchmark runs on this core


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def load_average():
    try:
        return os.getloadavg()
    except OSError:
        return (float("nan"),) * 3


def pin_to_bench_core():
    """This process (and every child it starts, by inheritance) on BENCH_CORE."""
    os.sched_setaffinity(0, {BENCH_CORE})


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def source_state(root):
    """Commit and whether the physics core / wrapper differ from it (the core is
    being optimised while benchmarks run, so say which code was measured)."""
    def git(*args):
        try:
            return subprocess.run(["git", "-C", root, *args], capture_output=True, text=True,
                                  check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--", "fmu_src")
    return commit, bool(dirty)


def describe(root, fmu_path):
    commit, dirty = source_state(root)
    return {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "kernel": platform.release(),
        "python": platform.python_version(),
        "commit": commit + (" + uncommitted changes in fmu_src/" if dirty else ""),
        "fmu_sha256": sha256(fmu_path)[:16],
    }
