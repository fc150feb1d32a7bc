# The FMI 3.0 co-simulation FMU (build/TelescopicBeam-fmi3.fmu): the same core
# and adapter as the FMI 2.0 FMU, the shared wrapper of fmu_src/fmi, the FMI
# 3.0 entry points of fmu_src/fmi3. Included from the top-level CMakeLists.txt
# after the FMI 2.0 targets (it uses tb_core, tb_strict, TB_GENERATED_DIR).
#
#   -DFMI3_INCLUDE_DIR=DIR   FMI 3.0 headers (default: fmpy's c-code folder, as for FMI 2.0)

set(FMI3_INCLUDE_DIR "" CACHE PATH "Folder with fmi3Functions.h (default: the folder of the FMI 2.0 headers)")
if(NOT FMI3_INCLUDE_DIR)
  set(FMI3_INCLUDE_DIR "${FMI2_INCLUDE_DIR}" CACHE PATH "Folder with fmi3Functions.h" FORCE)
endif()
if(NOT EXISTS "${FMI3_INCLUDE_DIR}/fmi3Functions.h")
  message(FATAL_ERROR "FMI3_INCLUDE_DIR=${FMI3_INCLUDE_DIR} has no fmi3Functions.h (fmpy >= 0.3 ships it)")
endif()
message(STATUS "FMI 3.0 headers: ${FMI3_INCLUDE_DIR}")

# ---------------------------------------------------------------- generated from the FMI 2.0 modelDescription.xml
set(TB3_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated3")
set(TB3_MODEL_DESCRIPTION "${TB3_GENERATED_DIR}/modelDescription.xml")
set(TB3_VALUE_REFS "${TB3_GENERATED_DIR}/value_refs.h")
add_custom_command(
  OUTPUT "${TB3_MODEL_DESCRIPTION}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py"
          "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB3_MODEL_DESCRIPTION}"
  DEPENDS "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py"
  COMMENT "Generating the FMI 3.0 modelDescription.xml from the FMI 2.0 one"
  VERBATIM)
add_custom_command(
  OUTPUT "${TB3_VALUE_REFS}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
          "${TB3_MODEL_DESCRIPTION}" "${TB3_VALUE_REFS}"
  DEPENDS "${TB3_MODEL_DESCRIPTION}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
  COMMENT "Generating the FMI 3.0 value_refs.h"
  VERBATIM)
add_custom_target(tb3_value_refs DEPENDS "${TB3_VALUE_REFS}")

# ---------------------------------------------------------------- wrapper + adapter
# The shared wrapper sources, without the FMI 2.0-only ones (fmi2_*.cpp).
file(GLOB TB3_SHARED_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp")
list(FILTER TB3_SHARED_SOURCES EXCLUDE REGEX "/fmi2_[^/]*\\.cpp$")
file(GLOB TB3_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/*.cpp")
add_library(tb_fmi3 OBJECT ${TB3_SHARED_SOURCES} ${TB3_SOURCES} "${CMAKE_SOURCE_DIR}/fmu_src/model.cpp"
            "${TB3_VALUE_REFS}")
add_dependencies(tb_fmi3 tb3_value_refs)
# generated3 first: the shared sources see the FMI 3.0 variable table.
target_include_directories(tb_fmi3 PUBLIC
  "${TB3_GENERATED_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src" "${CMAKE_SOURCE_DIR}/fmu_src/fmi"
  "${CMAKE_SOURCE_DIR}/fmu_src/fmi3")
target_include_directories(tb_fmi3 SYSTEM PUBLIC "${FMI3_INCLUDE_DIR}")
target_link_libraries(tb_fmi3 PUBLIC tb_core)
tb_strict(tb_fmi3)

# ---------------------------------------------------------------- the shared library
add_library(TelescopicBeam3 MODULE $<TARGET_OBJECTS:tb_fmi3>)
target_link_libraries(TelescopicBeam3 PRIVATE tb_core)
# The binary of an FMU is named after its modelIdentifier: TelescopicBeam.so, in a folder of its own.
set_target_properties(TelescopicBeam3 PROPERTIES PREFIX "" OUTPUT_NAME "TelescopicBeam"
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fmi3")
tb_strict(TelescopicBeam3)
set(TB3_EXPORTS_MAP "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/exports.map")
set_property(TARGET TelescopicBeam3 APPEND PROPERTY LINK_DEPENDS "${TB3_EXPORTS_MAP}")
target_link_options(TelescopicBeam3 PRIVATE "-Wl,--version-script=${TB3_EXPORTS_MAP}" "-Wl,--exclude-libs,ALL")
if(NOT TB_SANITIZE AND NOT TB_FUZZ)
  target_link_options(TelescopicBeam3 PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined")
endif()

# ---------------------------------------------------------------- the FMU archive
set(TB3_FMU "${CMAKE_BINARY_DIR}/TelescopicBeam-fmi3.fmu")
set(TB3_FMU_STAGE "${CMAKE_BINARY_DIR}/fmu3_stage")
add_custom_command(
  OUTPUT "${TB3_FMU}"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${TB3_FMU_STAGE}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${TB3_FMU_STAGE}/binaries/x86_64-linux"
  COMMAND "${CMAKE_COMMAND}" -E copy "$<TARGET_FILE:TelescopicBeam3>"
          "${TB3_FMU_STAGE}/binaries/x86_64-linux/TelescopicBeam.so"
  COMMAND "${CMAKE_COMMAND}" -E copy "${TB3_MODEL_DESCRIPTION}" "${TB3_FMU_STAGE}/"
  # Temporary name, then rename: never a half-written FMU.
  COMMAND "${CMAKE_COMMAND}" -E chdir "${TB3_FMU_STAGE}"
          "${CMAKE_COMMAND}" -E tar cf "${TB3_FMU}.tmp" --format=zip modelDescription.xml binaries
  COMMAND "${CMAKE_COMMAND}" -E rename "${TB3_FMU}.tmp" "${TB3_FMU}"
  DEPENDS TelescopicBeam3 "${TB3_MODEL_DESCRIPTION}"
  COMMENT "Packaging TelescopicBeam-fmi3.fmu"
  VERBATIM)
add_custom_target(fmu3 ALL DEPENDS "${TB3_FMU}")
add_dependencies(fmu fmu3)
