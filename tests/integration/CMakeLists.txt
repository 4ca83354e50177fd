# Tests across modules: the simulator's sensing into the estimator.
add_executable(integration_tests sim_tracker_test.cc)
target_link_libraries(integration_tests PRIVATE lynxstack::sim lynxstack::estimators
  GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
