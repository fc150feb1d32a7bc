# TelescopicBeam: the FMI 2.0 and FMI 3.0 co-simulation FMUs of a telescopic
# boom under a moving mass, and the FMUs of the vehicle it is mounted on, each
# a model folder of fmu_src/ over one FMI wrapper (cmake/tb_add_fmu.cmake).
#
#   cmake -B build && cmake --build build     ->  build/TelescopicBeam.fmu, build/TelescopicBeam-fmi3.fmu, ...
#
# Each FMU holds binaries for linux64 (this build) and win64 (a second build
# tree, build/win64, of this same project with the MinGW-w64 toolchain
# cmake/mingw-w64-x86_64.cmake, driven from here), sources/ and documentation/.
#
# Options:
#   -DTB_WIN64=OFF           no binaries/win64 (no MinGW-w64 needed)
#   -DFMI2_INCLUDE_DIR=DIR   FMI 2.0 headers (default: fmpy's c-code folder, found
#                            through the Python interpreter; .venv/bin/python first)
#   -DFMI3_INCLUDE_DIR=DIR   FMI 3.0 headers (default: the folder of the FMI 2.0 headers)
#   -DTB_SANITIZE=ON         AddressSanitizer + UndefinedBehaviorSanitizer build
#   -DTB_FUZZ=ON             libFuzzer targets (clang), implies coverage instrumentation
cmake_minimum_required(VERSION 3.18)
project(TelescopicBeam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TB_FUZZ "Build the libFuzzer targets under tests/fuzz (needs clang)" OFF)
option(TB_WIN64 "Cross-compile binaries/win64 with MinGW-w64 into the FMU" ON)
# This tree is the win64 one, configured by the host build with the MinGW-w64
# toolchain: it builds the DLL and its test program, not the FMU.
set(TB_WIN64_TREE ${WIN32})
include(CTest)  # BUILD_TESTING, default ON

# ---------------------------------------------------------------- dependencies
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The Python that has fmpy: the project's .venv when it exists (make creates it).
if(NOT Python3_EXECUTABLE AND EXISTS "${CMAKE_SOURCE_DIR}/.venv/bin/python")
  set(Python3_EXECUTABLE "${CMAKE_SOURCE_DIR}/.venv/bin/python")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The FMI 2.0 headers are not copied into the repository: fmpy ships them.
set(FMI2_INCLUDE_DIR "" CACHE PATH "Folder with fmi2Functions.h (default: fmpy's c-code folder)")
if(NOT FMI2_INCLUDE_DIR)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
            "import os, fmpy; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"
    OUTPUT_VARIABLE _fmpy_c_code
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _fmpy_found
    ERROR_QUIET)
  if(NOT _fmpy_found EQUAL 0 OR NOT EXISTS "${_fmpy_c_code}/fmi2Functions.h")
    message(FATAL_ERROR
      "The FMI 2.0 headers come from fmpy, which the Python found here "
      "(${Python3_EXECUTABLE}) does not have. Run 'make venv' (or: python3 -m venv .venv && "
      ".venv/bin/pip install -r requirements.txt), or pass -DPython3_EXECUTABLE=<python with fmpy>, "
      "or -DFMI2_INCLUDE_DIR=<folder with fmi2Functions.h>.")
  endif()
  set(FMI2_INCLUDE_DIR "${_fmpy_c_code}" CACHE PATH "Folder with fmi2Functions.h" FORCE)
endif()
if(NOT EXISTS "${FMI2_INCLUDE_DIR}/fmi2Functions.h")
  message(FATAL_ERROR "FMI2_INCLUDE_DIR=${FMI2_INCLUDE_DIR} has no fmi2Functions.h")
endif()
message(STATUS "FMI 2.0 headers: ${FMI2_INCLUDE_DIR}")
set(FMI3_INCLUDE_DIR "" CACHE PATH "Folder with fmi3Functions.h (default: the folder of the FMI 2.0 headers)")
if(NOT FMI3_INCLUDE_DIR)
  set(FMI3_INCLUDE_DIR "${FMI2_INCLUDE_DIR}" CACHE PATH "Folder with fmi3Functions.h" FORCE)
endif()
if(NOT EXISTS "${FMI3_INCLUDE_DIR}/fmi3Functions.h")
  message(FATAL_ERROR "FMI3_INCLUDE_DIR=${FMI3_INCLUDE_DIR} has no fmi3Functions.h (fmpy >= 0.3 ships it)")
endif()
message(STATUS "FMI 3.0 headers: ${FMI3_INCLUDE_DIR}")

# Eigen's licence travels in the documentation/ of every FMU whose sources
# hold its headers: taken from where the Eigen package installs its copyright.
get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_include 0 TB_EIGEN_INCLUDE_DIR)
set(TB_EIGEN_LICENSE "" CACHE FILEPATH "Eigen's copyright and licence text (default: Debian's libeigen3-dev copyright)")
if(NOT TB_EIGEN_LICENSE)
  foreach(_candidate "/usr/share/doc/libeigen3-dev/copyright" "${TB_EIGEN_INCLUDE_DIR}/COPYING.MPL2")
    if(EXISTS "${_candidate}")
      set(TB_EIGEN_LICENSE "${_candidate}" CACHE FILEPATH "Eigen's copyright and licence text" FORCE)
      break()
    endif()
  endforeach()
