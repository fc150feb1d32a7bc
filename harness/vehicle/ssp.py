"""The inspection vehicle as an SSP 1.0 package: the chassis, the boom and the drive profile
as FMU components, their connections, and one parameter set per run (docs/vehicle.md#the-system-as-ssp).

The ssd declares each component's connectors (the connected inputs and outputs, the results
a user reads, and every parameter a set binds) with their types and connects them one to one
without transformations. Each run's values are bound at component level, one .ssv per
component with names relative to it (libcosim reads bindings there only; OMSimulator reads
them there too); the same values as one system-level set, names <component>.<variable>, are
the resource a user hands to fmpy's simulate_ssp, which applies no binding. The system and
its default experiment carry the vendor annotations that OMSimulator (its fixed-step master,
without which it cannot create the system) and libcosim (its fixed-step algorithm) read;
the SSP 1.0 schema allows them and other masters ignore them.

Every set starts the chassis from the boom's start loads given as its start_* parameters
(start_loads = 1), so that every master starts the truck in the same equilibrium, also one
that leaves the connections at 0 until its first step (docs/vehicle.md#the-start). The sets
bind Real and Integer values only: fmpy's SSP master sets an ssv Boolean as `value != 0.0` on
its text, which is true for "false" too, so the one Boolean a run could set (the chassis's
boom_inertia_on_chassis) stays at the FMU's default (false: the boom's loads as they are,
the harness's "direct" coupling).
"""

from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

from harness.motion.profiles import drive_table, plan_motion
from harness.paper.cases import CASES
from harness.vehicle.chassis import Chassis

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"
FMU_TYPE = "application/x-fmu-sharedlibrary"
SET_TYPE = "application/x-ssp-parameter-set"
SYSTEM = "InspectionVehicle"
DEFAULT_SET = "default"

# The SSP's components: element name, file in resources/.
COMPONENTS = (("chassis", "TruckChassis.fmu"), ("boom", "TelescopicBeam.fmu"), ("drive", "DriveProfile.fmu"))
# One to one, start -> end, in the order a master that copies them one by one (fmpy's
# container FMU, at its initialization and before each step) gives the harness's exchange
# (harness.vehicle.cosim): the drives first, so the boom's loads the chassis starts from are
# those with the drives at speed; then the loads, so the chassis's turret motion, which
# answers them at once, is read with the loads of this communication point.
LOADS = ("F_root", "M_root", "m_boom", "S_root", "J_root", "N_root")
TURRET_MOTION = ("a_base", "omega_base", "alpha_base", "ax_base", "theta_base")
DRIVES = ("v_P", "v_B")
CONNECTIONS = tuple(("drive", n, "boom", n) for n in DRIVES) + \
    tuple(("boom", n, "chassis", n) for n in LOADS) + \
    tuple(("chassis", n, "boom", n) for n in TURRET_MOTION)
# Outputs a user reads beside the connected ones.
RESULTS = {"chassis": ("phi", "z", "W_far", "W_boom", "W_min", "lift_off"),
           "boom": ("u_tip", "u_dyn", "x_P", "L2e", "at_end_stop")}
# The boom's modal damping in every set, as in the harness's vehicle job (harness.vehicle.study
# DEFAULT_ZETA, docs/vehicle.md "The undamped boom"): undamped, the explicit exchange's lag slowly
# drives the boom's highest modes.
VEHICLE_ZETA = 0.02
DRIVE_POINTS = 8  # the drive-profile FMU's table size (fmu_src/drive_profile/modelDescription.xml)
# The communication step the masters' annotations give (OMSimulator's fixed-step master,
# libcosim's fixed-step algorithm): the container's and the tests' 1 ms, inside every
# master's stable range (docs/vehicle.md#the-masters-side-by-side).
MASTER_STEP = 1e-3
START_LOADS = ("F_root", "M_root", "m_boom")   # the chassis's start_* parameters


@dataclass(frozen=True)
class ParameterSet:
    name: str
    description: str
    values: dict      # "<component>.<variable>" -> int (Integer) or float (Real): the parameters
    stop_time: float  # s, the run's end (the variant's DefaultExperiment)
    # Start values of connected inputs, in the system-level set only: fmpy's simulate_ssp sets
    # every name of the set it is given before initialization and starts no connection, so the
    # boom gets its drives' speeds at t = 0 there only from these (docs/vehicle.md#the-start).
    input_starts: dict = field(default_factory=dict)

    @property
    def fmpy_values(self):
        """The system-level set handed to fmpy: the parameters and the inputs' start values."""
        return dict(self.values, **self.input_starts)


def chassis_values(chassis, start):
    """The chassis's parameters of a set; start: the boom's loads at the start (F_root, M_root,
    m_boom), which the chassis starts from (start_loads = 1)."""
    values = {f"chassis.{name}": value for name, value in chassis.fmu_parameters().items()}
    values["chassis.start_loads"] = 1
    values.update({f"chassis.start_{name}": float(start[name]) for name in START_LOADS})
    return values


