"""Quiet motion: rest-to-rest drive profiles planned against limits on the
drives and the vibration, by simulated search through the sweep's cluster
(plan, search, evaluate, problem), their robustness to a boom that is not
the nominal one (robustness), the Table 1 comparison of naive, period-timed
and planned ramps (cases) and the figures (figures). Above master and sweep,
below run, report and the command line.
"""
