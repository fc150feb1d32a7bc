# One FMU per model over the shared FMI 2.0 wrapper (fmu_src/fmi), in the
# layout of the Reference FMUs: a model is a folder with
#
#   modelDescription.xml   its interface (the value references are generated from it)
#   model.cpp              the adapter between the wrapper and the core (defines tb_fmi::make_model)
#   core/*.cpp, *.h        the physics, knowing nothing of FMI
#   documentation.html     what the model is, for documentation/index.html
#
#   tb_add_fmu(NAME TruckChassis FOLDER fmu_src/truck_chassis DOCS docs/model.md docs/vehicle.md)
#
# DOCS: pages of the repository that travel in documentation/ under their own
# names, so that what sources/ and index.html cite resolves inside the FMU.
#
# builds the binary NAME in build/<folder's name>/ in both trees; the host tree
# packs build/NAME.fmu (binaries/linux64, binaries/win64 from the win64 tree,
# sources/, documentation/ with the licence) once the top-level file has
# defined the win64 tree (a deferred call). Call it before the top-level file
# returns for the win64 tree. The model's core uses no library but the
# standard one.

function(tb_add_fmu)
  cmake_parse_arguments(ARG "" "NAME;FOLDER" "DOCS" ${ARGN})
  set(_src "${CMAKE_SOURCE_DIR}/${ARG_FOLDER}")
  get_filename_component(_leaf "${ARG_FOLDER}" NAME)
  set(_bin "${CMAKE_BINARY_DIR}/${_leaf}")

  # The wrapper's and the model's namespaces are hidden by hidden_symbols.h
  # (the wrapper's, fmu_src/fmi): a copy beside the generated header, so that
  # no other header of the wrapper is on the core's include path.
  set(_hidden "${CMAKE_SOURCE_DIR}/fmu_src/fmi/hidden_symbols.h")
  configure_file("${_hidden}" "${_bin}/generated/hidden_symbols.h" COPYONLY)

  file(GLOB _core CONFIGURE_DEPENDS "${_src}/core/*.cpp")
  add_library(${ARG_NAME}_core STATIC ${_core})
  target_include_directories(${ARG_NAME}_core PUBLIC "${_src}/core" "${_bin}/generated")
  tb_strict(${ARG_NAME}_core)

  set(_value_refs "${_bin}/generated/value_refs.h")
  add_custom_command(
    OUTPUT "${_value_refs}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
            "${_src}/modelDescription.xml" "${_value_refs}"
    DEPENDS "${_src}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
    COMMENT "Generating ${_leaf}/generated/value_refs.h from its modelDescription.xml"
    VERBATIM)
  add_custom_target(${ARG_NAME}_value_refs DEPENDS "${_value_refs}")

  # The shared wrapper; make_model is the model's (model.cpp).
  file(GLOB _wrapper CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp" "${CMAKE_SOURCE_DIR}/fmu_src/fmi2/*.cpp")
  add_library(${ARG_NAME}_fmi OBJECT ${_wrapper} "${_src}/model.cpp" "${_value_refs}")
  add_dependencies(${ARG_NAME}_fmi ${ARG_NAME}_value_refs)
  # generated first: the wrapper sees this model's variable table.
  target_include_directories(${ARG_NAME}_fmi PUBLIC "${_bin}/generated" "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${_src}")
  target_include_directories(${ARG_NAME}_fmi SYSTEM PUBLIC "${FMI2_INCLUDE_DIR}")
  target_link_libraries(${ARG_NAME}_fmi PUBLIC ${ARG_NAME}_core)
  tb_strict(${ARG_NAME}_fmi)

  add_library(${ARG_NAME} MODULE $<TARGET_OBJECTS:${ARG_NAME}_fmi>)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_NAME}_core)
  set_target_properties(${ARG_NAME} PROPERTIES PREFIX "" OUTPUT_NAME "${ARG_NAME}" LIBRARY_OUTPUT_DIRECTORY "${_bin}")
  tb_strict(${ARG_NAME})
  if(TB_WIN64_TREE)
    # As the boom's DLL: only the dllexport'ed fmi2* leave it, the GCC runtime is linked in.
    target_link_options(${ARG_NAME} PRIVATE -static -s "-Wl,--exclude-all-symbols")
    return()
  endif()
  set(_exports "${CMAKE_SOURCE_DIR}/fmu_src/fmi2/exports.map")
  set_property(TARGET ${ARG_NAME} APPEND PROPERTY LINK_DEPENDS "${_exports}")
  target_link_options(${ARG_NAME} PRIVATE "-Wl,--version-script=${_exports}" "-Wl,--exclude-libs,ALL")
  if(NOT TB_SANITIZE AND NOT TB_FUZZ)
    # Stripped as the boom's (-s): the dynamic symbol table, the fmi2* exports, stays.
    target_link_options(${ARG_NAME} PRIVATE -static-libstdc++ -static-libgcc "-Wl,--no-undefined" -s)
  endif()

  # The win64 tree builds the DLL at the same place under build/win64.
  set(_dll "${CMAKE_BINARY_DIR}/win64/${_leaf}/${ARG_NAME}.dll")
  set_property(GLOBAL APPEND PROPERTY TB_WIN64_BYPRODUCTS "${_dll}")
  set(_compiled ${_wrapper} "${_src}/model.cpp" ${_core})
  set(_docs)
  foreach(_page IN LISTS ARG_DOCS)
    list(APPEND _docs "${CMAKE_SOURCE_DIR}/${_page}")
  endforeach()
  cmake_language(EVAL CODE
    "cmake_language(DEFER CALL tb_package_fmu [[${ARG_NAME}]] [[${_src}]] [[${_bin}]] [[${_dll}]] [[${_compiled}]]
     [[${_docs}]])")
endfunction()

# documentation/ and build/NAME.fmu, after the top-level file has set TB_WIN64.
function(tb_package_fmu name src bin dll compiled docs)
  set(_fmu "${CMAKE_BINARY_DIR}/${name}.fmu")
  set(_doc "${bin}/documentation")
  set(_pages)
  set(_copy_pages)
  foreach(_page IN LISTS docs)
    get_filename_component(_page_name "${_page}" NAME)
    list(APPEND _pages "${_doc}/${_page_name}")
    list(APPEND _copy_pages COMMAND "${CMAKE_COMMAND}" -E copy "${_page}" "${_doc}/${_page_name}")
  endforeach()
  set(_binaries --binary "linux64=$<TARGET_FILE:${name}>")
  set(_platforms --platform linux64)
  set(_depends ${name})
  if(TB_WIN64)
    list(APPEND _binaries --binary "win64=${dll}")
    list(APPEND _platforms --platform win64)
    list(APPEND _depends "${dll}")
  endif()
  add_custom_command(
    OUTPUT "${_doc}/index.html" "${_doc}/licenses/LICENSE.txt" ${_pages}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py"
            "${src}/modelDescription.xml" "${_doc}/index.html" ${_platforms}
            --about "${src}/documentation.html" --without-eigen
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_SOURCE_DIR}/LICENSE" "${_doc}/licenses/LICENSE.txt"
    ${_copy_pages}
    DEPENDS "${src}/modelDescription.xml" "${src}/documentation.html" ${docs}
            "${CMAKE_SOURCE_DIR}/fmu_src/gen_documentation.py" "${CMAKE_SOURCE_DIR}/fmu_src/gen_value_refs.py"
            "${CMAKE_SOURCE_DIR}/LICENSE"
    COMMENT "Generating ${name}'s documentation/index.html"
    VERBATIM)
  set(_compiled_args)
  foreach(_f IN LISTS compiled)
    list(APPEND _compiled_args --compiled "${_f}")
  endforeach()
  file(GLOB _headers CONFIGURE_DEPENDS "${src}/*.h" "${src}/core/*.h" "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.h")
  add_custom_command(
    OUTPUT "${_fmu}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
            --model-description "${src}/modelDescription.xml" --out "${_fmu}" ${_binaries}
            ${_compiled_args} --header "${bin}/generated/value_refs.h"
            --documentation "${_doc}"
    DEPENDS ${_depends} "${src}/modelDescription.xml" "${CMAKE_SOURCE_DIR}/fmu_src/pack_fmu.py"
            "${bin}/generated/value_refs.h" "${_doc}/index.html" "${_doc}/licenses/LICENSE.txt" ${_pages}
            ${compiled} ${_headers}
    COMMENT "Packaging ${name}.fmu"
    VERBATIM)
  add_custom_target(${name}_fmu ALL DEPENDS "${_fmu}")
  if(TB_WIN64)
    add_dependencies(${name}_fmu win64)
  endif()
  add_dependencies(fmu ${name}_fmu)
  add_dependencies(fmus ${name}_fmu)
endfunction()
