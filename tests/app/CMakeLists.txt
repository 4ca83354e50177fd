# The lynxstack command, run as a user runs it: a subprocess, its stdout,
# stderr and exit code.
add_executable(cli_tests cli_test.cc trials_cli_test.cc)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
  lynxstack::core lynxstack_warnings)
target_compile_definitions(cli_tests PRIVATE
  LYNXSTACK_CLI="$<TARGET_FILE:lynxstack>"
  LYNXSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests lynxstack)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
