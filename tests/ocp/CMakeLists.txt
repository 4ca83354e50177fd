add_executable(ocp_tests interception_test.cc point_to_point_test.cc options_test.cc
  quintic_segment_test.cc finger_clearance_test.cc occupancy_test.cc trajectory_checks.cc)
target_include_directories(ocp_tests PRIVATE ${PROJECT_SOURCE_DIR}/ocp ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(ocp_tests PRIVATE lynxstack::ocp GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(ocp_tests DISCOVERY_TIMEOUT 60)
