"""binaries/win64: what the DLL imports and exports (objdump -p), and the DLL
itself run under Wine by the win64 build of tests/driver/fmu_history, its
history compared with the linux64 binary's run of the same calls; the same
for the FMI 3.0 FMU's x86_64-windows binary (tests/driver/fmu3_history).
A state serialized on one platform continues on the other."""

import csv
import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from conftest import build_lock
from test_fmu_build import FMI2_CO_SIMULATION_FUNCTIONS

ROOT = Path(__file__).resolve().parents[2]
BUILD = ROOT / "build"
# Per standard: the history programs and the binaries' folders in the FMU.
STANDARDS = {
    "fmi2": dict(win=BUILD / "win64" / "tests" / "driver" / "fmu_history.exe",
                 host=BUILD / "tests" / "driver" / "fmu_history", target="fmu_history",
                 fmu=BUILD / "TelescopicBeam.fmu", linux="linux64/TelescopicBeam.so",
                 windows="win64/TelescopicBeam.dll"),
    "fmi3": dict(win=BUILD / "win64" / "tests" / "driver" / "fmu3_history.exe",
                 host=BUILD / "tests" / "driver" / "fmu3_history", target="fmu3_history",
                 fmu=BUILD / "TelescopicBeam-fmi3.fmu", linux="x86_64-linux/TelescopicBeam.so",
                 windows="x86_64-windows/TelescopicBeam.dll"),
}
WINE_PREFIX = BUILD / "wine"

# DLLs that every 64-bit Windows has: the kernel and the C runtime, either
# the old msvcrt or the Universal CRT's api sets.
SYSTEM_DLLS = {"kernel32.dll", "msvcrt.dll"}

# Both binaries come from the same sources and the same GCC version; what
# differs is the C runtime's libm (sin, cos, exp of msvcrt against glibc),
# last-bit differences that the integration carries along. Measured: 4e-13 m.
U_TIP_TOLERANCE = 1e-9  # m


def tool(name, package):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found: apt-get install {package} (make test installs it)")
    return path


def wine_loader():
    # Debian's wine64 puts its loader in its library folder, not on the PATH.
    for candidate in (shutil.which("wine64"), "/usr/lib/wine/wine64"):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    pytest.fail("wine64 not found: apt-get install wine64 (make test installs it)")


@pytest.fixture(scope="module")
def dll_path(fmu_dir):
    path = Path(fmu_dir) / "binaries" / "win64" / "TelescopicBeam.dll"
    assert path.is_file(), "the FMU has no binaries/win64/TelescopicBeam.dll"
    return path


def objdump(dll):
    exe = tool("x86_64-w64-mingw32-objdump", "binutils-mingw-w64-x86-64")
    return subprocess.run([exe, "-p", str(dll)], capture_output=True, text=True, check=True).stdout


def imported_dlls(dump):
    return [line.split("DLL Name:")[1].strip() for line in dump.splitlines() if "DLL Name:" in line]


def exported_names(dump):
    """The names of objdump's "[Ordinal/Name Pointer] Table"."""
    names, in_table = [], False
    for line in dump.splitlines():
        if "[Ordinal/Name Pointer] Table" in line or "[Name Pointer/Ordinal] Table" in line:
            in_table = True
            continue
        if in_table:
            parts = line.split("]")
            if line.strip().startswith("[") and len(parts) == 2 and parts[1].strip():
                names.append(parts[1].strip())
            elif not line.strip():
                in_table = False
    return names


