# The library's entry points that are more than a call through: the
# tournament's standings and its files.
add_executable(api_tests tournament_test.cc)
target_link_libraries(api_tests PRIVATE lynxstack::api GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60)
