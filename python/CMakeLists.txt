# The `lynxstack` Python package (pybind11, Debian's pybind11-dev 2.10) over
# the library: bindings/ is its compiled part (_lynxstack), which calls the
# library's entry points (api/) as the command does and returns their
# results as Python objects; lynxstack/ its Python face (numpy arrays,
# paths, docstrings); tests/ its tests. Built into build/python/lynxstack/
# (PYTHONPATH=build/python imports it); `pip install .` (pyproject.toml,
# setup.py) builds this target and installs the package; `cmake --install`
# puts it where Debian's python3 finds it. Debian's python3, not the first
# on PATH: the module is built against its headers and ABI.
option(LYNXSTACK_BUILD_PYTHON "Build the lynxstack Python module" ON)
if(NOT LYNXSTACK_BUILD_PYTHON)
  return()
endif()
# Not in the fuzzing tree (it builds its fuzz targets only). In the
# sanitizer tree (scripts/sanitize.sh) the module is instrumented like the
# rest; python3 is not, so ASan's runtime must be loaded first, by
# LD_PRELOAD, and libstdc++ with it (ASan looks up the real __cxa_throw
# when it starts: with libstdc++ dlopen'ed later, the first exception
# thrown aborts in its interceptor). python/tests preloads
# LYNXSTACK_ASAN_RUNTIME, both libraries.
if(CMAKE_CXX_FLAGS MATCHES "fuzzer")
  message(STATUS "lynxstack: no Python module in a fuzzing build")
  return()
endif()
set(LYNXSTACK_ASAN_RUNTIME "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  foreach(_lib libasan.so libstdc++.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_lib}
                    OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(_path "${_path}" REALPATH)
    string(APPEND LYNXSTACK_ASAN_RUNTIME " ${_path}")
  endforeach()
  string(STRIP "${LYNXSTACK_ASAN_RUNTIME}" LYNXSTACK_ASAN_RUNTIME)
endif()
set(LYNXSTACK_ASAN_RUNTIME "${LYNXSTACK_ASAN_RUNTIME}" CACHE INTERNAL
    "what to preload into python3 for an instrumented module (space-separated)")
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "lynxstack: pybind11 not found (scripts/setup.sh installs pybind11-dev): "
                 "no Python module")
  return()
endif()

set(LYNXSTACK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/lynxstack)
# NO_EXTRAS: no link-time optimisation (GCC 12 and -O2 only: docs/ARCHITECTURE.md).
pybind11_add_module(lynxstack_python MODULE NO_EXTRAS
  bindings/module.cc bindings/simulator.cc bindings/calls.cc)
set_target_properties(lynxstack_python PROPERTIES
  OUTPUT_NAME _lynxstack
  LIBRARY_OUTPUT_DIRECTORY ${LYNXSTACK_PYTHON_DIR})
target_link_libraries(lynxstack_python PRIVATE lynxstack::api lynxstack_warnings)
if(LYNXSTACK_ASAN_RUNTIME)  # the module records the sanitizers' runtimes it needs
  target_link_options(lynxstack_python PRIVATE -fsanitize=address,undefined)
endif()

# The pure-Python part, copied beside it at build time (edits propagate).
set(LYNXSTACK_PYTHON_SOURCES __init__.py _geometry.py _matches.py _calibrate.py _replay.py
                             _simulator.py)
set(_copies "")
foreach(_file ${LYNXSTACK_PYTHON_SOURCES})
  add_custom_command(
    OUTPUT ${LYNXSTACK_PYTHON_DIR}/${_file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/lynxstack/${_file}
            ${LYNXSTACK_PYTHON_DIR}/${_file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lynxstack/${_file})
  list(APPEND _copies ${LYNXSTACK_PYTHON_DIR}/${_file})
endforeach()
add_custom_target(lynxstack_python_files ALL DEPENDS ${_copies})
add_dependencies(lynxstack_python lynxstack_python_files)

# Where Debian's python3 looks for packages under the install prefix
# (/usr/lib/python3/dist-packages for /usr, else lib/python3.X/dist-packages).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_site lib/python3/dist-packages)
else()
  set(_site lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages)
endif()
set(LYNXSTACK_PYTHON_INSTALL_DIR ${_site} CACHE STRING
    "where the lynxstack module is installed, relative to the prefix")
install(TARGETS lynxstack_python LIBRARY DESTINATION ${LYNXSTACK_PYTHON_INSTALL_DIR}/lynxstack)
list(TRANSFORM LYNXSTACK_PYTHON_SOURCES PREPEND lynxstack/)
install(FILES ${LYNXSTACK_PYTHON_SOURCES} DESTINATION ${LYNXSTACK_PYTHON_INSTALL_DIR}/lynxstack)
