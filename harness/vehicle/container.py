"""The inspection vehicle as one FMU for importers without SSP (docs/vehicle.md#container-fmu):
fmpy's container FMU (fmpy.container_fmu) holding the three FMUs and the SSP's connections,
run by the container runtime fmpy ships for x86_64 Linux, Windows and macOS.

The container's parameters are the parameter sets' names (<component>.<variable>, starting
at the default set's values), so a user picks a Table 1 case by setting that case's ssv
values as start values; its outputs are the SSP's result connectors. The runtime copies
every connection, in the SSP's order, at the start of each step and then steps the FMUs on
them: the boom's loads reach the chassis first, so the turret motion the boom gets is that
of the current loads (docs/vehicle.md#the-masters-side-by-side).
"""

import copy
import os
import re
import shutil
import tempfile
import uuid
import zipfile
from pathlib import Path

from harness.io import atomic_path
from harness.vehicle.ssp import COMPONENTS, CONNECTIONS, RESULTS

MODEL_NAME = "InspectionVehicle"
# The container runtime steps its FMUs at this fixed step whatever the master's communication
# step: that of the SSP comparison, within the explicit exchange's stable range.
CONTAINER_STEP = 1e-3
# A fixed GUID: the container is rebuilt at every build from the same description.
GUID = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, "telescopic-beam/InspectionVehicle-container")) + "}"


def _variable(name, like, causality, start=None):
    from fmpy.model_description import ModelVariable
    v = ModelVariable(name=name, causality=causality, variability="fixed" if causality == "parameter" else
                      ("discrete" if like.type == "Boolean" else "continuous"))
    v.type = like.type
    v.unit = like.unit
    v.description = like.description
    if causality == "parameter":
        v.initial = "exact"
        v.start = repr(float(start)) if like.type == "Real" else str(int(start))
    else:
        v.initial = "calculated"
    return v


def _fmi3_typed(variable):
    """fmpy 0.3.32 writes a connection's type as its first connector's, which the runtime
    reads in FMI 3.0 names only (Float64, Int32): a copy so named."""
    renamed = copy.copy(variable)
    renamed.type = {"Real": "Float64", "Integer": "Int32"}.get(variable.type, variable.type)
    return renamed


def configuration(fmus, models, sets, step):
    """sets: the parameter sets, the default first: the container has every name they bind."""
    default_set = sets[0]
    from fmpy.container_fmu.config import Component, Configuration, Connection
    from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, Unknown
    components = {element: Component(name=element, filename=Path(fmus[element]), modelDescription=models[element][0])
                  for element, _ in COMPONENTS}
    md = ModelDescription(fmiVersion="2.0", modelName=MODEL_NAME)
    md.guid = GUID
    md.instantiationToken = GUID
    md.description = "The telescopic boom on its truck with its drives (fmpy container FMU)"
    md.coSimulation = CoSimulation(modelIdentifier="container_fmu")
    md.coSimulation.canHandleVariableCommunicationStepSize = True
    md.coSimulation.fixedInternalStepSize = step
    md.defaultExperiment = DefaultExperiment(startTime="0", stopTime=repr(default_set.stop_time))
    mappings = {}
    for element, names in RESULTS.items():
        for name in names:
            like = models[element][1][name]
            mappings[_variable(f"{element}.{name}", like, "output")] = [(components[element], like)]
    names = list(dict.fromkeys(full for pset in sets for full in pset.values))
    for full in names:
        element, _, name = full.partition(".")
        like = models[element][1][name]
        start = default_set.values.get(full, like.start)
        mappings[_variable(full, like, "parameter", start)] = [(components[element], like)]
    md.modelVariables = list(mappings)
    units = {u.name: u for m, _ in models.values() for u in m.unitDefinitions}
    md.unitDefinitions = [units[n] for n in sorted({v.unit for v in md.modelVariables if v.unit})]
    md.outputs = [Unknown(index=i + 1, variable=v) for i, v in enumerate(md.modelVariables) if v.causality == "output"]
    md.initialUnknowns = list(md.outputs)
    connections = [Connection(startElement=components[a], startConnectors=[_fmi3_typed(models[a][1][ac])],
                              endElement=components[b], endConnectors=[_fmi3_typed(models[b][1][bc])])
                   for a, ac, b, bc in CONNECTIONS]
    return Configuration(parallelDoStep=False, modelDescription=md, components=list(components.values()),
                         connections=connections, variableMappings=mappings)


def _one_based(model_description):
    """fmpy 0.3.32's runtime takes value reference v for the (v - 1)-th variable of its
    container.json (its 0 is the time), while create_container_fmu numbers them from 0."""
    return re.sub(r'valueReference="(\d+)"', lambda m: f'valueReference="{int(m.group(1)) + 1}"',
                  model_description)


def write_container(path, fmus, models, sets, step=CONTAINER_STEP):
    from fmpy.container_fmu.cli import create_container_fmu
    config = configuration(fmus, models, sets, step)
    work = Path(tempfile.mkdtemp(prefix="container_"))
    try:
        made = work / "made.fmu"
        (work / "tree").mkdir()  # create_container_fmu removes it first
        create_container_fmu(config, work / "tree", made)
        # fmpy 0.3.32 zips the tree with its own archive under construction inside it
        # (Container.zip): copied without it
        with zipfile.ZipFile(made) as src, atomic_path(path, suffix=".fmu") as tmp:
            with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as dst:
                for item in src.infolist():
                    if item.filename == "modelDescription.xml":
                        dst.writestr(item, _one_based(src.read(item).decode("utf-8")))
                    elif item.filename != "Container.zip":
                        dst.writestr(item, src.read(item))
            os.chmod(tmp, 0o644)
    finally:
        shutil.rmtree(work, ignore_errors=True)
