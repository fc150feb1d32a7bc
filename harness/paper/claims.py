"""The paper's seven claims (docs/model.md#table-1), judged on per-case figures of merit.

Pure functions of a mapping case name -> metrics (the keys of harness.motion.metrics),
so that they can be checked on fixed synthetic data. Each claim names its cases by the
paper's figure and their (v_P, v_B), so that it is judged on any scenario set that repeats
the paper's strategies (harness.paper.cases.CASE_SETS: Table 1, the three-stage set), the
set given as `cases` (default Table 1). "Vibration" is the
peak-to-peak of u_dyn during the motion; a trend of the displacement is read
on the static part u_static between the start and the arrival (sag_change_motion
> 0: the sag grows, i.e. |u_tip| grows and the signed, upward-positive u falls).
"""

from dataclasses import dataclass

from harness.paper.cases import CASES, cases_of_figure

VIBRATION = "u_dyn_p2p_motion"
SAG_CHANGE = "sag_change_motion"


@dataclass(frozen=True)
class ClaimResult:
    number: int
    statement: str
    holds: bool
    evidence: str   # the numbers the verdict rests on


def _case(cases, name):
    return next(c for c in cases if c.name == name)


def _named(cases, figure, v_P, v_B):
    """The name of the case of `figure` with drives (v_P, v_B)."""
    for c in cases:
        if c.figure == figure and c.v_P == v_P and c.v_B == v_B:
            return c.name
    raise KeyError(f"no case of figure {figure} with (v_P, v_B) = ({v_P:g}, {v_B:g})")


def _label(name, cases):
    case = _case(cases, name)
    return f"({case.v_P:g}, {case.v_B:g})"


def _listing(metrics, names, key, cases, unit="mm"):
    return "; ".join(f"{_label(n, cases)} {metrics[n][key] * 1e3:.2f}" for n in names) + f" {unit}"


def _figure_names(figure, cases):
    return [c.name for c in cases_of_figure(figure, cases)]


def _strongest(metrics, names):
    return max(names, key=lambda n: metrics[n][VIBRATION])


def _weakest(metrics, names):
    return min(names, key=lambda n: metrics[n][VIBRATION])


def _vibration_evidence(metrics, figure, cases):
    names = _figure_names(figure, cases)
    return (f"p2p u_dyn in motion, (v_P, v_B): {_listing(metrics, names, VIBRATION, cases)}; "
            f"strongest {_label(_strongest(metrics, names), cases)}, "
            f"weakest {_label(_weakest(metrics, names), cases)}")


def _sag_evidence(metrics, names, cases):
    return f"sag change during motion (+ grows): {_listing(metrics, names, SAG_CHANGE, cases)}"


def claim_1(m, cases=CASES):
    names = _figure_names(3, cases)
    return ClaimResult(1, "Fig. 3: vibration strongest with both moving forward (1.5, 0.5)",
                       _strongest(m, names) == _named(cases, 3, 1.5, 0.5), _vibration_evidence(m, 3, cases))


def claim_2(m, cases=CASES):
    grows = [_named(cases, 3, 1.5, 0.0), _named(cases, 3, 1.5, 0.5)]
    holds = all(m[n][SAG_CHANGE] > 0 for n in grows) and m[_named(cases, 3, 1.5, -0.5)][SAG_CHANGE] < 0
    return ClaimResult(2, "Fig. 3: |u_tip| grows for v_B = 0 and 0.5 and shrinks for v_B = -0.5",
                       holds, _sag_evidence(m, _figure_names(3, cases), cases))


def claim_3(m, cases=CASES):
    names = _figure_names(4, cases)
    return ClaimResult(3, "Fig. 4: vibration strongest with both moving backward (-1.5, -0.5)",
                       _strongest(m, names) == _named(cases, 4, -1.5, -0.5), _vibration_evidence(m, 4, cases))


