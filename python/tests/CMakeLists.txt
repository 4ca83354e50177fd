# The lynxstack Python package against the command-line tool on the same
# inputs, its Simulator with a controller written in Python, its errors,
# calls from several threads (pytest on Debian's python3): from the build
# tree (Python.*), and installed in a venv by pip (Python.InstalledPackage,
# the same tests and a wheel; not in the sanitizer tree).
if(NOT TARGET lynxstack_python)
  return()
endif()
set(_environment "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "LYNXSTACK_BIN=$<TARGET_FILE:lynxstack>")
if(LYNXSTACK_ASAN_RUNTIME)
  # The instrumented module in an uninstrumented python3 (python): ASan's
  # runtime and libstdc++ first, Python's allocations through malloc where
  # ASan sees them.
  # Leak checks off: the interpreter keeps its objects at exit by design.
  list(APPEND _environment "LD_PRELOAD=${LYNXSTACK_ASAN_RUNTIME}" "PYTHONMALLOC=malloc"
       "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
endif()
foreach(_suite Module Simulator Threads)
  string(TOLOWER ${_suite} _file)
  add_test(NAME Python.${_suite}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_file}.py)
  set_tests_properties(Python.${_suite} PROPERTIES
    ENVIRONMENT "${_environment}"
    TIMEOUT 600)
endforeach()

if(NOT LYNXSTACK_ASAN_RUNTIME)
  add_test(NAME Python.InstalledPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} $<TARGET_FILE:lynxstack>)
  set_tests_properties(Python.InstalledPackage PROPERTIES TIMEOUT 900)
endif()
