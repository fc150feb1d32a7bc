#!/usr/bin/env python3
"""Generate the value-reference header of the FMU from modelDescription.xml.

Reads the FMI 2.0 modelDescription.xml and the FMI 3.0 one generated from it
(fmu_src/fmi3/gen_model_description.py): Float64, Int32 and UInt64 of FMI 3.0
are the table's Real, Integer and UInt64, and an array's Dimension is kept.

modelDescription.xml is the one source of the FMU's variable names, value
references, causalities, variabilities, start values and integer ranges; the
wrapper's checks and the adapter's switch statements use what this script
writes, so the binary cannot drift from the XML.

Usage: gen_value_refs.py MODEL_DESCRIPTION OUTPUT_HEADER [--ranges RANGES_HEADER]

--ranges also writes the Integer variables' ranges as plain constants
(xml_range::<name>_min, _max) for the model's core, which includes no header
of the FMI wrapper: a core that sizes its arrays by such a range takes it from
the model description instead of repeating it.

Exits non-zero with a one-line message when the XML is unusable (duplicate
names or value references, a name that is not a C++ identifier, a type the
wrapper does not support). The header is written to a temporary name and
renamed, so a failed run never leaves a half-written file.
"""

import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET

TYPES = ("Real", "Integer", "Boolean", "String")
# FMI 3.0 element -> the table's type
FMI3_TYPES = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "UInt64": "UInt64", "String": "String"}
CAUSALITIES = ("parameter", "calculatedParameter", "structuralParameter", "input", "output", "local",
               "independent")
VARIABILITIES = ("constant", "fixed", "tunable", "discrete", "continuous")
IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


class XmlError(Exception):
    pass


