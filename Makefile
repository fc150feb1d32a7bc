# TelescopicBeam: the two commands of the README, each doing its own set-up on
# a fresh Debian machine (as root): Debian packages, .venv, the FMU build.
#
#   make fmu     build/TelescopicBeam.fmu: linux64 + win64 binaries, sources/, documentation/
#   make demo    build the FMU, run the paper's Table 1, figures, sweeps, a plan and validation (results/)
#   make test    C++ unit tests (ctest), pytest, then the ASan/UBSan build and the fuzzers
#   make bench   benchmarks: results/bench.md, a row appended to bench/history.csv,
#                its table rendered into docs/performance.md
#
# Variables: PYTHON (interpreter for .venv, default python3), JOBS,
# FUZZ_SECONDS (per fuzz target, default 30).

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c

PYTHON ?= python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
FUZZ_SECONDS ?= 30

VENV := .venv
VENV_PYTHON := $(VENV)/bin/python
BUILD := build
CLANG_BUILD := $(BUILD)/clang
FMU := $(BUILD)/TelescopicBeam.fmu

# What the build and the tests need from Debian: clang and its runtime for the
# sanitizer and libFuzzer build; MinGW-w64 (posix threads, see
# cmake/mingw-w64-x86_64.cmake) and its binutils for binaries/win64, and Wine
# to run the win64 test program.
APT_PACKAGES := cmake make g++ libeigen3-dev googletest libgtest-dev python3-venv binutils \
                clang libclang-rt-14-dev \
                g++-mingw-w64-x86-64-posix binutils-mingw-w64-x86-64 wine64

.PHONY: all demo test bench deps venv fmu test-unit test-python test-sanitize clean

all: fmu

# ------------------------------------------------------------------ set-up
deps:
	@missing=""; \
	for p in $(APT_PACKAGES); do dpkg -s "$$p" >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" -ne 0 ]; then \
	    echo "make: missing Debian packages:$$missing (run make as root, or apt-get install them)" >&2; exit 1; \
	  fi; \
	  echo "Installing Debian packages:$$missing"; \
	  apt-get update; \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	fi

venv: $(VENV)/.requirements-installed

$(VENV)/.requirements-installed: requirements.txt | deps
	@test -x $(VENV_PYTHON) || $(PYTHON) -m venv $(VENV)
	$(VENV_PYTHON) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	@touch $@

$(BUILD)/CMakeCache.txt: | venv
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=$(abspath $(VENV_PYTHON))

fmu: venv $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# ------------------------------------------------------------------ the two commands
# The sweeps, the plan, the quiet cases and the vehicle example run before
# validate so that report.md includes their maps, tables and curves.
demo: fmu
	$(VENV_PYTHON) -m harness table
	$(VENV_PYTHON) -m harness figures
	$(VENV_PYTHON) -m harness sweep --start 18.5 --dest 15.5 --tip0 18.5 --vP=-2:0:9 --vB=-0.5:0.5:9 --out results/sweep
	$(VENV_PYTHON) -m harness plan MOTB-PBM-3 --robustness --out results/plan
	$(VENV_PYTHON) -m harness quiet --out results
	$(VENV_PYTHON) -m harness sweep --start 18.5 --dest 15.5 --tip0 18.5 --vP=-1.5 --vB=0 \
	  --shape linear,scurve,zv,zvd --start-ramp 2 --start-unit period --stop-ramp 0.2:3.0:15 --settle 2 \
	  --out results/ramp_sweep
	$(VENV_PYTHON) -m harness vehicle --out results/vehicle
	$(VENV_PYTHON) -m harness validate

test: test-unit test-python test-sanitize

test-unit: fmu
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

test-python: fmu
	$(VENV_PYTHON) -m pytest tests

# The core and the wrapper under AddressSanitizer + UndefinedBehaviorSanitizer
# (clang, in build/clang): the core's unit tests, the driver's 1000 instance
# lives under LeakSanitizer, and each libFuzzer target for FUZZ_SECONDS.
$(CLANG_BUILD)/CMakeCache.txt: | venv
	CC=clang CXX=clang++ cmake -S . -B $(CLANG_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DTB_SANITIZE=ON -DTB_FUZZ=ON -DTB_FUZZ_SECONDS=$(FUZZ_SECONDS) -DTB_WIN64=OFF \
	  -DPython3_EXECUTABLE=$(abspath $(VENV_PYTHON))

test-sanitize: venv $(CLANG_BUILD)/CMakeCache.txt
	cmake -S . -B $(CLANG_BUILD) -DTB_FUZZ_SECONDS=$(FUZZ_SECONDS) >/dev/null
	cmake --build $(CLANG_BUILD) -j $(JOBS)
	ctest --test-dir $(CLANG_BUILD) --output-on-failure -j $(JOBS)
	@cat $(CLANG_BUILD)/tests/fuzz/*.summary 2>/dev/null || true

# ------------------------------------------------------------------ benchmarks
bench: fmu
	$(VENV_PYTHON) -m bench

clean:
	rm -rf $(BUILD)
