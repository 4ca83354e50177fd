add_executable(trials_tests trial_row_test.cc worker_pool_test.cc run_trial_test.cc
  progress_test.cc shard_settings_test.cc trial_summary_test.cc)
target_link_libraries(trials_tests PRIVATE lynxstack::trials GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(trials_tests DISCOVERY_TIMEOUT 60)
