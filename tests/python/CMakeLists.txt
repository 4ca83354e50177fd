# The lynxstack Python module against the command-line tool on the same
# inputs, its Simulator with a controller written in Python, and its errors
# (pytest on Debian's python3).
if(NOT TARGET lynxstack_python)
  return()
endif()
foreach(_suite Module Simulator)
  string(TOLOWER ${_suite} _file)
  add_test(NAME Python.${_suite}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_file}.py)
  set_tests_properties(Python.${_suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LYNXSTACK_BIN=$<TARGET_FILE:lynxstack>"
    TIMEOUT 600)
endforeach()
