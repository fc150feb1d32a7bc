# libFuzzer targets (clang, -DTB_FUZZ=ON), linked against the wrapper's
# objects and the core directly, each run by ctest for TB_FUZZ_SECONDS over
# a copy of its corpus (tests/fuzz/corpus/<target>): fuzz_* on the FMI 2.0
# entry points, fuzz3_* on the FMI 3.0 ones. ctest runs them in parallel
# (make test: -j JOBS), so four targets cost about 2 x TB_FUZZ_SECONDS on two cores.
# make test sets 10 s (a smoke run over the corpus and a little beyond it),
# make fuzz the long campaign (docs/verification.md#sanitizers-and-fuzzing).
set(TB_FUZZ_SECONDS 10 CACHE STRING "Seconds per fuzz target in ctest")
# Start-up, the corpus's replay and the final stats on top of the fuzzing time.
math(EXPR _fuzz_timeout "${TB_FUZZ_SECONDS} + 300")

function(tb_fuzz_target target objects wrapper generated_dir headers_dir value_refs)
  add_executable(${target} ${target}.cpp $<TARGET_OBJECTS:${wrapper}> $<TARGET_OBJECTS:${objects}>)
  target_link_libraries(${target} PRIVATE TelescopicBeam_core)
  target_include_directories(${target} PRIVATE
    "${generated_dir}" "${CMAKE_SOURCE_DIR}/fmu_src/telescopic_beam" "${CMAKE_SOURCE_DIR}/fmu_src/fmi")
  target_include_directories(${target} SYSTEM PRIVATE "${headers_dir}")
  add_dependencies(${target} ${value_refs})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  tb_strict(${target})
  add_test(NAME ${target}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" "$<TARGET_FILE:${target}>"
            "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" "${CMAKE_CURRENT_BINARY_DIR}/${target}.work"
            "${TB_FUZZ_SECONDS}" "${CMAKE_CURRENT_BINARY_DIR}/${target}.summary")
  # COST: started right after the driver's cycles, before the unit tests.
  set_tests_properties(${target} PROPERTIES LABELS "fuzz" TIMEOUT ${_fuzz_timeout} COST ${TB_FUZZ_SECONDS})
  add_dependencies(ctest_programs ${target})
endfunction()

foreach(target fuzz_deserialize fuzz_call_sequence)
  tb_fuzz_target(${target} TelescopicBeam_fmi tb_fmi2_wrapper "${TelescopicBeam_GENERATED_DIR}" "${FMI2_INCLUDE_DIR}"
                 TelescopicBeam_value_refs)
endforeach()
foreach(target fuzz3_deserialize fuzz3_call_sequence)
  tb_fuzz_target(${target} TelescopicBeam3_fmi tb_fmi3_wrapper "${TelescopicBeam3_GENERATED_DIR}" "${FMI3_INCLUDE_DIR}"
                 TelescopicBeam3_value_refs)
endforeach()
