"""The seven claims on the three-stage set's names, on fixed synthetic metrics built so
that each holds or fails by design; the report's three-stage section; --boom on the
command line."""

import copy

import pytest

from harness import cli
from harness.errors import HarnessError
from harness.paper.cases import CASES, THREE_STAGE_CASES
from harness.paper.claims import SAG_CHANGE, VIBRATION, evaluate_claims

MM = 1e-3
# (vibration p2p, sag change) in mm by (figure, v_P, v_B), chosen so that every claim holds
HOLDING = {
    (3, 1.5, 0.0): (2.0, 1.0), (3, 1.5, 0.5): (5.0, 2.0), (3, 1.5, -0.5): (1.0, -1.0),
    (4, -1.5, 0.0): (2.0, -1.0), (4, -1.5, 0.5): (1.0, 1.0), (4, -1.5, -0.5): (5.0, -2.0),
    (5, 1.5, 0.0): (2.0, 1.0), (5, 1.5, 0.5): (5.0, 2.0), (5, 1.5, -0.5): (0.5, -1.0), (5, 0.0, 0.5): (1.0, 5.0),
    (6, -1.5, 0.0): (2.0, -1.0), (6, -1.5, 0.5): (0.5, 1.0), (6, -1.5, -0.5): (5.0, -2.0), (6, 0.0, -0.5): (1.0, -3.0),
}


def _metrics(cases, table=HOLDING):
    return {c.name: {VIBRATION: table[(c.figure, c.v_P, c.v_B)][0] * MM,
                     SAG_CHANGE: table[(c.figure, c.v_P, c.v_B)][1] * MM} for c in cases}


def test_all_hold_on_the_three_stage_names():
    results = evaluate_claims(_metrics(THREE_STAGE_CASES), THREE_STAGE_CASES)
    assert [c.number for c in results] == [1, 2, 3, 4, 5, 6, 7]
    assert all(c.holds for c in results)
    assert "(1.5, 0.5) 5.00" in results[0].evidence


def test_the_three_stage_names_are_not_table_1_s():
    # the claims read the names of the set they are given: Table 1's names are not there
    with pytest.raises(KeyError):
        evaluate_claims(_metrics(THREE_STAGE_CASES))


# (figure, v_P, v_B), vibration or None, sag change or None -> the claims that then fail
PERTURBATIONS = [
    ((3, 1.5, 0.0), 6.0, None, {1, 7}),
    ((3, 1.5, -0.5), None, 0.5, {2}),
    ((4, -1.5, 0.5), 6.0, None, {3, 7}),
    ((4, -1.5, 0.5), None, -0.5, {4}),
    ((5, 0.0, 0.5), None, 1.5, {5}),
    ((5, 1.5, -0.5), 1.5, None, {5, 7}),
    ((6, 0.0, -0.5), None, 0.5, {6}),
    ((6, -1.5, 0.0), 0.1, None, {6, 7}),
]


@pytest.mark.parametrize("key, vibration, sag, failing", PERTURBATIONS)
@pytest.mark.parametrize("cases", [CASES, THREE_STAGE_CASES], ids=["table-1", "three-stage"])
def test_each_claim_fails_when_its_data_says_so(cases, key, vibration, sag, failing):
    table = copy.deepcopy(HOLDING)
    v, s = table[key]
    table[key] = (v if vibration is None else vibration, s if sag is None else sag)
    results = evaluate_claims(_metrics(cases, table), cases)
    assert {c.number for c in results if not c.holds} == failing


def _validation(three_stage):
    from harness.paper.validate import CLAIM_VARIANTS, Comparison, Validation
    v = Validation("build/TelescopicBeam.fmu", 8, 0.2, 3.0)
    v.comparisons = [Comparison(c.name, "table", 1, 1e-5, 1.0, 1e-5, 0.0, 0.0, 0.0, 0.0, max_dF_root=1.0,
                                max_dM_root=10.0) for c in CASES]
    for variant in CLAIM_VARIANTS:
        v.metrics[variant] = _metrics(CASES)
        v.claims[variant] = evaluate_claims(v.metrics[variant])
    v.convergence_modes, v.convergence_steps = [(8, 1e-5)], [(1e-3, 1e-5)]
    if three_stage:
        table = copy.deepcopy(HOLDING)
        table[(5, 1.5, 0.5)] = (0.1, 2.0)    # claims 5 and 7 fail on three stages
        v.three_stage_metrics = {name: {**m, **{k: 0.0 for k in _OTHER}} for name, m in
                                 _metrics(THREE_STAGE_CASES, table).items()}
        v.three_stage_claims = evaluate_claims(v.three_stage_metrics, THREE_STAGE_CASES)
        v.comparisons.append(Comparison("3S-MOTB-PBM-3", "three-stage", 1, 2e-4, 0.5, 1e-5, 0.0, 0.0, 0.0, 0.0,
                                        max_dF_root=1.0, max_dM_root=10.0, max_dL3e=0.0, stage_mismatches=0))
    else:
        v.three_stage_note = "build/TelescopicBeam.fmu has no parameter n_stages: it models two stages only"
    for name in v.metrics["table"]:
        v.metrics["table"][name].update({k: 0.0 for k in _OTHER})
    return v