def test_archive_holds_the_win64_dll(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        assert "binaries/win64/TelescopicBeam.dll" in z.namelist()


def windows_binary(standard, folder):
    """The standard's FMU's Windows DLL, extracted into folder."""
    paths = STANDARDS[standard]
    with zipfile.ZipFile(paths["fmu"]) as z:
        return Path(z.extract("binaries/" + paths["windows"], str(folder)))


@pytest.mark.parametrize("standard", sorted(STANDARDS))
def test_dll_imports_only_system_dlls(fmu_path, standard, tmp_path):
    dlls = imported_dlls(objdump(windows_binary(standard, tmp_path)))
    assert dlls, "objdump found no imports"
    others = [d for d in dlls if d.lower() not in SYSTEM_DLLS and not d.lower().startswith("api-ms-win-crt-")]
    assert others == [], f"the DLL needs {others}, which Windows does not have (link them statically)"


def test_dll_exports_the_fmi2_functions_and_nothing_else(dll_path):
    names = exported_names(objdump(dll_path))
    assert names, "objdump found no exports"
    assert [n for n in names if not n.startswith("fmi2")] == []
    assert set(names) == FMI2_CO_SIMULATION_FUNCTIONS


def windows_path(path):
    """Wine maps the Unix root to drive Z:."""
    return "Z:" + str(Path(path).resolve()).replace("/", "\\")


def read_history(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_history(command, env=None):
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, f"{command[0]} failed:\n{done.stdout}\n{done.stderr}"


@pytest.fixture(scope="module", params=sorted(STANDARDS))
def histories(request, model_description, tmp_path_factory):
    """(linux rows, windows rows, linux rows of the state windows serialized)
    of the same calls on the default experiment, for either standard. The
    linux run serializes its state halfway for the windows run to continue,
    and the other way round."""
    from fmpy import extract
    paths = STANDARDS[request.param]
    wine = wine_loader()
    experiment = model_description.defaultExperiment
    stop, step = f"{float(experiment.stopTime):g}", f"{float(experiment.stepSize):g}"
    assert paths["win"].is_file(), f"{paths['win']} was not built (configure without -DTB_WIN64=OFF)"
    with build_lock():
        done = subprocess.run(["cmake", "--build", str(BUILD), "--target", paths["target"]], capture_output=True,
                              text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    out = tmp_path_factory.mktemp(f"history-{request.param}")
    unzipped = Path(extract(str(paths["fmu"]), unzipdir=str(out / "fmu")))
    so, dll = unzipped / "binaries" / paths["linux"], unzipped / "binaries" / paths["windows"]
    assert dll.is_file(), f"the FMU has no binaries/{paths['windows']}"
    linux_state, win_state = out / "linux.state", out / "windows.state"
    run_history([paths["host"], so, out / "linux.csv", stop, step, linux_state])
    # The prefix under build/: the first start sets it up (about 15 s), later
    # ones reuse it. No Mono or Gecko: a console program needs neither.
    env = dict(os.environ, WINEPREFIX=str(WINE_PREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    run_history([wine, paths["win"], windows_path(dll), windows_path(out / "windows.csv"), stop, step,
                 windows_path(win_state), windows_path(linux_state)], env=env)
    run_history([paths["host"], so, out / "linux-foreign.csv", stop, step, "", win_state])
    foreign = [r for r in read_history(out / "linux-foreign.csv") if r["run"] == "foreign"]
    return read_history(out / "linux.csv"), read_history(out / "windows.csv"), foreign


def test_win64_runs_every_history_under_wine(histories):
    linux, win, _ = histories
    runs = ["default", "moving", "continued", "restored"]
    assert sorted({r["run"] for r in win}) == sorted(runs + ["foreign"])
    assert [(r["run"], r["time"]) for r in win if r["run"] in runs] == [(r["run"], r["time"]) for r in linux]


def test_moving_run_reaches_the_extension_stop(histories):
    # MOCB-PFM-2: L2e from 8.3 m at 0.5 m/s reaches L2e_max = 9.3 m at 2 s.
    for rows in histories[:2]:
        moving = [r for r in rows if r["run"] == "moving"]
        assert [float(r["time"]) for r in moving if r["at_end_stop"] == "1"][0] == pytest.approx(2.0, abs=1e-9)
        assert float(moving[-1]["L2e"]) == pytest.approx(9.3, abs=1e-12)


def test_win64_u_tip_is_the_linux64_u_tip(histories):
    linux, win, _ = histories
    win = [r for r in win if r["run"] != "foreign"]
    worst = max(abs(float(a["u_tip"]) - float(b["u_tip"])) for a, b in zip(linux, win))
    assert worst <= U_TIP_TOLERANCE
    assert [r["at_end_stop"] for r in win] == [r["at_end_stop"] for r in linux]


def _without_run(rows, run):
    return [{k: v for k, v in r.items() if k != "run"} for r in rows if r["run"] == run]


def test_restored_state_continues_bit_for_bit_on_win64(histories):
    # fmu_history itself fails when they differ; the CSV shows it too.
    _, win, _ = histories
    continued = _without_run(win, "continued")
    assert continued and continued == _without_run(win, "restored")


def _same_history(a, b):
    assert [r["time"] for r in a] == [r["time"] for r in b] and a
    assert [r["at_end_stop"] for r in a] == [r["at_end_stop"] for r in b]
    return max(abs(float(x["u_tip"]) - float(y["u_tip"])) for x, y in zip(a, b))


def test_state_serialized_on_linux_continues_on_windows(histories):
    linux, win, _ = histories
    # The same bytes on both platforms (little-endian IEEE doubles, fixed
    # widths); the continuation differs from linux's by libm's last bits only.
    assert _same_history(_without_run(win, "foreign"), _without_run(linux, "continued")) <= U_TIP_TOLERANCE


def test_state_serialized_on_windows_continues_on_linux(histories):
    _, win, linux_foreign = histories
    assert _same_history(_without_run(linux_foreign, "foreign"), _without_run(win, "continued")) <= U_TIP_TOLERANCE

