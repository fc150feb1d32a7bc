# The master's clock against the FMU's over tens of millions of steps
# (clock_checks.h): the shared wrapper's sources of each standard with a
# model that keeps only the time (null_model.cpp) in place of the beam, so a
# run costs seconds. Not in the sanitizer build, where it would cost minutes.
file(GLOB _shared CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi/*.cpp")
# The generated value-reference headers are not listed as sources: their GENERATED
# property belongs to the top directory (CMP0118), so add_dependencies orders them.
file(GLOB _fmi2 CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi2/*.cpp")
add_executable(fmi2_clock fmi2_clock.cpp null_model.cpp ${_shared} ${_fmi2})
add_dependencies(fmi2_clock TelescopicBeam_value_refs)
target_include_directories(fmi2_clock PRIVATE
  "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TelescopicBeam_GENERATED_DIR}")
target_include_directories(fmi2_clock SYSTEM PRIVATE "${FMI2_INCLUDE_DIR}")
tb_strict(fmi2_clock)

file(GLOB _fmi3 CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fmu_src/fmi3/*.cpp")
add_executable(fmi3_clock fmi3_clock.cpp null_model.cpp ${_shared} ${_fmi3})
add_dependencies(fmi3_clock TelescopicBeam3_value_refs)
# generated3 first: the shared sources see the FMI 3.0 variable table.
target_include_directories(fmi3_clock PRIVATE
  "${TelescopicBeam3_GENERATED_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${CMAKE_SOURCE_DIR}/fmu_src/fmi3")
target_include_directories(fmi3_clock SYSTEM PRIVATE "${FMI3_INCLUDE_DIR}")
tb_strict(fmi3_clock)

foreach(_test fmi2_clock fmi3_clock)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "fmu" TIMEOUT 300)
endforeach()
add_dependencies(ctest_programs fmi2_clock fmi3_clock)
