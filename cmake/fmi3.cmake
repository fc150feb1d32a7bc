# The FMI 3.0 co-simulation FMU (build/TelescopicBeam-fmi3.fmu): the same core
# and adapter as the FMI 2.0 FMU, the shared wrapper of fmu_src/fmi, the FMI
# 3.0 entry points of fmu_src/fmi3. Included from the top-level CMakeLists.txt
# right after the FMI 2.0 library (it uses tb_core, tb_strict), in both build
# trees: the win64 tree builds the DLL only, the host tree the .so and the FMU,
# packed once the rest of the top-level file has defined the documentation and
# the win64 tree (a deferred call).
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

# The FMI 3.0 DLL of the win64 tree, for the host tree's packing.
set(TB3_WIN64_DLL "${CMAKE_BINARY_DIR}/win64/fmi3/TelescopicBeam.dll")

# ---------------------------------------------------------------- generated from the FMI 2.0 modelDescription.xml
set(TB3_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated3")
set(TB3_MODEL_DESCRIPTION "${TB3_GENERATED_DIR}/modelDescription.xml")
set(TB3_VALUE_REFS "${TB3_GENERATED_DIR}/value_refs.h")
add_custom_command(
  OUTPUT "${TB3_MODEL_DESCRIPTION}"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py"
          "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${TB3_MODEL_DESCRIPTION}"
  DEPENDS "${CMAKE_SOURCE_DIR}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py"
          "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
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
# The shared wrapper sources (fmu_src/fmi), the FMI 3.0 entry points
# (fmu_src/fmi3) and the boom's adapter (its FMI 3.0 part under TB_FMI_VERSION == 3).
file(GLOB TB3_SHARED_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp")
file(GLOB TB3_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/*.cpp")
set(TB3_COMPILED_SOURCES ${TB3_SOURCES} ${TB3_SHARED_SOURCES} "${TB_MODEL_DIR}/model.cpp")
add_library(tb_fmi3 OBJECT ${TB3_COMPILED_SOURCES} "${TB3_VALUE_REFS}")
add_dependencies(tb_fmi3 tb3_value_refs)
# generated3 first: the shared sources see the FMI 3.0 variable table.
target_include_directories(tb_fmi3 PUBLIC
  "${TB3_GENERATED_DIR}" "${TB_MODEL_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi"
  "${CMAKE_SOURCE_DIR}/fmu_src/fmi3")
target_include_directories(tb_fmi3 SYSTEM PUBLIC "${FMI3_INCLUDE_DIR}")
target_link_libraries(tb_fmi3 PUBLIC tb_core)
tb_strict(tb_fmi3)

# ---------------------------------------------------------------- the shared library
add_library(TelescopicBeam3 MODULE $<TARGET_OBJECTS:tb_fmi3>)
target_link_libraries(TelescopicBeam3 PRIVATE tb_core)
# The binary of an FMU is named after its modelIdentifier: TelescopicBeam.so
# (.dll), in a folder of its own beside the FMI 2.0 one.
set_target_properties(TelescopicBeam3 PROPERTIES PREFIX "" OUTPUT_NAME "TelescopicBeam"
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fmi3")
tb_strict(TelescopicBeam3)
if(TB_WIN64_TREE)
  # As the FMI 2.0 DLL: the dllexport'ed fmi3* functions are the only exports,
  # the GCC runtime is linked in.
  target_link_options(TelescopicBeam3 PRIVATE -static -s "-Wl,--exclude-all-symbols")
  return()
endif()
set(TB3_EXPORTS_MAP "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/exports.map")
set_property(TARGET TelescopicBeam3 APPEND PROPERTY LINK_DEPENDS "${TB3_EXPORTS_MAP}")
target_link_options(TelescopicBeam3 PRIVATE "-Wl,--version-script=${TB3_EXPORTS_MAP}" "-Wl,--exclude-libs,ALL")
if(NOT TB_SANITIZE AND NOT TB_FUZZ)
  # Stripped as the FMI 2.0 library: the fmi3* exports stay in .dynsym.
  target_link_options(TelescopicBeam3 PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined" -s)
endif()

# ---------------------------------------------------------------- sources/buildDescription.xml
# FMI 3.0 lists the sources in sources/buildDescription.xml (FMI 2.0 in
# <SourceFiles>); written from the list compiled here, so they cannot differ.
set(TB3_BUILD_DESCRIPTION "${TB3_GENERATED_DIR}/buildDescription.xml")
set(_tb3_files "")
foreach(_f IN LISTS TB3_COMPILED_SOURCES TB_CORE_SOURCES)
  get_filename_component(_name "${_f}" NAME)
  string(APPEND _tb3_files "      <SourceFile name=\"${_name}\"/>\n")
endforeach()
file(GENERATE OUTPUT "${TB3_BUILD_DESCRIPTION}" CONTENT
"<?xml version=\"1.0\" encoding=\"UTF-8\"?>
<!-- Generated by cmake/fmi3.cmake from the files the binaries are built from. -->
<fmiBuildDescription fmiVersion=\"3.0\">
  <BuildConfiguration modelIdentifier=\"TelescopicBeam\">
    <SourceFileSet language=\"C++17\">
${_tb3_files}    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
")

# ---------------------------------------------------------------- the FMU archive
# Packed by pack_fmu.py as the FMI 2.0 FMU is, after the top-level file has
# defined the documentation and the win64 tree.
function(tb3_package)
  set(TB3_FMU "${CMAKE_BINARY_DIR}/TelescopicBeam-fmi3.fmu")
  set(_binaries --binary "x86_64-linux=$<TARGET_FILE:TelescopicBeam3>")
  set(_depends TelescopicBeam3)
  if(TB_WIN64)
    list(APPEND _binaries --binary "x86_64-windows=${TB3_WIN64_DLL}")
    list(APPEND _depends "${TB3_WIN64_DLL}")
  endif()
  set(_compiled_args)
  foreach(_f IN LISTS TB3_COMPILED_SOURCES TB_CORE_SOURCES)
    list(APPEND _compiled_args --compiled "${_f}")
  endforeach()
  file(GLOB _headers CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/*.h")
  # documentation/ as for the FMI 2.0 FMU, from the FMI 3.0 model description.
  set(_doc "${CMAKE_BINARY_DIR}/documentation3")
  set(_licenses "${_doc}/licenses/LICENSE.txt" "${_doc}/licenses/Eigen-copyright.txt")
  set(_model_page "${_doc}/model.md")
  set(_platforms --platform x86_64-linux)
  if(TB_WIN64)
    list(APPEND _platforms --platform x86_64-windows)
  endif()
  add_custom_command(
    OUTPUT "${_doc}/index.html" ${_licenses} "${_model_page}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
            "${TB3_MODEL_DESCRIPTION}" "${_doc}/index.html" ${_platforms} --eigen-version "${Eigen3_VERSION}"
            --build-description "${TB3_BUILD_DESCRIPTION}"
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/LICENSE" "${_doc}/licenses/LICENSE.txt"
    COMMAND "${CMAKE_COMMAND}" -E copy "${TB_EIGEN_LICENSE}" "${_doc}/licenses/Eigen-copyright.txt"
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/docs/model.md" "${_model_page}"
    DEPENDS "${TB3_MODEL_DESCRIPTION}" "${TB3_BUILD_DESCRIPTION}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
            "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py" "${CMAKE_SOURCE_DIR}/LICENSE" "${TB_EIGEN_LICENSE}"
            "${CMAKE_SOURCE_DIR}/docs/model.md"
    COMMENT "Generating the FMI 3.0 documentation/index.html"
    VERBATIM)
  add_custom_command(
    OUTPUT "${TB3_FMU}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
            --model-description "${TB3_MODEL_DESCRIPTION}" --build-description "${TB3_BUILD_DESCRIPTION}"
            --out "${TB3_FMU}" ${_binaries}
            ${_compiled_args} --header "${TB3_VALUE_REFS}" --header "${TB_XML_RANGES}" --eigen "${TB_EIGEN_INCLUDE_DIR}"
            --documentation "${_doc}"
    DEPENDS ${_depends} "${TB3_MODEL_DESCRIPTION}" "${TB3_BUILD_DESCRIPTION}" "${TB3_VALUE_REFS}" "${TB_XML_RANGES}"
            "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py" "${_doc}/index.html" ${_licenses} "${_model_page}"
            ${TB3_COMPILED_SOURCES} ${TB_CORE_SOURCES} ${_headers} ${TB_SOURCE_HEADERS}
    COMMENT "Packaging TelescopicBeam-fmi3.fmu"
    VERBATIM)
  add_custom_target(fmu3 ALL DEPENDS "${TB3_FMU}")
  if(TB_WIN64)
    add_dependencies(fmu3 win64)  # the DLL is the win64 tree's byproduct, built by that target
  endif()
  add_dependencies(fmus fmu3)
endfunction()
cmake_language(DEFER CALL tb3_package)
