"""The boom FMU and the chassis FMU at a fixed communication step H, with the usual explicit exchange.

At each communication point t_k the master has the boom's outputs y_k (which
reflect the inputs of the step that ended at t_k) and the chassis at t_k:

1. the chassis gets the boom's loads y_k (F_root, M_root, m_boom, S_root, J_root, N_root);
2. its outputs at t_k answer them at once (direct feedthrough): the base inputs u_k
   (a_base, omega_base, alpha_base, and along the boom ax_base = -h phi'', theta_base = phi);
3. the boom gets v_P, v_B and u_k and steps to t_k + H, giving y_{k+1};
4. the chassis steps over H with y_k held, exactly (zero-order hold).

The boom's loads at t_{k+1} therefore answer the base's acceleration of one step
before. Two couplings (docs/vehicle.md), the chassis FMU's boom_inertia_on_chassis:

- "direct": the chassis takes F_root and M_root as they are. The boom's rigid
  inertia (m_boom, S_root, J_root) then acts on the chassis one step late.
- "rigid-on-chassis": the chassis carries the boom's rigid inertia in its own
  mass matrix and takes from the boom only what is left, F_root - m_boom a_base
  - S_root alpha_base and M_root - S_root a_base - J_root alpha_base with the base
  motion the boom had over the step.

The axial force (docs/vehicle.md, the axial force): axial="fmu" gives the chassis the boom's
N_root; axial="rigid" gives it instead the rigid-body N_x = m_boom (g theta_base + ax_base) at the
motion the boom had over the step (zero over the first), which is the chassis of before, without
what the drives push: the comparison of the report.
"""

from dataclasses import dataclass
import math
import os

import numpy as np

from harness.errors import HarnessError
from harness.master.session import FmuSession
from harness.motion.profiles import communication_times, drive_table, sample_drives
from harness.vehicle.chassis import RigidBoom, chassis_inertia, rigid_boom_inertia, static_wheel_loads

COUPLINGS = ("direct", "rigid-on-chassis")
AXIAL = ("fmu", "rigid")
OUTPUTS = ("F_root", "M_root", "m_boom", "S_root", "J_root", "N_root", "u_tip", "u_dyn", "x_P", "L2e")
LOADS = ("F_root", "M_root", "m_boom", "S_root", "J_root", "N_root")   # boom -> chassis, by the same names
BASE = ("a_base", "omega_base", "alpha_base", "ax_base", "theta_base")  # chassis -> boom, by the same names
AT_REST = (0.0,) * len(BASE)
TRUCK = ("phi", "z", "W_far", "W_boom")
START_LOADS = ("F_root", "M_root", "m_boom")   # the chassis's start_* parameters (docs/vehicle.md#the-start)
CHASSIS_FMU = "TruckChassis.fmu"
DIVERGED_ROLL = 0.2   # rad: far beyond the small angles of docs/model.md#base-coupling; the run stops there
SERIES = ("time", "z", "phi", "phi_rate", "a_base", "omega_base", "alpha_base", "wheel_far", "wheel_boom",
          "static_far", "static_boom", "N_chassis", "N_rigid") + OUTPUTS


def chassis_fmu_path(boom_fmu_path):
    """The chassis FMU the build puts beside the boom's: build/TruckChassis.fmu."""
    return os.path.join(os.path.dirname(os.path.abspath(boom_fmu_path)), CHASSIS_FMU)


@dataclass
class CoupledRun:
    name: str
    coupling: str
    step: float
    series: dict            # SERIES -> array, one value per communication point reached
    diverged: bool          # stopped at |phi| > DIVERGED_ROLL or a non-finite value

    @property
    def min_wheel(self):
        return float(np.min(self.series["wheel_far"]))

    @property
    def min_static(self):
        """The rigid-boom estimate: the smallest far-side wheel load from the boom's static
        weight and moment, g m_boom and g S_root, over the run's configurations."""
        return float(np.min(self.series["static_far"]))


class _Instance:
    """An FMU instance through fmpy in initialization mode, stepped by hand."""

    def __init__(self, fmu, instance_name, needs, what):
        from fmpy.fmi2 import defaultCallbacks
        md = fmu.model_description
        missing = [n for n in needs if n not in {v.name for v in md.modelVariables}]
        if missing:
            raise HarnessError(f"FMU {fmu.path} lacks {', '.join(missing)}: {what}")
        # fmpy's own callbacks: the FMU's messages printed, as fmpy does.
        self.session = FmuSession(fmu.unzipdir, md, name=instance_name, callbacks=defaultCallbacks)
        self.vr = self.session.vr
        self.slave = self.session.fmu
        self.session.enter_initialization(start=0.0)

    def start(self):
        self.session.exit_initialization()

    def step(self, t, H):
        self.session.step(t, H)

    def close(self):
        self.session.close()