def drive_values(table):
    """The drive-profile FMU's parameters for a drive table (rows time, v_P, v_B)."""
    if len(table) > DRIVE_POINTS:
        raise ValueError(f"a drive table of {len(table)} points does not fit the drive profile's {DRIVE_POINTS}")
    values = {"drive.n_points": len(table)}
    for i, row in enumerate(table, start=1):
        values[f"drive.time_{i}"] = float(row["time"])
        values[f"drive.v_P_{i}"] = float(row["v_P"])
        values[f"drive.v_B_{i}"] = float(row["v_B"])
    return values


def case_motions(boom_defaults):
    """The Table 1 cases as the harness's vehicle job plans them (harness.vehicle.study.plan_runs)."""
    overrides = {"zeta": VEHICLE_ZETA}
    geometry = dict(boom_defaults, **overrides)
    return [plan_motion(c.name, c.v_P, c.v_B, c.z_P0, c.z_a, c.tip0, geometry, overrides=overrides) for c in CASES]


def drives_at_start(table):
    """(v_P, v_B) at t = 0 of a drive table, as the drive profile and the harness give them."""
    from harness.motion.profiles import sample_drives
    v_P, v_B = sample_drives(table, [0.0])
    return float(v_P[0]), float(v_B[0])


def case_set(motion, start_loads, chassis=Chassis()):
    """start_loads(boom parameters, v_P0, v_B0) -> the boom's loads at the start (a dict)."""
    table = drive_table(motion)
    boom = {f"boom.{k}": float(v) for k, v in motion.parameters.items()}
    values = chassis_values(chassis, start_loads(dict(motion.parameters), *drives_at_start(table)))
    values.update(boom)
    values.update(drive_values(table))
    v_P0, v_B0 = drives_at_start(table)
    return ParameterSet(motion.name, f"Table 1 case {motion.name}: v_P = {motion.v_P:g} m/s, "
                        f"v_B = {motion.v_B:g} m/s, mass from {motion.start:g} m to {motion.dest:g} m, "
                        f"tip at {motion.tip0:g} m; the default truck", values, motion.t_end,
                        {"boom.v_P": v_P0, "boom.v_B": v_B0})


def default_set(boom_defaults, start_loads, chassis=Chassis()):
    """The paper's boom in its default start configuration, at rest, on the default truck."""
    boom = {"L2e0": float(boom_defaults["L2e0"]), "xP0": float(boom_defaults["xP0"]), "zeta": VEHICLE_ZETA}
    table = [{"time": 0.0, "v_P": 0.0, "v_B": 0.0}]
    values = chassis_values(chassis, start_loads(boom, 0.0, 0.0))
    values.update({f"boom.{k}": v for k, v in boom.items()})
    values.update(drive_values(table))
    return ParameterSet(DEFAULT_SET, "The paper's boom in the boom FMU's start configuration, drives at rest, "
                        "on the default truck", values, 5.0, {"boom.v_P": 0.0, "boom.v_B": 0.0})


def parameter_sets(boom_defaults, start_loads, chassis=Chassis()):
    """start_loads(boom parameters, v_P0, v_B0) -> the boom's loads when its initialization ends
    (harness.vehicle.cosim.boom_start_loads on the boom FMU)."""
    return [default_set(boom_defaults, start_loads, chassis)] + \
        [case_set(m, start_loads, chassis) for m in case_motions(boom_defaults)]


def component_values(pset, element):
    """The set's values of one component, by the names of its FMU's variables."""
    prefix = element + "."
    return {full[len(prefix):]: v for full, v in pset.values.items() if full.startswith(prefix)}


def component_ssv(pset, element):
    """The archive name of the set's values of one component."""
    return f"resources/{pset.name}/{element}.ssv"


def ssv_text(name, description, values, types):
    """A parameter set as an .ssv: values name -> value, types name -> 'Real' or 'Integer'."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" version="1.0" name={quoteattr(name)} '
             f'description={quoteattr(description)}>',
             '  <ssv:Parameters>']
    for key, value in values.items():
        kind = types[key]
        text = str(int(value)) if kind == "Integer" else repr(float(value))
        lines.append(f'    <ssv:Parameter name={quoteattr(key)}><ssv:{kind} value="{text}"/></ssv:Parameter>')
    lines += ['  </ssv:Parameters>', '</ssv:ParameterSet>', '']
    return "\n".join(lines)


def oms_annotation(indent):
    """OMSimulator's annotation: a co-simulation system on its fixed-step master at MASTER_STEP."""
    pad = " " * indent
    return [f'{pad}<ssd:Annotations>',
            f'{pad}  <ssc:Annotation type="org.openmodelica">',
            f'{pad}    <oms:Annotations>',
            f'{pad}      <oms:SimulationInformation>',
            f'{pad}        <oms:FixedStepMaster description="oms-ma" stepSize="{MASTER_STEP!r}" relativeTolerance="1e-06"/>',
            f'{pad}      </oms:SimulationInformation>',
            f'{pad}    </oms:Annotations>',
            f'{pad}  </ssc:Annotation>']


