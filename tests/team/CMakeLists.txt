# Team scripts (docs/TEAM_SCRIPTS.md): the request parser in C++, and the
# whole path (lynxstack, its Python stand-ins, a script's process) by pytest
# on Debian's python3 with python3-pytest and python3-numpy.
add_executable(team_tests request_test.cc)
target_link_libraries(team_tests PRIVATE lynxstack::team GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(team_tests DISCOVERY_TIMEOUT 60)

foreach(suite interface clocks realtime bad_scripts compat bounds tournament)
  add_test(NAME TeamScripts.${suite}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(TeamScripts.${suite} PROPERTIES
    ENVIRONMENT "LYNXSTACK_BIN=$<TARGET_FILE:lynxstack>;LYNXSTACK_SOURCE=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endforeach()