def claim_4(m, cases=CASES):
    # Signed, upward-positive u increases <=> the sag shrinks.
    holds = (m[_named(cases, 4, -1.5, 0.0)][SAG_CHANGE] < 0 and m[_named(cases, 4, -1.5, -0.5)][SAG_CHANGE] < 0
             and m[_named(cases, 4, -1.5, 0.5)][SAG_CHANGE] > 0)
    return ClaimResult(4, "Fig. 4: signed u increases (sag shrinks) for v_B = 0 and -0.5, "
                          "decreases (sag grows) for v_B = 0.5",
                       holds, _sag_evidence(m, _figure_names(4, cases), cases))


def claim_5(m, cases=CASES):
    names = _figure_names(5, cases)
    strongest = _strongest(m, names) == _named(cases, 5, 1.5, 0.5)
    weakest = _weakest(m, names) == _named(cases, 5, 1.5, -0.5)
    most_sag = max(names, key=lambda n: m[n][SAG_CHANGE]) == _named(cases, 5, 0.0, 0.5)
    parts = (f"strongest (1.5, 0.5): {'yes' if strongest else 'no'}, "
             f"smallest (1.5, -0.5): {'yes' if weakest else 'no'}, "
             f"sag grows most for (0, 0.5): {'yes' if most_sag else 'no'}")
    return ClaimResult(5, "Fig. 5: strongest for (1.5, 0.5), smallest for (1.5, -0.5); "
                          "for (0, 0.5) the sag grows the most",
                       strongest and weakest and most_sag,
                       f"{parts}. {_vibration_evidence(m, 5, cases)}. {_sag_evidence(m, names, cases)}")


def claim_6(m, cases=CASES):
    names = _figure_names(6, cases)
    against = _named(cases, 6, -1.5, 0.5)
    strongest = _strongest(m, names) == _named(cases, 6, -1.5, -0.5)
    weakest = _weakest(m, names) == against
    others = [n for n in names if n != against]
    sag = m[against][SAG_CHANGE] > 0 and all(m[n][SAG_CHANGE] < 0 for n in others)
    parts = (f"strongest (-1.5, -0.5): {'yes' if strongest else 'no'}, "
             f"smallest (-1.5, 0.5): {'yes' if weakest else 'no'}, "
             f"sag grows only for (-1.5, 0.5): {'yes' if sag else 'no'}")
    return ClaimResult(6, "Fig. 6: strongest for (-1.5, -0.5), smallest for (-1.5, 0.5), "
                          "whose sag grows while it shrinks in the other three",
                       strongest and weakest and sag,
                       f"{parts}. {_vibration_evidence(m, 6, cases)}. {_sag_evidence(m, names, cases)}")


def claim_7(m, cases=CASES):
    """In every figure the strongest case has mass and beam moving the same way
    (v_P v_B > 0); on the telescopic beam (Figs. 5, 6) the smallest has them
    moving against each other (v_P v_B < 0)."""
    verdicts = []
    for figure in (3, 4, 5, 6):
        names = _figure_names(figure, cases)
        s = _case(cases, _strongest(m, names))
        ok = s.v_P * s.v_B > 0
        text = f"Fig. {figure} strongest {_label(s.name, cases)} {'same way' if ok else 'not same way'}"
        if figure in (5, 6):
            w = _case(cases, _weakest(m, names))
            against = w.v_P * w.v_B < 0
            ok = ok and against
            text += f", smallest {_label(w.name, cases)} {'against' if against else 'not against'}"
        verdicts.append((ok, text))
    return ClaimResult(7, "Conclusion: mass and beam moving the same way give the strongest vibration; "
                          "the mass moving on the telescopic beam against the beam's motion the smallest",
                       all(ok for ok, _ in verdicts), "; ".join(t for _, t in verdicts))


CLAIMS = (claim_1, claim_2, claim_3, claim_4, claim_5, claim_6, claim_7)


def evaluate_claims(metrics, cases=CASES):
    """ClaimResult for each of the seven claims, in order, on the scenario set `cases`."""
    return [claim(metrics, cases) for claim in CLAIMS]
