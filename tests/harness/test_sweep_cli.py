"""`python -m harness sweep` from the command line: bad input is one line on
stderr and exit code 2 before any run (nothing written), and a small sweep
writes its CSVs and maps."""

import os
import socket
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MOTION = ["--start", "18.5", "--dest", "17.5", "--tip0", "18.5", "--settle", "0.3"]


def harness(*args):
    env = dict(os.environ, PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "harness", "sweep", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=120)


def assert_one_line_error(result, fragment, out):
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2, result.stderr
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("error: ") and fragment in lines[0], lines[0]
    assert not (out / "sweep.csv").exists()


@pytest.mark.parametrize("grid, fragment", [
    (["--vP=-2:-0.5:0", "--vB=0"], "empty grid"),
    (["--vP=-2", "--vB=0", "--set", "no_such=1"], "unknown parameter 'no_such'"),
    (["--vP=-2", "--vB=0", "--set", "n_modes=2.5"], "n_modes"),
    (["--vP=-2", "--vB=0", "--set", "L2e0=5"], "use --tip0"),
    (["--vP=-2:x:3", "--vB=0"], "start:stop:count"),
])
def test_bad_grid(fmu_path, tmp_path, grid, fragment):
    out = tmp_path / "out"
    assert_one_line_error(harness("--fmu", fmu_path, "--out", str(out), *MOTION, *grid), fragment, out)


def test_destination_off_the_boom(fmu_path, tmp_path):
    out = tmp_path / "out"
    r = harness("--fmu", fmu_path, "--out", str(out), "--start", "18.5", "--dest", "25", "--tip0", "18.5",
                "--vP=-2")
    assert_one_line_error(r, "off the boom", out)


def test_unreachable_scheduler(fmu_path, tmp_path):
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    out = tmp_path / "out"
    r = harness("--fmu", fmu_path, "--out", str(out), *MOTION, "--vP=-2", "--vB=0",
                "--scheduler", f"tcp://127.0.0.1:{port}")
    assert_one_line_error(r, "cannot reach the dask scheduler", out)


def test_small_sweep_writes_csvs_and_maps(fmu_path, tmp_path):
    out = tmp_path / "out"
    r = harness("--fmu", fmu_path, "--out", str(out), *MOTION, "--vP=-2:-1:2", "--vB=0,0.5", "--workers", "0")
    assert r.returncode == 0, r.stderr
    assert "4 runs (4 simulated now): 4 ok" in r.stdout
    header = (out / "sweep.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["v_P", "v_B", "status"] and "time_to_destination" in header
    assert (out / "pareto.csv").exists()
    assert (out / "sweep_map_u_dyn_peak_motion.png").stat().st_size > 0
    assert (out / "sweep_pareto.png").stat().st_size > 0
