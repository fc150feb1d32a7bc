"""The command line's expected errors: one line on stderr, exit code 2, no
traceback, and nothing already written lost."""

import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def harness(*args, cwd=ROOT):
    env = dict(os.environ, PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "harness", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def assert_one_line_error(result, fragment):
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2, result.stderr
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("error: ") and fragment in lines[0], lines[0]
    assert "Traceback" not in result.stderr + result.stdout


def test_missing_fmu(tmp_path):
    r = harness("table", "--fmu", str(tmp_path / "none.fmu"), "--out", str(tmp_path / "out"))
    assert_one_line_error(r, "FMU not found")
    assert not (tmp_path / "out").exists()


def test_unknown_case_without_fmu(tmp_path):
    r = harness("run", "NO-SUCH-CASE", "--fmu", str(tmp_path / "none.fmu"))
    assert_one_line_error(r, "unknown case 'NO-SUCH-CASE'")


def test_figures_without_table(tmp_path):
    r = harness("figures", "--out", str(tmp_path))
    assert_one_line_error(r, "no Table 1 results")


@pytest.mark.parametrize("args, fragment", [
    (("bogus",), "invalid choice"),
    (("run", "--vP", "fast"), "invalid float value"),
    (("run",), "give a case name or a custom motion"),
    (("run", "MOCB-PFM-1", "--vP", "1"), "not both"),
    (("run", "MOCB-PFM-1", "--step", "0"), "the communication step must be in (0, 100] ms, got 0 ms"),
    (("table", "--step", "fine"), "not a number of milliseconds: 'fine'"),
    (("validate", "--step", "inf"), "must be in (0, 100] ms"),
    (("sweep", "--dest", "5", "--step", "-1"), "must be in (0, 100] ms"),
])
def test_usage_errors_are_one_line(args, fragment):
    assert_one_line_error(harness(*args), fragment)


def test_unknown_parameter(fmu_path):
    r = harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--settle", "0", "--set", "stiffness=1")
    assert_one_line_error(r, "unknown parameter 'stiffness'")


def test_parameter_names_come_from_the_fmu(fmu_path):
    # An output is not a parameter; the motion's own start values are refused too.
    assert_one_line_error(harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--set", "u_tip=1"),
                          "unknown parameter 'u_tip'")
    assert_one_line_error(harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--set", "xP0=3"),
                          "set by the motion")
    assert_one_line_error(harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--set", "n_modes=many"),
                          "cannot take the value")


def test_destination_off_the_boom_keeps_existing_csv(fmu_path, tmp_path):
    csv = tmp_path / "run.csv"
    csv.write_text("precious\n")
    r = harness("run", "--fmu", fmu_path, "--vP", "1.5", "--vB", "0", "--start", "2", "--dest", "25",
                "--tip0", "19", "--csv", str(csv))
    assert_one_line_error(r, "destination 25 m is off the boom")
    assert csv.read_text() == "precious\n"


def test_fmu_rejecting_a_value_is_one_line(fmu_path):
    r = harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--settle", "0", "--set", "EI1=-1")
    assert_one_line_error(r, "FMU failed")


def test_run_prints_figures_of_merit(fmu_path, tmp_path):
    csv = tmp_path / "run.csv"
    r = harness("run", "--fmu", fmu_path, "--vP=-1.5", "--vB=-0.5", "--start", "8", "--dest", "5",
                "--tip0", "19", "--settle", "0.5", "--csv", str(csv))
    assert r.returncode == 0, r.stderr
    assert "time to destination" in r.stdout and "u_dyn peak-to-peak, motion" in r.stdout
    assert csv.read_text().startswith('"time","v_P","v_B",')


def test_run_step_sets_the_output_interval(fmu_path, tmp_path):
    csv = tmp_path / "run.csv"
    r = harness("run", "MOCB-PFM-1", "--fmu", fmu_path, "--settle", "0.1", "--step", "5", "--csv", str(csv))
    assert r.returncode == 0, r.stderr
    assert "outputs every 5 ms" in r.stdout
    times = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=0)
    # arrival 2 s + ramp 0.2 s + settle 0.1 s, a row every 5 ms
    assert len(times) == 461 and np.allclose(np.diff(times), 5e-3)


def test_table_then_figures(fmu_path, tmp_path):
    out = tmp_path / "results"
    r = harness("table", "--fmu", fmu_path, "--out", str(out), "--settle", "0.1")
    assert r.returncode == 0, r.stderr
    csvs = sorted(p.name for p in out.glob("*.csv"))
    assert len(csvs) == 14 and "MOTB-PBM-4.csv" in csvs
    assert "Table 1" in r.stderr  # the progress bar
    r = harness("figures", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.glob("*.png")) == ["fig3.png", "fig4.png", "fig5.png", "fig6.png",
                                                       "fig_u_dyn.png"]
    # a failing second run leaves the first one's files as they were
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    r = harness("table", "--fmu", str(tmp_path / "gone.fmu"), "--out", str(out))
    assert_one_line_error(r, "FMU not found")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
