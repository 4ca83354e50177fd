# cmake -P script: install, configure the consumer, build it, run it.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# Every library the installed targets link is a target the package config
# finds (lynxstack::*, Eigen3::, Ceres::, PkgConfig::), never a bare name
# that links only where the linker happens to look.
file(GLOB targets_files ${WORK_DIR}/prefix/lib*/cmake/lynxstack/lynxstackTargets.cmake)
file(STRINGS "${targets_files}" links REGEX "INTERFACE_LINK_LIBRARIES")
foreach(line IN LISTS links)
  string(REGEX REPLACE ".*INTERFACE_LINK_LIBRARIES \"(.*)\".*" "\\1" items "${line}")
  string(REPLACE "\\$<LINK_ONLY:>" "" items "${items}")
  foreach(item IN LISTS items)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item AND NOT item MATCHES "::")
      message(FATAL_ERROR "installed targets link a bare library name: ${item}")
    endif()
  endforeach()
endforeach()
# A clean environment: only what the package config finds is found.
run(env -i PATH=/usr/bin:/bin ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}")
run(env -i PATH=/usr/bin:/bin ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
if(NOT last_output MATCHES "x_mm=255.325 blocks=13 winner=tie fit=too_few_samples plan=no_start")
  message(FATAL_ERROR "consumer printed: ${last_output}")
endif()
message(STATUS "consumer: ${last_output}")