class _Truck(_Instance):
    """The chassis FMU's instance."""

    def __init__(self, fmu, chassis, coupling, start=None):
        """start: the boom's loads at the start (F_root, M_root, m_boom) as the chassis's start_*
        parameters; None: the chassis starts from its inputs when initialization ends."""
        super().__init__(fmu, "chassis", LOADS + BASE + TRUCK, "it is not the chassis FMU")
        names = list(chassis.fmu_parameters())
        self.slave.setReal([self.vr[n] for n in names], list(chassis.fmu_parameters().values()))
        self.slave.setBoolean([self.vr["boom_inertia_on_chassis"]], [coupling == "rigid-on-chassis"])
        if start is not None:
            self.slave.setInteger([self.vr["start_loads"]], [1])
            self.slave.setReal([self.vr[f"start_{n}"] for n in START_LOADS], [float(start[n]) for n in START_LOADS])
        self.loads = [self.vr[n] for n in LOADS]
        self.outputs = [self.vr[n] for n in BASE + TRUCK]

    def set_loads(self, y, N_root=None):
        """The boom's loads y; N_root: the axial force to give in place of the boom's."""
        values = dict(y) if N_root is None else dict(y, N_root=N_root)
        self.slave.setReal(self.loads, [float(values[n]) for n in LOADS])

    def read(self):
        return dict(zip(BASE + TRUCK, self.slave.getReal(self.outputs)))


class _Boom(_Instance):
    """The boom FMU's instance, with the motion's parameters set."""

    def __init__(self, fmu, motion, step):
        super().__init__(fmu, "boom", BASE + OUTPUTS, "it has no base coupling")
        self.session.set(**motion.parameters)
        self.inputs = [self.vr[n] for n in ("v_P", "v_B") + BASE]
        self.outputs = [self.vr[n] for n in OUTPUTS]

    def set_inputs(self, v_P, v_B, u):
        self.slave.setReal(self.inputs, [float(v_P), float(v_B)] + [float(x) for x in u])

    def read(self):
        return dict(zip(OUTPUTS, self.slave.getReal(self.outputs)))


def start_boom(boom, v_P0, v_B0):
    """The boom's loads when its initialization ends, as every start of the vehicle takes them
    (docs/vehicle.md#the-start): the FMU in its static equilibrium with the drives at their speeds
    of t = 0 and the turret at rest."""
    boom.set_inputs(v_P0, v_B0, AT_REST)
    boom.start()
    return boom.read()


def boom_start_loads(fmu, parameters, v_P0, v_B0):
    """start_boom's loads for the boom FMU `fmu` with these start values (a dict of its
    parameters): what the build writes into each parameter set's start_* values of the chassis."""
    from types import SimpleNamespace
    boom = _Boom(fmu, SimpleNamespace(parameters=dict(parameters)), 0.0)
    try:
        return start_boom(boom, v_P0, v_B0)
    finally:
        boom.close()


def rigid_axial_force(chassis, m_boom, u):
    """The boom's axial force on the turret as a rigid body at the base motion u (BASE's order),
    N_x = m_boom (g theta_base + ax_base), positive along the boom's -x (docs/vehicle.md)."""
    return m_boom * (chassis.g * u[4] + u[3])


