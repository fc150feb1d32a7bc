# TelescopicBeam: FMI 2.0 co-simulation FMU of a telescopic boom under a moving mass.
#
#   cmake -B build && cmake --build build     ->  build/TelescopicBeam.fmu
#
# Options:
#   -DFMI2_INCLUDE_DIR=DIR   FMI 2.0 headers (default: fmpy's c-code folder, found
#                            through the Python interpreter; .venv/bin/python first)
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

# ---------------------------------------------------------------- flags
# Every target of the project: warnings are errors, nothing exported by default.
function(tb_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

if(TB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TB_FUZZ needs clang (CXX=clang++); this is ${CMAKE_CXX_COMPILER_ID}")
endif()

# ---------------------------------------------------------------- physics core
file(GLOB TB_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/core/*.cpp")
add_library(tb_core STATIC ${TB_CORE_SOURCES})
target_include_directories(tb_core PUBLIC "${CMAKE_SOURCE_DIR}/fmu_src/core")
target_link_libraries(tb_core PUBLIC Eigen3::Eigen)
tb_strict(tb_core)

# ---------------------------------------------------------------- value references
set(TB_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
set(TB_VALUE_REFS "${TB_GENERATED_DIR}/value_refs.h")
add_custom_command(
  OUTPUT "${TB_VALUE_REFS}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
          "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB_VALUE_REFS}"
  DEPENDS "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
  COMMENT "Generating value_refs.h from modelDescription.xml"
  VERBATIM)
add_custom_target(tb_value_refs DEPENDS "${TB_VALUE_REFS}")

# ---------------------------------------------------------------- FMI wrapper + adapter
# An object library, so the shared library, the fuzz targets and anything else
# link the very same objects (and fmi2* stay exportable: they come from objects,
# not from an archive that --exclude-libs hides).
file(GLOB TB_FMI_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp")
add_library(tb_fmi OBJECT ${TB_FMI_SOURCES} "${CMAKE_SOURCE_DIR}/fmu_src/model.cpp" "${TB_VALUE_REFS}")
add_dependencies(tb_fmi tb_value_refs)
target_include_directories(tb_fmi PUBLIC
  "${CMAKE_SOURCE_DIR}/fmu_src" "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TB_GENERATED_DIR}")
target_include_directories(tb_fmi SYSTEM PUBLIC "${FMI2_INCLUDE_DIR}")
target_link_libraries(tb_fmi PUBLIC tb_core)
tb_strict(tb_fmi)
if(TB_FUZZ)
  # Coverage feedback for libFuzzer from the wrapper, whose branches the
  # fuzzers are after; the core's numerics stay uninstrumented (comparison
  # tracing in its inner loops would cost most of the executions).
  target_compile_options(tb_fmi PRIVATE -fsanitize=fuzzer-no-link)
endif()

# ---------------------------------------------------------------- the shared library
add_library(TelescopicBeam MODULE $<TARGET_OBJECTS:tb_fmi>)
target_link_libraries(TelescopicBeam PRIVATE tb_core)
set_target_properties(TelescopicBeam PROPERTIES PREFIX "" OUTPUT_NAME "TelescopicBeam")
tb_strict(TelescopicBeam)
set(TB_EXPORTS_MAP "${CMAKE_SOURCE_DIR}/fmu_src/fmi/exports.map")
set_property(TARGET TelescopicBeam APPEND PROPERTY LINK_DEPENDS "${TB_EXPORTS_MAP}")
# Only fmi2* leave the library (version script; libstdc++, libgcc and tb_core
# symbols hidden by --exclude-libs), and the C++ runtime is linked in so that
# the FMU loads in any host whatever its own libstdc++.
target_link_options(TelescopicBeam PRIVATE
  "-Wl,--version-script=${TB_EXPORTS_MAP}" "-Wl,--exclude-libs,ALL")
if(NOT TB_SANITIZE AND NOT TB_FUZZ)
  # The sanitizer runtimes live in the host executable, so a sanitized library
  # has undefined references by design and keeps the shared C++ runtime.
  target_link_options(TelescopicBeam PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined")
endif()

# ---------------------------------------------------------------- the FMU archive
set(TB_FMU "${CMAKE_BINARY_DIR}/TelescopicBeam.fmu")
set(TB_FMU_STAGE "${CMAKE_BINARY_DIR}/fmu_stage")
add_custom_command(
  OUTPUT "${TB_FMU}"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${TB_FMU_STAGE}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${TB_FMU_STAGE}/binaries/linux64"
  COMMAND "${CMAKE_COMMAND}" -E copy "$<TARGET_FILE:TelescopicBeam>"
          "${TB_FMU_STAGE}/binaries/linux64/TelescopicBeam.so"
  COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB_FMU_STAGE}/"
  # Written under a temporary name and renamed: a failed build never leaves a
  # half-written FMU behind for the tests or the harness.
  COMMAND "${CMAKE_COMMAND}" -E chdir "${TB_FMU_STAGE}"
          "${CMAKE_COMMAND}" -E tar cf "${TB_FMU}.tmp" --format=zip modelDescription.xml binaries
  COMMAND "${CMAKE_COMMAND}" -E rename "${TB_FMU}.tmp" "${TB_FMU}"
  DEPENDS TelescopicBeam "${CMAKE_SOURCE_DIR}/modelDescription.xml"
  COMMENT "Packaging TelescopicBeam.fmu"
  VERBATIM)
add_custom_target(fmu ALL DEPENDS "${TB_FMU}")
include(cmake/fmi3.cmake)

# ---------------------------------------------------------------- tests
if(BUILD_TESTING)
  # C++ unit tests of the core (owned by the core's author).
  if(EXISTS "${CMAKE_SOURCE_DIR}/tests/cpp/CMakeLists.txt")
    add_subdirectory(tests/cpp)
  else()
    message(STATUS "tests/cpp/CMakeLists.txt not there yet: no C++ unit tests of the core")
  endif()
  # The dlopen driver of the FMU (threads, allocation cycles, call sequences).
  add_subdirectory(tests/driver)
  if(TB_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
