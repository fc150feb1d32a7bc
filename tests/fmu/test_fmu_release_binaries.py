"""The shipped binaries of both FMUs are release binaries: stripped of their
symbol tables (the statically linked C++ runtime's names are most of an
unstripped library), with their exports intact, exactly the entry points of
the FMI standard's headers.

Read from the FMU archives, as an importer gets them: ELF section types and
the PE file header are read here from the bytes (ELF-64 and PE/COFF layouts),
the exports with nm -D and objdump -p as the other build tests do."""

import re
import struct
import subprocess
import zipfile
from pathlib import Path

import pytest

from test_fmu_build import FMI2_CO_SIMULATION_FUNCTIONS
from test_fmu_win64 import exported_names, objdump

BUILD = Path(__file__).resolve().parents[2] / "build"
FMU2 = BUILD / "TelescopicBeam.fmu"
FMU3 = BUILD / "TelescopicBeam-fmi3.fmu"

SHT_SYMTAB, SHT_DYNSYM = 2, 11

# (archive, binary inside it, which standard's entry points it exports)
SHIPPED = (
    (FMU2, "binaries/linux64/TelescopicBeam.so", 2),
    (FMU2, "binaries/win64/TelescopicBeam.dll", 2),
    (FMU3, "binaries/x86_64-linux/TelescopicBeam.so", 3),
    (FMU3, "binaries/x86_64-windows/TelescopicBeam.dll", 3),
)


def fmi3_functions():
    """Every function fmi3Functions.h (FMI 3.0 section 2.2, as fmpy ships it) declares for export:
    an FMI 3.0 binary exports all of them, whatever interface types it supports."""
    import fmpy
    header = (Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h").read_text()
    names = set(re.findall(r"^FMI3_Export\s+fmi3\w+TYPE\s+(fmi3\w+)\s*;", header, re.MULTILINE))
    assert len(names) > 60, "fmi3Functions.h parsed to too few functions"
    return names


@pytest.fixture(scope="module")
def binaries(fmu_path, tmp_path_factory):
    """{name in its archive: extracted file} of every shipped binary."""
    out = tmp_path_factory.mktemp("release")
    files = {}
    for archive, name, _ in SHIPPED:
        with zipfile.ZipFile(archive) as z:
            assert name in z.namelist(), f"{archive.name} has no {name}"
            path = out / archive.stem / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(z.read(name))
        files[name] = path
    return files


def elf_section_types(data):
    """(sh_type, name) of each section of an ELF-64 little-endian file."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not an ELF-64 little-endian file"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)

    def header(k):
        name, kind = struct.unpack_from("<II", data, shoff + k * shentsize)
        offset, = struct.unpack_from("<Q", data, shoff + k * shentsize + 0x18)
        return name, kind, offset

    strings = header(shstrndx)[2]
    sections = []
    for k in range(shnum):
        name, kind, _ = header(k)
        end = data.index(b"\0", strings + name)
        sections.append((kind, data[strings + name:end].decode()))
    return sections


def pe_symbol_table(data):
    """(PointerToSymbolTable, NumberOfSymbols) of a PE file's COFF header: both 0 when stripped."""
    pe, = struct.unpack_from("<I", data, 0x3C)
    assert data[pe:pe + 4] == b"PE\0\0", "not a PE file"
    return struct.unpack_from("<II", data, pe + 4 + 8)


def expected_exports(version):
    return FMI2_CO_SIMULATION_FUNCTIONS if version == 2 else fmi3_functions()


@pytest.mark.parametrize("name,version", [(n, v) for _, n, v in SHIPPED if n.endswith(".so")])
def test_shipped_linux_library_is_stripped_and_exports_the_fmi_functions(binaries, name, version):
    sections = elf_section_types(binaries[name].read_bytes())
    assert [n for kind, n in sections if kind == SHT_SYMTAB] == [], "a .symtab beyond the dynamic one"
    assert [n for _, n in sections if n.startswith(".debug")] == []
    assert [n for kind, n in sections if kind == SHT_DYNSYM] == [".dynsym"]
    out = subprocess.run(["nm", "-D", "--defined-only", str(binaries[name])], capture_output=True, text=True,
                         check=True).stdout
    assert {line.split()[-1] for line in out.splitlines() if line.strip()} == expected_exports(version)


@pytest.mark.parametrize("name,version", [(n, v) for _, n, v in SHIPPED if n.endswith(".dll")])
def test_shipped_windows_library_is_stripped_and_exports_the_fmi_functions(binaries, name, version):
    assert pe_symbol_table(binaries[name].read_bytes()) == (0, 0), "the DLL carries a COFF symbol table"
    assert set(exported_names(objdump(binaries[name]))) == expected_exports(version)
