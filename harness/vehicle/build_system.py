"""Build-time generator of the inspection vehicle's SSP and container FMU (run by CMake).

    python -m harness.vehicle.build_system --chassis build/TruckChassis.fmu --boom build/TelescopicBeam.fmu
        --drive build/DriveProfile.fmu --ssp build/InspectionVehicle.ssp --container build/InspectionVehicle.fmu
        --cases build/InspectionVehicle-cases

The SSP holds SystemStructure.ssd (the default parameter set bound), one variant ssd per
Table 1 case (<case>.ssd, binding that case's set, with its stop time), the FMUs and the
parameter sets in resources/: resources/<set>/<component>.ssv, which the ssds bind, and
resources/<set>.ssv, the same values with system-level names for fmpy. --cases adds one
package per case, <case>.ssp, whose SystemStructure.ssd is that case's variant (for masters
that run only SystemStructure.ssd, as OMSimulator's command line does). Every chassis
start_* value is the boom FMU's load at its start (harness.vehicle.cosim.boom_start_loads).
Every file is checked against the SSP 1.0 schemas that fmpy ships before a package is
written; every archive is written under a temporary name, made readable by all and renamed.
Exits non-zero with one line on a problem.
"""

import argparse
import os
import sys
import zipfile

from harness.errors import HarnessError
from harness.io import atomic_path
from harness.vehicle.ssp import (COMPONENTS, DEFAULT_SET, component_ssv, component_values, parameter_sets, ssd_text,
                                 ssv_text)
from harness.vehicle.ssp_schema import check_ssd, check_ssv


def read_models(paths):
    """element -> (ModelDescription, {name: ModelVariable}) for the components' FMUs."""
    from fmpy.model_description import read_model_description
    models = {}
    for element, _ in COMPONENTS:
        try:
            md = read_model_description(paths[element])
        except Exception as exc:
            raise HarnessError(f"cannot read the {element} FMU {paths[element]}: {exc}") from None
        models[element] = (md, {v.name: v for v in md.modelVariables})
    return models


def parameter_types(models, sets):
    """'<element>.<name>' -> 'Real' or 'Integer' for every name a set binds (and every input start
    value of fmpy's set), checked against the FMUs: each must be a parameter (an input) of its
    component's FMU, of a type a set may carry."""
    types = {}
    for pset in sets:
        for full in pset.fmpy_values:
            element, _, name = full.partition(".")
            variables = models.get(element, (None, {}))[1]
            v = variables.get(name)
            causality = "input" if full in pset.input_starts else "parameter"
            if v is None or v.causality != causality:
                raise HarnessError(f"parameter set {pset.name}: {full} is not a{'n' if causality == 'input' else ''} "
                                   f"{causality} of the {element} FMU")
            if v.type not in ("Real", "Integer"):
                raise HarnessError(f"parameter set {pset.name}: {full} is a {v.type}; the sets bind Real and "
                                   "Integer only")
            types[full] = v.type
    return types


def system_files(models, sets):
    """ssd name -> {archive name: text} of the ssd and the ssv files it binds, for each set."""
    types = parameter_types(models, sets)
    bound = {}
    for full in dict.fromkeys(full for pset in sets for full in pset.values):
        element, _, name = full.partition(".")
        bound.setdefault(element, []).append(name)
    variables = {element: m[1] for element, m in models.items()}
    units = {u.name: u for md, _ in models.values() for u in md.unitDefinitions}
    systems = {}
    for pset in sets:
        ssd_name = "SystemStructure.ssd" if pset.name == DEFAULT_SET else f"{pset.name}.ssd"
        files = {ssd_name: ssd_text(variables, units, pset, bound),
                 f"resources/{pset.name}.ssv": ssv_text(pset.name, pset.description, pset.fmpy_values, types)}
        for element, _ in COMPONENTS:
            values = component_values(pset, element)
            if values:
                local = {name: types[f"{element}.{name}"] for name in values}
                files[component_ssv(pset, element)] = ssv_text(
                    f"{pset.name} {element}", f"{pset.description}: the {element}'s values", values, local)
        systems[ssd_name] = files
    return systems


def write_ssp(path, files, fmus):
    """files: archive name -> text (ssd and ssv), checked against the schemas first."""
    for name, text in files.items():
        (check_ssd if name.endswith(".ssd") else check_ssv)(text, name)
    with atomic_path(path) as tmp:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            for name, text in files.items():
                z.writestr(name, text)
            for element, fmu in COMPONENTS:
                z.write(fmus[element], f"resources/{fmu}")
        os.chmod(tmp, 0o644)


def write_case_packages(folder, systems, fmus):
    """One package per case: its variant as SystemStructure.ssd, with the sets it binds."""
    os.makedirs(folder, exist_ok=True)
    for ssd_name, files in systems.items():
        if ssd_name == "SystemStructure.ssd":
            continue
        case = ssd_name[:-len(".ssd")]
        renamed = {("SystemStructure.ssd" if name == ssd_name else name): text for name, text in files.items()}
        write_ssp(os.path.join(folder, f"{case}.ssp"), renamed, fmus)


def start_loads_of(boom_path):
    """The boom FMU's loads at its start, for each set's chassis start_* values."""
    from harness.master.simulate import load_fmu
    from harness.vehicle.cosim import LOADS, boom_start_loads
    boom = load_fmu(boom_path)

    def start_loads(parameters, v_P0, v_B0):
        from fmpy.fmi1 import FMICallException
        try:
            y = boom_start_loads(boom, parameters, v_P0, v_B0)
        except FMICallException as exc:
            raise HarnessError(f"the boom FMU does not start with {parameters}: {exc}") from None
        return {name: y[name] for name in LOADS}
    return start_loads


def parse_arguments(argv):
    p = argparse.ArgumentParser(prog="build_system", description="Build InspectionVehicle.ssp and its container FMU")
    for element, _ in COMPONENTS:
        p.add_argument(f"--{element}", required=True, help=f"the {element} FMU")
    p.add_argument("--ssp", required=True)
    p.add_argument("--container")
    p.add_argument("--cases", help="folder for one package per Table 1 case, <case>.ssp")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_arguments(argv)
    fmus = {element: getattr(args, element) for element, _ in COMPONENTS}
    try:
        models = read_models(fmus)
        boom_defaults = {v.name: float(v.start) for v in models["boom"][0].modelVariables
                         if v.causality == "parameter" and v.type == "Real"}
        sets = parameter_sets(boom_defaults, start_loads_of(fmus["boom"]))
        systems = system_files(models, sets)
        write_ssp(args.ssp, {name: text for files in systems.values() for name, text in files.items()}, fmus)
        if args.cases:
            write_case_packages(args.cases, systems, fmus)
        if args.container:
            from harness.vehicle.container import write_container
            write_container(args.container, fmus, models, sets)
    except (HarnessError, OSError, ValueError) as exc:
        print(f"build_system: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
