"""Shared fixtures: the built FMU (built here when needed) and FMU2Slave
instances whose log messages the tests can read."""

import fcntl
import shutil
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from harness.master.session import FmuSession

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "build"
FMU = BUILD / "TelescopicBeam.fmu"
FMU3 = BUILD / "TelescopicBeam-fmi3.fmu"
CHASSIS_FMU = BUILD / "TruckChassis.fmu"


@contextmanager
def build_lock():
    """Held around every cmake of build/: pytest's workers (make test runs
    pytest-xdist) and concurrent pytest runs never build over each other."""
    BUILD.mkdir(exist_ok=True)
    with open(BUILD / ".pytest-build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        yield


def pytest_configure(config):
    config.addinivalue_line("markers", "source_build: the module builds an FMU from its sources/ with FMPy "
                                       "(a minute or more of compiling); collected first")


def pytest_collection_modifyitems(items):
    """The source_build modules first, the rest in their order: make test's
    pytest-xdist workers (--dist loadscope --no-loadscope-reorder) start
    those at once instead of ending the run with one of them alone."""
    items.sort(key=lambda item: item.get_closest_marker("source_build") is None)


def _build_fmu():
    """Configure (once) and build the FMU; an up-to-date
    build costs a second."""
    if shutil.which("cmake") is None:
        pytest.exit("cmake is not installed: run `make test` (it installs the Debian packages)", returncode=2)
    with build_lock():
        if not (BUILD / "CMakeCache.txt").exists():
            _run(["cmake", "-S", str(ROOT), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release",
                  f"-DPython3_EXECUTABLE={sys.executable}"])
        _run(["cmake", "--build", str(BUILD), "--target", "fmus", "-j", "2"])


def _run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.exit(f"building the FMU failed: {' '.join(cmd)}\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}",
                    returncode=2)


@pytest.fixture(scope="session")
def fmu_path():
    """Path of build/TelescopicBeam.fmu, built if needed."""
    _build_fmu()
    return str(FMU)


@pytest.fixture(scope="session")
def so_path(fmu_path):
    return str(BUILD / "telescopic_beam" / "TelescopicBeam.so")


def _read_model_description(path):
    from fmpy import read_model_description
    return read_model_description(path)


def _extracted(path, tmp_path_factory, folder):
    """An FMU extracted once per pytest run (each instance loads its binary from there)."""
    from fmpy import extract
    return extract(path, unzipdir=str(tmp_path_factory.mktemp(folder)))


def _instances(make_one):
    """A factory of instances, make_one(...), and, after the test, the freeing of those still alive."""
    made = []

    def make(*args, **kwargs):
        s = make_one(*args, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return _read_model_description(fmu_path)


@pytest.fixture(scope="session")
def fmu_dir(fmu_path, tmp_path_factory):
    return _extracted(fmu_path, tmp_path_factory, "fmu")


class Slave(FmuSession):
    """An FMI 2.0 instance (harness.master.session.FmuSession) with value
    references by name and every log message kept in `messages` as
    (status, category, text)."""

    def __init__(self, fmu_dir, model_description, name="test", logging_on=False):
        super().__init__(fmu_dir, model_description, name=name, logging_on=logging_on)
        self.fmu_dir = fmu_dir

    def first(self, causality):
        """The name of the model's first variable of that causality (an input, an output)."""
        return next(v.name for v in self.md.modelVariables if v.causality == causality)


def _slaves(fmu_dir, model_description, default_name):
    """A factory of Slave instances and, after the test, the freeing of those still alive."""
    def make(name=default_name, logging_on=False):
        return Slave(fmu_dir, model_description, name=name, logging_on=logging_on)

    yield from _instances(make)


@pytest.fixture
def new_slave(fmu_dir, model_description):
    """Factory of Slave instances, freed at the end of the test."""
    yield from _slaves(fmu_dir, model_description, "test")


@pytest.fixture(scope="session")
def chassis_fmu_path():
    """Path of build/TruckChassis.fmu, built if needed (the fmu target builds every FMU)."""
    _build_fmu()
    return str(CHASSIS_FMU)


@pytest.fixture(scope="session")
def chassis_model_description(chassis_fmu_path):
    return _read_model_description(chassis_fmu_path)


@pytest.fixture(scope="session")
def chassis_dir(chassis_fmu_path, tmp_path_factory):
    return _extracted(chassis_fmu_path, tmp_path_factory, "chassis")


@pytest.fixture
def new_chassis(chassis_dir, chassis_model_description):
    """Factory of Slave instances of the chassis FMU, freed at the end of the test."""
    yield from _slaves(chassis_dir, chassis_model_description, "chassis")


@pytest.fixture(params=["TelescopicBeam", "TruckChassis"])
def any_slave(request):
    """The factory of either FMU's instances: the tests of the shared wrapper run on both models."""
    return request.getfixturevalue("new_slave" if request.param == "TelescopicBeam" else "new_chassis")


# ---------------------------------------------------------------- the FMI 3.0 FMU

@pytest.fixture(scope="session")
def fmu3_path():
    _build_fmu()  # the target fmus builds both FMUs
    return str(FMU3)


@pytest.fixture(scope="session")
def md3(fmu3_path):
    return _read_model_description(fmu3_path)


@pytest.fixture(scope="session")
def fmu3_dir(fmu3_path, tmp_path_factory):
    return _extracted(fmu3_path, tmp_path_factory, "fmu3")


class Slave3(FmuSession):
    """An FMI 3.0 instance (harness.master.session.FmuSession) with value
    references by name and every log message kept in `messages` as
    (status, category, text)."""

    def __init__(self, fmu_dir, md, name="test3", intermediate_update=None, required=(), logging_on=False):
        super().__init__(fmu_dir, md, name=name, logging_on=logging_on, intermediate_update=intermediate_update,
                         required=required)
        self.var = self.variables

    def real(self, *names):
        """The Float64 values of the named variables, as a list."""
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def line(self, name, n):
        return np.array(self.fmu.getFloat64([self.vr[name]], nValues=n))

    def errors(self):
        return [m for _, c, m in self.messages if c == "logStatusError"]


@pytest.fixture
def new_slave3(fmu3_dir, md3):
    yield from _instances(lambda **kwargs: Slave3(fmu3_dir, md3, **kwargs))
