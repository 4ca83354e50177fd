# The match: full matches of the policies, a match one tick at a time, the
# policy factory's options.
add_executable(match_tests match_test.cc match_session_test.cc options_test.cc
                           world_statistics_test.cc)
target_include_directories(match_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(match_tests PRIVATE lynxstack::match GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(match_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
