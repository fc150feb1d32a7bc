"""cmake/stage_times.sh, the stage table of make demo and make test: a stage that succeeds is
a row, one that fails is not and its exit status goes on to make; the table
ends with the total and is written as Markdown (no timing is judged here)."""

import subprocess
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / "cmake" / "stage_times.sh"


def stage(*args):
    return subprocess.run([str(SCRIPT), *map(str, args)], capture_output=True, text=True)


def test_table_lists_the_stages_that_ran_and_the_total(tmp_path):
    log, out = tmp_path / "build" / "stage-times.tsv", tmp_path / "results" / "stage-times.md"
    assert stage("start", log).returncode == 0
    assert stage("run", log, "harness table", "true").returncode == 0
    failed = stage("run", log, "harness validate", "sh", "-c", "exit 3")
    assert failed.returncode == 3
    done = stage("table", log, out)
    assert done.returncode == 0, done.stderr
    rows = [line.split("|")[1].strip() for line in done.stdout.splitlines() if line.startswith("| ")]
    assert rows == ["stage", "harness table", "**total**"]
    assert out.read_text() == "# Stage times of make demo\n\n" + done.stdout
    assert [p.name for p in out.parent.iterdir()] == ["stage-times.md"]  # no temporary left behind


def test_cpu_column_counts_the_stage_processes_cpu_not_their_wall_time(tmp_path):
    # A child that burns 0.5 s of its own CPU (process_time, not the clock, so the machine's load
    # does not matter) and one that sleeps 0.5 s: only the first is CPU time.
    log = tmp_path / "stage-times.tsv"
    burn = "import time\nwhile time.process_time() < 0.5: pass"
    assert stage("start", log).returncode == 0
    assert stage("run", log, "burn", "python3", "-c", burn).returncode == 0
    assert stage("run", log, "sleep", "sleep", "0.5").returncode == 0
    rows = [line.split("\t") for line in log.read_text().splitlines()[1:]]
    cpu = {name: float(seconds) for name, _, seconds in rows}
    assert 0.4 <= cpu["burn"] < 5.0  # the kernel counts in clock ticks (10 ms)
    assert cpu["sleep"] < 0.2
    table = stage("table", log).stdout
    assert "| stage | wall time | CPU time |" in table
