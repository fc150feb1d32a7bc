"""Every named namespace of the FMUs' sources is opened hidden (fmu_src/fmi/hidden_symbols.h).

The project's own build hides the internals by -fvisibility=hidden and a version
script anyway, and an optimized build inlines most small members; a build of
sources/ with neither (FMPy's Debug configuration) exports whatever a namespace
opened without TB_HIDDEN defines: the implicit constructors of its structs, its
functions. So the rule is checked on the sources themselves, each opening."""

import pathlib
import re

import pytest

SOURCES = pathlib.Path(__file__).resolve().parents[2] / "fmu_src"
OPENING = re.compile(r"^\s*namespace\s+([A-Za-z_][\w:]*)\s*(.*?)\{", re.MULTILINE)


def _files():
    return sorted(p for p in SOURCES.rglob("*") if p.suffix in (".h", ".cpp", ".hpp"))


@pytest.mark.parametrize("path", _files(), ids=lambda p: str(p.relative_to(SOURCES)))
def test_named_namespaces_are_opened_hidden(path):
    text = path.read_text()
    bare = [m.group(1) for m in OPENING.finditer(text) if "TB_HIDDEN" not in m.group(2)]
    # (TB_HIDDEN itself comes with hidden_symbols.h, directly or through a header: without it
    # the file does not compile.)
    assert bare == [], f"{path.relative_to(SOURCES)} opens namespace(s) {bare} without TB_HIDDEN"
