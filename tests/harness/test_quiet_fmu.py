"""Quiet motion through the FMU: a ramp of one first-mode period against the
0.2 s ramp, the f1 look-ups the ramps are timed with, and the `plan` command's
refusals and its infeasible answer."""

import pytest

from harness.cli import main
from harness.io import read_csv
from harness.master.frequency import FrequencyLookup, FrequencyMap
from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.motion.metrics import figures_of_merit
from harness.motion.rest_to_rest import drive_distances, rest_to_rest_motion, uniform_spec

# MOTB-PBM-1's geometry (Table 1): the mass from 18.5 m to 15.5 m on the
# telescopic beam at 1.5 m/s, the tip held at 18.5 m (no extension).
START, DEST, TIP = 18.5, 15.5, 18.5


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return load_fmu(fmu_path)


def test_one_period_ramps_leave_ten_times_less_than_0_2_s(fmu):
    parameters = run_parameters(fmu, {})
    travel = drive_distances(-1.5, 0.0, START, DEST, TIP, parameters)
    assert travel.D_B == 0.0 and travel.D_P == pytest.approx(DEST - START)
    lookup = FrequencyLookup(fmu)
    residual = {}
    for label, spec in (("naive", uniform_spec("linear", 0.2, 0.2)),
                        ("one period", uniform_spec("linear", 1.0, 1.0, "period"))):
        motion, frequencies, _ = rest_to_rest_motion(label, spec, travel, parameters, lookup, settle=2.0)
        series = simulate_motion(fmu, motion)
        # rest to rest: the mass ends at its destination, the beam where it was
        assert series["x_P"][-1] == pytest.approx(DEST, abs=1e-6)
        assert series["L2e"][-1] == pytest.approx(TIP - parameters["L1"], abs=1e-12)
        assert series["v_P"][0] == 0.0 and series["v_P"][-1] == 0.0
        residual[label] = figures_of_merit(series, motion)["u_dyn_p2p_settle"]
    lookup.close()
    # the timed ramps last one period of the f1 they pass through: the start
    # ramp is the table's first segment, the stop ramp its last
    (t0, _, _), (t1, v1, _) = motion.table[:2]
    assert v1 == -1.5 and t1 - t0 == pytest.approx(1 / frequencies[("P", "start")])
    assert motion.table[-1][0] - motion.table[-2][0] == pytest.approx(1 / frequencies[("P", "stop")])
    assert residual["naive"] >= 10 * residual["one period"], residual


def test_frequency_map_matches_direct_look_ups(fmu):
    lookup = FrequencyLookup(fmu)
    L1 = run_parameters(fmu, {})["L1"]
    # the mass 18.5 -> 15.5 m on the telescopic beam while it retracts 0.75 m:
    # coordinates L2e and x_P - L2e
    L2e0, L2e1 = TIP - L1, TIP - L1 - 0.75
    fmap = FrequencyMap(lookup, (L2e0, L2e1), (START - L2e0, DEST - L2e1), telescopic=True)
    for s in (0.3, 0.65):
        L2e = L2e0 + s * (L2e1 - L2e0)
        x_P = START + 0.5 * (DEST - START)
        assert fmap(L2e, x_P) == pytest.approx(lookup(L2e, x_P), rel=2e-4)
    lookup.close()


@pytest.mark.parametrize("args, words", [
    (["--residual", "0"], "--residual must be a positive finite number"),
    (["--aP-max", "-1"], "--aP-max must be a positive finite number"),
    (["--vB-max", "nan"], "--vB-max must be a positive finite number"),
    (["--a-tip", "0"], "--a-tip must be a positive finite number"),
    (["--max-force-P", "0"], "--max-force-P must be a positive finite number"),
    (["--max-force-B", "nan"], "--max-force-B must be a positive finite number"),
    (["--shapes", "bang"], "unknown ramp shape 'bang'"),
    (["--mP-range", "500:300"], "--mP-range needs 0 < LO <= HI"),
])
def test_plan_refuses_bad_limits(fmu_path, capsys, args, words):
    assert main(["plan", "MOTB-PBM-3", "--fmu", fmu_path, "--workers", "0"] + args) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and words in err and "\n" not in err


@pytest.mark.parametrize("args, words", [
    (["--start", "18.5", "--dest", "25", "--tip0", "18.5"], "destination 25 m is off the boom"),
    (["--start", "18.5", "--dest", "15.5", "--tip0", "18.5", "--tip1", "21"], "final tip 21 m is outside"),
    (["--start", "5", "--dest", "15", "--tip0", "18.5", "--tip1", "19.5"], "crosses the joint"),
    (["--start", "5", "--dest", "5", "--tip0", "18.5"], "nothing to plan"),
    (["--start", "12", "--dest", "17", "--tip0", "18.5", "--tip1", "16"], "beyond the final tip"),
    (["MOTB-PBM-3", "--dest", "15"], "not both"),
])
def test_plan_refuses_impossible_motions(fmu_path, capsys, args, words):
    assert main(["plan", "--fmu", fmu_path, "--workers", "0"] + args) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and words in err and "\n" not in err


