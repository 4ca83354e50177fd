# lynxstack::team: a team's Python script as a match policy
# (docs/TEAM_SCRIPTS.md), the protocol both ways: its requests and their
# parser, the replies, the line channel it talks over, its process, the Python stand-ins
# it imports (compiled in, cmake/EmbedStandins.cmake), and its Policy.
set(LYNXSTACK_STANDINS
  ${CMAKE_CURRENT_SOURCE_DIR}/python/lynxstack_launch.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/_lynxstack_channel.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/arm_controller.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/rospy.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/_lynxstack_compat.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/_lynxstack_py2_source.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/_lynxstack_py2_runtime.py
  ${CMAKE_CURRENT_SOURCE_DIR}/python/_lynxstack_numpy113.py)
# The list travels as one argument, its items joined by "|".
string(REPLACE ";" "|" LYNXSTACK_STANDINS_ARG "${LYNXSTACK_STANDINS}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/standins_files.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/standins_files.cc
          "-DFILES=${LYNXSTACK_STANDINS_ARG}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedStandins.cmake
  DEPENDS ${LYNXSTACK_STANDINS} ${PROJECT_SOURCE_DIR}/cmake/EmbedStandins.cmake
  COMMENT "Embedding the team-script stand-ins"
  VERBATIM)

lynxstack_add_module(NAME team
  SOURCES
    script_config.cc
    request.cc
    channel.cc
    listener.cc
    script_supervisor.cc
    capped_log.cc
    script_process.cc
    standins.cc
    ${CMAKE_CURRENT_BINARY_DIR}/standins_files.cc
    reply.cc
    script_policy.cc
  PUBLIC lynxstack::control nlohmann_json::nlohmann_json)
# It declares the File struct standins.cc also declares: not in one unity batch.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/standins_files.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
