"""The FMI 3.0 FMU's library, archive and win64 DLL."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


def test_only_fmi3_symbols_leave_the_library(fmu3_path):
    import subprocess
    library = BUILD / "telescopic_beam" / "fmi3" / "TelescopicBeam.so"
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True, text=True,
                             check=True).stdout.split()
    exported = {s for s in symbols if s.startswith("fmi")}
    assert exported and all(s.startswith("fmi3") for s in exported)
    needed = subprocess.run(["readelf", "-d", str(library)], capture_output=True, text=True, check=True).stdout
    assert "libstdc++" not in needed  # the C++ runtime is linked in, as in the FMI 2.0 FMU


def test_harness_runs_either_fmu(fmu_path, fmu3_path, capsys):
    """`harness run` through the FMI 3.0 FMU (exact profile through the
    intermediate update) prints the figures of merit of the FMI 2.0 FMU fed
    the exact profile through input derivatives."""
    from harness.cli import main
    from harness.master.simulate import load_fmu, run_parameters, simulate_motion
    from harness.motion.metrics import figures_of_merit, format_metrics
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    assert main(["run", "MOTB-PBM-3", "--fmu", fmu3_path, "--settle", "0.3"]) == 0
    printed = capsys.readouterr().out
    assert "intermediate update" in printed.splitlines()[0]
    fmu2 = load_fmu(fmu_path)
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(fmu2, {}), 0.2, 0.3)
    exact = simulate_motion(fmu2, motion)
    expected = format_metrics(figures_of_merit(exact, motion))
    assert printed.splitlines()[1:] == expected.splitlines() and "peak |u_dyn|" in expected


def test_archive_holds_both_binaries_the_sources_and_the_documentation(fmu3_path):
    import zipfile
    with zipfile.ZipFile(fmu3_path) as z:
        names = set(z.namelist())
        build = z.read("sources/buildDescription.xml").decode()
    assert {"modelDescription.xml", "binaries/x86_64-linux/TelescopicBeam.so",
            "binaries/x86_64-windows/TelescopicBeam.dll", "documentation/index.html",
            "documentation/licenses/LICENSE.txt", "sources/value_refs.h"} <= names
    listed = set(re.findall(r'SourceFile name="([^"]+)"', build))
    assert {n[len("sources/"):] for n in names if n.startswith("sources/") and n.endswith(".cpp")} == listed
    assert "fmi3_functions.cpp" in listed and "fmi2_functions.cpp" not in listed


def test_win64_dll_exports_the_fmi3_functions_of_the_linux_library(fmu3_dir):
    import subprocess
    from test_fmu_win64 import SYSTEM_DLLS, exported_names, imported_dlls, objdump
    dump = objdump(Path(fmu3_dir) / "binaries" / "x86_64-windows" / "TelescopicBeam.dll")
    linux = subprocess.run(["nm", "-D", "--defined-only", str(Path(fmu3_dir) / "binaries" / "x86_64-linux" /
                                                                "TelescopicBeam.so")],
                           capture_output=True, text=True, check=True).stdout.split()
    assert set(exported_names(dump)) == {s for s in linux if s.startswith("fmi3")}
    assert {d.lower() for d in imported_dlls(dump)} <= SYSTEM_DLLS
