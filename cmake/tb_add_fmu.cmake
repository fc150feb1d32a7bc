# One FMU per model over the shared FMI wrapper, in the layout of the
# Reference FMUs. A model is a folder with
#
#   modelDescription.xml   its FMI 2.0 interface (the value references are generated from it)
#   model.cpp              the adapter between the wrapper and the core (defines tb_fmi::make_model)
#   core/*.cpp, *.h        the physics, knowing nothing of FMI
#   documentation.html     what the model is, for documentation/index.html (optional)
#
# and the wrapper is three folders: fmu_src/fmi (what every standard shares),
# fmu_src/fmi2 and fmu_src/fmi3 (each standard's entry points).
#
#   tb_add_fmu(NAME DriveProfile FOLDER fmu_src/drive_profile DOCS docs/model.md docs/vehicle.md)
#
# NAME               the model identifier: the binary's name and build/NAME.fmu
# MODEL_DESCRIPTION  the interface, when it is not FOLDER/modelDescription.xml
# EIGEN              the core uses Eigen: linked, its headers in sources/, its licence in documentation/
# FMI3               also build/NAME-fmi3.fmu, the FMI 3.0 FMU of the same adapter and core, its model
#                    description generated from the FMI 2.0 one (fmu_src/fmi3/gen_model_description.py);
#                    the adapter compiles what only FMI 3.0 has under TB_FMI_VERSION == 3
# DOCS               pages of the repository that travel in documentation/ under their own names, so
#                    that what sources/ and index.html cite resolves inside the FMU
# PRECOMPILE         a header of the core (relative to FOLDER) that most of its files include, compiled
#                    once for the core's target (CMake's precompiled headers; sources/ builds do not use it)
#
# builds the binaries in build/<folder's name>/ (FMI 3.0: its fmi3/) in both
# trees; the host tree packs each FMU (binaries/linux64 and win64 from the
# win64 tree, sources/, documentation/ with the licences) once the top-level
# file has defined the win64 tree (a deferred call). Call it before the
# top-level file returns for the win64 tree. It sets <NAME>_GENERATED_DIR (and
# <NAME>3_GENERATED_DIR) to the folder of the generated value_refs.h, for the
# test programs.