def osp_annotation(indent):
    """libcosim's annotation of the default experiment: its fixed-step algorithm at MASTER_STEP.
    libcosim reads the ssd with boost's property tree, which takes an attribute for a child: the
    namespaces are declared on the root, and osp:Algorithm has no attribute."""
    pad = " " * indent
    return [f'{pad}  <ssc:Annotation type="com.opensimulationplatform">',
            f'{pad}    <osp:Algorithm>',
            f'{pad}      <osp:FixedStepAlgorithm baseStepSize="{MASTER_STEP!r}"/>',
            f'{pad}    </osp:Algorithm>',
            f'{pad}  </ssc:Annotation>']


def _connector(name, kind, variable):
    """variable: the FMU's fmpy ModelVariable (its type and unit)."""
    unit = f' unit={quoteattr(variable.unit)}' if variable.type == "Real" and variable.unit else ""
    return f'          <ssd:Connector name={quoteattr(name)} kind="{kind}"><ssc:{variable.type}{unit}/></ssd:Connector>'


def component_connectors(element, variables, parameter_names):
    """(name, kind) of every connector of one component, in the ssd's order."""
    connectors = [(end, "input") for _, _, el, end in CONNECTIONS if el == element]
    connectors += [(start, "output") for el, start, _, _ in CONNECTIONS if el == element]
    connectors += [(n, "output") for n in RESULTS.get(element, ()) if (n, "output") not in connectors]
    connectors += [(n, "parameter") for n in parameter_names]
    seen, ordered = set(), []
    for c in connectors:
        if c not in seen:
            seen.add(c)
            ordered.append(c)
    missing = [n for n, _ in ordered if n not in variables]
    if missing:
        raise ValueError(f"{element}: its FMU has no variable {', '.join(missing)}")
    return ordered


def units_lines(units):
    """ssd:Units from the FMUs' unit definitions (fmpy Unit objects, by name), which the
    connectors' unit attributes name."""
    lines = ['  <ssd:Units>']
    for name in sorted(units):
        base = units[name].baseUnit
        exps = " ".join(f'{k}="{getattr(base, k)}"' for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
                        if base is not None and getattr(base, k))
        lines.append(f'    <ssc:Unit name={quoteattr(name)}><ssc:BaseUnit {exps}/></ssc:Unit>')
    lines.append('  </ssd:Units>')
    return lines


def ssd_text(models, units, pset, parameter_names):
    """SystemStructure.ssd (or a variant) binding `pset` at component level. models: element ->
    {name: ModelVariable}; units: name -> fmpy Unit; parameter_names: element -> the parameters
    some set binds (each a parameter connector)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" xmlns:oms="{OMS_NS}" '
             f'xmlns:osp="{OSP_NS}" version="1.0" '
             f'name="{SYSTEM}" description={quoteattr("The telescopic boom on its truck, with its drives: " + pset.description)}>',
             f'  <ssd:System name="{SYSTEM}">',
             '    <ssd:Elements>']
    for element, fmu in COMPONENTS:
        lines.append(f'      <ssd:Component name="{element}" type="{FMU_TYPE}" source="resources/{fmu}">')
        lines.append('        <ssd:Connectors>')
        for name, kind in component_connectors(element, models[element], parameter_names.get(element, ())):
            lines.append(_connector(name, kind, models[element][name]))
        lines.append('        </ssd:Connectors>')
        if component_values(pset, element):
            lines += ['        <ssd:ParameterBindings>',
                      f'          <ssd:ParameterBinding type="{SET_TYPE}" source="{component_ssv(pset, element)}"/>',
                      '        </ssd:ParameterBindings>']
        lines.append('      </ssd:Component>')
    lines.append('    </ssd:Elements>')
    lines.append('    <ssd:Connections>')
    for a, ac, b, bc in CONNECTIONS:
        lines.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" '
                     f'endConnector="{bc}"/>')
    lines.append('    </ssd:Connections>')
    lines += oms_annotation(4) + ['    </ssd:Annotations>']
    lines.append('  </ssd:System>')
    lines += units_lines(units)
    lines += [f'  <ssd:DefaultExperiment startTime="0" stopTime="{pset.stop_time!r}">']
    lines += oms_annotation(4) + osp_annotation(4) + ['    </ssd:Annotations>']
    lines += ['  </ssd:DefaultExperiment>', '</ssd:SystemStructureDescription>', '']
    return "\n".join(lines)
