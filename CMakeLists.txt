cmake_minimum_required(VERSION 3.16)
project(lynxstack VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Build settings. See docs/ARCHITECTURE.md, "Known pitfalls on Debian 12":
# GCC 12 at -O3 miscompiled a gradient loop, so Release is -O2.
# ---------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Only over CMake's own default (-O3 for Release): flags a user set stay.
# (RelWithDebInfo's default is already -O2.)
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags for Release builds" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(LYNXSTACK_BUILD_TESTS "Build the Google Test suites" ON)
option(LYNXSTACK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The libFuzzer targets (clang only; scripts/fuzz.sh build makes build-fuzz/).
option(LYNXSTACK_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz" OFF)

# Unity builds: each target's sources compiled in batches of up to 8 files,
# one translation unit a batch, so that the heavy headers (CLI11 above all,
# Eigen, Ceres, gtest) are parsed and their inline code generated once a
# batch instead of once a file. On this 2-core machine it builds every
# target of a Release tree in 194 s instead of 358 s (docs/BENCHMARKS.md,
# "CI"). Sources keep their own includes, and names private to a file stay
# unique in its directory (a batch is one translation unit).
# LYNXSTACK_UNITY_BUILD=OFF builds file by file, to the same program: the
# same replays, byte for byte (matches of seeds 1 and 7, checked).
option(LYNXSTACK_UNITY_BUILD "Compile each target's sources in batches (CMake's UNITY_BUILD)" ON)
if(LYNXSTACK_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

include(GNUInstallDirs)

# Warnings for the project's own targets only (never for third-party headers,
# which are included as SYSTEM by their imported targets).
add_library(lynxstack_warnings INTERFACE)
target_compile_options(lynxstack_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
  -Wno-sign-conversion)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 REQUIRED)

include(cmake/LynxstackModule.cmake)
# The layers, each above everything it includes (docs/ARCHITECTURE.md;
# tests/layers checks it): the ground, the simulator beside the estimators
# and the planners, the controller, a team's script, the match, trials,
# the entry points (api), and on top the command and the Python package.
add_subdirectory(src)
add_subdirectory(sim)
add_subdirectory(estimators)
add_subdirectory(ocp)
add_subdirectory(control)
add_subdirectory(team)
add_subdirectory(match)
add_subdirectory(trials)
add_subdirectory(api)
add_subdirectory(app)
add_subdirectory(python)

if(LYNXSTACK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
elseif(LYNXSTACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LYNXSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# ---------------------------------------------------------------------------
# Install: libraries, public headers and an exported CMake package, so that
# another project can find_package(lynxstack) and link lynxstack::core.
# ---------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/lynxstack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lynxstackTargets
  NAMESPACE lynxstack::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lynxstack)
configure_package_config_file(cmake/lynxstackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lynxstackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lynxstack)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/lynxstackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/lynxstackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/lynxstackConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lynxstack)
