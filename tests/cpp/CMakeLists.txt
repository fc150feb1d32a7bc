# Unit tests of the physics core (fmu_src/telescopic_beam/core), GoogleTest from Debian.
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)  # test_table_sharing's threads
include(GoogleTest)
add_executable(core_tests
  test_modes.cpp
  test_reference_figures.cpp
  test_basis_derivatives.cpp
  test_table.cpp
  test_integrator.cpp
  test_manufactured.cpp
  test_kinematics.cpp
  test_parameters.cpp
  test_fundamental_frequency.cpp
  test_no_allocation.cpp
  test_basis_orders.cpp
  test_base_coupling.cpp
  test_axial_load.cpp
  test_table_sharing.cpp
  test_step_terms.cpp
  test_more_stages.cpp
  test_vector_math.cpp)
target_link_libraries(core_tests PRIVATE TelescopicBeam_core GTest::gtest_main Threads::Threads)
tb_strict(core_tests)
# GoogleTest and Eigen parsed once for the 15 files, not in each.
target_precompile_headers(core_tests PRIVATE <gtest/gtest.h>
                          "${CMAKE_SOURCE_DIR}/fmu_src/telescopic_beam/core/eigen_dense.h")
# Under the sanitizers every test runs but the table's accuracy studies, which
# build one length table after another and compare it with direct evaluation
# at many points: the same code the remaining tests (TableSharing.*, the
# other LengthTable.* tests) and the driver's instance lives run under the
# sanitizers; the Release tree runs them all
# (docs/verification.md#what-make-test-costs).
if(TB_SANITIZE)
  string(JOIN ":" _accuracy_studies LengthTable.SameTipHistoryAsDirectPath LengthTable.AnotherBoomMatchesDirectEvaluationToo
         LengthTable.AssembledMatricesMatchDirectEvaluation LengthTable.VeeringWithinMillimetresIsResolved
         LengthTable.ErrorEstimateCoversTheTrueError)
  gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${_accuracy_studies}")
else()
  gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
endif()

# Unit tests of the chassis core (fmu_src/truck_chassis/core).
add_executable(chassis_tests test_truck_chassis.cpp)
target_link_libraries(chassis_tests PRIVATE TruckChassis_core GTest::gtest_main)
tb_strict(chassis_tests)
gtest_discover_tests(chassis_tests DISCOVERY_TIMEOUT 60)
add_dependencies(ctest_programs core_tests chassis_tests)
