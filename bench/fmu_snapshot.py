"""One fixed copy of the FMU for the whole benchmark run.

The FMU under build/ is rebuilt by others while the benchmarks run; every
benchmark measures this copy instead, so that all numbers in one bench.md are
of the same binary (its hash is printed)."""

import os
import shutil
import zipfile

from bench.native import BenchError


class Snapshot:
    """The copied FMU, its extracted tree and what the benchmarks need from
    its model description (value references read from the XML)."""

    def __init__(self, fmu_path, work_dir):
        if not os.path.isfile(fmu_path):
            raise BenchError(f"FMU not found: {fmu_path} (build it with: make fmu)")
        from fmpy.model_description import read_model_description
        os.makedirs(work_dir, exist_ok=True)
        self.fmu = os.path.join(work_dir, os.path.basename(fmu_path))
        shutil.copyfile(fmu_path, self.fmu)
        self.unzipdir = os.path.join(work_dir, "extracted")
        with zipfile.ZipFile(self.fmu) as z:
            z.extractall(self.unzipdir)
        self.model_description = read_model_description(self.fmu)
        md = self.model_description
        self.guid = md.guid
        identifier = md.coSimulation.modelIdentifier
        self.shared_library = os.path.join(self.unzipdir, "binaries", "linux64", identifier + ".so")
        if not os.path.isfile(self.shared_library):
            raise BenchError(f"{fmu_path} has no binaries/linux64/{identifier}.so")
        self.resources_uri = "file://" + os.path.join(self.unzipdir, "resources")
        self.variables = {v.name: v for v in md.modelVariables}
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output"]

    def variable(self, name):
        if name not in self.variables:
            raise BenchError(f"the FMU has no variable '{name}'")
        return self.variables[name]

    def value_reference(self, name):
        return self.variable(name).valueReference
