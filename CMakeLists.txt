# TelescopicBeam: FMI 2.0 co-simulation FMU of a telescopic boom under a moving mass.
#
#   cmake -B build && cmake --build build     ->  build/TelescopicBeam.fmu
#
# The FMU holds binaries/linux64 (this build), binaries/win64 (a second build
# tree, build/win64, of this same project with the MinGW-w64 toolchain
# cmake/mingw-w64-x86_64.cmake, driven from here), sources/ and documentation/.
#
# Options:
#   -DTB_WIN64=OFF           no binaries/win64 (no MinGW-w64 needed)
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

# ---------------------------------------------------------------- value references
set(TB_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
set(TB_VALUE_REFS "${TB_GENERATED_DIR}/value_refs.h")
# The Integer variables' ranges for the core (n_modes' sizes its arrays), beside
# its copy of hidden_symbols.h.
set(TB_XML_RANGES "${CMAKE_BINARY_DIR}/core_include/xml_ranges.h")
add_custom_command(
  OUTPUT "${TB_VALUE_REFS}" "${TB_XML_RANGES}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
          "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB_VALUE_REFS}" --ranges "${TB_XML_RANGES}"
  DEPENDS "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
  COMMENT "Generating value_refs.h from modelDescription.xml"
  VERBATIM)
add_custom_target(tb_value_refs DEPENDS "${TB_VALUE_REFS}" "${TB_XML_RANGES}")

# ---------------------------------------------------------------- physics core
# The boom is a model folder as the others (fmu_src/telescopic_beam: core/,
# model.cpp) over the shared wrapper;
# its interface is the top-level modelDescription.xml.
set(TB_MODEL_DIR "${CMAKE_SOURCE_DIR}/fmu_src/telescopic_beam")
file(GLOB TB_CORE_SOURCES CONFIGURE_DEPENDS "${TB_MODEL_DIR}/core/*.cpp")
add_library(tb_core STATIC ${TB_CORE_SOURCES})
# The wrapper's hidden_symbols.h is copied beside the core, so that no other
# header of the wrapper is on the core's include path.
configure_file("${CMAKE_SOURCE_DIR}/fmu_src/fmi/hidden_symbols.h" "${CMAKE_BINARY_DIR}/core_include/hidden_symbols.h"
               COPYONLY)
target_include_directories(tb_core PUBLIC "${TB_MODEL_DIR}/core" "${CMAKE_BINARY_DIR}/core_include")
target_link_libraries(tb_core PUBLIC Eigen3::Eigen)
add_dependencies(tb_core tb_value_refs)
tb_strict(tb_core)

# ---------------------------------------------------------------- FMI wrapper + adapter
# An object library, so the shared library, the fuzz targets and anything else
# link the very same objects (and fmi2* stay exportable: they come from objects,
# not from an archive that --exclude-libs hides).
file(GLOB TB_FMI_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp" "${CMAKE_SOURCE_DIR}/fmu_src/fmi2/*.cpp")
set(TB_MODEL_SOURCES "${TB_MODEL_DIR}/model.cpp")
add_library(tb_fmi OBJECT ${TB_FMI_SOURCES} ${TB_MODEL_SOURCES} "${TB_VALUE_REFS}")
add_dependencies(tb_fmi tb_value_refs)
target_include_directories(tb_fmi PUBLIC "${TB_MODEL_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TB_GENERATED_DIR}")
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
include(cmake/fmi3.cmake)  # the FMI 3.0 FMU, in both trees
# ---------------------------------------------------------------- further models over the same wrapper
include(cmake/tb_add_fmu.cmake)
tb_add_fmu(NAME TruckChassis FOLDER fmu_src/truck_chassis DOCS docs/model.md docs/vehicle.md)  # the truck
tb_add_fmu(NAME DriveProfile FOLDER fmu_src/drive_profile DOCS docs/model.md docs/vehicle.md)  # the SSP's drives
include(cmake/vehicle_system.cmake)  # InspectionVehicle.ssp and its container FMU
if(TB_WIN64_TREE)
  # fmi2Functions.h marks the fmi2* functions __declspec(dllexport) on Windows:
  # they are the DLL's only exports (no automatic export of anything else).
  # -static links libstdc++, libgcc and winpthread in, so the DLL imports
  # only from KERNEL32 and the C runtime, which every Windows has; -s leaves
  # out the symbol table of all that (2 MB).
  target_link_options(TelescopicBeam PRIVATE -static -s "-Wl,--exclude-all-symbols")
  if(BUILD_TESTING)
    add_subdirectory(tests/driver)  # the win64 test program, run under Wine
  endif()
  return()
endif()
set(TB_EXPORTS_MAP "${CMAKE_SOURCE_DIR}/fmu_src/fmi2/exports.map")
set_property(TARGET TelescopicBeam APPEND PROPERTY LINK_DEPENDS "${TB_EXPORTS_MAP}")
# Only fmi2* leave the library (version script; libstdc++, libgcc and tb_core
# symbols hidden by --exclude-libs), and the C++ runtime is linked in so that
# the FMU loads in any host whatever its own libstdc++.
target_link_options(TelescopicBeam PRIVATE
  "-Wl,--version-script=${TB_EXPORTS_MAP}" "-Wl,--exclude-libs,ALL")
if(NOT TB_SANITIZE AND NOT TB_FUZZ)
  # The sanitizer runtimes live in the host executable, so a sanitized library
  # has undefined references by design and keeps the shared C++ runtime.
  # The shipped library is stripped (-s: no .symtab of the runtime linked in,
  # 2 MB of it); its dynamic symbol table, the fmi2* exports, stays. The
  # sanitizer and fuzz builds keep their symbols for the stack traces.
  target_link_options(TelescopicBeam PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined" -s)
endif()

# ---------------------------------------------------------------- binaries/win64
# A second build tree of this project with the MinGW-w64 toolchain, built
# with the FMU: the DLL and the win64 test program (tests/driver).
set(TB_WIN64_DIR "${CMAKE_BINARY_DIR}/win64")
set(TB_WIN64_DLL "${TB_WIN64_DIR}/TelescopicBeam.dll")
set(TB_WIN64_HISTORY "${TB_WIN64_DIR}/tests/driver/fmu_history.exe")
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
      "-DEigen3_DIR=${Eigen3_DIR}"
      # The win64 test program only when this tree builds its tests too.
      "-DBUILD_TESTING=${BUILD_TESTING}"
    # Its own make decides what is out of date, as for any source change here.
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${TB_WIN64_DLL}" "${TB_WIN64_HISTORY}" ${TB3_WIN64_DLL} "${TB_WIN64_DIR}/tests/driver/fmu3_history.exe"
                     ${_model_dlls})
  set(TB_FMU_WIN64 --binary "win64=${TB_WIN64_DLL}")
  set(TB_WIN64_DEPENDS "${TB_WIN64_DLL}")
  set(TB_PLATFORMS --platform linux64 --platform win64)
else()
  set(TB_FMU_WIN64)
  set(TB_WIN64_DEPENDS)
  set(TB_PLATFORMS --platform linux64)
endif()

# ---------------------------------------------------------------- documentation
# documentation/index.html from modelDescription.xml, and the licences: the
# project's, and Eigen's (its headers are in sources/ and compiled into every
# binary), taken from where the Eigen package installs its copyright.
set(TB_DOC_DIR "${CMAKE_BINARY_DIR}/documentation")
set(TB_DOC_INDEX "${TB_DOC_DIR}/index.html")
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
set(TB_DOC_LICENSES "${TB_DOC_DIR}/licenses/LICENSE.txt" "${TB_DOC_DIR}/licenses/Eigen-copyright.txt")
# docs/model.md travels as documentation/model.md: the comments in sources/ cite
# it as docs/model.md#<anchor>, and index.html links to it.
set(TB_DOC_MODEL "${TB_DOC_DIR}/model.md")
add_custom_command(
  OUTPUT "${TB_DOC_INDEX}" ${TB_DOC_LICENSES} "${TB_DOC_MODEL}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
          "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB_DOC_INDEX}" ${TB_PLATFORMS}
          --eigen-version "${Eigen3_VERSION}"
  COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/LICENSE" "${TB_DOC_DIR}/licenses/LICENSE.txt"
  COMMAND "${CMAKE_COMMAND}" -E copy "${TB_EIGEN_LICENSE}" "${TB_DOC_DIR}/licenses/Eigen-copyright.txt"
  COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/docs/model.md" "${TB_DOC_MODEL}"
  DEPENDS "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
          "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py" "${CMAKE_SOURCE_DIR}/LICENSE" "${TB_EIGEN_LICENSE}"
          "${CMAKE_SOURCE_DIR}/docs/model.md"
  COMMENT "Generating documentation/index.html from modelDescription.xml"
  VERBATIM)

# ---------------------------------------------------------------- the FMU archive
# pack_fmu.py checks that <SourceFiles> lists exactly the .cpp files compiled
# here, lays sources/ out flat and writes the zip under a temporary name, so a
# failed build never leaves a half-written FMU behind for the tests or the harness.
set(TB_FMU "${CMAKE_BINARY_DIR}/TelescopicBeam.fmu")
set(TB_COMPILED_SOURCES ${TB_FMI_SOURCES} ${TB_MODEL_SOURCES} ${TB_CORE_SOURCES})
file(GLOB TB_SOURCE_HEADERS CONFIGURE_DEPENDS
  "${TB_MODEL_DIR}/*.h" "${TB_MODEL_DIR}/core/*.h" "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.h")
set(_compiled_args)
foreach(_f IN LISTS TB_COMPILED_SOURCES)
  list(APPEND _compiled_args --compiled "${_f}")
endforeach()
add_custom_command(
  OUTPUT "${TB_FMU}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
          --model-description "${CMAKE_SOURCE_DIR}/modelDescription.xml" --out "${TB_FMU}"
          --binary "linux64=$<TARGET_FILE:TelescopicBeam>" ${TB_FMU_WIN64}
          ${_compiled_args} --header "${TB_VALUE_REFS}" --header "${TB_XML_RANGES}" --eigen "${TB_EIGEN_INCLUDE_DIR}"
          --documentation "${TB_DOC_DIR}"
  DEPENDS TelescopicBeam "${CMAKE_SOURCE_DIR}/modelDescription.xml"
          "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py" "${TB_VALUE_REFS}" "${TB_XML_RANGES}" "${TB_DOC_INDEX}" ${TB_DOC_LICENSES} "${TB_DOC_MODEL}"
          ${TB_COMPILED_SOURCES} ${TB_SOURCE_HEADERS} ${TB_WIN64_DEPENDS}
  COMMENT "Packaging TelescopicBeam.fmu"
  VERBATIM)
add_custom_target(fmu ALL DEPENDS "${TB_FMU}")
if(TB_WIN64)
  add_dependencies(fmu win64)
endif()
# Every FMU the project ships, and nothing else (no tests, no test drivers):
# what make fmu and make demo build. Each FMU target adds itself here with
# one line, add_dependencies(fmus <its target>).
add_custom_target(fmus)
add_dependencies(fmus fmu)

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
