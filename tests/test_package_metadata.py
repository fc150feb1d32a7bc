"""pyproject.toml: the console script is the harness's one entry point, and
the pinned dependencies are those of requirements.txt (which make installs)."""

import importlib
import pathlib
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _project():
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def test_console_script_resolves_to_the_cli_main():
    target = _project()["scripts"]["telescopic-beam"]
    module, _, attribute = target.partition(":")
    import harness.cli
    assert getattr(importlib.import_module(module), attribute) is harness.cli.main


def test_pins_are_those_of_requirements_txt():
    project = _project()
    pinned = set(project["dependencies"]) | set(project["optional-dependencies"]["test"])
    lines = (ROOT / "requirements.txt").read_text().splitlines()
    required = {line.strip() for line in lines if line.strip() and not line.lstrip().startswith("#")}
    assert pinned == required
    assert all("==" in p for p in pinned)
