find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module keeps link time low on a 2-core machine.
add_executable(core_tests
  core/geometry_test.cc
  core/forward_kinematics_test.cc
  core/inverse_kinematics_test.cc
  core/cube_grasps_test.cc
  core/block_randomizer_test.cc
  core/referee_test.cc
  core/state_file_test.cc
  core/field_check_test.cc
  core/demand_test.cc
  core/course_setpoints_test.cc
)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core_tests PRIVATE lynxstack::core GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(sim)
add_subdirectory(estimators)
add_subdirectory(ocp)
add_subdirectory(control)
add_subdirectory(team)
add_subdirectory(match)
add_subdirectory(integration)
add_subdirectory(trials)
add_subdirectory(api)
add_subdirectory(app)
add_subdirectory(viewer)
add_subdirectory(install_consumer)
add_subdirectory(fuzz)
add_subdirectory(hardening)
add_subdirectory(${PROJECT_SOURCE_DIR}/python/tests ${CMAKE_BINARY_DIR}/python/tests)
add_subdirectory(layers)

# The sources as clang-format makes them (.clang-format: Google, 100
# columns); scripts/check_format.sh --fix formats them.
add_test(NAME Format.SourcesAreClangFormatted
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)

# The notebooks, executed headless on their checked-in data
# (notebooks_data/run_notebooks.sh).
add_test(NAME Notebooks.ExecuteOnTheCheckedInData
         COMMAND bash ${PROJECT_SOURCE_DIR}/notebooks_data/run_notebooks.sh)
# matches_from_python imports this tree's Python module.
set_tests_properties(Notebooks.ExecuteOnTheCheckedInData PROPERTIES TIMEOUT 600
  ENVIRONMENT "LYNXSTACK_PYTHONPATH=${CMAKE_BINARY_DIR}/python")

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/, which scripts/setup.sh builds under CI=true or
# LYNXSTACK_SANITIZE=1; skipped without it). Alone: its own suite runs two
# tests at a time and starts the Slurm daemons too.
add_test(NAME Sanitizers.WholeSuiteUnderAsanAndUbsan
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh test)
set_tests_properties(Sanitizers.WholeSuiteUnderAsanAndUbsan PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 2400 RUN_SERIAL TRUE)

# ctest -j2 starts the longest tests first when it knows their costs
# (Testing/Temporary/CTestCostData.txt, written by each run); a fresh tree,
# as in CI, does not, and ran them in declaration order, the longest last.
# It starts from the costs measured in CI (scripts/update_test_costs.sh);
# only the order depends on them, never a result.
set(LYNXSTACK_COST_DATA ${PROJECT_BINARY_DIR}/Testing/Temporary/CTestCostData.txt)
if(NOT EXISTS ${LYNXSTACK_COST_DATA})
  configure_file(test_costs.txt ${LYNXSTACK_COST_DATA} COPYONLY)
endif()
