find_package(Ceres REQUIRED)
add_executable(estimators_tests
  turntable_fit_test.cc
  sensing_log_test.cc
  cramer_rao_test.cc
  turntable_tracker_test.cc
  turntable_model_test.cc
  track_cost_test.cc
  on_table_test.cc
  options_test.cc
)
# track_cost_test.cc and on_table_test.cc check internal headers of estimators/ (and so needs
# Ceres' headers itself).
target_include_directories(estimators_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests
  ${PROJECT_SOURCE_DIR}/estimators)
target_link_libraries(estimators_tests PRIVATE lynxstack::estimators Ceres::ceres GTest::gtest_main
  lynxstack_warnings)
gtest_discover_tests(estimators_tests DISCOVERY_TIMEOUT 60)