function(tb_add_fmu)
  cmake_parse_arguments(ARG "EIGEN;FMI3" "NAME;FOLDER;MODEL_DESCRIPTION;PRECOMPILE" "DOCS" ${ARGN})
  set(_src "${CMAKE_SOURCE_DIR}/${ARG_FOLDER}")
  get_filename_component(_leaf "${ARG_FOLDER}" NAME)
  set(_bin "${CMAKE_BINARY_DIR}/${_leaf}")
  if(ARG_MODEL_DESCRIPTION)
    set(_xml "${CMAKE_SOURCE_DIR}/${ARG_MODEL_DESCRIPTION}")
  else()
    set(_xml "${_src}/modelDescription.xml")
  endif()
  set(_gen_refs "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py")

  # The core's include folder: the wrapper's hidden_symbols.h (a copy, so that
  # no other header of the wrapper is on the core's include path) and the
  # Integer variables' ranges, generated with the value references.
  set(_core_include "${_bin}/core_include")
  configure_file("${CMAKE_SOURCE_DIR}/fmu_src/fmi/hidden_symbols.h" "${_core_include}/hidden_symbols.h" COPYONLY)
  set(_value_refs "${_bin}/generated/value_refs.h")
  set(_ranges "${_core_include}/xml_ranges.h")
  add_custom_command(
    OUTPUT "${_value_refs}" "${_ranges}"
    COMMAND "${Python3_EXECUTABLE}" "${_gen_refs}" "${_xml}" "${_value_refs}" --ranges "${_ranges}"
    DEPENDS "${_xml}" "${_gen_refs}"
    COMMENT "Generating ${_leaf}/generated/value_refs.h from its modelDescription.xml"
    VERBATIM)
  add_custom_target(${ARG_NAME}_value_refs DEPENDS "${_value_refs}" "${_ranges}")

  file(GLOB _core CONFIGURE_DEPENDS "${_src}/core/*.cpp")
  add_library(${ARG_NAME}_core STATIC ${_core})
  target_include_directories(${ARG_NAME}_core PUBLIC "${_src}/core" "${_core_include}")
  add_dependencies(${ARG_NAME}_core ${ARG_NAME}_value_refs)
  if(ARG_EIGEN)
    target_link_libraries(${ARG_NAME}_core PUBLIC Eigen3::Eigen)
  endif()
  if(ARG_PRECOMPILE)
    target_precompile_headers(${ARG_NAME}_core PRIVATE "${_src}/${ARG_PRECOMPILE}")
  endif()
  tb_strict(${ARG_NAME}_core)
  # No core reads errno. With it, GCC guards every sqrt by a branch to the C
  # library's (to set errno on a negative argument), and a loop with a branch
  # stays off the vector registers (the point terms over the modes,
  # step_terms.cpp). The results are the same bits either way; the builds of
  # sources/ by an importer, without the flag, compute the same numbers.
  target_compile_options(${ARG_NAME}_core PRIVATE -fno-math-errno)
  set(${ARG_NAME}_GENERATED_DIR "${_bin}/generated" PARENT_SCOPE)

  _tb_fmu_binary(2 ${ARG_NAME} ${ARG_NAME} "${_src}" "${_bin}" "${_bin}/generated" ${ARG_NAME}_value_refs)
  set(_standards 2)
  if(ARG_FMI3)
    # The FMI 3.0 interface, generated from the FMI 2.0 one, and its value references.
    set(_gen3 "${_bin}/generated3")
    set(_xml3 "${_gen3}/modelDescription.xml")
    add_custom_command(
      OUTPUT "${_xml3}"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py" "${_xml}" "${_xml3}"
      DEPENDS "${_xml}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/gen_model_description.py" "${_gen_refs}"
      COMMENT "Generating ${_leaf}'s FMI 3.0 modelDescription.xml from the FMI 2.0 one"
      VERBATIM)
    add_custom_command(
      OUTPUT "${_gen3}/value_refs.h"
      COMMAND "${Python3_EXECUTABLE}" "${_gen_refs}" "${_xml3}" "${_gen3}/value_refs.h"
      DEPENDS "${_xml3}" "${_gen_refs}"
      COMMENT "Generating ${_leaf}'s FMI 3.0 value_refs.h"
      VERBATIM)
    add_custom_target(${ARG_NAME}3_value_refs DEPENDS "${_gen3}/value_refs.h")
    _tb_fmu_binary(3 ${ARG_NAME}3 ${ARG_NAME} "${_src}" "${_bin}/fmi3" "${_gen3}" ${ARG_NAME}3_value_refs)
    set(${ARG_NAME}3_GENERATED_DIR "${_gen3}" PARENT_SCOPE)
    list(APPEND _standards 3)
  endif()
  if(TB_WIN64_TREE)
    return()
  endif()

  set(_docs)
  foreach(_page IN LISTS ARG_DOCS)
    list(APPEND _docs "${CMAKE_SOURCE_DIR}/${_page}")
  endforeach()
  foreach(_version IN LISTS _standards)
    if(_version EQUAL 2)
      set(_target ${ARG_NAME})
      set(_md "${_xml}")
      set(_fmu "${CMAKE_BINARY_DIR}/${ARG_NAME}.fmu")
      set(_out "${_bin}")
      set(_generated "${_bin}/generated")
    else()
      set(_target ${ARG_NAME}3)
      set(_md "${_xml3}")
      set(_fmu "${CMAKE_BINARY_DIR}/${ARG_NAME}-fmi3.fmu")
      set(_out "${_bin}/fmi3")
      set(_generated "${_gen3}")
    endif()
    get_property(_compiled TARGET ${_target}_fmi PROPERTY TB_COMPILED)
    list(APPEND _compiled ${_core})
    file(RELATIVE_PATH _rel "${CMAKE_BINARY_DIR}" "${_out}")
    set(_dll "${CMAKE_BINARY_DIR}/win64/${_rel}/${ARG_NAME}.dll")
    set_property(GLOBAL APPEND PROPERTY TB_WIN64_BYPRODUCTS "${_dll}")
    cmake_language(EVAL CODE
      "cmake_language(DEFER CALL _tb_package_fmu ${_version} [[${ARG_NAME}]] [[${_target}]] [[${_src}]] [[${_out}]]
       [[${_md}]] [[${_fmu}]] [[${_dll}]] [[${_compiled}]] [[${_docs}]] [[${ARG_EIGEN}]] [[${_generated}]]
       [[${_ranges}]])")
  endforeach()
endfunction()

