# libFuzzer targets (clang, -DTB_FUZZ=ON), linked against the wrapper's
# objects and the core directly, each run by ctest for TB_FUZZ_SECONDS over
# a copy of its corpus (tests/fuzz/corpus/<target>).
set(TB_FUZZ_SECONDS 30 CACHE STRING "Seconds per fuzz target in ctest")

foreach(target fuzz_deserialize fuzz_call_sequence)
  add_executable(${target} ${target}.cpp $<TARGET_OBJECTS:tb_fmi>)
  target_link_libraries(${target} PRIVATE tb_core)
  target_include_directories(${target} PRIVATE
    "${CMAKE_SOURCE_DIR}/fmu_src" "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TB_GENERATED_DIR}")
  target_include_directories(${target} SYSTEM PRIVATE "${FMI2_INCLUDE_DIR}")
  add_dependencies(${target} tb_value_refs)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  tb_strict(${target})
  add_test(NAME ${target}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" "$<TARGET_FILE:${target}>"
            "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" "${CMAKE_CURRENT_BINARY_DIR}/${target}.work"
            "${TB_FUZZ_SECONDS}" "${CMAKE_CURRENT_BINARY_DIR}/${target}.summary")
  set_tests_properties(${target} PROPERTIES LABELS "fuzz" TIMEOUT 900)
endforeach()
