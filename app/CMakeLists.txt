# The lynxstack command: a thin main() with git-style subcommands, one file
# each. Each parses its flags, calls the library, prints, and maps failures to
# an exit code (0 ok, 1 runtime failure, 2 bad usage or bad input).

# The subcommands as a library: the command and the command-line fuzz target
# (tests/fuzz) parse the same command line.
add_library(lynxstack_commands STATIC
  commands.cc
  kin_command.cc
  score_command.cc
  world_command.cc
  sim_command.cc
  script_flags.cc
  match_command.cc
  bench_match.cc
  bench_forecast.cc
  trials_command.cc
  tournament_command.cc
  replay_command.cc
  calibrate_command.cc
  synthlog_command.cc
  bench_command.cc
  score_report.cc
)
target_include_directories(lynxstack_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lynxstack_commands
  PUBLIC lynxstack::core lynxstack::sim lynxstack::estimators lynxstack::ocp lynxstack::control
         lynxstack::team lynxstack::match lynxstack::trials lynxstack::api CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE lynxstack_warnings)

add_executable(lynxstack main.cc)
target_link_libraries(lynxstack PRIVATE lynxstack_commands lynxstack_warnings)
install(TARGETS lynxstack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