def cosimulate(fmu, motion, chassis, step=1e-3, coupling="direct", t_end=None, chassis_fmu=None, axial="fmu"):
    """One coupled run of `motion` (drives as in Table 1) on `chassis` at communication step `step`;
    chassis_fmu: the loaded chassis FMU (default: the one beside the boom's); axial: "fmu" (the
    boom's N_root) or "rigid" (the rigid-body N_x at the held motion, module docstring)."""
    from harness.master.simulate import load_fmu
    if coupling not in COUPLINGS:
        raise HarnessError(f"coupling '{coupling}' unknown (use one of {', '.join(COUPLINGS)})")
    if axial not in AXIAL:
        raise HarnessError(f"axial force '{axial}' unknown (use one of {', '.join(AXIAL)})")
    if not (math.isfinite(step) and step > 0):
        raise HarnessError(f"communication step must be > 0, got {step:g} s")
    chassis.check()
    chassis_fmu = chassis_fmu or load_fmu(chassis_fmu_path(fmu.path), LOADS)
    times = communication_times(motion, step)
    if t_end is not None:
        times = times[times <= t_end + 1e-12]
    v_P, v_B = sample_drives(drive_table(motion), times)
    rows = {k: [] for k in SERIES}
    diverged = False
    # The start (docs/vehicle.md#the-start), as the container makes it: the boom starts in its
    # static equilibrium with the drives at speed and the turret at rest, level; the chassis rests
    # in its equilibrium under the boom's start loads given as its start_* parameters (the values
    # the build writes into every parameter set: boom_start_loads, this same start).
    boom = _Boom(fmu, motion, step)
    try:
        y = start_boom(boom, v_P[0], v_B[0])
        truck = _Truck(chassis_fmu, chassis, coupling, y)
    except BaseException:
        boom.close()
        raise
    try:
        held = AT_REST   # the base motion the boom's loads y answer
        N_rigid = rigid_axial_force(chassis, y["m_boom"], held)
        truck.set_loads(y, y["N_root"] if axial == "fmu" else N_rigid)
        truck.start()
        for k, t in enumerate(times):
            N_rigid = rigid_axial_force(chassis, y["m_boom"], held)
            N_given = y["N_root"] if axial == "fmu" else N_rigid
            truck.set_loads(y, N_given)
            c = truck.read()
            u = tuple(c[n] for n in BASE)
            s_far, s_near = static_wheel_loads(chassis, chassis.g * y["m_boom"], chassis.g * y["S_root"])
            for key, value in (("time", t), ("z", c["z"]), ("phi", c["phi"]), ("phi_rate", c["omega_base"]),
                               ("a_base", u[0]), ("omega_base", u[1]), ("alpha_base", u[2]),
                               ("wheel_far", c["W_far"]), ("wheel_boom", c["W_boom"]), ("static_far", s_far),
                               ("static_boom", s_near), ("N_chassis", N_given), ("N_rigid", N_rigid)):
                rows[key].append(value)
            for key in OUTPUTS:
                rows[key].append(y[key])
            if not (np.all(np.isfinite(list(c.values()))) and abs(c["phi"]) < DIVERGED_ROLL):
                diverged = True
                break
            if k == len(times) - 1:
                break
            H = times[k + 1] - t
            boom.set_inputs(v_P[k], v_B[k], u)
            boom.step(t, H)
            truck.step(t, H)   # with y_k held: its inputs are still the loads set at t_k
            y, held = boom.read(), u
    finally:
        truck.close()
        boom.close()
    series = {k: np.asarray(v_, float) for k, v_ in rows.items()}
    return CoupledRun(motion.name, coupling, step, series, diverged)


def one_step_response(fmu, motion, step):
    """How much of the boom's inertia the loads answer with within one communication step:
    R with (dF_root, dM_root) = R (a_base, alpha_base) one step after a unit base input is set
    on the boom at rest in its start configuration (drives at rest). For a rigid boom R would be
    [[m_boom, S_root], [S_root, J_root]]; the FMU's is far smaller at short steps, since the
    boom's modes cannot change their absolute acceleration within a step."""
    from dataclasses import replace
    at_rest = replace(motion, v_P=0.0, v_B=0.0)
    R = np.zeros((2, 2))
    for j, u in enumerate(((1.0, 0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0, 0.0))):
        boom = _Boom(fmu, at_rest, step)
        try:
            boom.set_inputs(0.0, 0.0, AT_REST)
            boom.start()
            y0 = boom.read()
            boom.set_inputs(0.0, 0.0, u)
            boom.step(0.0, step)
            y1 = boom.read()
        finally:
            boom.close()
        R[:, j] = (y1["F_root"] - y0["F_root"], y1["M_root"] - y0["M_root"])
    return R, RigidBoom(y0["m_boom"], y0["S_root"], y0["J_root"])


def lag_ratios(chassis, R, rigid):
    """The spectral radius of the one-step-late inertia against the inertia the chassis carries
    at once, for each coupling: a value near or above 1 makes the explicit exchange unstable.

    In (z, phi), (a_base, alpha_base) = T (z'', phi'') with T = [[1, e], [0, 1]] and the loads act
    through T^T, so the boom answers within the step with D = T^T R T. direct: the chassis carries
    M_c and meets D one step late; rigid-on-chassis: it carries M_c + M_rigid and meets
    M_rigid - D one step late (what it subtracted but the boom had not yet transmitted)."""
    T = np.array([[1.0, chassis.turret_offset], [0.0, 1.0]])
    D = T.T @ R @ T
    M_c = chassis_inertia(chassis, rigid)
    M_r = rigid_boom_inertia(chassis, rigid)

    def radius(M, lagged):
        return float(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(M, lagged)))))

    return {"direct": radius(M_c, D), "rigid-on-chassis": radius(M_c + M_r, M_r - D)}
