# TelescopicBeam: the two commands of the README, each doing its own set-up on
# a fresh Debian machine (as root): Debian packages, .venv, the FMU build.
#
#   make fmu     the FMUs only: build/TelescopicBeam.fmu (FMI 2.0) and build/TelescopicBeam-fmi3.fmu,
#                linux64 + win64 binaries, sources/, documentation/; the truck and drive FMUs, and
#                the vehicle system made of them: build/InspectionVehicle.ssp, its per-case packages
#                build/InspectionVehicle-cases/<case>.ssp and the container build/InspectionVehicle.fmu
#   make demo    build the FMUs, run the paper's Table 1, figures, sweeps, a plan and validation
#                (results/), then print the wall and CPU time of each stage (results/stage-times.md)
#   make test    the test-only packages too, the C++ unit tests and test drivers (ctest),
#                pytest on JOBS workers, then the ASan/UBSan build and a short run of each fuzzer
#                (what it costs: docs/verification.md#what-make-test-costs)
#   make fuzz    the long fuzzing campaign: each libFuzzer target for FUZZ_SECONDS (300 s here)
#   make bench   benchmarks: results/bench.md, a row appended to bench/history.csv,
#                its table rendered into docs/performance.md
#
# Variables: PYTHON (interpreter for .venv, default python3), JOBS (compile jobs,
# ctest jobs and pytest workers), FUZZ_SECONDS (per fuzz target: 10 in make test,
# a smoke run over the corpus; 300 in make fuzz).

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c

PYTHON ?= python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
FUZZ_SECONDS ?= 10

VENV := .venv
VENV_PYTHON := $(VENV)/bin/python
BUILD := build
CLANG_BUILD := $(BUILD)/clang
FMU := $(BUILD)/TelescopicBeam.fmu

# What make demo and make fmu need from Debian: the compilers, Eigen, Python's
# venv, and MinGW-w64 (posix threads, see cmake/mingw-w64-x86_64.cmake) with
# its binutils for binaries/win64. make test adds GoogleTest for the C++ unit
# tests, clang and its runtime for the sanitizer and libFuzzer build, and Wine
# to run the win64 test program.
DEMO_PACKAGES := cmake make g++ libeigen3-dev python3-venv binutils \
                 g++-mingw-w64-x86-64-posix binutils-mingw-w64-x86-64
TEST_PACKAGES := googletest libgtest-dev clang libclang-rt-14-dev wine64

# Python's bytecode cache lives in build/pycache, and is written even where the environment sets
# PYTHONDONTWRITEBYTECODE (this project's CI machine does): without a cache every Python process
# compiles what it imports (numpy, scipy, matplotlib, fmpy, the harness) from source again, and
# make test starts about 140 of them (docs/verification.md#what-make-test-costs). The source tree
# and .venv get no __pycache__ either way; make clean removes the cache with build/.
unexport PYTHONDONTWRITEBYTECODE
export PYTHONPYCACHEPREFIX := $(abspath $(BUILD))/pycache

# $(call timed,NAME) prefixes a recipe line: its wall time goes into the
# table make demo prints at its end (STAGE_LOG, set by make demo only).
timed = $(if $(STAGE_LOG),cmake/stage_times.sh run $(STAGE_LOG) "$(1)")

.PHONY: all demo demo-stages test test-stages bench deps deps-test venv fmu build-all test-unit test-python test-sanitize \
        sanitize-build fuzz clean

all: fmu

# ------------------------------------------------------------------ set-up
deps:
	@$(call timed,packages) cmake/debian_packages.sh $(DEMO_PACKAGES)

deps-test:
	@$(call timed,test packages) cmake/debian_packages.sh $(DEMO_PACKAGES) $(TEST_PACKAGES)

venv: $(VENV)/.requirements-installed

# --no-compile: pip would byte-compile all of the venv's modules, most of
# which no command imports; Python compiles the ones it imports on first use.
$(VENV)/.requirements-installed: requirements.txt | deps
	@$(call timed,venv) bash -c 'test -x $(VENV_PYTHON) || $(PYTHON) -m venv $(VENV); \
	  $(VENV_PYTHON) -m pip install --quiet --disable-pip-version-check --no-compile -r requirements.txt'
	@touch $@

# A new build tree builds no tests (no GoogleTest needed); build-all turns them on.
$(BUILD)/CMakeCache.txt: | venv
	$(call timed,configure) cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
	  -DPython3_EXECUTABLE=$(abspath $(VENV_PYTHON))

# The FMUs only (the CMake target fmus: each shipped FMU, for both platforms, and the vehicle
# system of cmake/vehicle_system.cmake).
fmu: venv $(BUILD)/CMakeCache.txt
	$(call timed,build) cmake --build $(BUILD) -j $(JOBS) --target fmus

# Everything: the FMUs, the C++ unit tests and the test drivers (host and win64).
build-all: deps-test venv $(BUILD)/CMakeCache.txt
	@grep -q '^BUILD_TESTING:BOOL=ON$$' $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DBUILD_TESTING=ON
	$(call timed,build) cmake --build $(BUILD) -j $(JOBS)

# ------------------------------------------------------------------ the two commands
# make demo times each stage (cmake/stage_times.sh) and prints the table at
# the end; results/stage-times.md keeps it.
demo:
	@cmake/stage_times.sh start $(BUILD)/stage-times.tsv
	@$(MAKE) --no-print-directory demo-stages STAGE_LOG=$(BUILD)/stage-times.tsv
	@echo; cmake/stage_times.sh table $(BUILD)/stage-times.tsv results/stage-times.md

