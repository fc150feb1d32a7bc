"""The harness's packages import one way only, so the folder tree is the architecture.

Layers, lowest first: the foundation (errors under io and workers); motion (geometry, kinematics,
profiles, metrics); the two solvers' sides, reference and master, which never
import each other; the jobs built on them, sweep and paper, which never import
each other; the vehicle example, which runs the paper's cases on a truck;
the planner of quiet motions, which runs its simulations on the
sweep's cluster and compares the paper's cases (planning); the run job and the
report that assemble them (run, report); and the command line above all (cli,
then __main__).
A module may import its own package and any lower layer, nothing else.
"""

import ast
import pathlib

import pytest

HARNESS = pathlib.Path(__file__).resolve().parents[2] / "harness"

LAYER = {
    "errors": -1,     # the one exception type, which every layer may raise
    "io": 0, "workers": 0,
    "motion": 1,
    "reference": 2, "master": 2,
    "sweep": 3, "paper": 3,
    "vehicle": 3.5,   # runs the paper's Table 1 on a truck: above paper
    "planning": 4,
    "run": 5, "report": 5,
    "cli": 6,
    "__main__": 7,
}


def _unit(module_path):
    """The layer unit of a harness module: its package, or the module itself at the top."""
    parts = module_path.relative_to(HARNESS).with_suffix("").parts
    return parts[0]


def _imported_units(source, package_parts):
    units = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            if node.level:  # relative: resolve against this module's package
                base = package_parts[:len(package_parts) - node.level + 1]
                name = ".".join(("harness",) + tuple(base[1:]) + ((node.module,) if node.module else ()))
            else:
                name = node.module or ""
            names = [name] if name != "harness" else [f"harness.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for n in names:
            parts = n.split(".")
            if parts[0] == "harness" and len(parts) > 1:
                units.add(parts[1])
    return units


def _modules():
    return sorted(p for p in HARNESS.rglob("*.py") if "__pycache__" not in p.parts)


def test_every_unit_has_a_layer():
    units = {_unit(p) for p in _modules() if _unit(p) != "__init__"}
    assert units <= set(LAYER), f"give these a layer: {sorted(units - set(LAYER))}"


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(HARNESS)))
def test_imports_run_downward(path):
    unit = _unit(path)
    if unit == "__init__":
        return
    package_parts = ("harness",) + path.relative_to(HARNESS).with_suffix("").parts
    for target in _imported_units(path.read_text(), package_parts):
        if target == unit:
            continue
        assert LAYER[target] < LAYER[unit], (
            f"{path.relative_to(HARNESS)} (layer {unit}) imports harness.{target}, "
            f"which is not below it")


def test_the_check_sees_a_wrong_import():
    # A reference module that reached for the FMU master must be caught.
    units = _imported_units("from harness.master.simulate import load_fmu\n",
                            ("harness", "reference", "solver"))
    assert units == {"master"} and not LAYER["master"] < LAYER["reference"]