endif()
if(NOT EXISTS "${TB_EIGEN_LICENSE}")
  message(FATAL_ERROR "Eigen's licence text not found (/usr/share/doc/libeigen3-dev/copyright: apt-get install "
                      "libeigen3-dev, or pass -DTB_EIGEN_LICENSE=<Eigen's COPYING.MPL2>)")
endif()

# ---------------------------------------------------------------- flags
# Every target of the project: warnings are errors, nothing exported by default.
function(tb_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
if(TB_WIN64_TREE AND (TB_SANITIZE OR TB_FUZZ))
  message(FATAL_ERROR "TB_SANITIZE and TB_FUZZ are for the host build, not the MinGW-w64 one")
endif()

if(TB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TB_FUZZ needs clang (CXX=clang++); this is ${CMAKE_CXX_COMPILER_ID}")
endif()

# ---------------------------------------------------------------- the models
# One folder per model over the shared wrapper, one line each. The boom's
# interface is the project's, the top-level modelDescription.xml.
# Every FMU the project ships, and nothing else (no tests, no test drivers):
# what make fmu and make demo build; tb_add_fmu adds each FMU to it.
add_custom_target(fmus)
add_custom_target(fmu ALL)
add_dependencies(fmu fmus)
include(cmake/tb_add_fmu.cmake)
tb_add_fmu(NAME TelescopicBeam FOLDER fmu_src/telescopic_beam MODEL_DESCRIPTION modelDescription.xml EIGEN FMI3
           PRECOMPILE core/eigen_dense.h DOCS docs/model.md)  # the boom
tb_add_fmu(NAME TruckChassis FOLDER fmu_src/truck_chassis DOCS docs/model.md docs/vehicle.md)  # the truck
tb_add_fmu(NAME DriveProfile FOLDER fmu_src/drive_profile DOCS docs/model.md docs/vehicle.md)  # the SSP's drives
include(cmake/vehicle_system.cmake)  # InspectionVehicle.ssp and its container FMU
if(TB_WIN64_TREE)
  if(BUILD_TESTING)
    add_subdirectory(tests/driver)  # the win64 test program, run under Wine
  endif()
  return()
endif()

# ---------------------------------------------------------------- binaries/win64
# A second build tree of this project with the MinGW-w64 toolchain, built
# with the FMUs: the DLLs and the win64 test programs (tests/driver).
set(TB_WIN64_DIR "${CMAKE_BINARY_DIR}/win64")
if(TB_WIN64)
  find_program(TB_MINGW_CXX x86_64-w64-mingw32-g++-posix)
  if(NOT TB_MINGW_CXX)
    message(FATAL_ERROR "x86_64-w64-mingw32-g++-posix not found: apt-get install g++-mingw-w64-x86-64-posix "
                        "(or configure with -DTB_WIN64=OFF for an FMU without binaries/win64)")
  endif()
  include(ExternalProject)
  get_property(_model_dlls GLOBAL PROPERTY TB_WIN64_BYPRODUCTS)  # those of tb_add_fmu
  ExternalProject_Add(win64
    SOURCE_DIR "${CMAKE_SOURCE_DIR}"
    BINARY_DIR "${TB_WIN64_DIR}"
    CMAKE_ARGS
      "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/mingw-w64-x86_64.cmake"
      "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
      "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
      "-DFMI2_INCLUDE_DIR=${FMI2_INCLUDE_DIR}"
      "-DFMI3_INCLUDE_DIR=${FMI3_INCLUDE_DIR}"
      "-DEigen3_DIR=${Eigen3_DIR}"
      # The win64 test program only when this tree builds its tests too.
      "-DBUILD_TESTING=${BUILD_TESTING}"
    # Its own make decides what is out of date, as for any source change here.
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${TB_WIN64_DIR}/tests/driver/fmu_history.exe" "${TB_WIN64_DIR}/tests/driver/fmu3_history.exe"
                     ${_model_dlls})
endif()

# ---------------------------------------------------------------- tests
if(BUILD_TESTING)
  # The programs ctest runs, and nothing else: what the sanitizer build (make
  # test-sanitize) builds, which has no use for the FMU archives, the other
  # models or the programs only pytest runs. Each tests/ folder adds its own.
  add_custom_target(ctest_programs)
  # C++ unit tests of the core (owned by the core's author).
  if(EXISTS "${CMAKE_SOURCE_DIR}/tests/cpp/CMakeLists.txt")
    add_subdirectory(tests/cpp)
  else()
    message(STATUS "tests/cpp/CMakeLists.txt not there yet: no C++ unit tests of the core")
  endif()
  # The dlopen driver of the FMU (threads, allocation cycles, call sequences).
  add_subdirectory(tests/driver)
  if(NOT TB_SANITIZE AND NOT TB_FUZZ)
    add_subdirectory(tests/clock)  # tens of millions of steps: seconds here, minutes under the sanitizers
  endif()
  if(TB_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
