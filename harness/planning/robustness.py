"""Robustness of a planned profile: its residual vibration when the boom is
not the one it was timed for (the sensitivity curve of input shaping).

The drive table stays the one planned for the nominal boom; the run changes
m_P (the crew and their tools) by -30..+30 % or EI1, EI2 (the stiffness) by
-10..+10 %, one at a time. A ramp timed to a wrong f1 no longer cancels
its own excitation: for a single mode the ZV shaper leaves
|cos(pi f / (2 f_design))| of the unshaped residual, the ZVD its square, so
ZVD's curve is flatter at the nominal point at the price of a longer ramp.
"""

from dataclasses import replace

M_P_ERRORS = (-30, -20, -10, 0, 10, 20, 30)   # %
EI_ERRORS = (-10, -5, 0, 5, 10)               # %


def perturbed_motions(motion, geometry):
    """[(parameter, error %, Motion)] of the robustness runs of one profile."""
    runs = []
    for name, errors in (("m_P", M_P_ERRORS), ("EI1", EI_ERRORS), ("EI2", EI_ERRORS)):
        nominal = float(motion.parameters.get(name, geometry[name]))
        for e in errors:
            parameters = dict(motion.parameters)
            parameters[name] = nominal * (1 + e / 100.0)
            runs.append((name, e, replace(motion, name=f"{motion.name} {name} {e:+d} %", parameters=parameters)))
    return runs


def robustness_curves(profiles, geometry, evaluator):
    """profiles: {shape: Motion}. Returns {parameter: {shape: [(error %, residual m)]}}
    with every run of every shape in one set of runs."""
    jobs = []
    for shape, motion in profiles.items():
        jobs += [(shape, name, e, m) for name, e, m in perturbed_motions(motion, geometry)]
    results = evaluator.run([m for _, _, _, m in jobs])
    curves = {}
    for (shape, name, e, _), (metrics, error) in zip(jobs, results):
        value = metrics["u_dyn_p2p_settle"] if metrics else float("nan")
        curves.setdefault(name, {}).setdefault(shape, []).append((e, value))
    return curves