# The sweeps, the plan, the quiet cases and the vehicle example run before
# validate so that report.md includes their maps, tables and curves.
demo-stages: fmu
	$(call timed,harness table) $(VENV_PYTHON) -m harness table
	$(call timed,harness figures) $(VENV_PYTHON) -m harness figures
	$(call timed,harness sweep) $(VENV_PYTHON) -m harness sweep --start 18.5 --dest 15.5 --tip0 18.5 \
	  --vP=-2:0:9 --vB=-0.5:0.5:9 --out results/sweep
	$(call timed,harness plan) $(VENV_PYTHON) -m harness plan MOTB-PBM-3 --robustness --out results/plan
	$(call timed,harness quiet) $(VENV_PYTHON) -m harness quiet --out results
	$(call timed,harness sweep (ramps)) $(VENV_PYTHON) -m harness sweep --start 18.5 --dest 15.5 --tip0 18.5 \
	  --vP=-1.5 --vB=0 --shape linear,scurve,zv,zvd --start-ramp 2 --start-unit period --stop-ramp 0.2:3.0:15 \
	  --settle 2 --out results/ramp_sweep
	$(call timed,harness vehicle) $(VENV_PYTHON) -m harness vehicle --out results/vehicle
	$(call timed,harness validate) $(VENV_PYTHON) -m harness validate

# make test times each stage as make demo does; build/test-stage-times.md keeps the table.
test:
	@cmake/stage_times.sh start $(BUILD)/test-stage-times.tsv
	@$(MAKE) --no-print-directory test-stages STAGE_LOG=$(abspath $(BUILD)/test-stage-times.tsv)
	@echo; cmake/stage_times.sh table $(BUILD)/test-stage-times.tsv $(BUILD)/test-stage-times.md "make test"

test-stages: test-unit test-python test-sanitize

test-unit: build-all
	$(call timed,ctest) ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# pytest-xdist, one worker per job. --dist loadscope keeps each module on one
# worker, so that a module's fixtures (FMPy's builds of sources/, the Wine
# runs, the sweeps) run once. The modules go out in tests/conftest.py's order
# (--no-loadscope-reorder): those that compile sources/ first, so that no
# worker ends the run alone with one; conftest.py also serializes every cmake
# --build of build/ between the workers. A test that hangs fails after 15
# minutes with its stack instead of holding the run until CI's own limit (a
# run whose worker crashed once went on to that limit without a word).
test-python: build-all
	$(call timed,pytest) $(VENV_PYTHON) -m pytest -n $(JOBS) --dist loadscope --no-loadscope-reorder --timeout 900 tests

# The core and the wrapper under AddressSanitizer + UndefinedBehaviorSanitizer
# (clang, in build/clang): the core's unit tests (but the table's accuracy studies),
# the driver's 100 instance
# lives under LeakSanitizer, and each libFuzzer target for FUZZ_SECONDS. Only
# the programs ctest runs are built (the CMake target ctest_programs): no FMU
# archive, no win64, no program that only pytest runs. -O1 with line tables
# only, as the sanitizers' own documentation suggests: a cheaper build than
# -O2 -g, no slower a ctest, the reports' stacks as precise
# (docs/verification.md#what-make-test-costs).
$(CLANG_BUILD)/CMakeCache.txt: | deps-test venv
	CC=clang CXX=clang++ $(call timed,sanitizer configure) cmake -S . -B $(CLANG_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
	  -DTB_SANITIZE=ON -DTB_FUZZ=ON -DTB_FUZZ_SECONDS=$(FUZZ_SECONDS) -DTB_WIN64=OFF \
	  -DPython3_EXECUTABLE=$(abspath $(VENV_PYTHON))

sanitize-build: deps-test venv $(CLANG_BUILD)/CMakeCache.txt
	cmake -S . -B $(CLANG_BUILD) -DTB_FUZZ_SECONDS=$(FUZZ_SECONDS) >/dev/null
	$(call timed,sanitizer build) cmake --build $(CLANG_BUILD) -j $(JOBS) --target ctest_programs

test-sanitize: sanitize-build
	$(call timed,sanitizer ctest and fuzzers) ctest --test-dir $(CLANG_BUILD) --output-on-failure -j $(JOBS)
	@cat $(CLANG_BUILD)/tests/fuzz/*.summary 2>/dev/null || true

# The long campaign, the fuzzers only (ctest's label fuzz), two at a time:
# four targets cost about 2 x FUZZ_SECONDS of wall time. The inputs they find
# stay in build/clang/tests/fuzz/<target>.work/corpus; a finding's input goes
# into tests/fuzz/corpus with its fix (docs/verification.md#sanitizers-and-fuzzing).
fuzz: FUZZ_SECONDS = 300
fuzz: sanitize-build
	ctest --test-dir $(CLANG_BUILD) --output-on-failure -j $(JOBS) -L fuzz
	@cat $(CLANG_BUILD)/tests/fuzz/*.summary

# ------------------------------------------------------------------ benchmarks
# BASELINE_FMU=path: an FMU to compare with in the same run (today's FMU
# before a change): its numbers beside this one's in bench.md and docs/performance.md.
bench: fmu
	$(VENV_PYTHON) -m bench $(if $(BASELINE_FMU),--baseline $(BASELINE_FMU))

clean:
	rm -rf $(BUILD)
