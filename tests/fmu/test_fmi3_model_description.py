"""The FMI 3.0 model description against the FMI 2.0 one it is generated from."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


TYPE_OF = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


def test_fmpy_validate_finds_no_problems(fmu3_path):
    from fmpy.validation import validate_fmu
    assert validate_fmu(fmu3_path) == []


def _fmi3_xml(fmu3_path):
    import xml.etree.ElementTree as ET
    import zipfile
    with zipfile.ZipFile(fmu3_path) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def test_variables_agree_with_the_fmi2_model_description(model_description, md3, fmu3_path):
    """Names, value references, causalities, variabilities, units, starts,
    ranges and descriptions come from the FMI 2.0 XML and cannot drift."""
    by_name = {v.name: v for v in md3.modelVariables}
    for v2 in model_description.modelVariables:
        v3 = by_name.pop(v2.name)
        assert v3.type == TYPE_OF[v2.type], v2.name
        for attribute in ("valueReference", "causality", "variability", "initial", "description", "unit", "min",
                          "max"):
            assert getattr(v3, attribute) == getattr(v2, attribute), (v2.name, attribute)
        assert str(v3.start) == str(v2.start), v2.name
    # fmpy does not read intermediateUpdate: the XML itself. By rule, every
    # continuous input (the FMU asks for them before each internal step) and
    # every output (all are brought up to the end of each internal step).
    updatable = {e.get("name") for e in _fmi3_xml(fmu3_path).find("ModelVariables")
                 if e.get("intermediateUpdate") == "true"}
    assert updatable == {v.name for v in model_description.modelVariables
                         if (v.causality == "input" and v.variability == "continuous") or v.causality == "output"
                         } | {"x_line", "u_line"}
    # What only FMI 3.0 can say
    assert sorted(by_name) == ["n_stations", "time", "u_line", "x_line"]
    assert by_name["n_stations"].causality == "structuralParameter" and by_name["n_stations"].start == "21"
    for name in ("u_line", "x_line"):
        assert by_name[name].dimensions[0].valueReference == by_name["n_stations"].valueReference
        assert by_name[name].unit == "m"


def test_model_structure_agrees_with_the_fmi2_model_description(model_description, md3):
    """Outputs and initial unknowns with their dependencies, by name: FMI 2.0
    counts by index, FMI 3.0 by value reference."""
    def by_name(unknowns):
        return [(u.variable.name, None if u.dependencies is None else [d.name for d in u.dependencies])
                for u in unknowns]
    arrays = [("x_line", []), ("u_line", [])]
    assert by_name(md3.outputs) == by_name(model_description.outputs) + arrays
    initial = by_name(md3.initialUnknowns)
    assert initial[:-2] == by_name(model_description.initialUnknowns)
    assert [name for name, _ in initial[-2:]] == ["x_line", "u_line"]


def test_model_description_states_the_input_ramp(model_description, md3):
    assert md3.description.startswith(model_description.description)
    assert "linear ramp over the first internal step" in md3.description
    assert md3.coSimulation.providesIntermediateUpdate
    assert md3.guid != model_description.guid  # states of the two FMUs differ in payload


def test_log_categories_as_in_fmi2(model_description, md3):
    assert [c.name for c in md3.logCategories] == [c.name for c in model_description.logCategories]