def c_string(text):
    """A C++ string literal for text (ASCII; escapes quotes and backslashes)."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ")
    return '"' + escaped + '"'


def c_real(text):
    value = float(text)
    return repr(value) if value == value and abs(value) != float("inf") else None


def parse_variable(sv, index, fmi3=False):
    """sv: an FMI 2.0 ScalarVariable, or an FMI 3.0 variable element (fmi3)."""
    name = sv.get("name")
    if not name or not IDENTIFIER.match(name):
        raise XmlError(f"variable {index}: name {name!r} is not a C++ identifier")
    if fmi3:
        kind, kind_tag = sv, FMI3_TYPES.get(sv.tag)
        if kind_tag is None:
            raise XmlError(f"variable {name}: type {sv.tag} is not supported by the wrapper")
    else:
        kinds = [child for child in sv if child.tag in TYPES]
        if len(kinds) != 1:
            raise XmlError(f"variable {name}: expected exactly one of {', '.join(TYPES)}")
        kind = kinds[0]
        kind_tag = kind.tag
    causality = sv.get("causality", "local")
    variability = sv.get("variability", "continuous")
    if causality not in CAUSALITIES:
        raise XmlError(f"variable {name}: unknown causality {causality!r}")
    if variability not in VARIABILITIES:
        raise XmlError(f"variable {name}: unknown variability {variability!r}")
    try:
        vr = int(sv.get("valueReference"))
    except (TypeError, ValueError):
        raise XmlError(f"variable {name}: valueReference is missing or not an integer")
    if not 0 <= vr < 2**32:
        raise XmlError(f"variable {name}: valueReference {vr} does not fit fmi2ValueReference")
    var = {
        "index": index,
        "name": name,
        "vr": vr,
        "type": kind_tag,
        "causality": causality,
        "variability": variability,
        "description": sv.get("description", ""),
        "unit": kind.get("unit", ""),
        "start": kind.get("start"),
        "min": kind.get("min"),
        "max": kind.get("max"),
        "dimension": None,
        "intermediate_update": sv.get("intermediateUpdate") == "true",
    }
    dimensions = sv.findall("Dimension")
    if len(dimensions) > 1:
        raise XmlError(f"variable {name}: only one-dimensional arrays are supported")
    if dimensions:
        try:
            var["dimension"] = int(dimensions[0].get("valueReference"))
        except (TypeError, ValueError):
            raise XmlError(f"variable {name}: a Dimension needs the valueReference of a structural parameter")
    if kind_tag == "String":
        raise XmlError(f"variable {name}: String variables are not supported by the wrapper")
    for key in ("start", "min", "max"):
        text = var[key]
        if text is None:
            continue
        try:
            if kind_tag == "Real" and c_real(text) is None:
                raise ValueError
            if kind_tag in ("Integer", "UInt64") and not -2**31 <= int(text) < 2**31:
                raise ValueError
            if kind_tag == "Boolean" and text not in ("true", "false", "1", "0"):
                raise ValueError
        except ValueError:
            raise XmlError(f"variable {name}: {key}={text!r} is not a {kind_tag} the wrapper can hold")
    return var


def read_model_description(path):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise XmlError(f"cannot read {path}: {e}")
    fmi3 = root.get("fmiVersion") == "3.0"
    if root.tag != "fmiModelDescription" or root.get("fmiVersion") not in ("2.0", "3.0"):
        raise XmlError(f"{path} is not an FMI 2.0 or 3.0 model description")
    cs = root.find("CoSimulation")
    if cs is None or not cs.get("modelIdentifier"):
        raise XmlError(f"{path} has no CoSimulation element with a modelIdentifier")
    guid = root.get("instantiationToken" if fmi3 else "guid")
    if not guid:
        raise XmlError(f"{path} has no {'instantiationToken' if fmi3 else 'guid'}")
    variables = []
    model_variables = root.find("ModelVariables")
    if model_variables is None:
        raise XmlError(f"{path} has no ModelVariables")
    elements = list(model_variables) if fmi3 else model_variables.findall("ScalarVariable")
    for index, sv in enumerate(elements, start=1):
        variables.append(parse_variable(sv, index, fmi3))
    names, refs = set(), set()
    for v in variables:
        if v["name"] in names:
            raise XmlError(f"variable name {v['name']} is not unique")
        names.add(v["name"])
        # Value references are unique over all types here, so a value
        # reference alone names a variable in every log message.
        if v["vr"] in refs:
            raise XmlError(f"valueReference {v['vr']} of {v['name']} is used twice")
        refs.add(v["vr"])
    by_vr = {v["vr"]: v for v in variables}
    for v in variables:
        d = v["dimension"]
        if d is not None and not (d in by_vr and by_vr[d]["causality"] == "structuralParameter"
                                  and by_vr[d]["type"] == "UInt64"):
            raise XmlError(f"variable {v['name']}: its Dimension {d} is not a UInt64 structural parameter")
    categories = [c.get("name") for c in root.findall("LogCategories/Category")]
    return {
        "fmi_version": 3 if fmi3 else 2,
        "model_identifier": cs.get("modelIdentifier"),
        "guid": guid,
        "variables": variables,
        "log_categories": categories,
    }


def start_fields(v):
    """start_real, start_integer, start_boolean, has_start"""
    start = v["start"]
    if start is None:
        return "0.0, 0, false, false"
    if v["type"] == "Real":
        return f"{c_real(start)}, 0, false, true"
    if v["type"] in ("Integer", "UInt64"):
        return f"0.0, {int(start)}, false, true"
    return f"0.0, 0, {'true' if start in ('true', '1') else 'false'}, true"


def range_fields(v):
    """min, max, has_min, has_max (doubles: exact for every fmi2Integer)"""
    lo, hi = v["min"], v["max"]
    lo_c = repr(float(lo)) if lo is not None else "0.0"
    hi_c = repr(float(hi)) if hi is not None else "0.0"
    return f"{lo_c}, {hi_c}, {'true' if lo is not None else 'false'}, {'true' if hi is not None else 'false'}"


def array_fields(v):
    """dimension, has_dimension, intermediate_update"""
    d = v["dimension"]
    return f"{d if d is not None else 0}, {'true' if d is not None else 'false'}, " \
           f"{'true' if v['intermediate_update'] else 'false'}"


def render(md, source_name):
    lines = [
        f"// Generated from {source_name} by fmu_src/gen_value_refs.py at build time. Do not edit.",
        "#pragma once",
        "",
        '#include "variable_table.h"',
        "",
        "// The standard of the model description: a model's adapter compiles the",
        "// variables only one standard's interface has under #if TB_FMI_VERSION == 3.",
        f"#define TB_FMI_VERSION {md['fmi_version']}",
        "",
        "namespace tb_fmi {",
        "",
        f"constexpr const char* kModelIdentifier = {c_string(md['model_identifier'])};",
        f"constexpr const char* kGuid = {c_string(md['guid'])};",
        "",
        "// Log categories declared in <LogCategories>, in XML order.",
        f"constexpr int kNumLogCategories = {len(md['log_categories'])};",
        "constexpr const char* kLogCategoryNames[kNumLogCategories] = {",
    ]
    lines += [f"    {c_string(c)}," for c in md["log_categories"]]
    lines += ["};", "", "namespace vr {"]
    for v in md["variables"]:
        lines.append(f"constexpr ValueRef {v['name']} = {v['vr']};  // {v['type']} {v['causality']}")
    lines += ["}  // namespace vr", ""]
    lines += [
        f"constexpr int kNumVariables = {len(md['variables'])};",
        "// name, vr, type, causality, variability, unit,",
        "// start_real, start_integer, start_boolean, has_start, min, max, has_min, has_max,",
        "// dimension, has_dimension, intermediate_update",
        "constexpr VariableInfo kVariables[kNumVariables] = {",
    ]
    for v in md["variables"]:
        lines.append(
            f"    {{{c_string(v['name'])}, {v['vr']}, VarType::{v['type'].lower()}, "
            f"Causality::{v['causality']}, Variability::{v['variability']}, {c_string(v['unit'])}, "
            f"{start_fields(v)}, {range_fields(v)}, {array_fields(v)}}},"
        )
    lines += ["};", "", "}  // namespace tb_fmi", ""]
    return "\n".join(lines)


def render_ranges(md, source_name):
    lines = [
        f"// Generated from {source_name} by fmu_src/gen_value_refs.py at build time. Do not edit.",
        "// The ranges the model description gives its Integer variables, for the model's core.",
        "#pragma once",
        "",
        "namespace xml_range {",
        "",
    ]
    for v in md["variables"]:
        if v["type"] == "Integer" and v["min"] is not None and v["max"] is not None:
            lines.append(f"constexpr int {v['name']}_min = {int(v['min'])};")
            lines.append(f"constexpr int {v['name']}_max = {int(v['max'])};")
    lines += ["", "}  // namespace xml_range", ""]
    return "\n".join(lines)


def write_atomically(path, text):
    """Write `text` to `path` under a temporary name in the same folder and rename
    it over the target, so that no reader (the build, a test) sees half a file.
    The other generators of the build use this one too."""
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    stem = os.path.splitext(os.path.basename(path))[0]
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{stem}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)  # mkstemp's 0600 would travel into the FMU's zip entries
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def main(argv):
    ranges = None
    if len(argv) == 5 and argv[3] == "--ranges":
        ranges = argv[4]
    elif len(argv) != 3:
        print("usage: gen_value_refs.py MODEL_DESCRIPTION OUTPUT_HEADER [--ranges RANGES_HEADER]", file=sys.stderr)
        return 2
    try:
        md = read_model_description(argv[1])
    except XmlError as e:
        print(f"gen_value_refs.py: error: {e}", file=sys.stderr)
        return 1
    write_atomically(argv[2], render(md, os.path.basename(argv[1])))
    if ranges is not None:
        write_atomically(ranges, render_ranges(md, os.path.basename(argv[1])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
