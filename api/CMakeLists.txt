# The replay page's assets (viewer/), three.js among them from the npm
# registry (pinned in viewer/package-lock.json; scripts/setup.sh runs
# `npm ci` there), compiled in so that the installed command needs no files.
set(LYNXSTACK_THREE_JS ${PROJECT_SOURCE_DIR}/viewer/node_modules/three/build/three.min.js)
if(NOT EXISTS ${LYNXSTACK_THREE_JS})
  message(FATAL_ERROR "three.js is missing (${LYNXSTACK_THREE_JS}): run scripts/setup.sh, "
                      "or `npm ci --ignore-scripts` in viewer/")
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
          -DHTML=${PROJECT_SOURCE_DIR}/viewer/viewer.html -DJS=${PROJECT_SOURCE_DIR}/viewer/viewer.js
          -DTHREE=${LYNXSTACK_THREE_JS} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/viewer/viewer.html ${PROJECT_SOURCE_DIR}/viewer/viewer.js
          ${LYNXSTACK_THREE_JS} ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
  COMMENT "Embedding the replay page's assets")

# lynxstack::api: the library's entry points as the command and the Python
# package call them, so that both give the same result for the same input:
# requests by name (the policies, the sensing, the fault) with every value
# checked, and the results as the JSON the command prints and the package
# returns.
lynxstack_add_module(NAME api
  SOURCES
    json.cc
    team_policy.cc
    match_request.cc
    match_json.cc
    bench_match_json.cc
    calibrate.cc
    trials_batch.cc
    forecast_bench.cc
    replay_page.cc
    tournament.cc
    tournament_standings.cc
    tournament_files.cc
    ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  PUBLIC lynxstack::trials lynxstack::estimators nlohmann_json::nlohmann_json)
