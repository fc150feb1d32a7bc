"""sources/ of the FMU: what <SourceFiles> lists, that every include resolves
with sources/ alone on the include path, the #error of a pre-C++17 compiler,
and FMPy's own build of the sources (binaries/ removed first), of the FMI 2.0
and the FMI 3.0 FMU, giving the shipped binary's u_tip on a moving case
without a warning and exporting what the shipped binary exports. The builds
compile through tests/fmu/compile_cache.py: a file that the FMI 3.0 FMU
ships identical to the FMI 2.0 one (same flags, same preprocessed text) is
compiled once."""

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"
COMPILE_CACHE = Path(__file__).resolve().parent / "compile_cache.py"
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)

pytestmark = pytest.mark.source_build  # tests/conftest.py: collected first

# Both binaries are built by GCC with -O3 from the same sources (FMPy's build
# sets CMAKE_BUILD_TYPE=Release, as the project's does).
U_TIP_TOLERANCE = 1e-9  # m

# MOCB-PFM-2 of Table 1 (docs/model.md#table-1): tip at 19 m, the mass from 2 m
# at 1.5 m/s, extension at 0.5 m/s, which reaches its stop at 2 s.
MOVING_CASE = {"L2e0": 19.0 - 10.7, "xP0": 2.0, "v_P": 1.5, "v_B": 0.5}


def listed_sources(model_description):
    return model_description.buildConfigurations[0].sourceFileSets[0].sourceFiles


def test_source_files_are_listed_and_shipped(fmu_path, model_description):
    listed = listed_sources(model_description)
    with zipfile.ZipFile(fmu_path) as z:
        shipped = {n[len("sources/"):] for n in z.namelist() if n.startswith("sources/") and n.endswith(".cpp")
                   and "/" not in n[len("sources/"):]}
    assert len(listed) == len(set(listed))
    assert set(listed) == shipped
    # fmu_src/fmi3 is the FMI 3.0 FMU's own, fmu_src/fmi2 the FMI 2.0 entry points (its sources: tests/fmu/test_fmi3_build.py),
    # fmu_src/truck_chassis and fmu_src/drive_profile the models of the chassis and drive-profile FMUs
    # (tests/vehicle/test_fmu_chassis.py, tests/vehicle/test_fmu_drive_profile.py)
    others = {"fmi3", "truck_chassis", "drive_profile"}
    compiled = {p.name for p in (ROOT / "fmu_src").rglob("*.cpp") if not others & set(p.parts)}
    assert set(listed) == compiled


def test_every_project_include_resolves_in_sources(fmu_dir):
    sources = Path(fmu_dir) / "sources"
    available = {p.name for p in sources.iterdir() if p.is_file()} | {p.name for p in FMI_HEADERS.glob("*.h")}
    unresolved = []
    for f in sorted(sources.glob("*.[ch]*")):
        for name in INCLUDE.findall(f.read_text()):
            if name not in available:
                unresolved.append(f"{f.name}: {name}")
    assert unresolved == []
    assert (sources / "Eigen" / "Dense").is_file()
    assert (sources / "value_refs.h").read_text() == (ROOT / "build" / "telescopic_beam" / "generated" / "value_refs.h").read_text()


def compile_first_source(fmu_dir, model_description, standard):
    first = Path(fmu_dir) / "sources" / listed_sources(model_description)[0]
    return subprocess.run(["g++", f"-std={standard}", "-fsyntax-only", "-I", str(first.parent),
                           "-I", str(FMI_HEADERS), str(first)], capture_output=True, text=True)


def test_pre_cxx17_compiler_stops_with_an_error_naming_cxx17(fmu_dir, model_description):
    done = compile_first_source(fmu_dir, model_description, "c++14")
    assert done.returncode != 0
    first_error = next(line for line in done.stderr.splitlines() if "error" in line)
    assert "#error" in first_error and "C++17" in first_error


def test_first_source_compiles_as_cxx17(fmu_dir, model_description):
    done = compile_first_source(fmu_dir, model_description, "c++17")
    assert done.returncode == 0, done.stderr


def rebuild_from_sources(fmu_path, tmp_path_factory):
    """The FMU unzipped without binaries/ and built again by FMPy's
    build_platform_binary with all warnings on: (unzip dir, build dir, output)."""
    if shutil.which("cmake") is None or shutil.which("c++") is None:
        pytest.fail("cmake and a C++ compiler are needed: apt-get install cmake g++ (make test installs them)")
    unzipdir = tmp_path_factory.mktemp("source_fmu")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(unzipdir)
    shutil.rmtree(unzipdir / "binaries")
    build_dir = tmp_path_factory.mktemp("source_build")
    # The compiles go through compile_cache.py, whose objects are this pytest
    # worker's (its basetemp): what an earlier build here compiled from the
    # same preprocessed text with the same flags is not compiled again.
    launcher = ";".join([sys.executable, str(COMPILE_CACHE), str(tmp_path_factory.getbasetemp() / "object_cache"),
                         str(unzipdir)])
    script = ("import sys; from fmpy.build import build_platform_binary; "
              "build_platform_binary(sys.argv[1], build_dir=sys.argv[2], all_warnings=True, "
              "cmake_options={'CMAKE_CXX_COMPILER_LAUNCHER:STRING': sys.argv[3]})")
    # FMPy runs `cmake --build` without -j; CMake takes the level from here.
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL=str(min(2, os.cpu_count() or 1)))
    done = subprocess.run([sys.executable, "-c", script, str(unzipdir), str(build_dir), launcher],
                          capture_output=True, text=True, env=env, timeout=900)
    assert done.returncode == 0, f"FMPy's build of sources/ failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    return unzipdir, build_dir, done.stdout + done.stderr


