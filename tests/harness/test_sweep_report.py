"""The sweep's report paragraph on fixed synthetic rows, built so that the
paper's conclusion holds, fails, or is spoiled by end stops by design."""

from harness.sweep.report import conclusion_paragraph


def row(vP, vB, vib_mm, end_stop=0.0, status="ok"):
    return {"v_P": vP, "v_B": vB, "status": status, "u_dyn_p2p_motion": vib_mm * 1e-3,
            "u_dyn_peak_motion": vib_mm * 5e-4, "time_to_destination": 1.0, "end_stop": end_stop}


def test_conclusion_holds_when_same_way_is_strongest_and_against_smallest():
    # Mass backward (v_P < 0): same way is v_B < 0.
    rows = [row(-2, -0.5, 3.0), row(-2, 0.0, 2.0), row(-2, 0.5, 1.0),
            row(-1, -0.5, 2.5), row(-1, 0.5, 0.5)]
    text = conclusion_paragraph(rows)[0]
    assert "2 of the 2 mass speeds" in text and "2 of 2" in text
    assert "holds across the map" in text
    assert "(v_P, v_B) = (-1, 0.5), 0.5 mm" in text


def test_conclusion_in_part_when_one_speed_disagrees():
    rows = [row(-2, -0.5, 3.0), row(-2, 0.5, 1.0), row(-1, -0.5, 0.4), row(-1, 0.5, 0.9)]
    text = conclusion_paragraph(rows)[0]
    assert "1 of the 2 mass speeds" in text and "holds only in part" in text


def test_end_stop_runs_are_set_apart_and_unreachable_ignored():
    rows = [row(-2, -0.5, 3.0), row(-2, 0.5, 1.0), row(-0.5, 0.5, 20.0, end_stop=1.0),
            row(0.0, 0.5, 0.0, status="unreachable")]
    text = conclusion_paragraph(rows)[0]
    assert "strongest for (v_P, v_B) = (-2, -0.5), 3 mm" in text
    assert "1 runs hit an end stop" in text and "20 mm" in text
