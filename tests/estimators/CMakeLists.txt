add_executable(estimators_tests
  turntable_fit_test.cc
  sensing_log_test.cc
  cramer_rao_test.cc
  turntable_tracker_test.cc
  turntable_model_test.cc
)
target_include_directories(estimators_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(estimators_tests PRIVATE lynxstack::estimators GTest::gtest_main
  lynxstack_warnings)
gtest_discover_tests(estimators_tests DISCOVERY_TIMEOUT 60)
