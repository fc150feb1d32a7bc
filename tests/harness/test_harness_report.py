"""report.md from a synthetic validation, and the exit code of `validate`."""


from harness import cli
from harness.paper.cases import CASES
from harness.paper.claims import evaluate_claims
from harness.motion.metrics import METRICS
from harness.paper.validate import CLAIM_VARIANTS, TOLERANCE, Comparison, Validation


def _metrics():
    values = {}
    for i, case in enumerate(CASES):
        m = {key: 1e-3 * (i + 1) for key, *_ in METRICS}
        m["end_stop"] = 0.0
        values[case.name] = m
    return values


def _comparison(name, group, du, v0_fmu=0.0, dF=1.0, dM=10.0):
    return Comparison(name, group, 1, du, 1.0, 1e-5, 0.0, 0.0, v0_fmu, 0.0, max_dF_root=dF, max_dM_root=dM,
                      raw_dF_root=3 * dF, raw_dM_root=3 * dM, range_F_root=2000.0, range_M_root=30000.0)


def _validation(table_du, startup_du=None, load_dF=2.0):
    v = Validation("build/TelescopicBeam.fmu", 6, 0.2, 3.0)
    v.extra_descriptions = {"CROSS-OUT": "crosses"}
    v.comparisons = [_comparison(c.name, "table", table_du if c.v_B else 1e-5, 2e-3 if c.v_B else 0.0)
                     for c in CASES]
    v.comparisons += [_comparison("CROSS-OUT", "extra", 2e-5), _comparison("MOTB-PBM-3", "printed", 3e-5)]
    v.base_descriptions = {"HEAVE-STEP": "a heave step"}
    v.comparisons += [_comparison("HEAVE-STEP", "base", 1e-5, dF=load_dF)]
    if startup_du is not None:
        v.comparisons += [_comparison("MOTB-PBM-2", "startup", startup_du)]
    for variant in CLAIM_VARIANTS:
        v.metrics[variant] = _metrics()
        v.claims[variant] = evaluate_claims(v.metrics[variant])
    v.convergence_modes = [(2, 4e-4), (6, 2e-5)]
    v.convergence_steps = [(2e-3, 2e-4), (1e-3, 8e-5)]
    return v


def test_passing_validation_says_pass(tmp_path):
    from harness.report import render_report
    text = render_report(_validation(1e-4), str(tmp_path))
    assert "**PASS**: 17 of 17 runs" in text
    assert "Diagnosis" not in text
    assert "| MOTB-PBM-3 | 1 | 0.1000 |" in text
    assert "(Fig. 3: fig3.png not found" in text  # figures not drawn yet: said, not linked


def test_failing_validation_is_diagnosed(tmp_path):
    from harness.report import render_report
    text = render_report(_validation(1.5e-3, startup_du=6e-5), str(tmp_path))
    assert "**FAIL**: 7 of 17 runs" in text
    assert f"within {TOLERANCE * 1e3:g} mm" in text
    assert "### Diagnosis of the disagreement" in text and "agree within 0.0600 mm" in text


def test_validate_exits_1_on_disagreement_and_writes_the_report(tmp_path, monkeypatch, capsys):
    import harness.paper.validate
    monkeypatch.setattr(harness.paper.validate, "run_validation", lambda *a, **k: _validation(1.5e-3))
    assert cli.main(["validate", "--out", str(tmp_path)]) == 1
    assert (tmp_path / "report.md").read_text().count("**FAIL**") >= 10
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("validation FAILED: ") and "1.500 mm" in err[0]


def test_validate_exits_0_when_it_passes(tmp_path, monkeypatch):
    import harness.paper.validate
    monkeypatch.setattr(harness.paper.validate, "run_validation", lambda *a, **k: _validation(1e-4))
    assert cli.main(["validate", "--out", str(tmp_path)]) == 0


def test_a_load_beyond_its_tolerance_fails_the_validation(tmp_path):
    from harness.paper.validate import LOAD_TOLERANCE
    from harness.report import render_report
    v = _validation(1e-4, load_dF=1.5 * LOAD_TOLERANCE["F_root"])
    assert not v.passed
    text = render_report(v, str(tmp_path))
    assert "**FAIL**: 16 of 17 runs" in text and "failing: HEAVE-STEP" in text


def test_velocity_jumps_are_found_in_the_series():
    """An end stop, or the mass crossing x = L1 while the beam moves, counts; a crossing with the
    beam at rest does not (its ground speed is then continuous, docs/model.md#kinematics)."""
    import numpy as np
    from harness.paper.validate import _has_velocity_jump
    side = np.array([0, 0, 1, 1], dtype=float)
    ref = {"at_end_stop": np.zeros(4), "on_telescopic": side}
    assert _has_velocity_jump({"v_B": np.full(4, 0.5)}, ref)
    assert not _has_velocity_jump({"v_B": np.zeros(4)}, ref)
    assert _has_velocity_jump({"v_B": np.zeros(4)}, {"at_end_stop": np.array([0, 0, 0, 1.0]),
                                                     "on_telescopic": np.zeros(4)})
