# The master's clock against the FMU's over tens of millions of steps
# (clock_checks.h): the shared wrapper's sources of each standard with a
# model that keeps only the time (null_model.cpp) in place of the beam, so a
# run costs seconds. Not in the sanitizer build, where it would cost minutes.
# The wrapper's objects of each standard, compiled once for the models, and
# model_identity.cpp with the beam's generated variable table.
# The generated value-reference headers are not listed as sources: their GENERATED
# property belongs to the top directory (CMP0118), so add_dependencies orders them.
set(_identity "${CMAKE_SOURCE_DIR}/fmu_src/fmi/model_identity.cpp")
add_executable(fmi2_clock fmi2_clock.cpp null_model.cpp "${_identity}" $<TARGET_OBJECTS:tb_fmi2_wrapper>)
add_dependencies(fmi2_clock TelescopicBeam_value_refs)
target_include_directories(fmi2_clock PRIVATE "${TelescopicBeam_GENERATED_DIR}")
target_link_libraries(fmi2_clock PRIVATE tb_fmi2_wrapper)
tb_strict(fmi2_clock)

add_executable(fmi3_clock fmi3_clock.cpp null_model.cpp "${_identity}" $<TARGET_OBJECTS:tb_fmi3_wrapper>)
add_dependencies(fmi3_clock TelescopicBeam3_value_refs)
target_include_directories(fmi3_clock PRIVATE "${TelescopicBeam3_GENERATED_DIR}")
target_link_libraries(fmi3_clock PRIVATE tb_fmi3_wrapper)
tb_strict(fmi3_clock)

foreach(_test fmi2_clock fmi3_clock)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "fmu" TIMEOUT 300)
endforeach()
add_dependencies(ctest_programs fmi2_clock fmi3_clock)
