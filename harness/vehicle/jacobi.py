"""The harness's boom and truck FMUs exchanged in the order of fmpy's SSP master
(fmpy.ssp.simulation.simulate_ssp), so that the SSP run can be checked against the harness
at equal order (docs/vehicle.md#the-masters-side-by-side).

fmpy's order, a Jacobi exchange:

- every connection starts at 0; before initialization fmpy sets the names of the parameter set
  it is given: the chassis starts in its equilibrium under the boom's start loads (its start_*
  parameters), the boom in its static equilibrium with the drives at their start values in the
  set (their speeds at t = 0) and the turret at rest, level;
- in the first step every input is 0: the chassis steps under its start loads (start_loads = 1
  holds them over that step), the boom with its drives stopped;
- each step, every FMU steps on the others' outputs of the end of the previous step (zeros
  in the first step), then all connections are copied;
- the chassis's turret motion, which answers its loads at once, is read after its step with
  the loads it stepped on: the boom gets the accelerations of t_k from the loads of t_(k-1).

harness.vehicle.cosim starts the same chassis, gives the boom its start motion at its start, the
boom's loads to the chassis from the first step, and the accelerations of t_k from the loads of t_k.
"""

import numpy as np

from harness.motion.profiles import drive_table, sample_drives
from harness.vehicle.cosim import AT_REST, BASE, LOADS, _Boom, _Truck, chassis_fmu_path, start_boom


def cosimulate_jacobi(fmu, motion, chassis, step, t_end, chassis_fmu=None):
    """harness.vehicle.cosim's boom and truck FMUs in fmpy's order, coupling "direct". Series
    (time, u_tip, W_far, W_boom, phi) as fmpy's SSP result has them: row k, at t_k = k step,
    holds the values at the end of the step from t_k."""
    from harness.master.simulate import load_fmu
    chassis_fmu = chassis_fmu or load_fmu(chassis_fmu_path(fmu.path), LOADS)
    n = int(round(t_end / step))
    v_P, v_B = sample_drives(drive_table(motion), np.arange(n + 1) * step)
    rows = {k: [] for k in ("time", "u_tip", "W_far", "W_boom", "phi")}
    # Before initialization fmpy sets the set's names only: the boom's drives from their start
    # values in the set, the chassis's start_* values (the boom's loads at this same start, as the
    # build computes them); every other input keeps its start value 0.
    boom = _Boom(fmu, motion, step)
    try:
        start = start_boom(boom, v_P[0], v_B[0])
        truck = _Truck(chassis_fmu, chassis, "direct", start)
    except BaseException:
        boom.close()
        raise
    try:
        truck.start()
        loads = {name: 0.0 for name in LOADS}   # the connections' zeros
        turret, drives = AT_REST, (0.0, 0.0)
        t = 0.0
        for k in range(n):
            truck.set_loads(loads)
            truck.step(t, step)
            c = truck.read()   # the turret motion with the loads it stepped on
            boom.set_inputs(drives[0], drives[1], turret)
            boom.step(t, step)
            y = boom.read()
            for key, value in (("time", t), ("u_tip", y["u_tip"]), ("W_far", c["W_far"]),
                               ("W_boom", c["W_boom"]), ("phi", c["phi"])):
                rows[key].append(value)
            # all connections copied
            loads = {name: y[name] for name in LOADS}
            turret = tuple(c[name] for name in BASE)
            drives = (v_P[k + 1], v_B[k + 1])
            t += step   # fmpy sums the step
    finally:
        truck.close()
        boom.close()
    return {k: np.asarray(val, float) for k, val in rows.items()}
