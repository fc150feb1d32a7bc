"""The paper's Table 1 as data (docs/model.md#table-1).

docs/model.md#table-1 reads the column printed "L2e" as the tip position L1 + L2e,
and z_P0 and z_a as ground positions; each motion lasts until the mass reaches
z_a (its duration comes from harness.motion.geometry.motion_duration).
"""

from dataclasses import dataclass

from harness.errors import HarnessError


@dataclass(frozen=True)
class Case:
    """One row of Table 1 (docs/model.md#table-1)."""
    name: str
    figure: int
    v_P: float    # mass velocity relative to its beam [m/s]
    v_B: float    # extension velocity [m/s]
    z_a: float    # destination, ground position [m]
    z_P0: float   # start, ground position [m]
    tip0: float   # initial tip position L1 + L2e [m]

    @property
    def legend(self):
        return f"v_P = {self.v_P:g} m/s, v_B = {self.v_B:g} m/s"


CASES = (
    Case("MOCB-PFM-1", 3, 1.5, 0.0, 5.0, 2.0, 19.0),
    Case("MOCB-PFM-2", 3, 1.5, 0.5, 5.0, 2.0, 19.0),
    Case("MOCB-PFM-3", 3, 1.5, -0.5, 5.0, 2.0, 19.0),
    Case("MOCB-PBM-1", 4, -1.5, 0.0, 5.0, 8.0, 19.0),
    Case("MOCB-PBM-2", 4, -1.5, 0.5, 5.0, 8.0, 19.0),
    Case("MOCB-PBM-3", 4, -1.5, -0.5, 5.0, 8.0, 19.0),
    Case("MOTB-PFM-1", 5, 1.5, 0.0, 13.7, 10.7, 17.0),
    Case("MOTB-PFM-2", 5, 1.5, 0.5, 13.7, 10.7, 17.0),
    Case("MOTB-PFM-3", 5, 1.5, -0.5, 13.7, 10.7, 17.0),
    Case("MOTB-PFM-4", 5, 0.0, 0.5, 13.7, 10.7, 17.0),
    Case("MOTB-PBM-1", 6, -1.5, 0.0, 15.5, 18.5, 18.5),
    Case("MOTB-PBM-2", 6, -1.5, 0.5, 15.5, 18.5, 18.5),
    Case("MOTB-PBM-3", 6, -1.5, -0.5, 15.5, 18.5, 18.5),
    Case("MOTB-PBM-4", 6, 0.0, -0.5, 15.5, 18.5, 18.5),
)

FIGURE_TITLES = {
    3: "Fig. 3: mass on the constant beam, destination in front (MOCB-PFM)",
    4: "Fig. 4: mass on the constant beam, destination behind (MOCB-PBM)",
    5: "Fig. 5: mass on the telescopic beam, destination in front (MOTB-PFM)",
    6: "Fig. 6: mass on the telescopic beam, destination behind (MOTB-PBM)",
}


# The paper's 14 strategies on the three-stage boom (BOOMS["three-stage"], docs/model.md#more-stages):
# the same (v_P, v_B) pairs, grouped by the paper's figure whose strategy each repeats. "MOCB": the
# mass on the constant beam; "MOTB": the mass on the telescopic beam at the tip, stage 3, where its
# ground speed is v_P + 2 v_B. tip0 is the tip X_3 = L1 + L2e + L3e with L3e = L2e - 0.5; positions
# are ground positions. On stage 3 the travel is 1.5 m, not the paper's 3 m: the exposed stage 3 is
# too short for the slow cases (docs/harness.md#three-stage-cases gives the limits each case keeps to).
# Where each figure's strategies run on the three-stage boom: (z_a, z_P0, tip0).
THREE_STAGE_PLACES = {3: (5.0, 2.0, 16.0), 4: (4.0, 7.0, 16.0), 5: (14.5, 13.0, 18.0), 6: (14.5, 16.0, 16.0)}
THREE_STAGE_CASES = tuple(Case("3S-" + c.name, c.figure, c.v_P, c.v_B, *THREE_STAGE_PLACES[c.figure]) for c in CASES)

# Each scenario set: the boom it runs on (a BOOMS name) and its cases.
CASE_SETS = {"paper": CASES, "three-stage": THREE_STAGE_CASES}


def case_by_name(name, cases=CASES):
    for case in cases:
        if case.name == name:
            return case
    names = ", ".join(c.name for c in cases)
    raise HarnessError(f"unknown case '{name}' (known: {names})")


def cases_of_figure(figure, cases=CASES):
    return [c for c in cases if c.figure == figure]


def case_set(boom):
    """The cases of a named boom (the paper's Table 1 for "paper")."""
    if boom not in CASE_SETS:
        raise HarnessError(f"unknown boom '{boom}' (known: {', '.join(CASE_SETS)})")
    return CASE_SETS[boom]


# Named booms, as FMU parameter values over the defaults (which are the paper's two-stage boom).
# "three-stage" is the illustrative boom of docs/model.md#more-stages (the same 20 m reach, not from
# the paper), started at the table's second configuration (tip at 16 m), on whose synchronous path
# the tips 13 m and 19 m lie too; the extension runs from L2e = 1.0 (L3e at its minimum) to 6.5 m
# (the tip at 20 m).
BOOMS = {
    "paper": {},
    "three-stage": {"n_stages": 3, "L1": 7.5, "L2": 7.2, "L3": 6.9,
                    "rhoA1": 85.0, "rhoA2": 55.0, "rhoA3": 35.0,
                    "EI1": 3.5e7, "EI2": 2.2e7, "EI3": 1.3e7,
                    "m_P": 400.0, "L_max": 20.0, "L2e0": 4.5, "L3e0": 4.0,
                    "L2e_min": 0.5, "L3e_min": 0.5, "xP0": 2.0},
}


def boom_preset(name):
    """The parameter values of a named boom (a copy, to be overlaid on the defaults)."""
    if name not in BOOMS:
        raise HarnessError(f"unknown boom '{name}' (known: {', '.join(BOOMS)})")
    return dict(BOOMS[name])


def boom_parameters(fmu, name):
    """boom_preset(name), checked against the FMU's parameters (an FMU that models two stages
    only has no n_stages, and a three-stage boom cannot run on it)."""
    preset = boom_preset(name)
    missing = [key for key in preset if key not in fmu.parameters]
    if missing:
        raise HarnessError(f"boom '{name}' needs the FMU parameters {', '.join(missing)}, "
                           f"which {fmu.path} does not have")
    return preset
