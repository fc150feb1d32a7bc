"""Every Table 1 case, run as a plain master runs it (the drives held at the
case's speeds, no stop at the destination, past the time they reach their
end stops): every fmi2DoStep returns fmi2OK, as strict masters need, and
each drive that reaches a stop is one logEvents message."""

import re

import pytest
from fmpy.fmi2 import fmi2OK, fmi2True

L1 = 10.7    # m, docs/model.md#geometry
DT = 1e-3    # s, the internal step (start value of dt)
H = 0.01     # s, communication step
STOP = 8.0   # s, longer than every motion of Table 1 (at most 6 s)

# docs/model.md#table-1, typed in from there: case, v_P, v_B, z_P0, tip0.
TABLE_1 = [
    ("MOCB-PFM-1", 1.5, 0.0, 2.0, 19.0), ("MOCB-PFM-2", 1.5, 0.5, 2.0, 19.0),
    ("MOCB-PFM-3", 1.5, -0.5, 2.0, 19.0), ("MOCB-PBM-1", -1.5, 0.0, 8.0, 19.0),
    ("MOCB-PBM-2", -1.5, 0.5, 8.0, 19.0), ("MOCB-PBM-3", -1.5, -0.5, 8.0, 19.0),
    ("MOTB-PFM-1", 1.5, 0.0, 10.7, 17.0), ("MOTB-PFM-2", 1.5, 0.5, 10.7, 17.0),
    ("MOTB-PFM-3", 1.5, -0.5, 10.7, 17.0), ("MOTB-PFM-4", 0.0, 0.5, 10.7, 17.0),
    ("MOTB-PBM-1", -1.5, 0.0, 18.5, 18.5), ("MOTB-PBM-2", -1.5, 0.5, 18.5, 18.5),
    ("MOTB-PBM-3", -1.5, -0.5, 18.5, 18.5), ("MOTB-PBM-4", 0.0, -0.5, 18.5, 18.5),
]

# The first stop of the cases where the mass stays on the constant beam until
# then, in closed form (docs/model.md#kinematics: L2e = 8.3 + v_B t up to
# L2e_max = min(L2, L_max - L1) = 9.3 m; x_P = z_P0 + v_P t down to the root);
# the mass reaches the joint no earlier than 5.8 s.
#   MOCB-*-2: extension (9.3 - 8.3) / 0.5 = 2 s
#   MOCB-PBM-1 and -3: root 8 / 1.5 = 5.333 s (retraction would take 15.6 s)
#   MOCB-PFM-1 and -3: the mass reaches the tip after 8 s (11.3 s and 8.5 s)
FIRST_STOP = {
    "MOCB-PFM-1": None, "MOCB-PFM-2": ("extension reached its end stop", 2.0),
    "MOCB-PFM-3": None, "MOCB-PBM-1": ("the mass reached the end of the boom", 8.0 / 1.5),
    "MOCB-PBM-2": ("extension reached its end stop", 2.0),
    "MOCB-PBM-3": ("the mass reached the end of the boom", 8.0 / 1.5),
}
STOP_EVENT = re.compile(r"^(extension reached its end stop|the mass reached the end of the boom) at t = (\S+) s")


@pytest.mark.parametrize("name, v_P, v_B, z_P0, tip0", TABLE_1, ids=[c[0] for c in TABLE_1])
def test_table_1_case_steps_with_fmi2ok_and_logs_its_end_stops(new_slave, name, v_P, v_B, z_P0, tip0):
    s = new_slave()
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize(L2e0=tip0 - L1, xP0=z_P0, v_P=v_P, v_B=v_B)
    statuses, rises, events = [], 0, []
    held = s.boolean("at_end_stop")
    for k in range(int(round(STOP / H))):
        before = len(s.messages)
        statuses.append(s.fmu.fmi2DoStep(s.fmu.component, k * H, H, fmi2True))
        now = s.boolean("at_end_stop")
        rises += now and not held
        held = now
        events += [m for _, cat, m in s.messages[before:] if cat == "logEvents" and STOP_EVENT.match(m)]
    assert set(statuses) == {fmi2OK}
    assert [st for st, _, _ in s.messages if st != fmi2OK] == []
    # One event per drive that newly reaches a stop; both drives may reach
    # theirs within one step, so at least one per rise of at_end_stop.
    assert len(events) >= rises
    assert (rises == 0) == (events == [])
    if name in FIRST_STOP:
        expected = FIRST_STOP[name]
        if expected is None:
            assert events == []
        else:
            what, t = STOP_EVENT.match(events[0]).groups()
            assert what == expected[0]
            assert float(t) == pytest.approx(expected[1], abs=DT + 1e-6)  # printed to 6 digits


def test_at_least_half_of_the_plain_runs_reach_a_stop(new_slave):
    # Otherwise the test above would check little: count them.
    reached = 0
    for name, v_P, v_B, z_P0, tip0 in TABLE_1:
        s = new_slave(name=name)
        s.initialize(L2e0=tip0 - L1, xP0=z_P0, v_P=v_P, v_B=v_B)
        for k in range(int(round(STOP / H))):
            s.fmu.doStep(k * H, H)
            if s.boolean("at_end_stop"):
                reached += 1
                break
        s.free()
    assert reached >= len(TABLE_1) // 2
