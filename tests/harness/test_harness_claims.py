"""The seven claims on fixed synthetic metrics, built so that each holds or fails by design."""

import copy

import pytest

from harness.paper.claims import SAG_CHANGE, VIBRATION, evaluate_claims

MM = 1e-3
# (vibration p2p, sag change) in mm, chosen so that every claim holds:
HOLDING = {
    "MOCB-PFM-1": (2.0, 1.0), "MOCB-PFM-2": (5.0, 2.0), "MOCB-PFM-3": (1.0, -1.0),
    "MOCB-PBM-1": (2.0, -1.0), "MOCB-PBM-2": (1.0, 1.0), "MOCB-PBM-3": (5.0, -2.0),
    "MOTB-PFM-1": (2.0, 1.0), "MOTB-PFM-2": (5.0, 2.0), "MOTB-PFM-3": (0.5, -1.0), "MOTB-PFM-4": (1.0, 5.0),
    "MOTB-PBM-1": (2.0, -1.0), "MOTB-PBM-2": (0.5, 1.0), "MOTB-PBM-3": (5.0, -2.0), "MOTB-PBM-4": (1.0, -3.0),
}


def _metrics(table):
    return {name: {VIBRATION: v * MM, SAG_CHANGE: s * MM} for name, (v, s) in table.items()}


def _verdicts(table):
    return [c.holds for c in evaluate_claims(_metrics(table))]


def test_all_hold_by_construction():
    results = evaluate_claims(_metrics(HOLDING))
    assert [c.number for c in results] == [1, 2, 3, 4, 5, 6, 7]
    assert all(c.holds for c in results)


def test_evidence_carries_the_numbers():
    c1 = evaluate_claims(_metrics(HOLDING))[0]
    assert "(1.5, 0.5) 5.00" in c1.evidence and "(1.5, -0.5) 1.00" in c1.evidence


# (case, vibration or None, sag change or None) -> claims expected to fail
PERTURBATIONS = [
    (("MOCB-PFM-1", 6.0, None), {1, 7}),     # Fig. 3 strongest becomes (1.5, 0): not the same way
    (("MOCB-PFM-3", None, 0.5), {2}),        # the retracting case's sag grows
    (("MOCB-PFM-1", None, -0.5), {2}),       # a v_B = 0 sag shrinks
    (("MOCB-PBM-2", 6.0, None), {3, 7}),     # Fig. 4 strongest becomes (-1.5, 0.5)
    (("MOCB-PBM-2", None, -0.5), {4}),       # its signed u now increases too
    (("MOCB-PBM-3", None, 0.5), {4}),
    (("MOTB-PFM-4", None, 1.5), {5}),        # (0, 0.5) no longer the largest sag growth
    (("MOTB-PFM-3", 1.5, None), {5, 7}),     # smallest becomes (0, 0.5): not against
    (("MOTB-PFM-1", 6.0, None), {5, 7}),     # strongest becomes (1.5, 0)
    (("MOTB-PBM-4", None, 0.5), {6}),        # a second sag grows in Fig. 6
    (("MOTB-PBM-2", None, -0.5), {6}),       # (-1.5, 0.5)'s sag shrinks
    (("MOTB-PBM-1", 0.1, None), {6, 7}),     # smallest becomes (-1.5, 0): not against
    (("MOTB-PBM-4", 6.0, None), {6, 7}),     # strongest becomes (0, -0.5): not the same way
]


@pytest.mark.parametrize("change, failing", PERTURBATIONS)
def test_each_claim_fails_when_its_data_says_so(change, failing):
    name, vibration, sag = change
    table = copy.deepcopy(HOLDING)
    v, s = table[name]
    table[name] = (v if vibration is None else vibration, s if sag is None else sag)
    verdicts = _verdicts(table)
    assert {i + 1 for i, ok in enumerate(verdicts) if not ok} == failing
