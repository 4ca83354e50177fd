# The lynxstack Python module against the command-line tool on the same
# inputs, and its errors (pytest on Debian's python3).
if(NOT TARGET lynxstack_python)
  return()
endif()
add_test(NAME Python.Module
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py)
set_tests_properties(Python.Module PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LYNXSTACK_BIN=$<TARGET_FILE:lynxstack>"
  TIMEOUT 600)