def test_infeasible_plan_names_the_limit_and_the_best_value(fmu_path, tmp_path, capsys):
    # 1 micrometre after the stop: the higher modes alone leave more.
    code = main(["plan", "--fmu", fmu_path, "--workers", "0", "--out", str(tmp_path), "--start", "18.5",
                 "--dest", "17.5", "--tip0", "18.5", "--shapes", "zv", "--budget", "4",
                 "--residual", "0.001"])
    assert code == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert "peak-to-peak u_dyn after the stop <= 0.001 mm cannot be met; best achievable" in err
    best = float(err.split("best achievable ")[1].split(" mm")[0])
    assert best > 0.001
    table = read_csv(tmp_path / "plan_drive_table.csv")
    assert table["v_P"][0] == 0.0 and table["v_P"][-1] == 0.0
    # the table moves the mass by the planned 1 m (trapezoidal integral of a piecewise-linear v_P)
    t, v = table["time"], table["v_P"]
    assert sum(0.5 * (v[k] + v[k + 1]) * (t[k + 1] - t[k]) for k in range(len(t) - 1)) == pytest.approx(-1.0)
    for name in ("plan_comparison.png", "plan.json", "plan.txt"):
        assert (tmp_path / name).is_file()


def test_sweep_over_ramp_shapes_and_stop_ramps(fmu_path, tmp_path):
    from harness.sweep.driver import run_sweep
    from harness.sweep.ramp_maps import STOP_RAMP_MAP
    args = dict(start=START, dest=17.5, tip0=TIP, vP="-1.5", vB="0", settle=1.5, workers=0, progress=False,
                shapes="linear,zv", start_ramps="1", stop_ramps="0.2,1", start_unit="period",
                stop_unit="period")
    result = run_sweep(fmu_path, str(tmp_path), **args)
    rows = {(r["shape"], r["stop_ramp"]): r for r in result["rows"]}
    assert set(rows) == {("linear", 0.2), ("linear", 1.0), ("zv", 0.2), ("zv", 1.0)}
    assert all(r["status"] == "ok" for r in rows.values())
    # a linear stop of one period is quieter than one of a fifth of a period,
    # and a zv stop is quiet whatever its base ramp
    assert rows[("linear", 1.0)]["u_dyn_p2p_settle"] * 10 <= rows[("linear", 0.2)]["u_dyn_p2p_settle"]
    assert rows[("zv", 0.2)]["u_dyn_p2p_settle"] * 10 <= rows[("linear", 0.2)]["u_dyn_p2p_settle"]
    assert (tmp_path / STOP_RAMP_MAP).is_file()
    # the shape column reads back as text, and a second run resumes with nothing to do
    again = run_sweep(fmu_path, str(tmp_path), figures=False, **args)
    assert again["executed"] == 0
    assert [r["shape"] for r in again["rows"]] == [r["shape"] for r in result["rows"]]


def test_plan_over_a_range_of_m_P_takes_the_worst(fmu_path, tmp_path, capsys):
    import json
    code = main(["plan", "--fmu", fmu_path, "--workers", "0", "--out", str(tmp_path), "--start", "18.5",
                 "--dest", "17.5", "--tip0", "18.5", "--shapes", "zv", "--budget", "4", "--residual", "50",
                 "--mP-range", "300:500"])
    assert code == 0, capsys.readouterr().err
    summary = json.loads((tmp_path / "plan.json").read_text())
    assert summary["request"]["m_P_values"] == [300.0, 400.0, 500.0]
    planned = summary["planned"]
    # the limited value is the worst over the three masses; the ramps are timed
    # to the middle mass (the run the figures of merit come from), so the ends
    # of the range, mistimed, leave more
    assert planned["limited_values"]["u_dyn_p2p_settle"] > 1.2 * planned["figures_of_merit"]["u_dyn_p2p_settle"]
    assert summary["request"]["overrides"]["m_P"] == 400.0


def test_plan_holds_a_drive_force_limit(fmu_path, tmp_path, capsys):
    # The mass 1 m along the telescopic beam, the tip still (docs/model.md#axial-load,
    # base at rest): F_drive_P = F_drive_B = m_P a_P. 300 N allows linear ramps of
    # 400 kg * 1.5 m/s / 300 N = 2 s at the least; the naive 0.2 s ramps push 3000 N.
    import json
    code = main(["plan", "--fmu", fmu_path, "--workers", "0", "--out", str(tmp_path), "--start", "18.5",
                 "--dest", "17.5", "--tip0", "18.5", "--shapes", "linear", "--budget", "4", "--residual", "50",
                 "--max-force-P", "300"])
    assert code == 0, capsys.readouterr().err
    summary = json.loads((tmp_path / "plan.json").read_text())
    assert summary["request"]["limits"]["F_P"] == 300.0
    planned, naive = summary["planned"], summary["naive"]
    assert naive["limited_values"]["F_drive_P_peak"] == pytest.approx(400 * 1.5 / 0.2, rel=1e-6)
    assert planned["limited_values"]["F_drive_P_peak"] <= 300.0 * (1 + 1e-9)
    assert planned["figures_of_merit"]["F_drive_B_peak"] == pytest.approx(
        planned["figures_of_merit"]["F_drive_P_peak"], rel=1e-9)
    # power: force times the trolley's speed on its beam, at most the peak force times 1.5 m/s
    assert 0 < planned["figures_of_merit"]["power_P_peak"] <= 300.0 * 1.5 * (1 + 1e-9)
    table = read_csv(tmp_path / "plan_drive_table.csv")
    t, v = table["time"], table["v_P"]
    slopes = [abs(v[k + 1] - v[k]) / (t[k + 1] - t[k]) for k in range(len(t) - 1) if t[k + 1] > t[k]]
    assert max(slopes) <= 300.0 / 400 * (1 + 1e-6)
    assert (tmp_path / "plan_drive_forces.png").is_file()