@pytest.fixture(scope="module")
def source_build(fmu_path, tmp_path_factory):
    return rebuild_from_sources(fmu_path, tmp_path_factory)


@pytest.fixture(scope="module")
def source_build3(fmu_path, tmp_path_factory):
    return rebuild_from_sources(Path(fmu_path).parent / "TelescopicBeam-fmi3.fmu", tmp_path_factory)


def exported_symbols(library):
    """The dynamic symbols the library defines, mangled and demangled."""
    names = subprocess.run(["nm", "-D", "--defined-only", "--format=posix", str(library)], capture_output=True,
                           text=True, check=True).stdout.split("\n")
    mangled = [line.split()[0] for line in names if line.strip()]
    demangled = subprocess.run(["c++filt"], input="\n".join(mangled), capture_output=True, text=True,
                               check=True).stdout.split("\n")
    return dict(zip(mangled, demangled))


def assert_exports_as_shipped(rebuilt, shipped):
    """The rebuilt library exports the shipped one's functions, and beyond
    them nothing of the project or of Eigen: only instantiations of the
    standard library's templates, which libstdc++ declares with visibility
    "default" and no source can hide (docs/platforms.md)."""
    ours, theirs = exported_symbols(rebuilt), exported_symbols(shipped)
    assert theirs and all(name.startswith("fmi") for name in theirs)
    assert {name for name in ours if name.startswith("fmi")} == set(theirs)
    others = [text for name, text in ours.items() if name not in theirs]
    project = [text for text in others
               if any(part in text for part in ("tb::", "tb_fmi::", "Eigen::")) or "std::" not in text]
    assert project == []


def test_source_build_has_no_warnings_under_wall_wextra_wpedantic(source_build):
    _, build_dir, output = source_build
    flags = "\n".join(p.read_text() for p in build_dir.rglob("flags.make"))
    assert "-Wall -Wextra -Wpedantic" in flags  # what FMPy's all_warnings adds
    warnings = [line for line in output.splitlines() if "warning:" in line]
    assert warnings == []


def test_source_build_gives_the_shipped_u_tip(source_build, fmu_dir):
    from fmpy import simulate_fmu
    unzipdir, _, _ = source_build
    assert (unzipdir / "binaries" / "linux64" / "TelescopicBeam.so").is_file()
    runs = [simulate_fmu(str(d), fmi_type="CoSimulation", start_values=MOVING_CASE, stop_time=3.0,
                         output_interval=0.01, output=["u_tip", "L2e"])
            for d in (fmu_dir, unzipdir)]
    shipped, rebuilt = runs
    assert len(shipped) == len(rebuilt) == 301
    assert shipped["L2e"][-1] == pytest.approx(9.3, abs=1e-12)  # the run reached the extension stop
    assert np.max(np.abs(shipped["u_tip"] - rebuilt["u_tip"])) <= U_TIP_TOLERANCE


def test_source_build_exports_only_the_fmi2_functions_of_the_project(source_build, so_path):
    unzipdir, _, _ = source_build
    assert_exports_as_shipped(unzipdir / "binaries" / "linux64" / "TelescopicBeam.so", so_path)


def test_fmi3_source_build_gives_the_shipped_u_tip_and_exports(source_build3, fmu_path, tmp_path_factory):
    from fmpy import extract, simulate_fmu
    unzipdir, _, output = source_build3
    assert [line for line in output.splitlines() if "warning:" in line] == []
    rebuilt = unzipdir / "binaries" / "x86_64-linux" / "TelescopicBeam.so"
    shipped_dir = extract(str(Path(fmu_path).parent / "TelescopicBeam-fmi3.fmu"),
                          unzipdir=str(tmp_path_factory.mktemp("fmu3_shipped")))
    assert_exports_as_shipped(rebuilt, Path(shipped_dir) / "binaries" / "x86_64-linux" / "TelescopicBeam.so")
    runs = [simulate_fmu(str(d), fmi_type="CoSimulation", start_values=MOVING_CASE, stop_time=3.0,
                         output_interval=0.01, output=["u_tip", "L2e"])
            for d in (shipped_dir, unzipdir)]
    shipped, rebuilt_run = runs
    assert len(shipped) == len(rebuilt_run) == 301
    assert shipped["L2e"][-1] == pytest.approx(9.3, abs=1e-12)
    assert np.max(np.abs(shipped["u_tip"] - rebuilt_run["u_tip"])) <= U_TIP_TOLERANCE