# The shared library `target` (file name `model_id`) of one standard in `out`:
# the wrapper's shared code, the standard's entry points, the model's adapter,
# over the model's core.
# The wrapper of one standard (fmu_src/fmi and fmu_src/fmi<version>), compiled
# once for every model of this tree: it reads the model's identity and variable
# table through model_identity() (fmu_src/fmi/model_identity.h), which each
# model compiles with its own generated value_refs.h.
function(_tb_wrapper version)
  set(_wrapper tb_fmi${version}_wrapper)
  if(TARGET ${_wrapper})
    return()
  endif()
  file(GLOB _shared CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp")
  list(FILTER _shared EXCLUDE REGEX "/model_identity\\.cpp$")
  file(GLOB _entries CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi${version}/*.cpp")
  add_library(${_wrapper} OBJECT ${_entries} ${_shared})
  set_property(TARGET ${_wrapper} PROPERTY TB_COMPILED ${_entries} ${_shared})
  target_include_directories(${_wrapper} PUBLIC "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${CMAKE_SOURCE_DIR}/fmu_src/fmi${version}")
  target_include_directories(${_wrapper} SYSTEM PUBLIC "${FMI${version}_INCLUDE_DIR}")
  tb_strict(${_wrapper})
  if(TB_FUZZ)
    # Coverage feedback for libFuzzer from the wrapper, whose branches the
    # fuzzers are after; the core's numerics stay uninstrumented (comparison
    # tracing in its inner loops would cost most of the executions).
    target_compile_options(${_wrapper} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

function(_tb_fmu_binary version target model_id src out generated value_refs)
  _tb_wrapper(${version})
  set(_own "${CMAKE_SOURCE_DIR}/fmu_src/fmi/model_identity.cpp" "${src}/model.cpp")
  get_property(_wrapper_sources TARGET tb_fmi${version}_wrapper PROPERTY TB_COMPILED)
  # An object library, so the shared library, the fuzz targets and anything
  # else link the very same objects (and the entry points stay exportable:
  # they come from objects, not from an archive that --exclude-libs hides).
  # TB_COMPILED: every source of the binary, the wrapper's too (sources/).
  add_library(${target}_fmi OBJECT ${_own})
  set_property(TARGET ${target}_fmi PROPERTY TB_COMPILED ${_wrapper_sources} ${_own})
  add_dependencies(${target}_fmi ${value_refs})
  # generated first: the model's variable table of this standard.
  target_include_directories(${target}_fmi PUBLIC "${generated}" "${src}")
  target_link_libraries(${target}_fmi PUBLIC tb_fmi${version}_wrapper ${model_id}_core)
  tb_strict(${target}_fmi)
  if(TB_FUZZ)
    target_compile_options(${target}_fmi PRIVATE -fsanitize=fuzzer-no-link)
  endif()

  add_library(${target} MODULE $<TARGET_OBJECTS:tb_fmi${version}_wrapper> $<TARGET_OBJECTS:${target}_fmi>)
  target_link_libraries(${target} PRIVATE ${model_id}_core)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME "${model_id}" LIBRARY_OUTPUT_DIRECTORY "${out}")
  tb_strict(${target})
  if(TB_WIN64_TREE)
    # The FMI headers mark the entry points __declspec(dllexport) on Windows:
    # they are the DLL's only exports (no automatic export of anything else).
    # -static links libstdc++, libgcc and winpthread in, so the DLL imports
    # only from KERNEL32 and the C runtime, which every Windows has; -s leaves
    # out the symbol table of all that.
    target_link_options(${target} PRIVATE -static -s "-Wl,--exclude-all-symbols")
    return()
  endif()
  # Only the entry points leave the library (version script; libstdc++, libgcc
  # and the core's symbols hidden by --exclude-libs), and the C++ runtime is
  # linked in so that the FMU loads in any host whatever its own libstdc++.
  set(_exports "${CMAKE_SOURCE_DIR}/fmu_src/fmi${version}/exports.map")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${_exports}")
  target_link_options(${target} PRIVATE "-Wl,--version-script=${_exports}" "-Wl,--exclude-libs,ALL")
  if(NOT TB_SANITIZE AND NOT TB_FUZZ)
    # The sanitizer runtimes live in the host executable, so a sanitized
    # library has undefined references by design and keeps the shared C++
    # runtime. The shipped library is stripped (-s: no .symtab of the runtime
    # linked in); its dynamic symbol table, the entry points, stays. The
    # sanitizer and fuzz builds keep their symbols for the stack traces.
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined" -s)
  endif()
endfunction()

# documentation/ and the FMU archive of one standard, after the top-level file
# has set TB_WIN64 and the win64 tree.
function(_tb_package_fmu version name target src out md fmu dll compiled docs eigen generated ranges)
  if(version EQUAL 2)
    set(_linux linux64)
    set(_windows win64)
  else()
    set(_linux x86_64-linux)
    set(_windows x86_64-windows)
  endif()
  set(_doc "${out}/documentation")
  set(_binaries --binary "${_linux}=$<TARGET_FILE:${target}>")
  set(_platforms --platform ${_linux})
  set(_depends ${target})
  if(TB_WIN64)
    list(APPEND _binaries --binary "${_windows}=${dll}")
    list(APPEND _platforms --platform ${_windows})
    list(APPEND _depends "${dll}")
  endif()

  # FMI 3.0 lists the sources in sources/buildDescription.xml (FMI 2.0 in
  # <SourceFiles>); written from the list compiled here, so they cannot differ.
  set(_build_description)
  set(_build_description_file)
  if(version EQUAL 3)
    set(_build_description_file "${out}/buildDescription.xml")
    set(_files "")
    foreach(_f IN LISTS compiled)
      get_filename_component(_file_name "${_f}" NAME)
      string(APPEND _files "      <SourceFile name=\"${_file_name}\"/>\n")
    endforeach()
    file(GENERATE OUTPUT "${_build_description_file}" CONTENT
"<?xml version=\"1.0\" encoding=\"UTF-8\"?>
<!-- Generated by cmake/tb_add_fmu.cmake from the files the binaries are built from. -->
<fmiBuildDescription fmiVersion=\"3.0\">
  <BuildConfiguration modelIdentifier=\"${name}\">
    <SourceFileSet language=\"C++17\">
${_files}    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
")
    set(_build_description --build-description "${_build_description_file}")
  endif()

  # documentation/: index.html from the model description (and the model's
  # documentation.html), the licences (the project's; Eigen's when its headers
  # are in sources/ and compiled into every binary) and the DOCS pages.
  set(_about --without-eigen)
  if(eigen)
    set(_about --eigen-version "${Eigen3_VERSION}")
  endif()
  set(_about_depends)
  if(EXISTS "${src}/documentation.html")
    list(APPEND _about --about "${src}/documentation.html")
    set(_about_depends "${src}/documentation.html")
  endif()
  set(_licenses "${_doc}/licenses/LICENSE.txt")
  set(_license_texts "${CMAKE_SOURCE_DIR}/LICENSE")
  set(_copy_licenses COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/LICENSE" "${_doc}/licenses/LICENSE.txt")
  set(_eigen)
  if(eigen)
    list(APPEND _licenses "${_doc}/licenses/Eigen-copyright.txt")
    list(APPEND _license_texts "${TB_EIGEN_LICENSE}")
    list(APPEND _copy_licenses COMMAND "${CMAKE_COMMAND}" -E copy "${TB_EIGEN_LICENSE}"
         "${_doc}/licenses/Eigen-copyright.txt")
    set(_eigen --eigen "${TB_EIGEN_INCLUDE_DIR}")
  endif()
  set(_pages)
  set(_copy_pages)
  foreach(_page IN LISTS docs)
    get_filename_component(_page_name "${_page}" NAME)
    list(APPEND _pages "${_doc}/${_page_name}")
    list(APPEND _copy_pages COMMAND "${CMAKE_COMMAND}" -E copy "${_page}" "${_doc}/${_page_name}")
  endforeach()
  add_custom_command(
    OUTPUT "${_doc}/index.html" ${_licenses} ${_pages}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
            "${md}" "${_doc}/index.html" ${_platforms} ${_about} ${_build_description}
    ${_copy_licenses}
    ${_copy_pages}
    DEPENDS "${md}" ${_about_depends} ${docs} ${_build_description_file}
            "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
            ${_license_texts}
    COMMENT "Generating ${name}'s FMI ${version}.0 documentation/index.html"
    VERBATIM)

  # pack_fmu.py checks that the model's source list names exactly the .cpp
  # files compiled here, lays sources/ out flat and writes the zip under a
  # temporary name, so a failed build never leaves a half-written FMU behind
  # for the tests or the harness.
  set(_compiled_args)
  foreach(_f IN LISTS compiled)
    list(APPEND _compiled_args --compiled "${_f}")
  endforeach()
  file(GLOB _headers CONFIGURE_DEPENDS "${src}/*.h" "${src}/core/*.h" "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.h"
       "${CMAKE_SOURCE_DIR}/fmu_src/fmi${version}/*.h")
  add_custom_command(
    OUTPUT "${fmu}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
            --model-description "${md}" ${_build_description} --out "${fmu}" ${_binaries}
            ${_compiled_args} --header "${generated}/value_refs.h" --header "${ranges}" ${_eigen}
            --documentation "${_doc}"
    DEPENDS ${_depends} "${md}" ${_build_description_file} "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
            "${generated}/value_refs.h" "${ranges}" "${_doc}/index.html" ${_licenses} ${_pages}
            ${compiled} ${_headers}
    COMMENT "Packaging ${name} (FMI ${version}.0)"
    VERBATIM)
  add_custom_target(${target}_fmu ALL DEPENDS "${fmu}")
  if(TB_WIN64)
    add_dependencies(${target}_fmu win64)  # the DLL is the win64 tree's byproduct, built by that target
  endif()
  add_dependencies(fmus ${target}_fmu)
endfunction()