_OTHER = ("time_to_destination", "u_dyn_peak_motion", "u_dyn_p2p_settle", "u_dyn_peak_settle", "v_tip_rms_motion",
          "a_tip_peak_motion", "sag_start", "sag_end", "end_stop")


def test_report_judges_the_claims_on_three_stages_beside_table_1(tmp_path):
    from harness.report import THREE_STAGE_TITLE, render_report
    text = render_report(_validation(True), str(tmp_path))
    section = text[text.index(THREE_STAGE_TITLE):]
    rows = [line for line in section.splitlines() if line.startswith("| 5 |") or line.startswith("| 1 |")]
    assert rows[0].endswith("| **holds** | **holds** |")
    assert rows[1].endswith("| **holds** | **does not hold** |")
    assert "5. **does not hold**: strongest (1.5, 0.5): no" in section
    assert "| 3S-MOTB-PBM-3 | 1 | 0.2000 |" in text
    assert "- The paper's claims on the three-stage boom: 5 of 7 hold (not: 5, 7)." in text


def test_report_says_why_three_stages_were_not_run(tmp_path):
    from harness.report import THREE_STAGE_TITLE, render_report
    text = render_report(_validation(False), str(tmp_path))
    assert f"{THREE_STAGE_TITLE}\n\nNot run: build/TelescopicBeam.fmu has no parameter n_stages" in text


@pytest.mark.parametrize("command", [["plan", "3S-MOTB-PBM-3"], ["quiet"]])
def test_boom_option_parses(command):
    a = cli.build_parser().parse_args(command + ["--boom", "three-stage"])
    assert a.boom == "three-stage"
    assert cli.build_parser().parse_args(command).boom == "paper"


@pytest.mark.parametrize("command", [["plan", "MOTB-PBM-3"], ["quiet"]])
def test_unknown_boom_is_one_line(command, capsys):
    assert cli.main(command + ["--boom", "five-stage"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "invalid choice: 'five-stage'" in err[0]


def test_plan_names_the_case_of_the_boom_s_set(tmp_path):
    from harness.paper.cases import case_by_name, case_set
    assert case_by_name("3S-MOTB-PBM-3", case_set("three-stage")).tip0 == 16.0
    with pytest.raises(HarnessError, match="unknown case 'MOTB-PBM-3'"):
        case_by_name("MOTB-PBM-3", case_set("three-stage"))


class _StagedFmu:
    """The parameters an FMU with n_stages offers (their defaults: the paper's two-stage boom)."""
    path = "staged.fmu"
    defaults = {"n_stages": 2, "L1": 10.7, "L2": 10.7, "L3": 5.0, "L4": 5.0, "rhoA1": 85.0, "rhoA2": 55.0,
                "rhoA3": 35.0, "rhoA4": 35.0, "EI1": 3.5e7, "EI2": 2.2e7, "EI3": 1.3e7, "EI4": 1.3e7, "m_P": 400.0,
                "L_max": 20.0, "L2e0": 6.3, "L3e0": 1.0, "L4e0": 1.0, "L2e_min": 0.5, "L3e_min": 0.5,
                "L4e_min": 0.5, "xP0": 2.0, "n_modes": 8}
    parameters = dict.fromkeys(defaults)


def test_validate_s_three_stage_runs_carry_the_boom():
    from harness.paper.validate import THREE_STAGE_COMPARED, takes_stages, three_stage_motions
    fmu = _StagedFmu()
    assert takes_stages(fmu)
    motions = three_stage_motions(fmu, 0.2, 1.0, THREE_STAGE_COMPARED)
    assert [m.name for m in motions] == [c.name for c in THREE_STAGE_CASES if c.name in THREE_STAGE_COMPARED]
    assert len(motions) == 3 and len(three_stage_motions(fmu, 0.2, 3.0)) == 14
    for m in motions:
        p = m.parameters
        assert (p["n_stages"], p["L1"], p["L3"], p["rhoA3"], p["EI3"]) == (3, 7.5, 6.9, 35.0, 1.3e7)
        assert p["L3e0"] == pytest.approx(p["L2e0"] - 0.5, abs=1e-12)
        assert m.settle == 1.0
