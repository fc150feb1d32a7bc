"""The paper's side: Table 1 (cases), its claims (claims), the Table 1 runs
(table), Figs. 3-6 redrawn (figures), and the validation of the FMU against the
reference solver on those runs (validate).
"""
