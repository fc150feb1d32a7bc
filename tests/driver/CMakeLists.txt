# Masters of the FMU that load its binary as an importer would.
#
# fmu_history, fmu3_history: the same fmi2 (fmi3) calls on any platform's
# binary, as a CSV history; built here and in the win64 tree (run under Wine
# by tests/fmu/test_fmu_win64.py).
if(WIN32)
  set(_platform shared_library_win32.cpp)
else()
  set(_platform shared_library.cpp)
endif()
add_executable(fmu_history fmu_history.cpp ${_platform} fmu_library_entries.cpp)
target_include_directories(fmu_history PRIVATE
  "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TelescopicBeam_GENERATED_DIR}")
target_include_directories(fmu_history SYSTEM PRIVATE "${FMI2_INCLUDE_DIR}")
add_dependencies(fmu_history TelescopicBeam_value_refs)
# fmu3_history sees the FMI 3.0 value references and instantiation token.
add_executable(fmu3_history fmu3_history.cpp ${_platform} fmu3_library_entries.cpp)
target_include_directories(fmu3_history PRIVATE "${TelescopicBeam3_GENERATED_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi")
target_include_directories(fmu3_history SYSTEM PRIVATE "${FMI3_INCLUDE_DIR}")
add_dependencies(fmu3_history TelescopicBeam3_value_refs)
foreach(_history fmu_history fmu3_history)
  if(WIN32)
    # A console program that needs no MinGW DLL next to it under Wine.
    target_link_options(${_history} PRIVATE -static)
  else()
    target_link_libraries(${_history} PRIVATE ${CMAKE_DL_LIBS})
  endif()
  tb_strict(${_history})
endforeach()
if(WIN32)
  return()
endif()

# fmu_driver, a dlopen master: threads, allocation cycles and the C-level
# contract (NULL pointers, foreign handles), registered with ctest.
add_executable(fmu_driver driver.cpp shared_library.cpp fmu_library_entries.cpp)
target_include_directories(fmu_driver PRIVATE
  "${CMAKE_SOURCE_DIR}/fmu_src/fmi" "${TelescopicBeam_GENERATED_DIR}")
target_include_directories(fmu_driver SYSTEM PRIVATE "${FMI2_INCLUDE_DIR}")
add_dependencies(fmu_driver TelescopicBeam_value_refs TelescopicBeam)
find_package(Threads REQUIRED)
target_link_libraries(fmu_driver PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
tb_strict(fmu_driver)

set(_so "$<TARGET_FILE:TelescopicBeam>")
add_test(NAME fmu_driver_threads COMMAND fmu_driver "${_so}" threads 8)
add_test(NAME fmu_driver_contract COMMAND fmu_driver "${_so}" contract)
if(TB_SANITIZE)
  # 100 lives of an instance under AddressSanitizer + LeakSanitizer + UBSan:
  # every path of a life (driver.cpp's one_cycle) ten times, each n_modes 25
  # times, the table built twice.
  add_test(NAME fmu_driver_cycles_asan COMMAND fmu_driver "${_so}" cycles 100)
  # A long test of the sanitizer tree: ctest -j starts it first (COST) rather
  # than ending the run with it alone.
  set_tests_properties(fmu_driver_cycles_asan PROPERTIES COST 1000
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
else()
  add_test(NAME fmu_driver_cycles COMMAND fmu_driver "${_so}" cycles 50)
endif()
set_tests_properties(fmu_driver_threads fmu_driver_contract PROPERTIES LABELS "fmu")

# fmu3_driver: the same thread check on the FMI 3.0 FMU.
add_executable(fmu3_driver fmu3_driver.cpp shared_library.cpp fmu3_library_entries.cpp)
target_include_directories(fmu3_driver PRIVATE "${TelescopicBeam3_GENERATED_DIR}" "${CMAKE_SOURCE_DIR}/fmu_src/fmi")
target_include_directories(fmu3_driver SYSTEM PRIVATE "${FMI3_INCLUDE_DIR}")
add_dependencies(fmu3_driver TelescopicBeam3_value_refs TelescopicBeam3)
target_link_libraries(fmu3_driver PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
tb_strict(fmu3_driver)
add_test(NAME fmu3_driver_threads COMMAND fmu3_driver "$<TARGET_FILE:TelescopicBeam3>" threads 8)
set_tests_properties(fmu3_driver_threads PROPERTIES LABELS "fmu")
add_dependencies(ctest_programs fmu_driver fmu3_driver)
