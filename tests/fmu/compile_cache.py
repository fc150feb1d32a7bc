"""Compiler launcher of FMPy's builds of an FMU's sources/ in the tests
(tests/fmu/test_fmu_sources.py, tests/vehicle/test_fmu_chassis.py): a
translation unit whose compiler, flags and preprocessed text equal those of
one already compiled in this pytest worker takes that compile's object and
its diagnostics instead of being compiled again. The FMI 2.0 and FMI 3.0 FMUs
ship the same core and wrapper sources, so FMPy's build of the second
compiles only what differs between them (model.cpp, model_identity.cpp, the
standard's entry points); each build still preprocesses every file of its own
sources/ (docs/verification.md#what-make-test-costs).

    compile_cache.py CACHE_DIR UNZIP_DIR COMPILER ARGS...

UNZIP_DIR, where the FMU was unzipped, stands for itself under a fixed name in
the flags and the preprocessed text that are hashed (each FMU is unzipped
into a folder of its own). The object, the dependency file and its target
(-o, -MF, -MT) are not part of the key; the preprocessing run writes the
dependency file as the compile would. A compile without -std= is hashed
with the compiler's default written out (FMPy passes -std=gnu++17 for the
FMI 3.0 FMU's C++17 but nothing for FMI 2.0, whose model description names
no language; GCC 12's default is gnu++17, and the objects are the same).
Only compiles that succeed are kept.
"""

import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

PLACEHOLDER = "<fmu>"
OUTPUT_FLAGS = ("-o", "-MF", "-MT", "-MQ")
STANDARDS = {"201103L": "11", "201402L": "14", "201703L": "17", "202002L": "20"}


def default_standard(compiler):
    """The -std= flag the compiler assumes without one (as -std=gnu++17), or None when it cannot tell."""
    done = subprocess.run([compiler, "-dM", "-E", "-x", "c++", os.devnull], capture_output=True, text=True)
    macros = dict(line.split()[1:3] for line in done.stdout.splitlines() if len(line.split()) >= 3)
    year = STANDARDS.get(macros.get("__cplusplus", ""))
    if done.returncode != 0 or year is None:
        return None
    return f"-std={'c' if '__STRICT_ANSI__' in done.stdout else 'gnu'}++{year}"


def key_and_output(compiler, args, unzip):
    """The hashed flags (UNZIP_DIR replaced) and the object's path, or None when this is no compile to an object."""
    flags, output, i = [], None, 0
    while i < len(args):
        if args[i] in OUTPUT_FLAGS and i + 1 < len(args):
            if args[i] == "-o":
                output = args[i + 1]
            i += 2
            continue
        flags.append(args[i].replace(unzip, PLACEHOLDER))
        i += 1
    if output is None or "-c" not in args:
        return None, None
    # The standard last, given or the default.
    standards = [a for a in flags if a.startswith("-std=")]
    flags = [a for a in flags if not a.startswith("-std=")]
    flags += standards or [default_standard(compiler) or "-std=<default>"]
    return [compiler] + flags, output


def preprocessed(compiler, args, workdir):
    """The translation unit's preprocessed text (UNZIP_DIR not replaced yet), or None when that fails."""
    target = Path(workdir) / "unit.ii"
    at = args.index("-o")
    pre = args[:at] + ["-o", str(target)] + args[at + 2:] + ["-E"]
    done = subprocess.run([compiler] + pre, capture_output=True)
    return target.read_bytes() if done.returncode == 0 else None


def main(argv):
    cache, unzip, compiler, args = Path(argv[0]), argv[1], argv[2], argv[3:]
    flags, output = key_and_output(compiler, args, unzip)
    if flags is None:
        os.execvp(compiler, [compiler] + args)
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache) as work:
        text = preprocessed(compiler, args, work)
        if text is None:  # let the compiler report it
            os.execvp(compiler, [compiler] + args)
        digest = hashlib.sha256(json.dumps(flags).encode())
        digest.update(text.replace(unzip.encode(), PLACEHOLDER.encode()))
        entry = cache / digest.hexdigest()
        source = next((a for a in reversed(args) if a.endswith((".c", ".cc", ".cpp", ".cxx"))), output)
        if (entry / "object").is_file():
            Path(output).write_bytes((entry / "object").read_bytes())
            sys.stdout.write((entry / "stdout").read_text().replace(PLACEHOLDER, unzip))
            sys.stderr.write((entry / "stderr").read_text().replace(PLACEHOLDER, unzip))
            with open(cache / "log", "a") as log:
                log.write(f"reused {Path(source).name}\n")
            return 0
        done = subprocess.run([compiler] + args, capture_output=True, text=True)
        sys.stdout.write(done.stdout)
        sys.stderr.write(done.stderr)
        if done.returncode == 0:
            staged = Path(work) / "entry"
            staged.mkdir()
            (staged / "object").write_bytes(Path(output).read_bytes())
            (staged / "stdout").write_text(done.stdout.replace(unzip, PLACEHOLDER))
            (staged / "stderr").write_text(done.stderr.replace(unzip, PLACEHOLDER))
            try:
                staged.rename(entry)
            except OSError:  # the same unit compiled at the same time elsewhere: its entry stays
                pass
            with open(cache / "log", "a") as log:
                log.write(f"compiled {Path(source).name}\n")
        return done.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
