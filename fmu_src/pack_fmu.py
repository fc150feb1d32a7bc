#!/usr/bin/env python3
"""Pack TelescopicBeam.fmu: modelDescription.xml, the binaries, the sources and
the documentation in one zip file.

sources/ is flat, so that every #include resolves with sources/ alone on the
include path (as fmpy's build sets it): the .cpp files the binary is built
from, every header beside them, the generated value_refs.h, and Eigen's
Eigen/ folder. The .cpp files must be exactly those that modelDescription.xml
lists in <SourceFiles>: a source build from a shorter list would not link, and
a longer one would name a file that is not there.

Usage:
  pack_fmu.py --model-description XML --out FMU
              [--build-description XML]            FMI 3.0: the source list, packed as sources/
              [--binary PLATFORM=FILE ...]         e.g. linux64=build/TelescopicBeam.so
              [--compiled FILE.cpp ...]            the binary's translation units
              [--header FILE ...]                  headers for sources/ (value_refs.h, ...)
              [--eigen DIR]                        the folder that holds Eigen/
              [--documentation DIR]                becomes documentation/

Exits non-zero with a one-line message when a file is missing or the source
list does not match; the FMU is written to a temporary name and renamed, so a
failed run never leaves a half-written file behind, and made readable by all (0644).
"""

import argparse
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path


class PackError(Exception):
    pass


def listed_source_files(model_description, build_description=None):
    """The .cpp files the FMU's sources list: FMI 2.0 in <SourceFiles> of the
    model description, FMI 3.0 in sources/buildDescription.xml."""
    if build_description is not None:
        root = ET.parse(build_description).getroot()
        return [f.get("name") for f in root.findall("BuildConfiguration/SourceFileSet/SourceFile")]
    root = ET.parse(model_description).getroot()
    co_simulation = root.find("CoSimulation")
    if co_simulation is None:
        raise PackError(f"{model_description} has no <CoSimulation> element")
    return [f.get("name") for f in co_simulation.findall("SourceFiles/File")]


def check_source_list(listed, compiled):
    names = [Path(c).name for c in compiled]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise PackError(f"sources/ is flat, but {', '.join(duplicates)} occurs twice among the compiled files")
    unlisted = sorted(set(names) - set(listed))
    if unlisted:
        raise PackError(f"modelDescription.xml <SourceFiles> does not list {', '.join(unlisted)}, "
                        "which the binary is built from: add a <File name=...> for each")
    missing = [n for n in listed if n not in names]
    if missing:
        raise PackError(f"modelDescription.xml <SourceFiles> lists {', '.join(missing)}, "
                        "which the binary is not built from")


def source_entries(compiled, headers):
    """(archive name, file) for sources/: the .cpp files, every header in their
    folders, and the extra headers."""
    entries = {}
    folders = sorted({Path(c).resolve().parent for c in compiled})
    files = [Path(c) for c in compiled] + [h for d in folders for h in sorted(d.glob("*.h"))] + \
        [Path(h) for h in headers]
    for f in files:
        name = "sources/" + f.name
        if name in entries and entries[name].resolve() != f.resolve():
            raise PackError(f"sources/ is flat, but two files are named {f.name}: {entries[name]} and {f}")
        entries[name] = f
    return entries


def tree_entries(folder, prefix):
    folder = Path(folder)
    if not folder.is_dir():
        raise PackError(f"{folder} is not a folder")
    return {prefix + p.relative_to(folder).as_posix(): p for p in sorted(folder.rglob("*")) if p.is_file()}


def write_zip_atomically(path, entries):
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
            for name in sorted(entries):
                z.write(entries[name], name)
        # mkstemp creates the file 0600: an FMU is read by every user and tool of the machine
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def parse_arguments(argv):
    p = argparse.ArgumentParser(description="Pack TelescopicBeam.fmu")
    p.add_argument("--model-description", required=True)
    p.add_argument("--build-description", help="FMI 3.0: sources/buildDescription.xml, which lists the sources")
    p.add_argument("--out", required=True)
    p.add_argument("--binary", action="append", default=[], metavar="PLATFORM=FILE")
    p.add_argument("--compiled", action="append", default=[])
    p.add_argument("--header", action="append", default=[])
    p.add_argument("--eigen")
    p.add_argument("--documentation")
    return p.parse_args(argv)


def fmu_entries(args):
    entries = {"modelDescription.xml": Path(args.model_description)}
    for item in args.binary:
        platform, sep, file = item.partition("=")
        if not sep:
            raise PackError(f"--binary {item!r} is not PLATFORM=FILE")
        entries[f"binaries/{platform}/{Path(file).name}"] = Path(file)
    if args.build_description:
        entries["sources/buildDescription.xml"] = Path(args.build_description)
    if args.compiled:
        check_source_list(listed_source_files(args.model_description, args.build_description), args.compiled)
        entries.update(source_entries(args.compiled, args.header))
    if args.eigen:
        entries.update(tree_entries(Path(args.eigen) / "Eigen", "sources/Eigen/"))
    if args.documentation:
        entries.update(tree_entries(args.documentation, "documentation/"))
    for name, file in entries.items():
        if not file.is_file():
            raise PackError(f"{file} (for {name} in the FMU) does not exist")
    return entries


def main(argv):
    args = parse_arguments(argv)
    try:
        write_zip_atomically(args.out, fmu_entries(args))
    except (PackError, OSError, ET.ParseError) as e:
        print(f"pack_fmu.py: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
